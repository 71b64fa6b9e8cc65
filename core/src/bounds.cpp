#include <fur/bounds.hpp>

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

} // namespace fur
