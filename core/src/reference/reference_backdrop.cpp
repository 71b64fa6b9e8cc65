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

BackdropView::BackdropView(const Image& image, double rotationDegrees, double intensity, const Camera& camera,
                           const glm::dmat3& stageAxes, double aspect)
    : m_image(image), m_intensity(intensity), m_stageAxes(stageAxes)
{
    // The view matrix's rows are the view's right, up and back in world space.
    const glm::dmat3 view(viewMatrix(camera));
    m_right = {view[0][0], view[1][0], view[2][0]};
    m_up = {view[0][1], view[1][1], view[2][1]};
    m_back = {view[0][2], view[1][2], view[2][2]};
    m_halfHeight = std::tan(camera.fovYDegrees * kPi / 360.0);
    m_halfWidth = m_halfHeight * aspect;
    const double a = -rotationDegrees * kPi / 180.0;
    m_cos = std::cos(a);
    m_sin = std::sin(a);
}

glm::dvec3 BackdropView::radiance(const glm::dvec2& ndc) const
{
    const glm::dvec3 ray =
        glm::normalize(m_right * (ndc.x * m_halfWidth) + m_up * (ndc.y * m_halfHeight) - m_back);
    // In the stage's axes, then where the unturned environment holds what
    // the turned one shows along it.
    glm::dvec3 d{glm::dot(ray, m_stageAxes[0]), glm::dot(ray, m_stageAxes[1]), glm::dot(ray, m_stageAxes[2])};
    d = {m_cos * d.x - m_sin * d.y, m_sin * d.x + m_cos * d.y, d.z};
    // u grows clockwise seen from above (docs/shading.md, "Environment images").
    double u = -std::atan2(d.y, d.x) / (2.0 * kPi);
    if (u < 0.0)
        u += 1.0;
    const double v = std::acos(std::clamp(d.z, -1.0, 1.0)) / kPi;
    return bilinear(m_image, u, v) * m_intensity;
}

} // namespace fur::reference
