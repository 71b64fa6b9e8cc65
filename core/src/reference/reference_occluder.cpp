#include "reference/reference_occluder.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cstdint>
#include <limits>

namespace fur::reference {

namespace {

MeshPicker pickerOf(const std::vector<MeshOccluder::Triangle>& triangles)
{
    std::vector<glm::dvec3> positions;
    std::vector<std::uint32_t> indices;
    positions.reserve(3 * triangles.size());
    indices.reserve(3 * triangles.size());
    for (const MeshOccluder::Triangle& t : triangles)
        for (const glm::dvec3& v : t) {
            indices.push_back(std::uint32_t(positions.size()));
            positions.push_back(v);
        }
    return MeshPicker(std::move(positions), indices);
}

} // namespace

MeshOccluder::MeshOccluder(const std::vector<Triangle>& triangles) : m_picker(pickerOf(triangles))
{
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const Triangle& t : triangles)
        for (const glm::dvec3& v : t) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
    m_selfDistance = triangles.empty() ? 0.0 : 1e-6 * glm::length(hi - lo);
}

bool MeshOccluder::blocked(const glm::dvec3& p, const glm::dvec3& d) const
{
    if (m_picker.triangleCount() == 0)
        return false;
    // From selfDistance along the ray: the point's own triangle is behind it.
    const glm::dvec3 unit = glm::normalize(d);
    return m_picker.pick(p + unit * m_selfDistance, unit).has_value();
}

} // namespace fur::reference
