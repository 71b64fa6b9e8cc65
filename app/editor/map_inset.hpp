#pragma once
// Paint mode's map view (docs/editor.md, "Brush"): the painted map itself,
// in the mesh's UV space, as a picture in the viewport's corner, so the
// author sees where strokes land across UV islands and seams. A length map
// shows grey (black: cut, white: full length); a direction map its vector
// as colour, red along +T and green along +B over a mid-grey of no bend.
#include <fur/image/image.hpp>

#include <QImage>

namespace furstudio {

constexpr int kMapInsetSize = 192; // pixels a side

enum class MapInset { None, Direction, Length };

// `map` resampled (the texel under each pixel's centre) to `size` square,
// the map's first row at the top; null for an empty map.
QImage mapInsetImage(const fur::Image& map, MapInset which, int size = kMapInsetSize);

} // namespace furstudio
