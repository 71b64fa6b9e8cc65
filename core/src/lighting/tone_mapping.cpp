#include <fur/lighting/tone_mapping.hpp>

#include <algorithm>
#include <cmath>

namespace fur {

namespace {

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": f(x) = x (a x + b) / (x (c x + d) + e).
constexpr double kA = 2.51, kB = 0.03, kC = 2.43, kD = 0.59, kE = 0.14;

} // namespace

double toneMapped(double x, ToneMapping curve)
{
    x = std::max(x, 0.0);
    if (curve == ToneMapping::Filmic)
        x = x * (kA * x + kB) / (x * (kC * x + kD) + kE);
    return std::clamp(x, 0.0, 1.0);
}

double toneMappedInverse(double y, ToneMapping curve)
{
    y = std::clamp(y, 0.0, 1.0);
    if (curve == ToneMapping::None)
        return y;
    // x (a x + b) = y (x (c x + d) + e): (a - c y) x² + (b - d y) x - e y = 0,
    // the root at x >= 0 (a - c y > 0 for y <= 1).
    const double qa = kA - kC * y, qb = kB - kD * y, qc = -kE * y;
    return (-qb + std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
}

} // namespace fur
