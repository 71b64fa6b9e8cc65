#include "render/passes/shadow_views.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fur {

ShadowView fitShadowView(const Bounds& worldBounds, const glm::dvec3& towardsLight, int size,
                         const Bounds& depthBounds)
{
    const glm::dvec3 l = glm::normalize(towardsLight);
    // Any axis not along the light makes the map's u; v completes the frame.
    const glm::dvec3 other = std::abs(l.z) < 0.9 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 u = glm::normalize(glm::cross(other, l));
    const glm::dvec3 v = glm::cross(l, u);
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 c = worldBounds.corner(i);
        const glm::dvec3 s{glm::dot(c, u), glm::dot(c, v), glm::dot(c, l)};
        lo = glm::min(lo, s);
        hi = glm::max(hi, s);
    }
    if (!depthBounds.empty()) {
        lo.z = std::numeric_limits<double>::infinity();
        hi.z = -std::numeric_limits<double>::infinity();
        for (int i = 0; i < 8; ++i) {
            const double d = glm::dot(depthBounds.corner(i), l);
            lo.z = std::min(lo.z, d);
            hi.z = std::max(hi.z, d);
        }
    }
    // Square texels (the normal offset is one length), the filter's reach
    // kept inside the map at the bounds' edge.
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1e-9});
    const double side = extent * double(size) / double(size - 2 * int(std::ceil(kShadowNormalOffsetTexels)));
    const double depth = std::max(hi.z - lo.z, side * 1e-6);
    const glm::dvec2 centre{(lo.x + hi.x) * 0.5, (lo.y + hi.y) * 0.5};
    ShadowView view;
    view.texel = side / double(size);
    view.depthPerWorld = 1.0 / depth;
    // Rows: u' = (u.p - centre) / side + 1/2, v' likewise, depth = (hi - l.p) / depth.
    glm::dmat4 m(0.0);
    for (int c = 0; c < 3; ++c) {
        m[c][0] = u[c] / side;
        m[c][1] = v[c] / side;
        m[c][2] = -l[c] / depth;
    }
    m[3] = glm::dvec4(0.5 - centre.x / side, 0.5 - centre.y / side, hi.z / depth, 1.0);
    view.fromWorld = m;
    return view;
}

int furShadowSize(int bodyMapSize, int frameSide)
{
    const int largest = std::clamp(bodyMapSize / 2, 128, 1024);
    int side = 128;
    while (side < 4 * frameSide && side < largest)
        side *= 2;
    return std::min(side, largest);
}

int furOpacitySize(int furSize)
{
    return std::max(furSize / 2, 1);
}

int furCasterShells(int drawn)
{
    return std::clamp(drawn, 0, kMaxFurCasterShells);
}

FrameShadows frameShadows(const FrameParams& params, const Bounds& worldBounds, const Bounds& depthBounds,
                          const glm::dmat3& stage, int largestSize)
{
    FrameShadows shadows;
    if (worldBounds.empty())
        return shadows;
    // A Stage made in code is not checked as a file is: kept to what a file
    // allows and the GPU holds.
    shadows.size =
        std::clamp(params.stage.shadowMapSize, limits::kMinShadowMapSize,
                   std::max(std::min(limits::kMaxShadowMapSize, largestSize), limits::kMinShadowMapSize));
    const std::size_t lights = std::min(params.stage.lights.size(), std::size_t(kMaxStageLights));
    for (std::size_t i = 0; i < lights; ++i) {
        const DirectionalLight& light = params.stage.lights[i];
        if (!light.shadows)
            continue;
        const glm::dvec3 l =
            lightDirection(light, params.camera.eye, params.camera.target, params.camera.up, stage);
        shadows.lights[i] = fitShadowView(worldBounds, l, shadows.size, depthBounds);
        shadows.lights[i].layer = shadows.maps++;
        shadows.casting |= 1 << i;
    }
    return shadows;
}

} // namespace fur
