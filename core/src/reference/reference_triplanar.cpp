#include "reference/reference_triplanar.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace fur::reference {

glm::dvec3 triplanarWeights(const glm::dvec3& normal, double sharpness)
{
    const double length = glm::length(normal);
    if (!(length > 0.0))
        return glm::dvec3(1.0 / 3.0);
    glm::dvec3 w;
    for (int k = 0; k < 3; ++k)
        w[k] = std::pow(std::abs(normal[k]) / length, sharpness);
    w /= w.x + w.y + w.z; // the largest share is at least a third
    for (int k = 0; k < 3; ++k)
        w[k] = std::max(w[k] - kTriplanarCutoff, 0.0);
    return w / (w.x + w.y + w.z);
}

glm::dvec2 planeCoordinates(const glm::dvec3& p, int plane)
{
    switch (plane) {
    case 0:
        return {p.y, p.z};
    case 1:
        return {p.x, p.z};
    default:
        return {p.x, p.y};
    }
}

} // namespace fur::reference
