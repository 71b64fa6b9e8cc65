#include "reference/reference_camera.hpp"

#include <cmath>
#include <numbers>

namespace fur::reference {

namespace {

glm::dvec3 unit(const glm::dvec3& v, const glm::dvec3& fallback)
{
    const double length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return length > 0.0 ? v / length : fallback;
}

glm::dvec3 cross(const glm::dvec3& a, const glm::dvec3& b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

double dot(const glm::dvec3& a, const glm::dvec3& b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

double radians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}

} // namespace

glm::dmat4 viewMatrix(const Camera& camera)
{
    // The view's axes in world space: x right, y up, z back towards the eye.
    const glm::dvec3 back = unit(camera.eye - camera.target, {0.0, 0.0, 1.0});
    const glm::dvec3 right = unit(cross(camera.up, back), {1.0, 0.0, 0.0});
    const glm::dvec3 up = cross(back, right);
    // Rows of the rotation are the axes; the translation takes the eye to 0.
    glm::dmat4 m(1.0);
    for (int column = 0; column < 3; ++column) {
        m[column][0] = right[column];
        m[column][1] = up[column];
        m[column][2] = back[column];
    }
    m[3][0] = -dot(right, camera.eye);
    m[3][1] = -dot(up, camera.eye);
    m[3][2] = -dot(back, camera.eye);
    return m;
}

glm::dmat4 projectionMatrix(const Camera& camera, double aspect)
{
    const double f = 1.0 / std::tan(radians(camera.fovYDegrees) / 2.0);
    const double n = camera.nearPlane, fa = camera.farPlane;
    glm::dmat4 m(0.0);
    m[0][0] = f / aspect;
    m[1][1] = f;
    // z_clip = (z (f + n) + 2 f n) / (n - f), w_clip = -z: -w at z = -n, w at z = -f.
    m[2][2] = (fa + n) / (n - fa);
    m[2][3] = -1.0;
    m[3][2] = 2.0 * fa * n / (n - fa);
    return m;
}

glm::dvec3 towardsLight(const DirectionalLight& light, const Camera& camera, const glm::dmat3& stage)
{
    const double az = radians(light.azimuthDegrees);
    const double el = radians(light.elevationDegrees);
    if (light.space == LightSpace::World) // the stage's X, Y and Z as given
        return std::cos(el) * std::cos(az) * stage[0] + std::cos(el) * std::sin(az) * stage[1] +
               std::sin(el) * stage[2];
    // The view's frame, as viewMatrix builds it; the view's up is made
    // perpendicular to the way back when the two are parallel.
    const glm::dvec3 back = unit(camera.eye - camera.target, {0.0, 0.0, 1.0});
    glm::dvec3 right = cross(camera.up, back);
    if (std::sqrt(dot(right, right)) < 1e-12)
        right = cross(std::abs(back.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0), back);
    right = unit(right, {1.0, 0.0, 0.0});
    const glm::dvec3 up = cross(back, right);
    return unit(std::cos(el) * (std::cos(az) * back + std::sin(az) * right) + std::sin(el) * up, back);
}

} // namespace fur::reference
