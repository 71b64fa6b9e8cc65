#include "light_gizmos.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace furstudio {

GizmoFrame GizmoFrame::around(const fur::Camera& camera, const QSizeF& size, const glm::dvec3& boundsMin,
                              const glm::dvec3& boundsMax, const glm::dvec3& sceneUp)
{
    GizmoFrame f;
    f.camera = camera;
    f.stageAxes = fur::stageFrame(sceneUp);
    const double aspect = std::max(size.width(), 1.0) / std::max(size.height(), 1.0);
    f.projection = ScreenProjection(camera.projection(aspect) * camera.view(), size);
    f.centre = 0.5 * (boundsMin + boundsMax);
    f.radius = std::max(kSphereScale * 0.5 * glm::length(boundsMax - boundsMin), 1e-9);
    return f;
}

std::vector<LightGizmo> lightGizmos(const fur::Stage& stage, const GizmoFrame& frame)
{
    std::vector<LightGizmo> gizmos;
    const fur::Camera& c = frame.camera;
    const glm::dvec3 towardsEye = c.eye - frame.centre;
    for (std::size_t i = 0; i < stage.lights.size(); ++i) {
        const fur::DirectionalLight& l = stage.lights[i];
        LightGizmo g;
        g.light = int(i);
        g.direction = fur::lightDirection(l, c.eye, c.target, c.up, frame.stageAxes);
        const glm::dvec3 handle = frame.centre + frame.radius * g.direction;
        const glm::dvec3 tip = frame.centre + (1.0 - kGizmoArrowLength) * frame.radius * g.direction;
        const std::optional<QPointF> handleShown = frame.projection.project(handle);
        const std::optional<QPointF> tipShown = frame.projection.project(tip);
        if (!handleShown || !tipShown)
            continue;
        g.handle = *handleShown;
        g.tip = *tipShown;
        // Behind: the sphere hides the handle from the eye, n . (eye - centre) < r
        // (in perspective more than the far half: the rim is nearer the eye).
        g.behind = glm::dot(g.direction, towardsEye) < frame.radius;
        const glm::dvec3 shown = glm::clamp(l.colour * std::min(l.intensity, 1.0), 0.0, 1.0);
        g.colour = QColor::fromRgbF(float(shown.r), float(shown.g), float(shown.b));
        gizmos.push_back(g);
    }
    return gizmos;
}

int gizmoAt(const std::vector<LightGizmo>& gizmos, const QPointF& point)
{
    int best = -1;
    double bestScore = 0.0;
    for (std::size_t i = 0; i < gizmos.size(); ++i) {
        const QPointF d = gizmos[i].handle - point;
        const double distance = std::hypot(d.x(), d.y());
        if (distance > kGizmoPickRadius)
            continue;
        // Front handles win over those behind at any distance inside the radius.
        const double score = distance + (gizmos[i].behind ? kGizmoPickRadius : 0.0);
        if (best < 0 || score < bestScore) {
            best = int(i);
            bestScore = score;
        }
    }
    return best;
}

glm::dvec3 dragDirection(const GizmoFrame& frame, const QPointF& point, bool front)
{
    const ScreenProjection::Ray ray = frame.projection.ray(point);
    const glm::dvec3 origin = ray.origin, d = glm::normalize(ray.direction);
    // |origin + t d - centre| = radius: t² + 2 b t + c = 0.
    const glm::dvec3 o = origin - frame.centre;
    const double b = glm::dot(o, d);
    const double c = glm::dot(o, o) - frame.radius * frame.radius;
    const double discriminant = b * b - c;
    if (discriminant >= 0.0) {
        const double root = std::sqrt(discriminant);
        const double t = front ? -b - root : -b + root;
        return glm::normalize(o + t * d);
    }
    // Off the sphere: the sphere's point across from the ray's nearest
    // approach to the centre (near the outline, perpendicular to the ray).
    return glm::normalize(o - b * d);
}

fur::DirectionalLight draggedLight(const fur::DirectionalLight& light, const GizmoFrame& frame,
                                   const QPointF& point, bool front)
{
    const fur::Camera& c = frame.camera;
    fur::DirectionalLight turned = fur::lightFromDirection(light, dragDirection(frame, point, front), c.eye,
                                                           c.target, c.up, frame.stageAxes);
    const auto rounded = [](double degrees) {
        return std::round(degrees / kGizmoAngleStep) * kGizmoAngleStep;
    };
    turned.azimuthDegrees = rounded(turned.azimuthDegrees);
    turned.elevationDegrees = rounded(turned.elevationDegrees);
    return turned;
}

} // namespace furstudio
