#include <fur/mesh/gltf_import.hpp>

#include <fur/base/error.hpp>

#include "mesh/gltf_accessor.hpp"
#include "mesh/gltf_model.hpp"
#include "mesh/gltf_rig.hpp"
#include "mesh/gltf_scene.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>

namespace fur {
namespace {

using gltf::Instance;
using gltf::named;

// Ceilings on what one import may produce; a small file can instance a mesh
// many times, so the accessor bounds checks alone do not bound the output.
constexpr std::size_t kMaxVertices = std::size_t(1) << 24;
constexpr std::size_t kMaxIndices = std::size_t(3) << 25;
constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();

// Triangle list (indices into the primitive's vertices) for a triangle mode,
// with the winding the glTF spec defines for strips and fans. Strips and fans
// drop triangles with a repeated corner: those are restart joins, not faces.
std::vector<std::uint32_t> triangulate(const std::vector<std::uint32_t>& v, int mode)
{
    std::vector<std::uint32_t> out;
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (a != b && b != c && a != c)
            out.insert(out.end(), {a, b, c});
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        out.assign(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 3 * 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 0; i + 2 < v.size(); ++i)
            add(v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]);
    } else {
        for (std::size_t i = 1; i + 1 < v.size(); ++i)
            add(v[i], v[i + 1], v[0]);
    }
    return out;
}

std::optional<int> attribute(const tinygltf::Primitive& primitive, const char* name)
{
    const auto it = primitive.attributes.find(name);
    if (it == primitive.attributes.end())
        return std::nullopt;
    return it->second;
}

// Where a primitive's vertices are stored and what moves them.
struct Placement {
    enum class Kind {
        Baked,   // static: the node's world transform applied at import
        Skinned, // bound space; JOINTS/WEIGHTS into the skin's palette entries
        Rigid,   // the node's own space; one palette entry, the node's world transform
    };
    Kind kind = Kind::Baked;
    glm::dmat4 transform{1.0}; // applied to positions at import
    glm::dmat3 normalMatrix{1.0};
    bool mirrored = false;
    // Skinned: where the node places the primitive if its skin cannot be
    // used (the rest pose, as a static part); nullopt when that is singular.
    std::optional<std::pair<glm::dmat4, glm::dmat3>> unskinned;
    std::size_t entry = 0;                 // Rigid: the palette entry
    gltf::SkinPalette skin;                // Skinned
    const MorphWeightSet* morph = nullptr; // the instance's morph weights, if its mesh has targets
};

// The influences of one primitive's vertices, or why they cannot be used.
struct PrimitiveSkin {
    std::vector<SkinInfluences> influences; // per primitive vertex
    std::string problem;                    // non-empty: the primitive stays in the rest pose
};

class Builder {
public:
    Builder(const tinygltf::Model& model, const std::string& path, const gltf::SceneTree& tree,
            std::vector<MeshMaterial> materials, std::vector<MeshImage> images)
        : m_model(model), m_path(path), m_tree(tree)
    {
        m_mesh.materials = std::move(materials);
        m_mesh.images = std::move(images);
        m_rig.nodes = tree.nodes;
        m_rig.clips = gltf::readClips(model, tree, path, m_warnings);
        m_moving = gltf::movingNodes(tree, m_rig.clips);
        noteWhatIsNotDrawn();
    }

    void addInstance(const Instance& instance);
    ImportedMesh finish();

private:
    // A file's other scenes, said once (its cameras and lights are said
    // where the importer drops them, gltf_model.cpp's keepGeometry).
    void noteWhatIsNotDrawn()
    {
        if (m_model.scenes.size() > 1) {
            const int used = m_model.defaultScene != -1 ? m_model.defaultScene : 0;
            const std::string& name = m_model.scenes[std::size_t(used)].name;
            m_warnings.push_back("the file has " + std::to_string(m_model.scenes.size()) +
                                 " scenes: the default scene " + std::to_string(used) +
                                 (name.empty() ? "" : " '" + name + "'") + " is drawn, the others are not");
        }
    }

