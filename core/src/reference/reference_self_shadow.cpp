#include "reference/reference_self_shadow.hpp"

#include <algorithm>
#include <cmath>

namespace fur::reference {

glm::dvec4 lightThroughFur(const LitFrame& frame, const LitVaryings& v, const glm::dvec2& uv,
                           const glm::dvec3 (&uvPerWorld)[2], const Coverage& coverage)
{
    glm::dvec4 shade(1.0);
    const double strength = frame.shading.selfShadow;
    if (!(strength > 0.0))
        return shade;
    const double normalLength = glm::length(v.normal);
    const glm::dvec3 n = normalLength > 0.0 ? v.normal / normalLength : glm::dvec3(0.0, 0.0, 1.0);
    const double h = v.height;
    const double climb = 1.0 - h;
    for (std::size_t i = 0; i < frame.lights.size() && i < 4; ++i) {
        const glm::dvec3& l = frame.lights[i].direction;
        const double nl = glm::dot(n, l);
        const double c = std::max(nl, kGrazingCos);
        const glm::dvec3 run = (l - n * nl) * (v.furLength / c);
        const glm::dvec2 uvPerHeight(glm::dot(uvPerWorld[0], run), glm::dot(uvPerWorld[1], run));
        double integral = 0.0;
        for (int k = 0; k < kSelfShadowSteps; ++k) {
            const double rise = climb * (k + 0.5) / kSelfShadowSteps;
            integral += coverage(uv + uvPerHeight * rise, h + rise);
        }
        integral *= climb / kSelfShadowSteps;
        const double transmittance = std::exp(-frame.shading.selfShadowDensity * integral / c);
        shade[int(i)] = 1.0 - strength * (1.0 - transmittance);
    }
    return shade;
}

} // namespace fur::reference
