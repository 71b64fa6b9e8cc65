#pragma once
// Irradiance as 9 spherical-harmonic coefficients (Ramamoorthi and Hanrahan,
// "An Efficient Representation for Irradiance Environment Maps", 2001):
// bands 0-2 hold an environment's irradiance to within a few percent.

#include <fur/image/image.hpp>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace fur {

// Coefficients c_i of the real SH basis Y_i in the order
// (0,0), (1,-1), (1,0), (1,1), (2,-2), (2,-1), (2,0), (2,1), (2,2), with the
// cosine lobe's convolution (A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4) and the
// 1 / pi of a white Lambertian surface folded in: sum c_i Y_i(n) is the
// radiance such a surface facing n reflects, so a constant environment of
// radiance c gives c for every n.
struct IrradianceSH {
    std::array<glm::dvec3, 9> coefficients{};

    bool operator==(const IrradianceSH&) const = default;
    // sum c_i Y_i(n) for a unit n.
    glm::dvec3 evaluate(const glm::dvec3& n) const;
    // The irradiance of the environment turned by the rotation `r`
    // (orthonormal, determinant 1): evaluate(n) of the result is this
    // one's at r^T n. Exact: band 1 turns as a vector, band 2 as the
    // quadratic form n^T M n it is (M to r M r^T).
    IrradianceSH rotated(const glm::dmat3& r) const;
};

// The world's up axis, which the environment's top row and the hemisphere's
// sky face: +Z, the original demo's (and the built-in shapes') convention.
inline constexpr glm::dvec3 kWorldUp{0.0, 0.0, 1.0};

// Direction of an equirectangular image's texel centre (u, v in [0,1], v = 0
// the top row): azimuth phi = -2 pi u about +Z from +X (towards -Y: the
// image as seen from inside, the way panoramas are made), polar angle
// theta = pi v from +Z.
glm::dvec3 equirectangularDirection(double u, double v);

// Projects an equirectangular radiance image (RGB or grey; every texel
// weighted by its solid angle) onto the 9 coefficients.
IrradianceSH irradianceFromEquirectangular(const Image& radiance);

// The hemisphere light mix(ground, sky, (1 + n.up) / 2), exactly: it is
// linear in n, so bands 0 and 1 hold it with nothing left over.
IrradianceSH irradianceFromHemisphere(const glm::dvec3& sky, const glm::dvec3& ground);

} // namespace fur
