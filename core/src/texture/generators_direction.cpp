// Direction maps for grooming: a tangent-space vector m per texel, stored as
// red = 0.5 + m.x / 2 (along the tangent, the UV's u) and green = 0.5 + m.y / 2
// (along the bitangent, v); |m| <= 1 scales the bend (docs/grooming.md).

#include "texture/generators.hpp"
#include "texture/procedural_noise.hpp"

#include <algorithm>
#include <cmath>

namespace fur {

namespace {

using namespace noise;

constexpr float kPi = 3.14159265358979323846f;

GeneratorParam jitterParam()
{
    return numberParam("jitter", 12, 0, 90, "random turn of the direction in degrees, smooth across the map");
}

GeneratorParam magnitudeParam()
{
    return numberParam("magnitude", 1, 0, 1,
                       "length of the vector: how much of the groom's strength it takes");
}

// A smooth random angle in radians of at most `degrees`, periodic over the map.
class Jitter {
public:
    Jitter(std::uint64_t seed, float degrees)
        : m_noise(6, 6, 3, deriveSeed(seed, 0x6a17)), m_scale(degrees * kPi / 180.0f)
    {
    }
    float at(float u, float v) const { return m_scale * m_noise.sample(u, v); }

private:
    PeriodicFbm m_noise;
    float m_scale;
};

void setDirection(Image& image, int x, int y, float mx, float my)
{
    const float length = std::sqrt(mx * mx + my * my);
    if (length > 1.0f) {
        mx /= length;
        my /= length;
    }
    image.at(x, y, 0) = clamp01(0.5f + 0.5f * mx);
    image.at(x, y, 1) = clamp01(0.5f + 0.5f * my);
}

GeneratorInfo combedInfo()
{
    GeneratorInfo info;
    info.name = "combed";
    info.use = TextureUse::Direction;
    info.description = "Fur combed one way: the direction at an angle from the UV's u axis, a little jitter";
    info.params = {numberParam("angle", 0, -180, 180, "degrees from +u towards +v"), magnitudeParam(),
                   jitterParam()};
    return info;
}

Image generateCombed(const GeneratorInput& input)
{
    const int size = input.size();
    const float angle = input.number("angle") * kPi / 180.0f;
    const float magnitude = input.number("magnitude");
    const Jitter jitter(input.seed(), input.number("jitter"));
    Image image(size, size, 2);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float a = angle + jitter.at(texelCentre(x, size), texelCentre(y, size));
            setDirection(image, x, y, magnitude * std::cos(a), magnitude * std::sin(a));
        }
    return image;
}

GeneratorInfo swirlInfo()
{
    GeneratorInfo info;
    info.name = "swirl";
    info.use = TextureUse::Direction;
    info.description = "Whorls: the curl of a smooth noise, a flow without sources or sinks";
    info.params = {numberParam("scale", 3, 1, 32, "whorls across the map (a whole count, so it tiles)"),
                   magnitudeParam()};
    return info;
}

Image generateSwirl(const GeneratorInput& input)
{
    const int size = input.size();
    const int period = input.count("scale");
    const float magnitude = input.number("magnitude");
    const PeriodicNoise potential(period, period, deriveSeed(input.seed(), 0x5771));
    // The curl (d psi / dv, -d psi / du) by central differences a texel
    // apart, scaled so its typical length becomes `magnitude`; where the
    // potential is flat (a whorl's eye) the bend fades instead of flipping.
    const float step = 1.0f / float(size);
    std::vector<float> cx(std::size_t(size) * size), cy(cx.size());
    double sumSquares = 0.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = texelCentre(x, size), v = texelCentre(y, size);
            const std::size_t i = std::size_t(y) * size + x;
            cx[i] = (potential.sample(u, v + step) - potential.sample(u, v - step)) / (2.0f * step);
            cy[i] = -(potential.sample(u + step, v) - potential.sample(u - step, v)) / (2.0f * step);
            sumSquares += double(cx[i]) * cx[i] + double(cy[i]) * cy[i];
        }
    const float rms = float(std::sqrt(sumSquares / double(cx.size())));
    const float knee = 0.5f * std::max(rms, 1e-6f);
    Image image(size, size, 2);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const std::size_t i = std::size_t(y) * size + x;
            const float length = std::sqrt(cx[i] * cx[i] + cy[i] * cy[i]);
            const float k = magnitude / std::max(length, knee);
            setDirection(image, x, y, cx[i] * k, cy[i] * k);
        }
    return image;
}

GeneratorInfo partingInfo()
{
    GeneratorInfo info;
    info.name = "parting";
    info.use = TextureUse::Direction;
    info.description = "A parting: fur combed away from a line of constant u or v (meeting again half a map "
                       "away, so the map tiles)";
    info.params = {
        numberParam("axis", 0, 0, 1, "0: the line runs along u (at v = position); 1: along v"),
        numberParam("position", 0.25, 0, 1,
                    "where the line is, in UV (the fur meets again at position + 0.5)"),
        numberParam("width", 0.1, 0.01, 0.5, "how far from the line the comb reaches full magnitude"),
        magnitudeParam(), jitterParam()};
    return info;
}

Image generateParting(const GeneratorInput& input)
{
    const int size = input.size();
    const bool alongV = input.number("axis") >= 0.5f;
    const float position = input.number("position");
    const float width = input.number("width");
    const float magnitude = input.number("magnitude");
    const Jitter jitter(input.seed(), input.number("jitter"));
    Image image(size, size, 2);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = texelCentre(x, size), v = texelCentre(y, size);
            // Away from the line on either side: sin(2 pi d) is positive just
            // past it and negative just before, periodic, and smooth.
            const float d = (alongV ? u : v) - position;
            const float away = std::clamp(std::sin(2.0f * kPi * d) / (2.0f * kPi * width), -1.0f, 1.0f);
            const float a = jitter.at(u, v);
            const float nx = alongV ? 1.0f : 0.0f, ny = alongV ? 0.0f : 1.0f;
            const float c = std::cos(a), s = std::sin(a);
            setDirection(image, x, y, magnitude * away * (c * nx - s * ny),
                         magnitude * away * (s * nx + c * ny));
        }
    return image;
}

} // namespace

std::vector<GeneratorEntry> directionGeneratorEntries()
{
    return {
        {combedInfo(), &generateCombed}, {swirlInfo(), &generateSwirl}, {partingInfo(), &generateParting}};
}

} // namespace fur
