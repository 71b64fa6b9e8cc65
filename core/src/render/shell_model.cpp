#include <fur/render/shell_model.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace fur {

double wrappedPhase(double timeSeconds, double period)
{
    if (!(period > 0.0) || !std::isfinite(timeSeconds))
        return 0.0;
    const double cycles = timeSeconds / period;
    double f = cycles - std::floor(cycles);
    if (f >= 1.0) // cycles just below an integer can round up
        f = 0.0;
    return f;
}

double gustFactor(const WindSettings& wind, double timeSeconds)
{
    const double g = wrappedPhase(timeSeconds * wind.speed, wind.gustPeriod);
    const double wave = std::sin(glm::two_pi<double>() * g) / 2.0 + 0.5;
    return 1.0 - wind.gustDepth + wind.gustDepth * wave;
}

ShellFrame shellFrame(const Preset& preset, double timeSeconds, int shellCount)
{
    ShellFrame f;
    f.authored = std::clamp(preset.shells.layers, limits::kMinLayers, limits::kMaxLayers);
    f.drawn = shellCount <= 0 ? f.authored : std::clamp(shellCount, 1, limits::kMaxLayers);
    f.layerDivisor = f.drawn;
    f.spacing = preset.shells.thickness * f.authored / f.drawn;
    f.opacityCorrected = preset.shells.opacityCorrection && f.drawn != f.authored;
    f.opacityExponent = f.opacityCorrected ? double(f.authored) / f.drawn : 1.0;
    f.grouped = f.opacityCorrected && f.drawn < f.authored;

    const WindSettings& w = preset.wind;
    f.wind = !w.still();
    if (f.wind) {
        const double gust = gustFactor(w, timeSeconds);
        f.phase = glm::two_pi<double>() * wrappedPhase(timeSeconds * w.speed, w.wavePeriod);
        f.waveScaleNow = w.waveScale * gust;
        const double len = glm::length(w.direction);
        if (w.strength > 0.0 && len > 0.0)
            f.bend = w.direction / len * (w.strength * gust);
    }
    return f;
}

double maxFurReach(const Preset& preset)
{
    const double length = preset.shells.thickness * preset.shells.layers;
    // Each sway axis moves up to waveScale; all three together up to sqrt(3)
    // of it. The motion bend moves the tips up to maxBend more (deformation.glsl
    // limits its length, then weights it by height and the length factor),
    // whatever the surface's speed: fast fur is neither culled nor clipped.
    const double motion = preset.motion.on() ? preset.motion.maxBend : 0.0;
    return length + std::sqrt(3.0) * preset.wind.waveScale + preset.wind.strength + motion;
}

} // namespace fur
