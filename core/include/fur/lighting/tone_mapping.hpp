#pragma once
// The look of a lit frame (docs/shading.md, "Exposure and tone mapping"):
// an exposure in stops and a tone curve, applied to the blended frame at
// its resolve, so lit fur and bare parts under a bright stage roll off
// instead of clipping to white. Part of the stage (the preview's), never of
// a preset; unlit presets ignore it.

#include <fur/base/range.hpp>

namespace fur {

enum class ToneMapping {
    None,   // clamped to [0, 1]
    Filmic, // Narkowicz's fit of the ACES film curve: x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14)
};

// The curve at x >= 0 (clamped to [0, 1] either way).
double toneMapped(double x, ToneMapping curve);
// The x >= 0 the curve takes to y in [0, 1]: the value the frame is cleared
// to so the background comes out as the user's colour.
double toneMappedInverse(double y, ToneMapping curve);

namespace limits {
constexpr Range kExposure{-8.0, 8.0}; // stops: the frame times 2^exposure
} // namespace limits

} // namespace fur
