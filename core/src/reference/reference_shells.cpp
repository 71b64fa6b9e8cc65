#include "reference/reference_shells.hpp"
#include "reference/reference_sampling.hpp"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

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

glm::dvec3 StrandShape::direction(double s) const
{
    const auto power = [](double x, double k) { return k > 0.0 ? std::pow(x, k) : 1.0; };
    const double a = tipAngle * power(s, profile);
    glm::dvec3 d = std::cos(a) * normal + std::sin(a) * combDirection;
    const double pull = gravityStrength * power(s, stiffness);
    if (pull > 0.0) {
        const double c = std::clamp(glm::dot(d, gravity), -1.0, 1.0);
        const glm::dvec3 across = gravity - d * c;
        const double acrossLength = glm::length(across);
        const glm::dvec3 towards = acrossLength > 1e-10 ? across / acrossLength : tangent;
        const double turn = pull * std::acos(c);
        d = std::cos(turn) * d + std::sin(turn) * towards;
    }
    return d;
}

glm::dvec3 StrandShape::offset(double u) const
{
    // Five-point Gauss-Legendre on each of 16 equal pieces of [0, u].
    static constexpr double nodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                        0.9061798459386640};
    static constexpr double weights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                          0.4786286704993665, 0.2369268850561891};
    constexpr int pieces = 16;
    const double h = u / pieces;
    glm::dvec3 sum(0.0);
    for (int k = 0; k < pieces; ++k)
        for (int i = 0; i < 5; ++i)
            sum += weights[i] * direction(h * (k + 0.5 + 0.5 * nodes[i]));
    return sum * (0.5 * h * length);
}

std::vector<StrandShape> strandShapes(const Preset& preset, const Mesh& mesh, const Image& directionMap,
                                      const glm::dmat4& model, const std::vector<glm::dvec3>& normals,
                                      const std::vector<glm::vec4>& tangents,
                                      const std::vector<glm::dvec3>* posedTangents,
                                      const std::vector<double>& hairLength)
{
    const GroomSettings& groom = preset.groom;
    const Texture map(directionMap);
    const bool combs = groom.combs() && !directionMap.empty();
    const glm::dvec3 world = groom.gravityDirection == glm::dvec3(0.0)
                                 ? -glm::dvec3(mesh.up)
                                 : glm::normalize(groom.gravityDirection);
    const glm::dmat3 linear(model);
    const glm::dvec3 gravity =
        std::abs(glm::determinant(linear)) > 1e-300 ? glm::normalize(glm::inverse(linear) * world) : world;
    std::vector<StrandShape> shapes(normals.size());
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        StrandShape& s = shapes[i];
        s.normal = normals[i];
        const glm::dvec3 t = posedTangents ? (*posedTangents)[i] : glm::dvec3(tangents[i]);
        const glm::dvec3 inPlane = t - s.normal * glm::dot(s.normal, t);
        s.tangent = glm::length(inPlane) > 1e-12 ? glm::normalize(inPlane) : glm::dvec3(tangents[i]);
        const glm::dvec3 bitangent = glm::cross(s.normal, s.tangent) * (tangents[i].w < 0.0f ? -1.0 : 1.0);
        if (combs) {
            // The neutral band about 0.5 (docs/grooming.md: 1.5/255 a component).
            const glm::dvec2 raw = glm::dvec2(map.sample(glm::dvec2(mesh.uvs[i]))) * 2.0 - 1.0;
            constexpr double kNeutral = 1.5 / 255.0;
            const auto shrink = [](double c) {
                return std::copysign(std::max(std::abs(c) - kNeutral, 0.0) / (1.0 - kNeutral), c);
            };
            const glm::dvec2 m(shrink(raw.x), shrink(raw.y));
            const double magnitude = std::min(glm::length(m), 1.0);
            s.combDirection = magnitude > 0.0 ? glm::normalize(m.x * s.tangent + m.y * bitangent) : s.tangent;
            s.tipAngle = groom.strength * std::numbers::pi / 2.0 * magnitude;
        }
        s.profile = groom.profile;
        s.gravity = gravity;
        s.gravityStrength = groom.gravity;
        s.stiffness = preset.wind.stiffness;
        s.length = preset.shells.layers * preset.shells.thickness * hairLength[i];
    }
    return shapes;
}

glm::dvec3 shellPoint(const glm::dvec3& p, const glm::dvec3& normal, double hairLength, double height,
                      double layerCoefficient, const WindState& wind, double stiffness,
                      const StrandShape* shape)
{
    glm::dvec3 v = !shape                ? p + normal * height
                   : shape->length > 0.0 ? p + shape->offset(height / shape->length)
                                         : p; // a strand of length 0 stays at its root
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
