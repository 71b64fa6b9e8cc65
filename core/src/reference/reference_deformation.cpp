#include "reference/reference_deformation.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace fur::reference {

PosedVertices poseVertices(const Mesh& mesh, const Pose& pose, const std::vector<glm::vec4>* tangents)
{
    const MeshDeformation& d = mesh.deformation;
    const std::size_t n = mesh.vertexCount();
    std::vector<glm::dmat3> normalMatrices;
    for (const glm::dmat4& p : pose.palette) {
        const glm::dmat3 linear(p);
        normalMatrices.push_back(
            std::abs(glm::determinant(linear)) > 1e-300 ? glm::transpose(glm::inverse(linear)) : linear);
    }
    PosedVertices out;
    out.positions.resize(n);
    out.normals.resize(n);
    if (tangents)
        out.tangents.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        glm::dvec3 p(mesh.positions[v]);
        glm::dvec3 normal(mesh.normals[v]);
        glm::dvec3 tangent = tangents ? glm::dvec3((*tangents)[v]) : glm::dvec3(0.0);
        if (d.morphed() && !pose.morphWeights.empty()) {
            const MorphRange& range = d.morphs[v];
            for (std::uint32_t k = 0; k < range.count; ++k) {
                const double w = pose.morphWeights[range.firstWeight + k];
                p += w * glm::dvec3(d.positionDeltas[range.firstDelta + k]);
                normal += w * glm::dvec3(d.normalDeltas[range.firstDelta + k]);
            }
        }
        if (d.skinned() && !pose.palette.empty()) {
            glm::dvec3 skinnedP(0.0), skinnedN(0.0), skinnedT(0.0);
            double total = 0.0;
            for (int k = 0; k < kMaxInfluences; ++k) {
                const double w = d.influences[v].weights[std::size_t(k)];
                if (w <= 0.0)
                    continue;
                const std::size_t joint = d.influences[v].joints[std::size_t(k)];
                skinnedP += w * glm::dvec3(pose.palette[joint] * glm::dvec4(p, 1.0));
                skinnedN += w * (normalMatrices[joint] * normal);
                skinnedT += w * (glm::dmat3(pose.palette[joint]) * tangent);
                total += w;
            }
            if (total > 0.0) {
                p = skinnedP;
                normal = skinnedN;
                tangent = skinnedT;
            }
        }
        const double length = glm::length(normal);
        out.positions[v] = p;
        if (tangents)
            out.tangents[v] = tangent;
        out.normals[v] = length > 1e-10 ? normal / length : glm::dvec3(mesh.normals[v]);
    }
    return out;
}

} // namespace fur::reference
