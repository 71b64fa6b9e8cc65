#include <fur/mesh/pose.hpp>

#include <fur/base/error.hpp>
#include <fur/mesh/mesh.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace fur {

void validatePose(const Mesh& mesh, const Pose& pose, const char* source)
{
    if (pose.empty())
        return;
    const MeshDeformation& d = mesh.deformation;
    const auto fail = [&](const std::string& reason) { throw Error::at(source, "pose", reason); };
    if (pose.palette.size() != d.paletteSize)
        fail(std::to_string(pose.palette.size()) + " palette transforms for a mesh skinned to " +
             std::to_string(d.paletteSize));
    if (pose.morphWeights.size() != d.morphWeightCount)
        fail(std::to_string(pose.morphWeights.size()) + " morph weights for a mesh with " +
             std::to_string(d.morphWeightCount));
    for (std::size_t i = 0; i < pose.palette.size(); ++i)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(pose.palette[i][c][r]))
                    fail("palette transform " + std::to_string(i) + " is not finite");
    for (std::size_t i = 0; i < pose.morphWeights.size(); ++i)
        if (!std::isfinite(pose.morphWeights[i]))
            fail("morph weight " + std::to_string(i) + " is not finite");
}

DeformationBounds::DeformationBounds(const Mesh& mesh)
    : m_static(mesh.bounds()), m_skinned(mesh.deformation.skinned()), m_morphed(mesh.deformation.morphed())
{
    const MeshDeformation& d = mesh.deformation;
    m_perEntry.resize(d.paletteSize);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::dvec3 p(mesh.positions[v]);
        bool influenced = false;
        if (m_skinned)
            for (int k = 0; k < kMaxInfluences; ++k)
                if (d.influences[v].weights[std::size_t(k)] > 0.0f) {
                    m_perEntry[d.influences[v].joints[std::size_t(k)]].extend(p);
                    influenced = true;
                }
        if (!influenced)
            m_unskinned.extend(p);
    }
    m_maxDelta.assign(d.morphWeightCount, 0.0);
    if (m_morphed)
        for (const MorphRange& range : d.morphs)
            for (std::uint32_t k = 0; k < range.count; ++k) {
                const double len = glm::length(glm::dvec3(d.positionDeltas[range.firstDelta + k]));
                double& m = m_maxDelta[range.firstWeight + k];
                m = std::max(m, len);
            }
}

Bounds DeformationBounds::at(const Pose& pose) const
{
    if (pose.empty() || !(m_skinned || m_morphed))
        return m_static;
    // Morphs move a vertex by at most sum |w_k| |delta_k| before skinning.
    double grow = 0.0;
    if (m_morphed && pose.morphWeights.size() == m_maxDelta.size())
        for (std::size_t k = 0; k < m_maxDelta.size(); ++k)
            grow += std::abs(pose.morphWeights[k]) * m_maxDelta[k];
    Bounds out;
    if (!m_unskinned.empty())
        out.extend(m_unskinned.grown(grow));
    // A skinned vertex is a convex combination of its entries' transforms of
    // it, so it lies in the hull of the transformed boxes.
    if (m_skinned && pose.palette.size() == m_perEntry.size())
        for (std::size_t i = 0; i < m_perEntry.size(); ++i)
            if (!m_perEntry[i].empty())
                out.extend(m_perEntry[i].grown(grow).transformed(pose.palette[i]));
    return out;
}

PosedSurface poseSurface(const Mesh& mesh, const Pose& pose)
{
    validatePose(mesh, pose, "posed surface");
    const MeshDeformation& d = mesh.deformation;
    const std::vector<glm::vec4> stored = tangentFrames(mesh);
    PosedSurface out;
    const std::size_t n = mesh.vertexCount();
    out.positions.resize(n);
    out.normals.resize(n);
    out.tangents.resize(n);
    std::vector<glm::dmat3> inverseTransposes;
    for (const glm::dmat4& m : pose.palette) {
        const glm::dmat3 linear(m);
        inverseTransposes.push_back(
            std::abs(glm::determinant(linear)) > 1e-300 ? glm::transpose(glm::inverse(linear)) : linear);
    }
    for (std::size_t v = 0; v < n; ++v) {
        glm::dvec3 p(mesh.positions[v]), normal(mesh.normals[v]), tangent(stored[v]);
        if (d.morphed() && !pose.morphWeights.empty())
            for (std::uint32_t k = 0; k < d.morphs[v].count; ++k) {
                const double w = pose.morphWeights[d.morphs[v].firstWeight + k];
                p += w * glm::dvec3(d.positionDeltas[d.morphs[v].firstDelta + k]);
                normal += w * glm::dvec3(d.normalDeltas[d.morphs[v].firstDelta + k]);
            }
        if (d.skinned() && !pose.palette.empty()) {
            glm::dvec3 sp(0.0), sn(0.0), st(0.0);
            double total = 0.0;
            for (int k = 0; k < kMaxInfluences; ++k) {
                const double w = d.influences[v].weights[std::size_t(k)];
                if (!(w > 0.0))
                    continue;
                const std::size_t entry = d.influences[v].joints[std::size_t(k)];
                sp += w * glm::dvec3(pose.palette[entry] * glm::dvec4(p, 1.0));
                sn += w * (inverseTransposes[entry] * normal);
                st += w * (glm::dmat3(pose.palette[entry]) * tangent);
                total += w;
            }
            if (total > 0.0)
                p = sp, normal = sn, tangent = st;
        }
        const double length = glm::length(normal);
        normal = length > 1e-300 ? normal / length : glm::dvec3(mesh.normals[v]);
        glm::dvec3 inPlane = tangent - normal * glm::dot(normal, tangent);
        const double inPlaneLength = glm::length(inPlane);
        inPlane = inPlaneLength > 1e-12 ? inPlane / inPlaneLength : glm::dvec3(stored[v]);
        out.positions[v] = p;
        out.normals[v] = normal;
        out.tangents[v] = glm::vec4(glm::vec3(inPlane), stored[v].w);
    }
    return out;
}

} // namespace fur
