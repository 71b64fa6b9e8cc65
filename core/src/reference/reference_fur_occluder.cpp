#include "reference/reference_fur_occluder.hpp"

#include "reference/reference_self_shadow.hpp"
#include "reference/reference_triplanar.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace fur::reference {

namespace {

std::vector<glm::dvec3> positionsOf(const std::vector<FurOccluder::Vertex>& vertices)
{
    std::vector<glm::dvec3> out;
    out.reserve(vertices.size());
    for (const FurOccluder::Vertex& v : vertices)
        out.push_back(v.position);
    return out;
}

} // namespace

FurOccluder::FurOccluder(std::vector<Vertex> vertices, const std::vector<std::uint32_t>& triangles,
                         std::vector<double> heights, int shells, Coverage coverage, bool triplanar,
                         const glm::dvec2& uvOffset)
    : m_vertices(std::move(vertices)), m_indices(triangles), m_heights(std::move(heights)),
      m_shells(std::max(shells, 1)), m_coverage(std::move(coverage)), m_triplanar(triplanar),
      m_uvOffset(uvOffset), m_picker(positionsOf(m_vertices), triangles)
{
}

double FurOccluder::opticalDepth(const glm::dvec3& from, const glm::dvec3& l) const
{
    double depth = 0.0;
    m_picker.forEachHit(from, l, [&](const PickHit& hit) {
        const std::uint32_t t = hit.triangle;
        const Vertex& a = m_vertices[m_indices[t * 3]];
        const Vertex& b = m_vertices[m_indices[t * 3 + 1]];
        const Vertex& c = m_vertices[m_indices[t * 3 + 2]];
        const glm::dvec3& w = hit.barycentric;
        const double h = m_heights[t];
        double coverage = 0.0;
        if (m_triplanar) {
            const glm::dvec3 point = a.triplanarPoint * w.x + b.triplanarPoint * w.y + c.triplanarPoint * w.z;
            const glm::dvec3 shares =
                a.triplanarWeights * w.x + b.triplanarWeights * w.y + c.triplanarWeights * w.z;
            for (int k = 0; k < 3; ++k)
                if (shares[k] > 0.0)
                    coverage += shares[k] *
                                std::clamp(m_coverage(planeCoordinates(point, k) + m_uvOffset, h), 0.0, 1.0);
        } else {
            coverage = std::clamp(m_coverage(a.uv * w.x + b.uv * w.y + c.uv * w.z, h), 0.0, 1.0);
        }
        const glm::dvec3 n = a.normal * w.x + b.normal * w.y + c.normal * w.z;
        const double length = glm::length(n);
        const double cosine = length > 0.0 ? std::abs(glm::dot(n / length, l)) : 1.0;
        depth += coverage / (m_shells * std::max(cosine, kGrazingCos));
    });
    return depth;
}

} // namespace fur::reference