    void addPrimitive(const tinygltf::Primitive& primitive, const std::string& place, Placement placement);
    PrimitiveSkin readInfluences(const tinygltf::Primitive& primitive, const std::string& place,
                                 std::size_t count, const gltf::SkinPalette& skin);
    std::optional<gltf::SkinPalette> skinPalette(int skin);
    const MorphWeightSet* morphWeights(const tinygltf::Node& node, int rigNode, const tinygltf::Mesh& mesh);

    const tinygltf::Model& m_model;
    const std::string& m_path;
    const gltf::SceneTree& m_tree;
    Rig m_rig;
    std::vector<char> m_moving;                              // per rig node
    std::map<int, std::optional<gltf::SkinPalette>> m_skins; // per glTF skin, read once
    std::map<int, std::size_t> m_rigidEntries;               // per rig node
    std::vector<ImportedPart> m_parts;
    Mesh m_mesh;
    std::vector<SkinInfluences> m_influences; // per vertex (all weights 0 where not skinned)
    std::vector<MorphRange> m_morphs;         // per vertex
    bool m_deforms = false;
    std::vector<char> m_normalKnown;  // per vertex: the file gave a usable normal
    std::vector<char> m_uvKnown;      // per vertex: the file gave a UV
    std::vector<char> m_tangentKnown; // per vertex: the file gave a usable tangent (and a UV)
    std::size_t m_withTangents = 0;
    std::vector<std::string> m_warnings;
    std::size_t m_primitives = 0;
    std::size_t m_withNormals = 0;
    std::size_t m_withUvs = 0;
    std::size_t m_withFurLength = 0;
    std::size_t m_withColourLength = 0;
    std::size_t m_skipped = 0; // points and lines
    std::string m_firstSkipped;
    std::size_t m_badNormals = 0;
    std::size_t m_negativeLengths = 0;
};

std::optional<gltf::SkinPalette> Builder::skinPalette(int skin)
{
    const auto found = m_skins.find(skin);
    if (found != m_skins.end())
        return found->second;
    std::optional<gltf::SkinPalette> palette =
        gltf::readSkin(m_model, skin, m_tree, m_rig.palette, m_path, m_warnings);
    m_skins.emplace(skin, palette);
    return palette;
}

const MorphWeightSet* Builder::morphWeights(const tinygltf::Node& node, int rigNode,
                                            const tinygltf::Mesh& mesh)
{
    std::size_t targets = 0;
    for (const tinygltf::Primitive& p : mesh.primitives)
        targets = std::max(targets, p.targets.size());
    if (targets == 0)
        return nullptr;
    MorphWeightSet set;
    set.node = rigNode;
    set.first = m_rig.morphWeightCount();
    // The node's weights override the mesh's (glTF §3.7.2.2); neither: 0.
    const std::vector<double>& given = !node.weights.empty() ? node.weights : mesh.weights;
    set.defaults.assign(targets, 0.0);
    if (!given.empty() && given.size() != targets)
        m_warnings.push_back(named("node", std::size_t(m_tree.gltfIndex[std::size_t(rigNode)]), node.name) +
                             " has " + std::to_string(given.size()) + " morph weights for " +
                             std::to_string(targets) + " targets: the missing ones are 0");
    for (std::size_t k = 0; k < std::min(targets, given.size()); ++k)
        set.defaults[k] = std::isfinite(given[k]) ? given[k] : 0.0;
    m_rig.morphSets.push_back(std::move(set));
    return &m_rig.morphSets.back();
}

