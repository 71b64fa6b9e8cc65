#include <fur/lighting/stage.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace fur {

namespace {

double radians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}

} // namespace

IrradianceSH Ambient::irradiance() const
{
    IrradianceSH sh;
    if (kind == AmbientKind::Hemisphere)
        sh = irradianceFromHemisphere(sky, ground);
    else if (kind == AmbientKind::Environment)
        sh = environment;
    for (glm::dvec3& c : sh.coefficients)
        c *= intensity;
    return sh;
}

Stage defaultStage()
{
    Stage s;
    s.lights = {
        {-40.0, 35.0, {1.0, 0.96, 0.9}, 1.0, LightSpace::Camera}, // key: upper front left
        {60.0, 10.0, {0.85, 0.9, 1.0}, 0.35, LightSpace::Camera}, // fill: right
        {170.0, 30.0, {1.0, 1.0, 1.0}, 0.8, LightSpace::Camera},  // rim: behind
    };
    s.ambient.kind = AmbientKind::Hemisphere;
    s.ambient.sky = {0.36, 0.4, 0.46};
    s.ambient.ground = {0.2, 0.18, 0.16};
    return s;
}

glm::dvec3 lightDirection(const DirectionalLight& light, const glm::dvec3& eye, const glm::dvec3& target,
                          const glm::dvec3& viewUp)
{
    const double az = radians(light.azimuthDegrees);
    const double el = radians(light.elevationDegrees);
    if (light.space == LightSpace::World)
        return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    // The view's frame: back towards the eye, right, and up orthogonalised.
    glm::dvec3 back = eye - target;
    const double distance = glm::length(back);
    back = distance > 0.0 ? back / distance : glm::dvec3(0.0, 0.0, 1.0);
    glm::dvec3 right = glm::cross(viewUp, back);
    if (glm::length(right) < 1e-12)
        right =
            glm::cross(glm::abs(back.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0), back);
    right = glm::normalize(right);
    const glm::dvec3 up = glm::cross(back, right);
    return glm::normalize(std::cos(el) * (std::cos(az) * back + std::sin(az) * right) + std::sin(el) * up);
}

} // namespace fur
