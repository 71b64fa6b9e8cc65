#include "reference/reference_lighting.hpp"

#include "reference/reference_colour.hpp"

#include "reference/reference_camera.hpp"
#include "reference/reference_self_shadow.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace fur::reference {

namespace {

glm::dvec3 normalizedOr(const glm::dvec3& v, const glm::dvec3& fallback)
{
    const double l = glm::dot(v, v);
    return l > 1e-20 ? v / std::sqrt(l) : fallback;
}

// x^e for x >= 0 with 0^0 = 1.
double power(double x, double e)
{
    if (e <= 0.0)
        return 1.0;
    return x > 0.0 ? std::pow(x, e) : 0.0;
}

double smoothstep(double edge0, double edge1, double x)
{
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// A lobe of th = T'.H.
double lobe(double th, double exponent)
{
    const double sine = std::sqrt(std::max(1.0 - th * th, 0.0));
    return smoothstep(-1.0, 0.0, th) * power(sine, exponent);
}

} // namespace

std::uint32_t latticeHash(std::int32_t x, std::int32_t y, std::uint32_t seed)
{
    std::uint32_t h = std::uint32_t(x) * 0x8da6b343u ^ std::uint32_t(y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

double latticeValue(std::int32_t x, std::int32_t y, std::uint32_t seed)
{
    return double(latticeHash(x, y, seed) >> 8) / 16777216.0;
}

glm::dvec3 LitFrame::ambientAt(const glm::dvec3& n) const
{
    switch (ambient.kind) {
    case AmbientKind::None:
        return glm::dvec3(0.0);
    case AmbientKind::Hemisphere:
        return glm::mix(ambient.ground, ambient.sky, (1.0 + glm::dot(n, stageAxes[2])) * 0.5) *
               ambient.intensity;
    case AmbientKind::Environment: {
        // n in the stage's axes; turned by its rotation about their up, the
        // environment lights n as the unturned one lights n turned back
        // (the GPU turns the coefficients instead).
        const glm::dvec3 s{glm::dot(n, stageAxes[0]), glm::dot(n, stageAxes[1]), glm::dot(n, stageAxes[2])};
        const double a = -ambient.rotationDegrees * std::numbers::pi / 180.0;
        const glm::dvec3 back{std::cos(a) * s.x - std::sin(a) * s.y, std::sin(a) * s.x + std::cos(a) * s.y,
                              s.z};
        return (linearLight ? ambient.environmentLinear : ambient.environment).evaluate(back) *
               ambient.intensity;
    }
    }
    return glm::dvec3(0.0);
}

LitVaryings LitFrame::strandVaryings(const glm::dvec3& position, const glm::dvec3& normal,
                                     const glm::dvec3& tangent, double furLength, double height) const
{
    const ShadingSettings& s = shading;
    const glm::dvec3 n = normalizedOr(normalMatrix * normal, kWorldUp);
    const glm::dvec3 t = normalizedOr(linear * tangent, n);
    LitVaryings out;
    const glm::dvec3 view = normalizedOr(eyeFromOrigin - linear * position, n);
    const glm::dvec3 primaryT = normalizedOr(t + s.primary.shift * n, t);
    const glm::dvec3 secondaryT = normalizedOr(t + s.secondary.shift * n, t);
    glm::dvec3 rim(0.0);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const StageLight& light = lights[i];
        const glm::dvec3& l = light.direction;
        const double tl = glm::dot(t, l);
        const double kajiyaKay = std::sqrt(std::max(1.0 - tl * tl, 0.0));
        const double wrapped = std::clamp((glm::dot(n, l) + s.wrap) / (1.0 + s.wrap), 0.0, 1.0);
        const double diffuse = kajiyaKay + (wrapped - kajiyaKay) * s.normalBlend;
        out.lightDiffuse[int(i)] = diffuse;
        out.diffuse += light.radiance * diffuse;
        rim += light.radiance * power(std::max(-glm::dot(l, view), 0.0), s.rimFocus);
        const glm::dvec3 h = normalizedOr(l + view, n);
        out.primaryCos[int(i)] = glm::dot(primaryT, h);
        out.secondaryCos[int(i)] = glm::dot(secondaryT, h);
    }
    out.diffuse += ambientAt(n);
    out.point = linear * position;
    out.normal = n;
    out.furLength = furLength * glm::length(linear * normalizedOr(normal, kWorldUp));
    out.height = height;
    out.coatAbove = out.furLength * (1.0 - height);
    out.rim = rim * s.rimColour * (s.rimStrength * power(1.0 - std::abs(glm::dot(n, view)), s.rimPower));
    return out;
}

LitVaryings LitFrame::baseVaryings(const glm::dvec3& position, const glm::dvec3& normal) const
{
    const glm::dvec3 n = normalizedOr(normalMatrix * normal, kWorldUp);
    LitVaryings out;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const double lambert = std::max(glm::dot(n, lights[i].direction), 0.0);
        out.lightDiffuse[int(i)] = lambert;
        out.diffuse += lights[i].radiance * lambert;
    }
    out.diffuse += ambientAt(n);
    out.point = linear * position;
    out.normal = n;
    return out;
}

glm::dvec4 LitFrame::bodyShadow(const glm::dvec3& point) const
{
    glm::dvec4 share(1.0);
    if (!occluder)
        return share;
    for (std::size_t i = 0; i < lights.size() && i < 4; ++i)
        if (lights[i].shadows && occluder->blocked(point, lights[i].direction))
            share[int(i)] = 0.0;
    return share;
}

glm::dvec4 LitFrame::castShadow(const LitVaryings& v) const
{
    glm::dvec4 share = bodyShadow(v.point);
    if (!furOccluder)
        return share;
    const glm::dvec3 n = normalizedOr(v.normal, kWorldUp);
    for (std::size_t i = 0; i < lights.size() && i < 4; ++i) {
        if (!lights[i].shadows || share[int(i)] == 0.0)
            continue;
        const glm::dvec3& l = lights[i].direction;
        const double c = std::max(glm::dot(n, l), kGrazingCos);
        const double depth = furOccluder->opticalDepth(v.point + l * (v.coatAbove / c), l);
        share[int(i)] *= std::exp(-shading.selfShadowDensity * depth);
    }
    return share;
}

LitFrame litFrame(const Stage& stage, const ShadingSettings& shading, const Camera& camera,
                  const glm::dmat4& model, const glm::dmat3& stageAxes, bool linearLight)
{
    LitFrame f;
    const auto colour = [linearLight](const glm::dvec3& c) { return linearLight ? decodedSrgb(c) : c; };
    for (std::size_t i = 0; i < stage.lights.size() && i < std::size_t(kMaxStageLights); ++i) {
        const DirectionalLight& l = stage.lights[i];
        f.lights.push_back({towardsLight(l, camera, stageAxes), colour(l.colour) * l.intensity, l.shadows});
    }
    f.stageAxes = stageAxes;
    f.linearLight = linearLight;
    f.ambient = stage.ambient;
    f.ambient.sky = colour(f.ambient.sky);
    f.ambient.ground = colour(f.ambient.ground);
    f.shading = shading;
    f.shading.primary.colour = colour(shading.primary.colour);
    f.shading.secondary.colour = colour(shading.secondary.colour);
    f.shading.rimColour = colour(shading.rimColour);
    f.linear = glm::dmat3(model);
    f.normalMatrix =
        std::abs(glm::determinant(f.linear)) > 1e-300 ? glm::inverseTranspose(f.linear) : f.linear;
    f.eyeFromOrigin = camera.eye - glm::dvec3(model * glm::dvec4(0.0, 0.0, 0.0, 1.0));
    return f;
}

glm::dvec3 strandTangent(const glm::dvec3& p, const glm::dvec3& normal, double hairLength, double furLength,
                         double offsetAtZero, double h, const WindState& wind, double stiffness,
                         const StrandShape* shape)
{
    const auto at = [&](double x) {
        return shellPoint(p, normal, hairLength, offsetAtZero + furLength * x, x, wind, stiffness, shape);
    };
    // For 0 < k < 1 the bend's derivative h^(k-1) is infinite at the root,
    // where the strand leaves along the bend: its direction is the bend per
    // unit weight, the difference of the coefficients 1 and 0 at one height.
    if (h == 0.0 && stiffness > 0.0 && stiffness < 1.0 && wind.moving)
        return shellPoint(p, normal, hairLength, offsetAtZero, 1.0, wind, stiffness, shape) -
               shellPoint(p, normal, hairLength, offsetAtZero, 0.0, wind, stiffness, shape);
    constexpr double kStep = 1e-4;
    if (h < kStep)
        return (at(h + kStep) - at(h)) / kStep;
    return (at(h + kStep) - at(h - kStep)) / (2.0 * kStep);
}

double noiseMask(const glm::dvec2& uv, double scale, unsigned seed)
{
    const glm::dvec2 q = uv * scale;
    const glm::dvec2 cell = glm::floor(q);
    glm::dvec2 f = q - cell;
    f = f * f * (3.0 - 2.0 * f);
    const auto x = std::int32_t(cell.x), y = std::int32_t(cell.y);
    const double a = glm::mix(latticeValue(x, y, seed), latticeValue(x + 1, y, seed), f.x);
    const double b = glm::mix(latticeValue(x, y + 1, seed), latticeValue(x + 1, y + 1, seed), f.x);
    return glm::mix(a, b, f.y);
}

StrandLight lightStrand(const LitFrame& frame, const LitVaryings& v, double mask, const glm::dvec4* shade)
{
    const ShadingSettings& s = frame.shading;
    StrandLight out;
    out.diffuse = v.diffuse;
    out.specular = v.rim;
    for (std::size_t i = 0; i < frame.lights.size(); ++i) {
        const double reaching = shade ? (*shade)[int(i)] : 1.0;
        // The light's diffuse share less what the fur above holds back.
        out.diffuse -= frame.lights[i].radiance * (v.lightDiffuse[int(i)] * (1.0 - reaching));
        const glm::dvec3 radiance = frame.lights[i].radiance * reaching;
        out.specular += radiance * (s.primary.strength * lobe(v.primaryCos[int(i)], s.primary.exponent)) *
                        s.primary.colour;
        out.tinted += radiance *
                      (s.secondary.strength * lobe(v.secondaryCos[int(i)], s.secondary.exponent) * mask) *
                      s.secondary.colour;
    }
    return out;
}

double occlusionAt(const ShadingSettings& s, double h)
{
    return 1.0 - s.occlusion * power(1.0 - h, s.occlusionCurve);
}

glm::dvec3 litStrand(const glm::dvec3& albedo, const StrandLight& light, double occlusion)
{
    return occlusion * (albedo * (light.diffuse + light.tinted) + light.specular);
}

} // namespace fur::reference