void Builder::addInstance(const Instance& instance)
{
    const tinygltf::Mesh& mesh = m_model.meshes[static_cast<std::size_t>(instance.mesh)];
    const tinygltf::Node& node = m_model.nodes[std::size_t(instance.node)];
    const int rigNode = m_tree.rigIndex[std::size_t(instance.node)];
    const std::string nodeName = named("node", std::size_t(instance.node), node.name);

    ImportedPart part;
    part.node = node.name;
    part.mesh = mesh.name;
    for (const tinygltf::Primitive& p : mesh.primitives)
        part.materials.push_back(p.material >= 0 && std::size_t(p.material) < m_mesh.materials.size()
                                     ? m_mesh.materials[std::size_t(p.material)].name
                                     : std::string());

    Placement baked;
    baked.transform = instance.world;
    const glm::dmat3 linear(instance.world);
    const double det = glm::determinant(linear);
    const bool singular = !(std::abs(det) > 1e-300) || !std::isfinite(det);
    if (!singular)
        baked.normalMatrix = glm::transpose(glm::inverse(linear));
    baked.mirrored = det < 0.0;

    // glTF: a skinned mesh's own node transform is ignored, the joints place
    // it; an animated node's parts move with a palette entry of their own.
    std::optional<gltf::SkinPalette> skin;
    if (node.skin != -1)
        skin = skinPalette(node.skin);
    Placement placement = baked;
    if (skin) {
        placement = Placement{};
        placement.kind = Placement::Kind::Skinned;
        placement.skin = *skin;
        placement.mirrored = false; // the joints place it; a mirroring pose is not looked for
        if (!singular)
            placement.unskinned.emplace(baked.transform, baked.normalMatrix);
        part.skin = node.skin;
    } else if (m_moving[std::size_t(rigNode)]) {
        placement = Placement{};
        placement.kind = Placement::Kind::Rigid;
        placement.mirrored = baked.mirrored;
        const auto found = m_rigidEntries.find(rigNode);
        if (found != m_rigidEntries.end()) {
            placement.entry = found->second;
        } else {
            placement.entry = m_rig.palette.size();
            m_rig.palette.push_back({rigNode, glm::dmat4(1.0)});
            m_rigidEntries.emplace(rigNode, placement.entry);
        }
    } else if (singular) {
        // Zero scale is how exporters hide a node; it has no surface to grow fur on.
        m_warnings.push_back(nodeName + " has a singular transform (zero scale): its mesh is skipped");
        return;
    }
    placement.morph = morphWeights(node, rigNode, mesh);
    part.morphTargets = placement.morph ? placement.morph->defaults.size() : 0;
    m_parts.push_back(std::move(part));

    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        const std::string place =
            named("mesh", std::size_t(instance.mesh), mesh.name) + " primitive " + std::to_string(p);
        const std::size_t firstIndex = m_mesh.indices.size();
        addPrimitive(mesh.primitives[p], place, placement);
        if (m_mesh.indices.size() == firstIndex)
            continue; // skipped
        MeshPart meshPart;
        meshPart.firstIndex = std::uint32_t(firstIndex);
        meshPart.indexCount = std::uint32_t(m_mesh.indices.size() - firstIndex);
        const int material = mesh.primitives[p].material;
        meshPart.material = material >= 0 && std::size_t(material) < m_mesh.materials.size() ? material : -1;
        meshPart.node = node.name;
        meshPart.mesh = mesh.name;
        meshPart.sourceNode = instance.node;
        meshPart.sourcePrimitive = int(p);
        m_mesh.parts.push_back(std::move(meshPart));
    }
}

