#include <fur/render/camera.hpp>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace fur {

glm::dmat4 Camera::view() const
{
    return glm::lookAt(eye, target, up);
}

glm::dmat4 Camera::projection(double aspect) const
{
    return glm::perspective(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

Camera demoCamera()
{
    return Camera{{190.0, 0.0, 270.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 15.0, 20.0, 1000.0};
}

void fitClipPlanes(Camera& camera, const Bounds& bounds)
{
    if (bounds.empty())
        return;
    const double r = std::max(bounds.radius(), 1e-9);
    const double d = glm::length(bounds.centre() - camera.eye);
    const double farPlane = (d + r) * 1.05;
    // The near plane as far out as the bounds allow, but never below
    // far / 1e4 (depth precision) even when the eye is inside the bounds.
    const double nearPlane = std::max((d - r) * 0.95, farPlane * 1e-4);
    camera.nearPlane = nearPlane;
    camera.farPlane = farPlane;
}

Camera OrbitCamera::toCamera(const Bounds& bounds) const
{
    const double cp = std::cos(pitch);
    const glm::dvec3 dir(cp * std::cos(yaw), cp * std::sin(yaw), std::sin(pitch));
    Camera c;
    c.target = target;
    c.eye = target + dir * distance;
    c.up = {0.0, 0.0, 1.0};
    c.fovYDegrees = fovYDegrees;
    fitClipPlanes(c, bounds);
    return c;
}

void OrbitCamera::frame(const Bounds& bounds, double aspect)
{
    if (bounds.empty())
        return;
    target = bounds.centre();
    const double r = std::max(bounds.radius(), 1e-9);
    const double halfY = glm::radians(fovYDegrees) * 0.5;
    const double halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-6));
    distance = r / std::sin(std::min(halfX, halfY)) * 1.05;
}

void OrbitCamera::orbit(double deltaYaw, double deltaPitch)
{
    yaw = std::remainder(yaw + deltaYaw, glm::two_pi<double>());
    const double limit = glm::half_pi<double>() - 1e-3;
    pitch = std::clamp(pitch + deltaPitch, -limit, limit);
}

void OrbitCamera::pan(double dx, double dy)
{
    const double cp = std::cos(pitch);
    const glm::dvec3 dir(cp * std::cos(yaw), cp * std::sin(yaw), std::sin(pitch));
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 0, 1), dir));
    const glm::dvec3 upv = glm::cross(dir, right);
    const double viewHeight = 2.0 * distance * std::tan(glm::radians(fovYDegrees) * 0.5);
    target += (-right * dx + upv * dy) * viewHeight;
}

void OrbitCamera::zoom(double factor)
{
    if (factor > 0.0 && std::isfinite(factor))
        distance = std::clamp(distance * factor, 1e-6, 1e9);
}

glm::dmat4 turntable(double yaw)
{
    return glm::rotate(glm::dmat4(1.0), yaw, glm::dvec3(0.0, 0.0, 1.0));
}

} // namespace fur
