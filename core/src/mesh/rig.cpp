#include <fur/mesh/rig.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace fur {
namespace {

// Unit quaternion (x, y, z, w) in place; a zero one stays the identity.
void normaliseQuaternion(double* q)
{
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(len > 1e-300)) {
        q[0] = q[1] = q[2] = 0.0;
        q[3] = 1.0;
        return;
    }
    for (int i = 0; i < 4; ++i)
        q[i] /= len;
}

// Spherical interpolation the short way: q and -q are the same rotation, so
// the end with the negative dot product is flipped first (glTF §3.11.3).
void slerpShortest(const double* a, const double* b, double s, double* out)
{
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    double sign = 1.0;
    if (d < 0.0) {
        d = -d;
        sign = -1.0;
    }
    double wa = 1.0 - s, wb = s;
    if (d < 1.0 - 1e-9) { // otherwise the ends coincide and the linear mix is exact enough
        const double theta = std::acos(std::min(d, 1.0));
        const double sinTheta = std::sin(theta);
        wa = std::sin((1.0 - s) * theta) / sinTheta;
        wb = std::sin(s * theta) / sinTheta;
    }
    for (int i = 0; i < 4; ++i)
        out[i] = wa * a[i] + sign * wb * b[i];
    normaliseQuaternion(out);
}

glm::dmat4 localMatrix(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s)
{
    glm::dmat4 m = glm::mat4_cast(r);
    for (int c = 0; c < 3; ++c)
        m[c] *= s[c];
    m[3] = glm::dvec4(t, 1.0);
    return m; // T * R * S
}

} // namespace

std::vector<double> AnimationChannel::sample(double time) const
{
    const std::size_t c = std::size_t(components);
    const std::size_t keys = times.size();
    const bool cubic = interpolation == Interpolation::CubicSpline;
    // Key k's value; with CUBICSPLINE the in-tangent comes before it and the
    // out-tangent after.
    const auto value = [&](std::size_t k) { return &values[(cubic ? 3 * k + 1 : k) * c]; };
    std::vector<double> out(c, 0.0);
    if (keys == 0 || c == 0)
        return out;
    if (keys == 1 || !(time > times.front())) {
        std::copy_n(value(0), c, out.begin());
    } else if (time >= times.back()) {
        std::copy_n(value(keys - 1), c, out.begin());
    } else {
        const std::size_t k =
            std::size_t(std::upper_bound(times.begin(), times.end(), time) - times.begin()) - 1;
        const double span = times[k + 1] - times[k];
        const double s = (time - times[k]) / span;
        const double* a = value(k);
        const double* b = value(k + 1);
        if (interpolation == Interpolation::Step) {
            std::copy_n(a, c, out.begin());
        } else if (cubic) {
            // Hermite: p(s) = (2s^3 - 3s^2 + 1) v_k + (s^3 - 2s^2 + s) span b_k
            //               + (-2s^3 + 3s^2) v_k+1 + (s^3 - s^2) span a_k+1,
            // b_k key k's out-tangent, a_k+1 key k+1's in-tangent (glTF Appendix C).
            const double* outTangent = &values[(3 * k + 2) * c];
            const double* inTangent = &values[(3 * (k + 1)) * c];
            const double s2 = s * s, s3 = s2 * s;
            const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
            const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
            for (std::size_t i = 0; i < c; ++i)
                out[i] = h00 * a[i] + h10 * span * outTangent[i] + h01 * b[i] + h11 * span * inTangent[i];
        } else if (property == AnimatedProperty::Rotation && c == 4) {
            slerpShortest(a, b, s, out.data());
        } else {
            for (std::size_t i = 0; i < c; ++i)
                out[i] = a[i] + (b[i] - a[i]) * s;
        }
    }
    if (property == AnimatedProperty::Rotation && c == 4)
        normaliseQuaternion(out.data());
    return out;
}

std::size_t Rig::morphWeightCount() const
{
    std::size_t n = 0;
    for (const MorphWeightSet& set : morphSets)
        n = std::max(n, set.first + set.defaults.size());
    return n;
}