PrimitiveSkin Builder::readInfluences(const tinygltf::Primitive& primitive, const std::string& place,
                                      std::size_t count, const gltf::SkinPalette& skin)
{
    PrimitiveSkin out;
    out.influences.resize(count);
    for (int set = 0; set < 2; ++set) {
        const std::string joints = "JOINTS_" + std::to_string(set);
        const std::string weights = "WEIGHTS_" + std::to_string(set);
        const std::optional<int> j = attribute(primitive, joints.c_str());
        const std::optional<int> w = attribute(primitive, weights.c_str());
        if (!j && !w)
            continue;
        if (!j || !w) {
            out.problem = "has " + (j ? joints : weights) + " without " + (j ? weights : joints);
            return out;
        }
        const gltf::FloatAccessor ja =
            gltf::readFloatAccessor(m_model, *j, {TINYGLTF_TYPE_VEC4}, m_path, place + " " + joints);
        const gltf::FloatAccessor wa =
            gltf::readFloatAccessor(m_model, *w, {TINYGLTF_TYPE_VEC4}, m_path, place + " " + weights);
        if (ja.count != count || wa.count != count)
            throw Error::at(m_path, place,
                            joints + "/" + weights + " have " + std::to_string(ja.count) + "/" +
                                std::to_string(wa.count) + " elements but POSITION has " +
                                std::to_string(count));
        for (std::size_t v = 0; v < count; ++v)
            for (int k = 0; k < 4; ++k) {
                const float weight = wa.values[v * 4 + std::size_t(k)];
                const float joint = ja.values[v * 4 + std::size_t(k)];
                const std::size_t slot = std::size_t(set * 4 + k);
                if (!(weight >= 0.0f)) {
                    out.problem = "has a negative weight at vertex " + std::to_string(v);
                    return out;
                }
                if (weight == 0.0f)
                    continue;
                if (!(joint >= 0.0f && joint == std::floor(joint) && double(joint) < double(skin.joints))) {
                    out.problem = "has joint index " + std::to_string(joint) + " at vertex " +
                                  std::to_string(v) + ", past the skin's " + std::to_string(skin.joints) +
                                  " joints";
                    return out;
                }
                out.influences[v].joints[slot] = std::uint16_t(skin.first + std::size_t(joint));
                out.influences[v].weights[slot] = weight;
            }
    }
    // Weights are meant to sum to 1; quantised ones miss by a little, so
    // every vertex is renormalised. A vertex with none cannot be placed.
    for (std::size_t v = 0; v < count; ++v) {
        SkinInfluences& in = out.influences[v];
        const double sum = std::accumulate(in.weights.begin(), in.weights.end(), 0.0);
        if (!(sum > 1e-12)) {
            out.problem = "has weights that sum to 0 at vertex " + std::to_string(v);
            return out;
        }
        for (float& w : in.weights)
            w = float(w / sum);
    }
    return out;
}

