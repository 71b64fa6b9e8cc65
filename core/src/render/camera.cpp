#include <fur/lighting/stage.hpp>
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

OrbitBasis orbitBasis(const glm::dvec3& upAxis)
{
    // The stage's frame: an orbit's yaw 0 looks from where a world light's azimuth 0 comes from.
    const glm::dmat3 frame = stageFrame(upAxis);
    return {frame[0], frame[1], frame[2]};
}

namespace {

// Unit direction from the target to the eye.
glm::dvec3 orbitDirection(const OrbitCamera& o)
{
    const OrbitBasis b = orbitBasis(o.up);
    const double cp = std::cos(o.pitch);
    return (b.forward * std::cos(o.yaw) + b.side * std::sin(o.yaw)) * cp + b.up * std::sin(o.pitch);
}

} // namespace

Camera OrbitCamera::toCamera(const Bounds& bounds) const
{
    const glm::dvec3 dir = orbitDirection(*this);
    Camera c;
    c.target = target;
    c.eye = target + dir * distance;
    c.up = orbitBasis(up).up;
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
    const glm::dvec3 dir = orbitDirection(*this);
    const glm::dvec3 right = glm::normalize(glm::cross(orbitBasis(up).up, dir));
    const glm::dvec3 upv = glm::cross(dir, right);
    const double viewHeight = 2.0 * distance * std::tan(glm::radians(fovYDegrees) * 0.5);
    target += (-right * dx + upv * dy) * viewHeight;
}

void OrbitCamera::zoom(double factor)
{
    if (factor > 0.0 && std::isfinite(factor))
        distance = std::clamp(distance * factor, 1e-6, 1e9);
}

glm::dmat4 turntable(double yaw, const glm::dvec3& up)
{
    return glm::rotate(glm::dmat4(1.0), yaw, orbitBasis(up).up);
}

glm::dmat4 turntableAbout(double yaw, const glm::dvec3& up, const glm::dvec3& centre)
{
    return glm::translate(glm::dmat4(1.0), centre) * turntable(yaw, up) *
           glm::translate(glm::dmat4(1.0), -centre);
}

OrbitCamera OrbitCamera::lookingAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up,
                                   double fovYDegrees)
{
    OrbitCamera o;
    o.up = up;
    o.target = target;
    o.fovYDegrees = fovYDegrees;
    const glm::dvec3 d = eye - target;
    o.distance = glm::length(d);
    const OrbitBasis b = orbitBasis(up);
    const glm::dvec3 dir = o.distance > 0.0 ? d / o.distance : b.forward;
    // orbitDirection inverted: dir = (forward cos yaw + side sin yaw) cos pitch + up sin pitch.
    o.pitch = std::asin(std::clamp(glm::dot(dir, b.up), -1.0, 1.0));
    o.yaw = std::atan2(glm::dot(dir, b.side), glm::dot(dir, b.forward));
    return o;
}

} // namespace fur
