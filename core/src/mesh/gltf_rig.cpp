#include "mesh/gltf_rig.hpp"
#include "mesh/gltf_accessor.hpp"

#include <fur/base/error.hpp>

#include <algorithm>
#include <cmath>

namespace fur::gltf {
namespace {

std::optional<AnimatedProperty> propertyNamed(const std::string& path)
{
    if (path == "translation")
        return AnimatedProperty::Translation;
    if (path == "rotation")
        return AnimatedProperty::Rotation;
    if (path == "scale")
        return AnimatedProperty::Scale;
    if (path == "weights")
        return AnimatedProperty::Weights;
    return std::nullopt;
}

std::optional<Interpolation> interpolationNamed(const std::string& name)
{
    if (name.empty() || name == "LINEAR")
        return Interpolation::Linear;
    if (name == "STEP")
        return Interpolation::Step;
    if (name == "CUBICSPLINE")
        return Interpolation::CubicSpline;
    return std::nullopt;
}

// The morph target count of the mesh a node draws (0 without one).
std::size_t targetCount(const tinygltf::Model& model, int node)
{
    const int mesh = model.nodes[std::size_t(node)].mesh;
    if (mesh < 0 || std::size_t(mesh) >= model.meshes.size())
        return 0;
    std::size_t n = 0;
    for (const tinygltf::Primitive& p : model.meshes[std::size_t(mesh)].primitives)
        n = std::max(n, p.targets.size());
    return n;
}

// One channel, or the reason it cannot be used.
std::optional<AnimationChannel> readChannel(const tinygltf::Model& model,
                                            const tinygltf::Animation& animation,
                                            const tinygltf::AnimationChannel& c, const SceneTree& tree,
                                            const std::string& path, const std::string& place,
                                            std::string& why)
{
    const std::optional<AnimatedProperty> property = propertyNamed(c.target_path);
    if (!property) {
        why = "animates '" + c.target_path + "', which is not a node property";
        return std::nullopt;
    }
    if (c.target_node < 0 || std::size_t(c.target_node) >= model.nodes.size() ||
        tree.rigIndex[std::size_t(c.target_node)] < 0) {
        why = "targets node " + std::to_string(c.target_node) + ", which is not in the scene";
        return std::nullopt;
    }
    const RigNode& node = tree.nodes[std::size_t(tree.rigIndex[std::size_t(c.target_node)])];
    if (node.matrix && *property != AnimatedProperty::Weights) {
        why = "targets " + named("node", std::size_t(c.target_node), node.name) +
              ", which is given by a matrix (glTF forbids animating it)";
        return std::nullopt;
    }
    if (c.sampler < 0 || std::size_t(c.sampler) >= animation.samplers.size()) {
        why = "uses sampler " + std::to_string(c.sampler) + ", which is out of range";
        return std::nullopt;
    }
    const tinygltf::AnimationSampler& sampler = animation.samplers[std::size_t(c.sampler)];
    const std::optional<Interpolation> interpolation = interpolationNamed(sampler.interpolation);
    if (!interpolation) {
        why = "has interpolation '" + sampler.interpolation + "'";
        return std::nullopt;
    }
    AnimationChannel out;
    out.node = tree.rigIndex[std::size_t(c.target_node)];
    out.property = *property;
    out.interpolation = *interpolation;
    const FloatAccessor input =
        readFloatAccessor(model, sampler.input, {TINYGLTF_TYPE_SCALAR}, path, place + " input");
    if (input.count == 0) {
        why = "has no keys";
        return std::nullopt;
    }
    out.times.assign(input.values.begin(), input.values.end());
    for (std::size_t k = 1; k < out.times.size(); ++k)
        if (out.times[k] < out.times[k - 1]) {
            why = "has key times that go back (key " + std::to_string(k) + ")";
            return std::nullopt;
        }
    if (out.times.front() < 0.0) {
        why = "has a negative key time";
        return std::nullopt;
    }
    std::size_t components = 0;
    int type = TINYGLTF_TYPE_SCALAR;
    switch (*property) {
    case AnimatedProperty::Translation:
    case AnimatedProperty::Scale:
        components = 3;
        type = TINYGLTF_TYPE_VEC3;
        break;
    case AnimatedProperty::Rotation:
        components = 4;
        type = TINYGLTF_TYPE_VEC4;
        break;
    case AnimatedProperty::Weights:
        components = targetCount(model, c.target_node);
        if (components == 0) {
            why = "animates the morph weights of a node without morph targets";
            return std::nullopt;
        }
        break;
    }
    const FloatAccessor output = readFloatAccessor(model, sampler.output, {type}, path, place + " output");
    const std::size_t perKey = *interpolation == Interpolation::CubicSpline ? 3 : 1;
    const std::size_t expected = input.count * perKey * (type == TINYGLTF_TYPE_SCALAR ? components : 1);
    if (output.count != expected) {
        why = "has " + std::to_string(output.count) + " output elements for " + std::to_string(input.count) +
              " keys (expected " + std::to_string(expected) + ")";
        return std::nullopt;
    }
    out.values.assign(output.values.begin(), output.values.end());
    out.components = int(components);
    return out;
}

} // namespace

std::vector<AnimationClip> readClips(const tinygltf::Model& model, const SceneTree& tree,
                                     const std::string& path, std::vector<std::string>& warnings)
{
    std::vector<AnimationClip> clips;
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& animation = model.animations[a];
        AnimationClip clip;
        clip.name = animation.name.empty() ? "animation " + std::to_string(a) : animation.name;
        for (std::size_t c = 0; c < animation.channels.size(); ++c) {
            const std::string place = named("animation", a, animation.name) + " channel " + std::to_string(c);
            std::string why;
            std::optional<AnimationChannel> channel =
                readChannel(model, animation, animation.channels[c], tree, path, place, why);
            if (!channel) {
                warnings.push_back(place + " " + why + ": skipped");
                continue;
            }
            clip.duration = std::max(clip.duration, channel->times.back());
            clip.channels.push_back(std::move(*channel));
        }
        if (clip.channels.empty()) {
            warnings.push_back(named("animation", a, animation.name) + " has no usable channel: skipped");
            continue;
        }
        clips.push_back(std::move(clip));
    }
    return clips;
}

