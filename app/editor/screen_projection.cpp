#include "screen_projection.hpp"

#include <QLineF>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace furstudio {

ScreenProjection::ScreenProjection(const glm::dmat4& toClip, const QSizeF& size)
    : m_toClip(toClip), m_fromClip(glm::inverse(toClip)),
      m_size(std::max(size.width(), 1.0), std::max(size.height(), 1.0))
{
}

std::optional<QPointF> ScreenProjection::project(const glm::dvec3& point) const
{
    const glm::dvec4 clip = m_toClip * glm::dvec4(point, 1.0);
    if (!(clip.w > 0.0))
        return std::nullopt;
    return QPointF((clip.x / clip.w + 1.0) * 0.5 * m_size.width(),
                   (1.0 - clip.y / clip.w) * 0.5 * m_size.height());
}

ScreenProjection::Ray ScreenProjection::ray(const QPointF& widget) const
{
    // Through the widget point as project() maps it, from the near plane to the far one.
    const double x = 2.0 * widget.x() / m_size.width() - 1.0, y = 1.0 - 2.0 * widget.y() / m_size.height();
    const glm::dvec4 nearPoint = m_fromClip * glm::dvec4(x, y, -1.0, 1.0);
    const glm::dvec4 farPoint = m_fromClip * glm::dvec4(x, y, 1.0, 1.0);
    const glm::dvec3 a = glm::dvec3(nearPoint) / nearPoint.w, b = glm::dvec3(farPoint) / farPoint.w;
    return {a, b - a};
}

double ScreenProjection::pixelsPerUnitAt(const glm::dvec3& point) const
{
    const std::optional<QPointF> at = project(point);
    if (!at)
        return 0.0;
    const Ray r = ray(*at);
    const glm::dvec3 view = glm::normalize(r.direction);
    const glm::dvec3 across =
        glm::normalize(glm::cross(view, std::abs(view.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const double step = 1e-3 * std::max(glm::length(point - r.origin), 1e-12);
    const std::optional<QPointF> side = project(point + step * across);
    return side ? QLineF(*at, *side).length() / step : 0.0;
}

} // namespace furstudio
