#include <fur/mesh/bounds.hpp>

#include <glm/geometric.hpp>

namespace fur {

void Bounds::extend(const glm::dvec3& p)
{
    min = glm::min(min, p);
    max = glm::max(max, p);
}

void Bounds::extend(const Bounds& other)
{
    if (!other.empty()) {
        extend(other.min);
        extend(other.max);
    }
}

double Bounds::radius() const
{
    return empty() ? 0.0 : glm::length(size()) * 0.5;
}

Bounds Bounds::grown(double d) const
{
    if (empty())
        return *this;
    return Bounds{min - glm::dvec3(d), max + glm::dvec3(d)};
}

glm::dvec3 Bounds::corner(int i) const
{
    return {(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
}

Bounds Bounds::transformed(const glm::dmat4& m) const
{
    if (empty())
        return *this;
    Bounds out;
    for (int i = 0; i < 8; ++i)
        out.extend(glm::dvec3(m * glm::dvec4(corner(i), 1.0)));
    return out;
}

} // namespace fur
