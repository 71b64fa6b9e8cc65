#include "direction_overlay.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace furstudio {

glm::dvec2 combVector(const fur::Image& map, const glm::dvec2& uv)
{
    if (map.width <= 0 || map.height <= 0 || map.channels < 2)
        return glm::dvec2(0.0);
    // The comb writes texel (i, j) for uv x size in [i, i + 1) x [j, j + 1).
    const auto texel = [](double t, int size) {
        const int i = int(std::floor(t * size));
        return ((i % size) + size) % size;
    };
    const int x = texel(uv.x, map.width), y = texel(uv.y, map.height);
    glm::dvec2 m(2.0 * map.at(x, y, 0) - 1.0, 2.0 * map.at(x, y, 1) - 1.0);
    const double length = glm::length(m);
    return length > 1.0 ? m / length : m;
}

std::vector<QLineF> directionStrokes(const fur::BrushSurface& surface, const fur::Image& map,
                                     const ScreenProjection& projection)
{
    std::vector<QLineF> strokes;
    const QSizeF size = projection.size();
    for (double y = 0.5 * kDirectionSpacing; y < size.height(); y += kDirectionSpacing)
        for (double x = 0.5 * kDirectionSpacing; x < size.width(); x += kDirectionSpacing) {
            const QPointF at(x, y);
            const ScreenProjection::Ray ray = projection.ray(at);
            const std::optional<fur::PickHit> hit = surface.picker().pick(ray.origin, ray.direction, 1.0);
            if (!hit)
                continue;
            const fur::BrushSurface::Frame frame = surface.frameAt(*hit);
            const glm::dvec2 m = combVector(map, frame.uv);
            if (!frame.valid || glm::length(m) * kDirectionLength < kDirectionShortest)
                continue;
            const glm::dvec3 along = m.x * frame.tangent + m.y * frame.bitangent;
            // A mesh unit across the view at the hit, in pixels.
            const double pixelsPerUnit = projection.pixelsPerUnitAt(hit->position);
            const double step = 1e-3 * std::max(glm::length(hit->position - ray.origin), 1e-12);
            const std::optional<QPointF> root = projection.project(hit->position);
            const std::optional<QPointF> ahead = projection.project(hit->position + step * along);
            if (!root || !ahead || !(pixelsPerUnit > 0.0))
                continue;
            const QPointF stroke = (*ahead - *root) * (kDirectionLength / (step * pixelsPerUnit));
            if (std::hypot(stroke.x(), stroke.y()) < kDirectionShortest)
                continue;
            strokes.emplace_back(*root, *root + stroke);
        }
    return strokes;
}

} // namespace furstudio
