#pragma once
// Axis-aligned bounds in double: framing, near/far planes and culling are
// computed from these, so meshes of 0.01 or 10,000 units behave alike.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <limits>

namespace fur {

struct Bounds {
    glm::dvec3 min{std::numeric_limits<double>::infinity()};
    glm::dvec3 max{-std::numeric_limits<double>::infinity()};

    bool empty() const { return !(min.x <= max.x && min.y <= max.y && min.z <= max.z); }
    void extend(const glm::dvec3& p);
    void extend(const Bounds& other);
    glm::dvec3 centre() const { return (min + max) * 0.5; }
    glm::dvec3 size() const { return max - min; }
    // Radius of the bounding sphere around centre().
    double radius() const;
    // Grown by d on every side (fur length around a mesh).
    Bounds grown(double d) const;
    // Corner i of the box (bit 0: x, bit 1: y, bit 2: z; set = max).
    glm::dvec3 corner(int i) const;
    // The bounds of the eight corners moved by `m` (e.g. the model's turn),
    // so what encloses the mesh still encloses it after the transform.
    Bounds transformed(const glm::dmat4& m) const;
};

} // namespace fur
