#include "light_gizmos.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace furstudio {

namespace {

glm::dmat4 viewProjection(const GizmoFrame& frame)
{
    const double aspect = std::max(frame.size.width(), 1.0) / std::max(frame.size.height(), 1.0);
    return frame.camera.projection(aspect) * frame.camera.view();
}

} // namespace

GizmoFrame GizmoFrame::around(const fur::Camera& camera, const QSizeF& size, const glm::dvec3& boundsMin,
                              const glm::dvec3& boundsMax)
{
    GizmoFrame f;
    f.camera = camera;
    f.size = size;
    f.centre = 0.5 * (boundsMin + boundsMax);
    f.radius = std::max(kSphereScale * 0.5 * glm::length(boundsMax - boundsMin), 1e-9);
    return f;
}

bool GizmoFrame::project(const glm::dvec3& world, QPointF& widget) const
{
    const glm::dvec4 clip = viewProjection(*this) * glm::dvec4(world, 1.0);
    if (!(clip.w > 0.0))
        return false;
    widget =
        QPointF((clip.x / clip.w + 1.0) * 0.5 * size.width(), (1.0 - clip.y / clip.w) * 0.5 * size.height());
    return true;
}

void GizmoFrame::ray(const QPointF& widget, glm::dvec3& origin, glm::dvec3& direction) const
{
    const glm::dmat4 toWorld = glm::inverse(viewProjection(*this));
    const double x = 2.0 * widget.x() / std::max(size.width(), 1.0) - 1.0;
    const double y = 1.0 - 2.0 * widget.y() / std::max(size.height(), 1.0);
    const glm::dvec4 n = toWorld * glm::dvec4(x, y, -1.0, 1.0);
    const glm::dvec4 f = toWorld * glm::dvec4(x, y, 1.0, 1.0);
    origin = glm::dvec3(n) / n.w;
    direction = glm::normalize(glm::dvec3(f) / f.w - origin);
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
        g.direction = fur::lightDirection(l, c.eye, c.target, c.up);
        const glm::dvec3 handle = frame.centre + frame.radius * g.direction;
        const glm::dvec3 tip = frame.centre + (1.0 - kGizmoArrowLength) * frame.radius * g.direction;
        if (!frame.project(handle, g.handle) || !frame.project(tip, g.tip))
            continue;
        // Behind: the handle is farther from the eye than the sphere's rim.
        g.behind = glm::dot(g.direction, towardsEye) < 0.0;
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
    glm::dvec3 origin, d;
    frame.ray(point, origin, d);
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
    // Off the sphere: towards the ray's nearest point, on the outline.
    return glm::normalize(o - b * d);
}

fur::DirectionalLight draggedLight(const fur::DirectionalLight& light, const GizmoFrame& frame,
                                   const QPointF& point, bool front)
{
    const fur::Camera& c = frame.camera;
    fur::DirectionalLight turned =
        fur::lightFromDirection(light, dragDirection(frame, point, front), c.eye, c.target, c.up);
    const auto rounded = [](double degrees) {
        return std::round(degrees / kGizmoAngleStep) * kGizmoAngleStep;
    };
    turned.azimuthDegrees = rounded(turned.azimuthDegrees);
    turned.elevationDegrees = rounded(turned.elevationDegrees);
    return turned;
}

} // namespace furstudio