std::optional<int> Rig::findClip(const std::string& nameOrIndex) const
{
    for (std::size_t i = 0; i < clips.size(); ++i)
        if (clips[i].name == nameOrIndex)
            return int(i);
    if (!nameOrIndex.empty() && nameOrIndex.find_first_not_of("0123456789") == std::string::npos &&
        nameOrIndex.size() < 10) {
        const int index = std::stoi(nameOrIndex);
        if (std::size_t(index) < clips.size())
            return index;
    }
    return std::nullopt;
}

double Rig::wrappedTime(int clip, double time) const
{
    if (clip < 0 || std::size_t(clip) >= clips.size() || !std::isfinite(time))
        return 0.0;
    const double duration = clips[std::size_t(clip)].duration;
    if (!(duration > 0.0))
        return 0.0;
    const double t = time - duration * std::floor(time / duration);
    return t < duration ? std::max(t, 0.0) : 0.0; // rounding can land on the end itself
}

double Rig::clipTime(int clip, double time, Playback playback) const
{
    if (playback == Playback::Loop)
        return wrappedTime(clip, time);
    const double duration = clips[std::size_t(clip)].duration;
    return std::isfinite(time) ? std::clamp(time, 0.0, duration) : 0.0;
}

std::vector<glm::dmat4> Rig::worldTransforms(int clip, double time, Playback playback) const
{
    std::vector<glm::dvec3> translation(nodes.size()), scale(nodes.size());
    std::vector<glm::dquat> rotation(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        translation[i] = nodes[i].translation;
        rotation[i] = nodes[i].rotation;
        scale[i] = nodes[i].scale;
    }
    if (clip >= 0 && std::size_t(clip) < clips.size()) {
        const double t = clipTime(clip, time, playback);
        for (const AnimationChannel& channel : clips[std::size_t(clip)].channels) {
            const std::size_t n = std::size_t(channel.node);
            if (n >= nodes.size() || channel.property == AnimatedProperty::Weights)
                continue;
            const std::vector<double> v = channel.sample(t);
            if (channel.property == AnimatedProperty::Translation && v.size() == 3)
                translation[n] = {v[0], v[1], v[2]};
            else if (channel.property == AnimatedProperty::Scale && v.size() == 3)
                scale[n] = {v[0], v[1], v[2]};
            else if (channel.property == AnimatedProperty::Rotation && v.size() == 4)
                rotation[n] = glm::dquat(v[3], v[0], v[1], v[2]);
        }
    }
    std::vector<glm::dmat4> world(nodes.size(), glm::dmat4(1.0));
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const RigNode& node = nodes[i];
        const glm::dmat4 local =
            node.matrix ? *node.matrix : localMatrix(translation[i], rotation[i], scale[i]);
        world[i] = node.parent >= 0 ? world[std::size_t(node.parent)] * local : local;
    }
    return world;
}

Pose Rig::pose(int clip, double time, Playback playback) const
{
    Pose pose;
    if (!deforms())
        return pose;
    const std::vector<glm::dmat4> world = worldTransforms(clip, time, playback);
    pose.palette.reserve(palette.size());
    for (const PaletteEntry& entry : palette)
        pose.palette.push_back(world[std::size_t(entry.node)] * entry.inverseBind);
    pose.morphWeights.assign(morphWeightCount(), 0.0);
    for (const MorphWeightSet& set : morphSets)
        std::copy(set.defaults.begin(), set.defaults.end(),
                  pose.morphWeights.begin() + std::ptrdiff_t(set.first));
    if (clip >= 0 && std::size_t(clip) < clips.size()) {
        const double t = clipTime(clip, time, playback);
        for (const AnimationChannel& channel : clips[std::size_t(clip)].channels) {
            if (channel.property != AnimatedProperty::Weights)
                continue;
            for (const MorphWeightSet& set : morphSets) {
                if (set.node != channel.node || std::size_t(channel.components) != set.defaults.size())
                    continue;
                const std::vector<double> v = channel.sample(t);
                std::copy(v.begin(), v.end(), pose.morphWeights.begin() + std::ptrdiff_t(set.first));
            }
        }
    }
    return pose;
}

} // namespace fur
