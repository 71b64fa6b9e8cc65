#include "screen_projection.hpp"

#include <glm/vec4.hpp>

#include <algorithm>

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
    // Through the pixel's centre, from the near plane to the far one.
    const double x = 2.0 * widget.x() / m_size.width() - 1.0, y = 1.0 - 2.0 * widget.y() / m_size.height();
    const glm::dvec4 nearPoint = m_fromClip * glm::dvec4(x, y, -1.0, 1.0);
    const glm::dvec4 farPoint = m_fromClip * glm::dvec4(x, y, 1.0, 1.0);
    const glm::dvec3 a = glm::dvec3(nearPoint) / nearPoint.w, b = glm::dvec3(farPoint) / farPoint.w;
    return {a, b - a};
}

} // namespace furstudio