std::vector<char> movingNodes(const SceneTree& tree, const std::vector<AnimationClip>& clips)
{
    std::vector<char> moving(tree.nodes.size(), 0);
    for (const AnimationClip& clip : clips)
        for (const AnimationChannel& channel : clip.channels)
            if (channel.property != AnimatedProperty::Weights)
                moving[std::size_t(channel.node)] = 1;
    // Parents come first, so one pass carries motion down the tree.
    for (std::size_t i = 0; i < tree.nodes.size(); ++i)
        if (tree.nodes[i].parent >= 0 && moving[std::size_t(tree.nodes[i].parent)])
            moving[i] = 1;
    return moving;
}

std::optional<SkinPalette> readSkin(const tinygltf::Model& model, int skin, const SceneTree& tree,
                                    std::vector<PaletteEntry>& palette, const std::string& path,
                                    std::vector<std::string>& warnings)
{
    if (skin < 0 || std::size_t(skin) >= model.skins.size()) {
        warnings.push_back("skin " + std::to_string(skin) + " is out of range (the file has " +
                           std::to_string(model.skins.size()) + " skins): its meshes stay in the rest pose");
        return std::nullopt;
    }
    const tinygltf::Skin& s = model.skins[std::size_t(skin)];
    const std::string place = named("skin", std::size_t(skin), s.name);
    const auto reject = [&](const std::string& why) -> std::optional<SkinPalette> {
        warnings.push_back(place + " " + why + ": its meshes stay in the rest pose");
        return std::nullopt;
    };
    if (s.joints.empty())
        return reject("has no joints");
    if (s.joints.size() > 65535)
        return reject("has " + std::to_string(s.joints.size()) + " joints (at most 65535)");
    std::vector<glm::dmat4> inverseBind(s.joints.size(), glm::dmat4(1.0));
    if (s.inverseBindMatrices != -1) {
        const FloatAccessor m = readFloatAccessor(model, s.inverseBindMatrices, {TINYGLTF_TYPE_MAT4}, path,
                                                  place + " inverseBindMatrices");
        if (m.count < s.joints.size())
            return reject("has " + std::to_string(m.count) + " inverse bind matrices for " +
                          std::to_string(s.joints.size()) + " joints");
        for (std::size_t j = 0; j < s.joints.size(); ++j)
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    inverseBind[j][c][r] = m.values[j * 16 + std::size_t(c * 4 + r)];
    }
    SkinPalette out{palette.size(), s.joints.size()};
    std::vector<PaletteEntry> entries;
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
        const int joint = s.joints[j];
        if (joint < 0 || std::size_t(joint) >= model.nodes.size())
            return reject("joint " + std::to_string(j) + " is node " + std::to_string(joint) +
                          ", which does not exist (the file has " + std::to_string(model.nodes.size()) +
                          " nodes)");
        if (tree.rigIndex[std::size_t(joint)] < 0)
            return reject("joint " + std::to_string(j) + " is " +
                          named("node", std::size_t(joint), model.nodes[std::size_t(joint)].name) +
                          ", which is not in the scene");
        entries.push_back({tree.rigIndex[std::size_t(joint)], inverseBind[j]});
    }
    palette.insert(palette.end(), entries.begin(), entries.end());
    return out;
}

} // namespace fur::gltf
