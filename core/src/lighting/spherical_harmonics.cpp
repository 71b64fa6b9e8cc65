#include <fur/lighting/spherical_harmonics.hpp>

#include <cmath>
#include <numbers>

namespace fur {

namespace {

constexpr double kPi = std::numbers::pi;

// The real SH basis, bands 0-2, at a unit direction.
std::array<double, 9> basis(const glm::dvec3& n)
{
    const double x = n.x, y = n.y, z = n.z;
    return {
        0.282094791773878,                   // 1/2 sqrt(1/pi)
        0.488602511902920 * y,               // sqrt(3/(4 pi)) y
        0.488602511902920 * z,               //   z
        0.488602511902920 * x,               //   x
        1.092548430592079 * x * y,           // 1/2 sqrt(15/pi) xy
        1.092548430592079 * y * z,           //   yz
        0.315391565252520 * (3 * z * z - 1), // 1/4 sqrt(5/pi) (3z^2 - 1)
        1.092548430592079 * x * z,           //   xz
        0.546274215296040 * (x * x - y * y), // 1/4 sqrt(15/pi) (x^2 - y^2)
    };
}

// A_l / pi for the band of coefficient i: the cosine lobe's convolution and
// a white Lambertian surface's 1/pi.
constexpr double kBandScale[9] = {1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25};

} // namespace

glm::dvec3 IrradianceSH::evaluate(const glm::dvec3& n) const
{
    const std::array<double, 9> y = basis(n);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < 9; ++i)
        sum += coefficients[std::size_t(i)] * y[std::size_t(i)];
    return sum;
}

IrradianceSH IrradianceSH::rotated(const glm::dmat3& r) const
{
    // Band 2 as a symmetric traceless M with sum c_i Y_i = n^T M n on the
    // unit sphere (3z^2 - 1 = 2z^2 - x^2 - y^2 there): the basis' factors
    // a (xy, yz, xz), b (3z^2 - 1) and d (x^2 - y^2) as in basis().
    constexpr double a = 1.092548430592079, b = 0.315391565252520, d = 0.546274215296040;
    const glm::dmat3 rt = glm::transpose(r);
    IrradianceSH turned = *this;
    for (int channel = 0; channel < 3; ++channel) {
        const auto c = [&](int i) { return coefficients[std::size_t(i)][channel]; };
        // Band 1: 0.4886 (c3 x + c1 y + c2 z) = v . n, so v turns to r v.
        const glm::dvec3 v = r * glm::dvec3(c(3), c(1), c(2));
        glm::dmat3 m(0.0);
        m[0][1] = m[1][0] = 0.5 * a * c(4);
        m[1][2] = m[2][1] = 0.5 * a * c(5);
        m[0][2] = m[2][0] = 0.5 * a * c(7);
        m[0][0] = -b * c(6) + d * c(8);
        m[1][1] = -b * c(6) - d * c(8);
        m[2][2] = 2.0 * b * c(6);
        const glm::dmat3 t = r * m * rt;
        const auto set = [&](int i, double value) { turned.coefficients[std::size_t(i)][channel] = value; };
        set(1, v.y);
        set(2, v.z);
        set(3, v.x);
        set(4, 2.0 * t[0][1] / a);
        set(5, 2.0 * t[1][2] / a);
        set(6, t[2][2] / (2.0 * b));
        set(7, 2.0 * t[0][2] / a);
        set(8, (t[0][0] - t[1][1]) / (2.0 * d));
    }
    return turned;
}

glm::dvec3 equirectangularDirection(double u, double v)
{
    // Clockwise seen from above as u grows: a panorama seen from its
    // centre, where turning right runs along the image to the right.
    const double phi = -2.0 * kPi * u;
    const double theta = kPi * v;
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

IrradianceSH irradianceFromEquirectangular(const Image& radiance)
{
    IrradianceSH sh;
    const int w = radiance.width, h = radiance.height, channels = radiance.channels;
    if (w <= 0 || h <= 0 || channels <= 0)
        return sh;
    std::array<glm::dvec3, 9> sum{};
    double totalSolidAngle = 0.0;
    for (int y = 0; y < h; ++y) {
        const double v = (y + 0.5) / h;
        // A texel row's solid angle: (2 pi / w) (cos theta0 - cos theta1).
        const double solidAngle =
            2.0 * kPi / w * (std::cos(kPi * y / double(h)) - std::cos(kPi * (y + 1) / double(h)));
        for (int x = 0; x < w; ++x) {
            const std::array<double, 9> b = basis(equirectangularDirection((x + 0.5) / w, v));
            glm::dvec3 l;
            for (int c = 0; c < 3; ++c)
                l[c] = radiance.at(x, y, channels >= 3 ? c : 0);
            for (int i = 0; i < 9; ++i)
                sum[std::size_t(i)] += l * (b[std::size_t(i)] * solidAngle);
            totalSolidAngle += solidAngle;
        }
    }
    // The texel rows' solid angles add up to 4 pi exactly in theory; dividing
    // by what they add up to removes the quadrature's rounding.
    const double normalise = 4.0 * kPi / totalSolidAngle;
    for (int i = 0; i < 9; ++i)
        sh.coefficients[std::size_t(i)] = sum[std::size_t(i)] * (normalise * kBandScale[i]);
    return sh;
}

IrradianceSH irradianceFromHemisphere(const glm::dvec3& sky, const glm::dvec3& ground)
{
    // mix(ground, sky, (1 + n.up) / 2) = (sky + ground) / 2 + (sky - ground) / 2 (n.up),
    // with up = +Z: Y_0 = 0.2821, Y_(1,0) = 0.4886 z.
    static_assert(kWorldUp.z == 1.0, "the hemisphere's axis is the SH z axis");
    IrradianceSH sh;
    sh.coefficients[0] = (sky + ground) * 0.5 / 0.282094791773878;
    sh.coefficients[2] = (sky - ground) * 0.5 / 0.488602511902920;
    return sh;
}

} // namespace fur
