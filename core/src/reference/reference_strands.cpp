#include "reference/reference_strands.hpp"
#include "reference/reference_lighting.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fur::reference {

namespace {

constexpr unsigned kCurlSeed = 0x5eed; // fur.frag's curl phase noise
constexpr double kCurlCells = 4.0;     // noise cells across a tile of the mask

double smoothstep(double edge0, double edge1, double x)
{
    const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

} // namespace

glm::dvec2 clumpCentre(const StrandSettings& shape, const glm::ivec2& cell)
{
    const auto seed = std::uint32_t(shape.clumpSeed);
    return glm::dvec2(cell) +
           glm::dvec2(latticeValue(cell.x, cell.y, seed), latticeValue(cell.x, cell.y, seed + 0x9e3779b9u));
}

double strandFootprint(const StrandSettings& shape, const Texture& mask, const glm::dvec2& uvDx,
                       const glm::dvec2& uvDy)
{
    const glm::dvec2 size = glm::dvec2(mask.width(), mask.height()) * shape.density;
    return std::max(glm::length(uvDx * size), glm::length(uvDy * size));
}

double shapedStrand(const StrandSettings& shape, const Texture& mask, const glm::dvec2& uv, double h,
                    double footprint)
{
    constexpr double kTau = 2.0 * std::numbers::pi;
    glm::dvec2 s = uv * shape.density;
    const double squeeze = std::max(1.0 - shape.clumping * h, 0.05);
    if (shape.clumping > 0.0) {
        // In clump cells: the clump is the centre nearest the fragment among
        // the 3 x 3 cells around its own; a root at p is at C + (p - C) squeeze.
        const glm::dvec2 q = s * shape.clumps;
        const glm::ivec2 home(glm::floor(q));
        glm::ivec2 cell = home;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const glm::ivec2 other = home + glm::ivec2(dx, dy);
                const glm::dvec2 a = q - clumpCentre(shape, other), b = q - clumpCentre(shape, cell);
                if (glm::dot(a, a) < glm::dot(b, b))
                    cell = other;
            }
        const glm::dvec2 centre = clumpCentre(shape, cell);
        const glm::dvec2 root = centre + (q - centre) / squeeze;
        // A root nearer a neighbouring cell's centre belongs to that clump.
        const double own = glm::dot(root - centre, root - centre);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (dx == 0 && dy == 0)
                    continue;
                const glm::dvec2 d = root - clumpCentre(shape, cell + glm::ivec2(dx, dy));
                if (glm::dot(d, d) < own)
                    return 0.0;
            }
        s = root / shape.clumps;
    }
    if (shape.curlRadius > 0.0) {
        const double start = kTau * noiseMask(s, kCurlCells, kCurlSeed);
        const double turn = start + kTau * shape.curlTurns * h;
        const glm::dvec2 texel(1.0 / mask.width(), 1.0 / mask.height());
        s -= shape.curlRadius * texel *
             (glm::dvec2(std::cos(turn), std::sin(turn)) - glm::dvec2(std::cos(start), std::sin(start)));
    }
    const glm::dvec4 t = mask.sample(s);
    const double end = 1.0 - shape.lengthVariation * t.g;
    if (h >= end)
        return 0.0;
    const double thickness = shape.rootThickness + (shape.tipThickness - shape.rootThickness) * (h / end);
    const double threshold = 1.0 - thickness;
    if (threshold <= 0.0)
        return t.r; // the whole profile: the demo's alpha
    const double w = std::clamp(0.25 * footprint / squeeze, 1.0 / 64.0, 0.5);
    return t.r * smoothstep(threshold - w, threshold + w, t.r);
}

} // namespace fur::reference
