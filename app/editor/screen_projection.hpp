#pragma once
// A view's projection between a 3D space (the world, or the mesh's own
// space with the model's turn folded in) and the widget's pixels, taken
// once for a frame: the gizmos, the brush's outline and the direction
// overlay project many points through the same matrices.
#include <QPointF>
#include <QSizeF>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>

namespace furstudio {

class ScreenProjection {
public:
    struct Ray {
        glm::dvec3 origin{0.0};               // on the near plane
        glm::dvec3 direction{0.0, 0.0, -1.0}; // to the far plane (not unit)
    };

    ScreenProjection() = default;
    // `toClip`: the space's points to clip space (projection x view [x model]).
    ScreenProjection(const glm::dmat4& toClip, const QSizeF& size);

    // Where a point shows in the widget; none behind the eye.
    std::optional<QPointF> project(const glm::dvec3& point) const;
    // The ray from the eye through a widget point (project()'s inverse).
    Ray ray(const QPointF& widget) const;
    // Pixels per unit of the space at `point`, across the view (a short
    // step perpendicular to the eye's ray, projected); 0 behind the eye.
    double pixelsPerUnitAt(const glm::dvec3& point) const;
    const QSizeF& size() const { return m_size; }
    bool operator==(const ScreenProjection& o) const { return m_toClip == o.m_toClip && m_size == o.m_size; }

private:
    glm::dmat4 m_toClip{1.0};
    glm::dmat4 m_fromClip{1.0};
    QSizeF m_size{1.0, 1.0};
};

} // namespace furstudio
