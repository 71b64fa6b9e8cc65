#include "reference/reference_shells.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fur::reference {

namespace {

// t / period as a fraction of a cycle in [0, 1). fmod keeps a long session
// exact: the remainder of a double by a double is computed without rounding.
double cycleFraction(double timeSeconds, double period)
{
    if (!(period > 0.0) || !std::isfinite(timeSeconds))
        return 0.0;
    double r = std::fmod(timeSeconds, period);
    if (r < 0.0)
        r += period;
    const double f = r / period;
    return f < 1.0 ? f : 0.0;
}

} // namespace

ShellSet shellSet(const Preset& preset, int drawn)
{
    ShellSet s;
    s.authored = std::clamp(preset.shells.layers, 1, 256);
    s.drawn = std::clamp(drawn, 1, 256);
    if (!preset.shells.opacityCorrection || s.drawn == s.authored)
        return s;
    if (s.drawn > s.authored) {
        s.alpha = ShellAlpha::Power;
        s.exponent = double(s.authored) / s.drawn;
        return s;
    }
    // Authored shell j belongs to drawn shell floor(j M / N): every drawn
    // shell gets at least one (M < N) and the outermost authored one is the
    // last of the last group.
    s.alpha = ShellAlpha::Groups;
    s.groups.assign(std::size_t(s.drawn), {-1, -1});
    for (int j = 0; j < s.authored; ++j) {
        auto& g = s.groups[std::size_t((long long)j * s.drawn / s.authored)];
        if (g.first < 0)
            g.first = j;
        g.second = j;
    }
    return s;
}

WindState windAt(const WindSettings& wind, double timeSeconds)
{
    WindState w;
    w.moving = wind.waveScale != 0.0 || wind.strength != 0.0;
    if (!w.moving)
        return w;
    const double tau = 2.0 * std::numbers::pi;
    const double scaled = timeSeconds * wind.speed;
    // The demo's gust: 0.4 .. 1.0 of the sway for depth 0.6.
    const double gust = 1.0 - wind.gustDepth +
                        wind.gustDepth * (0.5 + 0.5 * std::sin(tau * cycleFraction(scaled, wind.gustPeriod)));
    w.phase = tau * cycleFraction(scaled, wind.wavePeriod);
    w.amplitude = wind.waveScale * gust;
    const double length = std::sqrt(glm::dot(wind.direction, wind.direction));
    if (wind.strength > 0.0 && length > 0.0)
        w.bend = wind.direction * (wind.strength * gust / length);
    return w;
}

glm::dvec3 shellPoint(const glm::dvec3& p, const glm::dvec3& normal, double hairLength, double height,
                      double layerCoefficient, const WindState& wind, double stiffness)
{
    glm::dvec3 v = p + normal * height;
    if (!wind.moving)
        return v;
    // pow(0, 0) is 1 here as in the shader: a stiffness of 0 sways every shell fully.
    const double weight = (stiffness > 0.0 ? std::pow(layerCoefficient, stiffness) : 1.0) * hairLength;
    const double sway = wind.amplitude * weight;
    v.x += std::sin(wind.phase + (p.x + p.y + p.z) * 0.1376) * sway;
    v.y += std::cos(wind.phase + (p.x - p.y + p.z) * 0.3726) * sway;
    v.z += std::sin(wind.phase + (p.x + p.y - p.z) * 0.2546) * sway;
    return v + wind.bend * weight;
}

} // namespace fur::reference
