#pragma once
// Paint mode's direction overlay (docs/editor.md, "Brush"): the comb's
// direction map drawn over the surface as short strokes. At the mesh under
// each point of a grid kDirectionSpacing pixels apart (the nearest surface
// the eye's ray meets: hidden sides draw nothing) the map's vector at that
// UV, in the surface's tangent frame, runs from the point; a full-length
// vector lying across the view is kDirectionLength pixels long, one turned
// towards or away from the eye shorter, and a texel of no bend draws none.
#include "screen_projection.hpp"

#include <fur/groom/comb_brush.hpp>
#include <fur/image/image.hpp>

#include <QLineF>
#include <glm/vec2.hpp>
#include <vector>

namespace furstudio {

constexpr double kDirectionSpacing = 24.0;
constexpr double kDirectionLength = 18.0;
// Shorter strokes are left out: a texel that barely bends.
constexpr double kDirectionShortest = 1.5;

// The comb's vector a direction map holds at `uv` (the mesh's UVs, repeated;
// the texel it falls in): 2 (red, green) - 1, at most 1 long. None from a
// map without two channels.
glm::dvec2 combVector(const fur::Image& map, const glm::dvec2& uv);

// The strokes, root to tip, for a view of the surface through `projection`
// (the mesh's own space onto the widget).
std::vector<QLineF> directionStrokes(const fur::BrushSurface& surface, const fur::Image& map,
                                     const ScreenProjection& projection);

} // namespace furstudio
