#include <fur/lighting/stage.hpp>

#include <fur/image/colour_space.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fur {

namespace {

double radians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}

double degrees(double radians)
{
    return radians * 180.0 / std::numbers::pi;
}

// A camera light's frame: back towards the eye, right, and up orthogonalised.
struct ViewFrame {
    glm::dvec3 back, right, up;
};

ViewFrame viewFrame(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& viewUp)
{
    glm::dvec3 back = eye - target;
    const double distance = glm::length(back);
    back = distance > 0.0 ? back / distance : glm::dvec3(0.0, 0.0, 1.0);
    glm::dvec3 right = glm::cross(viewUp, back);
    if (glm::length(right) < 1e-12)
        right =
            glm::cross(glm::abs(back.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0), back);
    right = glm::normalize(right);
    return {back, right, glm::cross(back, right)};
}

} // namespace

bool Ambient::operator==(const Ambient& o) const
{
    // The same picture is the common case (the stage's copies share it);
    // two reads of one file compare their texels.
    const bool samePicture = picture == o.picture || (picture && o.picture && *picture == *o.picture);
    return kind == o.kind && sky == o.sky && ground == o.ground && environmentFile == o.environmentFile &&
           environment == o.environment && environmentLinear == o.environmentLinear && samePicture &&
           rotationDegrees == o.rotationDegrees && intensity == o.intensity;
}

IrradianceSH Ambient::irradiance(const glm::dmat3& frame, bool linear) const
{
    IrradianceSH sh;
    if (kind == AmbientKind::Hemisphere)
        sh = linear ? irradianceFromHemisphere(srgbToLinear(sky), srgbToLinear(ground))
                    : irradianceFromHemisphere(sky, ground);
    else if (kind == AmbientKind::Environment)
        sh = (linear ? environmentLinear : environment).rotated(turnAboutUp(rotationDegrees));
    for (glm::dvec3& c : sh.coefficients)
        c *= intensity;
    return frame == glm::dmat3(1.0) ? sh : sh.rotated(frame);
}

glm::dmat3 stageFrame(const glm::dvec3& sceneUp)
{
    const double len = glm::length(sceneUp);
    const glm::dvec3 up = len > 1e-12 && std::isfinite(len) ? sceneUp / len : glm::dvec3(0.0, 0.0, 1.0);
    // Near +-Z the front is +X, near +-Y it is +-Z, made square to the up
    // (an up a little off the axis keeps the frame orthonormal).
    const auto square = [&](const glm::dvec3& front) {
        const glm::dvec3 forward = glm::normalize(front - up * glm::dot(front, up));
        return glm::dmat3(forward, glm::cross(up, forward), up);
    };
    if (std::abs(up.z) > 0.999)
        return square({1.0, 0.0, 0.0});
    if (std::abs(up.y) > 0.999)
        return square({0.0, 0.0, up.y > 0.0 ? 1.0 : -1.0});
    // Any other axis: a side across it from whichever of X and Y it is
    // further from (an up along X has no side across X).
    const glm::dvec3 across = std::abs(up.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 side = glm::normalize(glm::cross(up, across));
    return {glm::cross(side, up), side, up};
}

const Image* Stage::backdropImage() const
{
    if (backdrop == Backdrop::Colour || ambient.kind != AmbientKind::Environment || !ambient.picture)
        return nullptr;
    return backdrop == Backdrop::Environment ? &ambient.picture->sharp : &ambient.picture->blurred;
}

bool Stage::anyShadows() const
{
    for (std::size_t i = 0; i < lights.size() && i < std::size_t(kMaxStageLights); ++i)
        if (lights[i].shadows)
            return true;
    return false;
}

Stage defaultStage()
{
    Stage s;
    s.lights = {
        {-40.0, 35.0, {1.0, 0.96, 0.9}, 1.0, LightSpace::Camera}, // key: upper front left
        {60.0, 10.0, {0.85, 0.9, 1.0}, 0.35, LightSpace::Camera}, // fill: right
        {170.0, 30.0, {1.0, 1.0, 1.0}, 0.8, LightSpace::Camera},  // rim: behind
    };
    s.lights[0].shadows = true; // the key light casts the body's shadow; fill and rim do not
    s.ambient.kind = AmbientKind::Hemisphere;
    s.ambient.sky = {0.36, 0.4, 0.46};
    s.ambient.ground = {0.2, 0.18, 0.16};
    return s;
}

glm::dvec3 lightDirection(const DirectionalLight& light, const glm::dvec3& eye, const glm::dvec3& target,
                          const glm::dvec3& viewUp, const glm::dmat3& frame)
{
    const double az = radians(light.azimuthDegrees);
    const double el = radians(light.elevationDegrees);
    if (light.space == LightSpace::World)
        return frame * glm::dvec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const ViewFrame f = viewFrame(eye, target, viewUp);
    return glm::normalize(std::cos(el) * (std::cos(az) * f.back + std::sin(az) * f.right) +
                          std::sin(el) * f.up);
}

DirectionalLight lightFromDirection(DirectionalLight light, const glm::dvec3& direction,
                                    const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& viewUp,
                                    const glm::dmat3& frame)
{
    const double length = glm::length(direction);
    if (!(length > 0.0))
        return light;
    const glm::dvec3 d = direction / length;
    // Components along the azimuth's zero, its quarter turn, and up.
    glm::dvec3 c = glm::transpose(frame) * d;
    if (light.space == LightSpace::Camera) {
        const ViewFrame f = viewFrame(eye, target, viewUp);
        c = {glm::dot(d, f.back), glm::dot(d, f.right), glm::dot(d, f.up)};
    }
    light.elevationDegrees = degrees(std::asin(std::clamp(c.z, -1.0, 1.0)));
    if (std::hypot(c.x, c.y) > 1e-9)
        light.azimuthDegrees = degrees(std::atan2(c.y, c.x));
    return light;
}

} // namespace fur