void Builder::addPrimitive(const tinygltf::Primitive& primitive, const std::string& place,
                           Placement placement)
{
    const int mode = primitive.mode;
    if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP) {
        if (m_skipped++ == 0)
            m_firstSkipped = place;
        return;
    }
    if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN)
        throw Error::at(m_path, place, "mode " + std::to_string(mode) + " is not a glTF primitive mode");
    const std::optional<int> positionIndex = attribute(primitive, "POSITION");
    if (!positionIndex) {
        m_warnings.push_back(place + " has no POSITION attribute: skipped");
        return;
    }
    const gltf::FloatAccessor positions =
        gltf::readFloatAccessor(m_model, *positionIndex, {TINYGLTF_TYPE_VEC3}, m_path, place + " POSITION");
    const std::size_t count = positions.count;

    // Every other attribute must describe the same vertices.
    auto read = [&](const char* name,
                    std::initializer_list<int> types) -> std::optional<gltf::FloatAccessor> {
        const std::optional<int> index = attribute(primitive, name);
        if (!index)
            return std::nullopt;
        gltf::FloatAccessor a = gltf::readFloatAccessor(m_model, *index, types, m_path, place + " " + name);
        if (a.count != count)
            throw Error::at(m_path, place,
                            std::string(name) + " has " + std::to_string(a.count) +
                                " elements but POSITION has " + std::to_string(count));
        return a;
    };
    const std::optional<gltf::FloatAccessor> normals = read("NORMAL", {TINYGLTF_TYPE_VEC3});
    const std::optional<gltf::FloatAccessor> uvs = read("TEXCOORD_0", {TINYGLTF_TYPE_VEC2});
    const std::optional<gltf::FloatAccessor> tangents = read("TANGENT", {TINYGLTF_TYPE_VEC4});
    // _FURLENGTH is made for the purpose, so it wins over the colour.
    std::optional<gltf::FloatAccessor> length = read("_FURLENGTH", {TINYGLTF_TYPE_SCALAR});
    const bool lengthFromColour = !length && attribute(primitive, "COLOR_0");
    if (lengthFromColour)
        length = read("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4});

    PrimitiveSkin skin;
    if (placement.kind == Placement::Kind::Skinned) {
        if (!attribute(primitive, "JOINTS_0") && !attribute(primitive, "JOINTS_1"))
            skin.problem = "has no JOINTS_0/WEIGHTS_0";
        else
            skin = readInfluences(primitive, place, count, placement.skin);
        if (!skin.problem.empty()) {
            if (!placement.unskinned) {
                m_warnings.push_back(place + " " + skin.problem +
                                     " and its node's transform is singular: skipped");
                return;
            }
            // The rest pose of an unusable skin: placed by its node, static.
            m_warnings.push_back(place + " " + skin.problem + ": it stays in the rest pose, unskinned");
            placement.kind = Placement::Kind::Baked;
            placement.transform = placement.unskinned->first;
            placement.normalMatrix = placement.unskinned->second;
            placement.mirrored = glm::determinant(glm::dmat3(placement.transform)) < 0.0;
        }
    }

    // Morph targets: POSITION and NORMAL deltas per target.
    std::vector<std::optional<gltf::FloatAccessor>> targetPositions, targetNormals;
    if (placement.morph)
        for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
            const std::map<std::string, int>& target = primitive.targets[t];
            auto readTarget = [&](const char* name) -> std::optional<gltf::FloatAccessor> {
                const auto it = target.find(name);
                if (it == target.end())
                    return std::nullopt;
                gltf::FloatAccessor a =
                    gltf::readFloatAccessor(m_model, it->second, {TINYGLTF_TYPE_VEC3}, m_path,
                                            place + " target " + std::to_string(t) + " " + name);
                if (a.count != count)
                    throw Error::at(m_path, place,
                                    "target " + std::to_string(t) + " " + name + " has " +
                                        std::to_string(a.count) + " elements but POSITION has " +
                                        std::to_string(count));
                return a;
            };
            targetPositions.push_back(readTarget("POSITION"));
            targetNormals.push_back(readTarget("NORMAL"));
        }
    const std::size_t targetCount = targetPositions.size();

    std::vector<std::uint32_t> corners;
    if (primitive.indices != -1) {
        corners = gltf::readIndexAccessor(m_model, primitive.indices, count, m_path, place + " indices");
    } else {
        corners.resize(count);
        for (std::size_t i = 0; i < count; ++i)
            corners[i] = std::uint32_t(i);
    }
    if (mode == TINYGLTF_MODE_TRIANGLES && corners.size() % 3 != 0)
        m_warnings.push_back(place + ": " + std::to_string(corners.size() % 3) +
                             " trailing indices do not form a triangle and are ignored");
    const std::vector<std::uint32_t> triangles = triangulate(corners, mode);
    if (triangles.empty()) {
        m_warnings.push_back(place + " has no complete triangle: skipped");
        return;
    }
    if (!primitive.targets.empty() && !placement.morph)
        m_warnings.push_back(place + " has morph targets its mesh does not list: ignored");

    // Only the vertices the triangles use: primitives often share one big
    // vertex buffer, and unused vertices would only widen the bounds.
    std::vector<std::uint32_t> remap(count, kUnused);
    std::vector<std::uint32_t> used;
    for (const std::uint32_t v : triangles)
        if (remap[v] == kUnused) {
            remap[v] = std::uint32_t(used.size());
            used.push_back(v);
        }
    const std::size_t base = m_mesh.positions.size();
    if (base + used.size() > kMaxVertices || m_mesh.indices.size() + triangles.size() > kMaxIndices)
        throw Error::at(m_path, place,
                        "the import would exceed " + std::to_string(kMaxVertices) + " vertices or " +
                            std::to_string(kMaxIndices / 3) + " triangles");

    constexpr double kFloatMax = std::numeric_limits<float>::max();
    const glm::dmat4& world = placement.transform;
    const glm::dmat3 deltaMatrix(world);
    const glm::dmat3& normalMatrix = placement.normalMatrix;
    const bool mirrored = placement.mirrored;
    for (const std::uint32_t v : used) {
        const float* p = &positions.values[std::size_t(v) * 3];
        const glm::dvec3 world3 = glm::dvec3(world * glm::dvec4(p[0], p[1], p[2], 1.0));
        if (!(std::abs(world3.x) <= kFloatMax && std::abs(world3.y) <= kFloatMax &&
              std::abs(world3.z) <= kFloatMax))
            throw Error::at(m_path, place,
                            "POSITION element " + std::to_string(v) +
                                " is out of float range after the node transform");
        m_mesh.positions.emplace_back(world3);

        glm::vec3 n(0.0f, 0.0f, 1.0f);
        bool known = false;
        if (normals) {
            const float* q = &normals->values[std::size_t(v) * 3];
            const glm::dvec3 t = normalMatrix * glm::dvec3(q[0], q[1], q[2]);
            const double len = glm::length(t);
            known = len > 1e-30 && std::isfinite(len);
            if (known)
                n = glm::vec3(t / len);
            else
                ++m_badNormals;
        }
        m_mesh.normals.push_back(n);
        m_normalKnown.push_back(known);

        m_mesh.uvs.push_back(
            uvs ? glm::vec2(uvs->values[std::size_t(v) * 2], uvs->values[std::size_t(v) * 2 + 1])
                : glm::vec2(0.0f));
        m_uvKnown.push_back(uvs.has_value());

        // A tangent goes with the surface (the linear part, not the normal
        // matrix); a mirroring transform flips its handedness.
        glm::vec4 tangent(1.0f, 0.0f, 0.0f, 1.0f);
        bool tangentKnown = false;
        if (tangents && uvs) {
            const float* q = &tangents->values[std::size_t(v) * 4];
            glm::dvec3 t = deltaMatrix * glm::dvec3(q[0], q[1], q[2]);
            t -= glm::dvec3(n) * glm::dot(glm::dvec3(n), t);
            const double len = glm::length(t);
            tangentKnown = known && len > 1e-12 && std::isfinite(len) && std::isfinite(q[3]);
            if (tangentKnown)
                tangent = glm::vec4(glm::vec3(t / len), (q[3] < 0.0f) != mirrored ? -1.0f : 1.0f);
        }
        m_mesh.tangents.push_back(tangent);
        m_tangentKnown.push_back(tangentKnown);

        // COLOR_0 gives its red channel, not luminance: a length mask is
        // painted into one channel, and a luminance mix would let the other
        // channels (often left at white or used for other masks) leak in.
        float f = length ? length->values[std::size_t(v) * std::size_t(length->components)] : 1.0f;
        if (f < 0.0f) {
            f = 0.0f;
            ++m_negativeLengths;
        }
        m_mesh.lengthFactors.push_back(f);

        SkinInfluences influence;
        if (placement.kind == Placement::Kind::Skinned) {
            influence = skin.influences[v];
        } else if (placement.kind == Placement::Kind::Rigid) {
            influence.joints[0] = std::uint16_t(placement.entry);
            influence.weights[0] = 1.0f;
        }
        m_influences.push_back(influence);

        MorphRange morph;
        if (placement.morph) {
            morph.firstDelta = std::uint32_t(m_mesh.deformation.positionDeltas.size());
            morph.firstWeight = std::uint32_t(placement.morph->first);
            morph.count = std::uint32_t(targetCount);
            for (std::size_t t = 0; t < targetCount; ++t) {
                const auto delta = [&](const std::optional<gltf::FloatAccessor>& a, const glm::dmat3& m) {
                    if (!a)
                        return glm::vec3(0.0f);
                    const float* d = &a->values[std::size_t(v) * 3];
                    return glm::vec3(m * glm::dvec3(d[0], d[1], d[2]));
                };
                m_mesh.deformation.positionDeltas.push_back(delta(targetPositions[t], deltaMatrix));
                m_mesh.deformation.normalDeltas.push_back(delta(targetNormals[t], normalMatrix));
            }
        }
        m_morphs.push_back(morph);
    }
    m_deforms |= placement.kind != Placement::Kind::Baked || placement.morph != nullptr;
    // A mirroring transform turns counter-clockwise into clockwise; swapping
    // two corners keeps the front faces front.
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
        m_mesh.indices.push_back(std::uint32_t(base + remap[triangles[t]]));
        m_mesh.indices.push_back(std::uint32_t(base + remap[triangles[t + (mirrored ? 2 : 1)]]));
        m_mesh.indices.push_back(std::uint32_t(base + remap[triangles[t + (mirrored ? 1 : 2)]]));
    }

    ++m_primitives;
    m_withNormals += normals.has_value();
    m_withUvs += uvs.has_value();
    m_withTangents += tangents && uvs;
    m_withFurLength += length && !lengthFromColour;
    m_withColourLength += lengthFromColour;
}

