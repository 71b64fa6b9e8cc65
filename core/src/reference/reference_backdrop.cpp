#include "reference/reference_backdrop.hpp"

#include "reference/reference_camera.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fur::reference {

namespace {

constexpr double kPi = std::numbers::pi;

// Bilinear between texel centres: u repeats, v is clamped to the edge rows.
glm::dvec3 bilinear(const Image& image, double u, double v)
{
    const double x = u * image.width - 0.5, y = v * image.height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double tx = x - fx, ty = y - fy;
    const auto texel = [&](int i, int j) {
        i = ((i % image.width) + image.width) % image.width;
        j = std::clamp(j, 0, image.height - 1);
        glm::dvec3 c;
        for (int k = 0; k < 3; ++k)
            c[k] = image.at(i, j, image.channels >= 3 ? k : 0);
        return c;
    };
    const int x0 = int(fx), y0 = int(fy);
    return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), tx),
                    glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), tx), ty);
}

} // namespace

glm::dvec3 backdropRadiance(const Image& image, double rotationDegrees, double intensity,
                            const Camera& camera, const glm::dmat3& stageAxes, double aspect,
                            const glm::dvec2& ndc)
{
    // The view matrix's rows are the view's right, up and back in world space.
    const glm::dmat3 view(viewMatrix(camera));
    const glm::dvec3 right{view[0][0], view[1][0], view[2][0]};
    const glm::dvec3 up{view[0][1], view[1][1], view[2][1]};
    const glm::dvec3 back{view[0][2], view[1][2], view[2][2]};
    const double halfHeight = std::tan(camera.fovYDegrees * kPi / 360.0);
    const glm::dvec3 ray =
        glm::normalize(right * (ndc.x * halfHeight * aspect) + up * (ndc.y * halfHeight) - back);
    // In the stage's axes, then where the unturned environment holds what
    // the turned one shows along it.
    glm::dvec3 d{glm::dot(ray, stageAxes[0]), glm::dot(ray, stageAxes[1]), glm::dot(ray, stageAxes[2])};
    const double a = -rotationDegrees * kPi / 180.0;
    d = {std::cos(a) * d.x - std::sin(a) * d.y, std::sin(a) * d.x + std::cos(a) * d.y, d.z};
    // u grows clockwise seen from above (docs/shading.md, "Environment images").
    double u = -std::atan2(d.y, d.x) / (2.0 * kPi);
    if (u < 0.0)
        u += 1.0;
    const double v = std::acos(std::clamp(d.z, -1.0, 1.0)) / kPi;
    return bilinear(image, u, v) * intensity;
}

} // namespace fur::reference
