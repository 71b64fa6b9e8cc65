#include "image/area_downscale.hpp"

#include <fur/lighting/environment_backdrop.hpp>
#include <fur/lighting/spherical_harmonics.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace fur {

namespace {

constexpr double kPi = std::numbers::pi;

Image rgb(const Image& image)
{
    Image out(image.width, image.height, 3);
    out.highDynamicRange = true;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                out.at(x, y, c) = image.at(x, y, image.channels >= 3 ? c : 0);
    return out;
}

} // namespace

glm::dvec2 equirectangularCoordinates(const glm::dvec3& d)
{
    double u = -std::atan2(d.y, d.x) / (2.0 * kPi);
    if (u < 0.0)
        u += 1.0;
    if (u >= 1.0) // -0 and rounding
        u = 0.0;
    return {u, std::acos(std::clamp(d.z, -1.0, 1.0)) / kPi};
}

glm::dmat3 turnAboutUp(double degrees)
{
    const double a = degrees * kPi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    return {{c, s, 0.0}, {-s, c, 0.0}, {0.0, 0.0, 1.0}}; // columns: where X, Y and Z go
}

Image blurredEquirectangular(const Image& radiance, int width, double sigmaDegrees)
{
    // The source taken to the target's size first: with texels a third of
    // the Gaussian's width, averaging them first changes the result by far
    // less than the blur itself, and the sum below stays small.
    const Image source = downscaledToWidth(rgb(radiance), width);
    const int sw = source.width, sh = source.height;
    const int height = std::max(1, width / 2);
    // Each source texel's direction and solid angle.
    std::vector<glm::dvec3> directions(std::size_t(sw) * sh);
    std::vector<double> solidAngles(static_cast<std::size_t>(sh));
    for (int y = 0; y < sh; ++y) {
        solidAngles[std::size_t(y)] =
            2.0 * kPi / sw * (std::cos(kPi * y / double(sh)) - std::cos(kPi * (y + 1) / double(sh)));
        for (int x = 0; x < sw; ++x)
            directions[std::size_t(y) * sw + x] = equirectangularDirection((x + 0.5) / sw, (y + 0.5) / sh);
    }
    const double sigma = sigmaDegrees * kPi / 180.0;
    // Beyond 4 sigma a weight is below 3e-4 of the centre's: left out.
    const double cosCutoff = std::cos(std::min(4.0 * sigma, kPi));
    Image out(width, height, 3);
    out.highDynamicRange = true;
    const double reach = std::min(4.0 * sigma, kPi);
    for (int y = 0; y < height; ++y) {
        // A texel's angle to d is at least their polar angles' difference:
        // only the source rows within the reach of this row's can count.
        const double theta = kPi * (y + 0.5) / height;
        const int firstRow = std::max(0, int(std::floor((theta - reach) / kPi * sh)));
        const int lastRow = std::min(sh - 1, int(std::ceil((theta + reach) / kPi * sh)));
        // Per source row, the columns the reach can touch either side of
        // an output texel's azimuth (the spherical law of cosines:
        // cos angle = cos t cos t' + sin t sin t' cos dphi >= cos reach).
        std::vector<int> halfSpan(std::size_t(lastRow - firstRow + 1));
        for (int sy = firstRow; sy <= lastRow; ++sy) {
            const double t = kPi * (sy + 0.5) / sh;
            const double across = std::sin(theta) * std::sin(t);
            const double need = (cosCutoff - std::cos(theta) * std::cos(t)) / std::max(across, 1e-300);
            const double dphi = need <= -1.0 ? kPi : need >= 1.0 ? 0.0 : std::acos(need);
            halfSpan[std::size_t(sy - firstRow)] =
                std::min(sw / 2, int(std::ceil(dphi / (2.0 * kPi) * sw)) + 1);
        }
        for (int x = 0; x < width; ++x) {
            const glm::dvec3 d = equirectangularDirection((x + 0.5) / width, (y + 0.5) / height);
            const int centre = int(std::floor((x + 0.5) / width * sw));
            glm::dvec3 sum(0.0);
            double weights = 0.0;
            for (int sy = firstRow; sy <= lastRow; ++sy) {
                const int span = halfSpan[std::size_t(sy - firstRow)];
                const int last = std::min(centre + span, centre - span + sw - 1); // each column once
                for (int column = centre - span; column <= last; ++column) {
                    const int sx = ((column % sw) + sw) % sw;
                    const double cosine = glm::dot(d, directions[std::size_t(sy) * sw + sx]);
                    if (cosine < cosCutoff)
                        continue;
                    const double angle = std::acos(std::min(cosine, 1.0));
                    const double w =
                        std::exp(-angle * angle / (2.0 * sigma * sigma)) * solidAngles[std::size_t(sy)];
                    for (int c = 0; c < 3; ++c)
                        sum[c] += w * source.at(sx, sy, c);
                    weights += w;
                }
            }
            for (int c = 0; c < 3; ++c)
                out.at(x, y, c) = weights > 0.0 ? float(sum[c] / weights) : 0.0f;
        }
    }
    return out;
}

EnvironmentPicture environmentPicture(const Image& radiance)
{
    EnvironmentPicture picture;
    picture.sharp = downscaledToWidth(rgb(radiance), kBackdropMaxWidth);
    picture.blurred = blurredEquirectangular(picture.sharp, kBlurredBackdropWidth, kBackdropBlurDegrees);
    return picture;
}

} // namespace fur