std::string coverage(std::size_t have, std::size_t total)
{
    return std::to_string(total - have) + " of " + std::to_string(total) + " primitives";
}

ImportedMesh Builder::finish()
{
    if (m_skipped > 0)
        m_warnings.push_back("skipped " + std::to_string(m_skipped) +
                             " point/line primitive(s), fur needs triangles (first: " + m_firstSkipped + ")");
    if (m_mesh.indices.empty())
        throw Error::at(m_path, "",
                        m_skipped > 0 ? "no triangles to import (only points and lines)"
                                      : "no triangles to import");
    ImportedMesh out;
    out.primitiveCount = m_primitives;
    out.attributes.push_back("POSITION");

    // Generated over the whole mesh so that normals stay smooth where a
    // primitive without normals meets one with; the file's own are kept.
    bool anyNormalMissing = false;
    for (const char k : m_normalKnown)
        anyNormalMissing |= !k;
    if (anyNormalMissing) {
        const std::vector<glm::vec3> given = m_mesh.normals;
        generateNormals(m_mesh);
        for (std::size_t i = 0; i < given.size(); ++i)
            if (m_normalKnown[i])
                m_mesh.normals[i] = given[i];
    }
    if (m_withNormals == m_primitives)
        out.attributes.push_back(m_badNormals ? "NORMAL (zero-length ones generated)" : "NORMAL");
    else if (m_withNormals == 0)
        out.attributes.push_back("NORMAL (generated)");
    else
        out.attributes.push_back("NORMAL (generated for " + coverage(m_withNormals, m_primitives) + ")");
    if (m_badNormals > 0)
        m_warnings.push_back(std::to_string(m_badNormals) +
                             " zero-length or degenerate normals replaced by generated ones");

    if (m_withUvs < m_primitives) {
        // Per face, splitting vertices at the seams: the per-vertex data
        // travels with the mesh while it is split.
        m_mesh.deformation.influences = std::move(m_influences);
        m_mesh.deformation.morphs = std::move(m_morphs);
        generateBoxUvs(m_mesh, &m_uvKnown);
        m_influences = std::move(m_mesh.deformation.influences);
        m_morphs = std::move(m_mesh.deformation.morphs);
        m_mesh.deformation.influences.clear();
        m_mesh.deformation.morphs.clear();
        m_warnings.push_back("TEXCOORD_0 missing in " + coverage(m_withUvs, m_primitives) +
                             ": box-projected UVs generated per face (seams where faces turn)");
    }
    // Tangents where the file gave none (or gave them for UVs it did not
    // have), from the UVs as they are now; split vertices are new, and their
    // UVs generated, so theirs are made too.
    m_tangentKnown.resize(m_mesh.positions.size(), 0);
    // A mirror seam's vertices are split too, and carry their skin and
    // morphs with them: those travel with the mesh again while it is split.
    m_mesh.deformation.influences = std::move(m_influences);
    m_mesh.deformation.morphs = std::move(m_morphs);
    generateTangents(m_mesh, &m_tangentKnown);
    m_influences = std::move(m_mesh.deformation.influences);
    m_morphs = std::move(m_mesh.deformation.morphs);
    m_mesh.deformation.influences.clear();
    m_mesh.deformation.morphs.clear();
    if (m_withUvs == m_primitives)
        out.attributes.push_back("TEXCOORD_0");
    else if (m_withUvs == 0)
        out.attributes.push_back("TEXCOORD_0 (generated)");
    else
        out.attributes.push_back("TEXCOORD_0 (generated for " + coverage(m_withUvs, m_primitives) + ")");
    if (m_withTangents == m_primitives)
        out.attributes.push_back("TANGENT");
    else if (m_withTangents == 0)
        out.attributes.push_back("TANGENT (generated)");
    else
        out.attributes.push_back("TANGENT (generated for " + coverage(m_withTangents, m_primitives) + ")");

    const std::size_t withLength = m_withFurLength + m_withColourLength;
    if (withLength == 0) {
        m_mesh.lengthFactors.clear(); // no length data: the preset's length applies unscaled
    } else {
        if (m_withFurLength > 0)
            out.attributes.push_back("_FURLENGTH as length");
        if (m_withColourLength > 0)
            out.attributes.push_back("COLOR_0 as length");
        if (withLength < m_primitives)
            m_warnings.push_back("no _FURLENGTH or COLOR_0 in " + coverage(withLength, m_primitives) +
                                 ": their length factor is 1.0");
        if (m_negativeLengths > 0)
            m_warnings.push_back(std::to_string(m_negativeLengths) + " negative length factors clamped to 0");
    }

    if (m_rig.palette.size() > 65535)
        throw Error::at(m_path, "",
                        "the scene's skins and animated nodes need " + std::to_string(m_rig.palette.size()) +
                            " transforms (at most 65535)");
    MeshDeformation& d = m_mesh.deformation;
    bool skinned = false;
    for (const SkinInfluences& in : m_influences)
        skinned |= in.weights[0] > 0.0f;
    if (m_deforms && skinned) {
        d.influences = std::move(m_influences);
        d.paletteSize = m_rig.palette.size();
        out.attributes.push_back("JOINTS/WEIGHTS (" + std::to_string(d.paletteSize) + " transforms)");
    } else {
        m_rig.palette.clear(); // nothing is moved by one
    }
    if (!d.positionDeltas.empty() || !m_rig.morphSets.empty()) {
        d.morphs = std::move(m_morphs);
        d.morphWeightCount = m_rig.morphWeightCount();
        out.attributes.push_back("morph targets (" + std::to_string(d.morphWeightCount) + " weights)");
    }
    m_mesh.up = {0.0f, 1.0f, 0.0f}; // glTF is +Y up and in metres
    m_mesh.unitMetres = 1.0;
    // Fur exported on a built-in shape keeps the shape's up, which its
    // stage, gravity and turntable go by (docs/gltf-extension.md).
    for (const MeshPart& part : m_mesh.parts)
        if (part.material >= 0)
            if (const auto& fur = m_mesh.materials[std::size_t(part.material)].fur; fur && fur->up) {
                m_mesh.up = *fur->up;
                break;
            }

    validateMesh(m_mesh, m_path);
    out.mesh = std::move(m_mesh);
    out.rig = std::move(m_rig);
    out.parts = std::move(m_parts);
    for (std::size_t i = 0; i < m_model.skins.size(); ++i)
        out.skins.push_back({m_model.skins[i].name, m_model.skins[i].joints.size()});
    out.warnings = std::move(m_warnings);
    return out;
}

} // namespace

ImportedMesh importGltf(const std::string& path)
{
    gltf::LoadedModel loaded = gltf::loadModel(path);
    const gltf::SceneTree tree = gltf::flattenScene(loaded.model, path);
    Builder builder(loaded.model, path, tree, std::move(loaded.materials), std::move(loaded.images));
    for (const Instance& instance : tree.instances)
        builder.addInstance(instance);
    ImportedMesh out = builder.finish();
    out.warnings.insert(out.warnings.begin(), loaded.warnings.begin(), loaded.warnings.end());
    return out;
}

} // namespace fur
