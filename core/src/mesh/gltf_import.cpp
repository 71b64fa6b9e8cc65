#include <fur/mesh/gltf_import.hpp>

#include <fur/base/error.hpp>

#include "mesh/gltf_accessor.hpp"
#include "mesh/gltf_model.hpp"
#include "mesh/gltf_scene.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <limits>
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

class Builder {
public:
    Builder(const tinygltf::Model& model, const std::string& path) : m_model(model), m_path(path) {}

    void addInstance(const Instance& instance)
    {
        const tinygltf::Mesh& mesh = m_model.meshes[static_cast<std::size_t>(instance.mesh)];
        const glm::dmat3 linear(instance.world);
        const double det = glm::determinant(linear);
        if (!(std::abs(det) > 1e-300) || !std::isfinite(det)) {
            // Zero scale is how exporters hide a node; it has no surface to grow fur on.
            m_warnings.push_back(
                named("node", std::size_t(instance.node), m_model.nodes[std::size_t(instance.node)].name) +
                " has a singular transform (zero scale): its mesh is skipped");
            return;
        }
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
            addPrimitive(mesh.primitives[p],
                         named("mesh", std::size_t(instance.mesh), mesh.name) + " primitive " +
                             std::to_string(p),
                         instance.world, normalMatrix, det < 0.0);
    }

    ImportedMesh finish();

private:
    void addPrimitive(const tinygltf::Primitive& primitive, const std::string& place, const glm::dmat4& world,
                      const glm::dmat3& normalMatrix, bool mirrored);

    const tinygltf::Model& m_model;
    const std::string& m_path;
    Mesh m_mesh;
    std::vector<char> m_normalKnown; // per vertex: the file gave a usable normal
    std::vector<char> m_uvKnown;     // per vertex: the file gave a UV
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
    bool m_morphTargets = false;
};

void Builder::addPrimitive(const tinygltf::Primitive& primitive, const std::string& place,
                           const glm::dmat4& world, const glm::dmat3& normalMatrix, bool mirrored)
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
    // _FURLENGTH is made for the purpose, so it wins over the colour.
    std::optional<gltf::FloatAccessor> length = read("_FURLENGTH", {TINYGLTF_TYPE_SCALAR});
    const bool lengthFromColour = !length && attribute(primitive, "COLOR_0");
    if (lengthFromColour)
        length = read("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4});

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
    if (!primitive.targets.empty())
        m_morphTargets = true;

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

        // COLOR_0 gives its red channel, not luminance: a length mask is
        // painted into one channel, and a luminance mix would let the other
        // channels (often left at white or used for other masks) leak in.
        float f = length ? length->values[std::size_t(v) * std::size_t(length->components)] : 1.0f;
        if (f < 0.0f) {
            f = 0.0f;
            ++m_negativeLengths;
        }
        m_mesh.lengthFactors.push_back(f);
    }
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
    if (m_morphTargets)
        m_warnings.push_back("morph targets ignored: the base shape is imported");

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
        const std::vector<glm::vec2> given = m_mesh.uvs;
        generateBoxUvs(m_mesh);
        for (std::size_t i = 0; i < given.size(); ++i)
            if (m_uvKnown[i])
                m_mesh.uvs[i] = given[i];
        m_warnings.push_back("TEXCOORD_0 missing in " + coverage(m_withUvs, m_primitives) +
                             ": box-projected UVs generated, textures may stretch or seam");
    }
    if (m_withUvs == m_primitives)
        out.attributes.push_back("TEXCOORD_0");
    else if (m_withUvs == 0)
        out.attributes.push_back("TEXCOORD_0 (generated)");
    else
        out.attributes.push_back("TEXCOORD_0 (generated for " + coverage(m_withUvs, m_primitives) + ")");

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

    validateMesh(m_mesh, m_path);
    out.mesh = std::move(m_mesh);
    out.warnings = std::move(m_warnings);
    return out;
}

} // namespace

ImportedMesh importGltf(const std::string& path)
{
    gltf::LoadedModel loaded = gltf::loadModel(path);
    const std::vector<Instance> instances = gltf::flattenScene(loaded.model, path);
    Builder builder(loaded.model, path);
    for (const Instance& instance : instances)
        builder.addInstance(instance);
    ImportedMesh out = builder.finish();
    out.warnings.insert(out.warnings.begin(), loaded.warnings.begin(), loaded.warnings.end());
    return out;
}

} // namespace fur
