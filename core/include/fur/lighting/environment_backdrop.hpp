#pragma once
// The environment image as the frame's backdrop (docs/shading.md, "The
// environment as backdrop"): what the eye's ray meets behind the fur, sharp
// or blurred, turned with the environment's rotation. Part of the stage
// (the preview's), never of a preset; unlit presets ignore it.

#include <fur/base/range.hpp>
#include <fur/image/image.hpp>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace fur {

enum class Backdrop {
    Colour,             // the preset's background colour (as before)
    Environment,        // the environment image, sharp
    BlurredEnvironment, // ... blurred by kBackdropBlurDegrees
};

// Environment images are kept for the backdrop at most this wide: a
// 2048-texel equirectangular map has 0.18 degree texels, finer than a
// 1920-pixel view of 60 degrees shows (0.03 degrees a pixel would need
// 12k texels; the backdrop is look-dev context, not a matte).
inline constexpr int kBackdropMaxWidth = 2048;
// The blurred backdrop: a spherical Gaussian of this standard deviation
// (out of focus behind the fur), on a map this wide.
inline constexpr double kBackdropBlurDegrees = 6.0;
inline constexpr int kBlurredBackdropWidth = 128;

struct EnvironmentPicture {
    Image sharp;   // RGB radiance, equirectangular, at most kBackdropMaxWidth wide
    Image blurred; // the same convolved with the blur, kBlurredBackdropWidth wide

    bool operator==(const EnvironmentPicture&) const = default;
};

// `radiance`: equirectangular, RGB or grey (spread to RGB), finite, >= 0.
EnvironmentPicture environmentPicture(const Image& radiance);

// The image convolved on the sphere with a Gaussian of `sigmaDegrees`
// (weights exp(-angle^2 / 2 sigma^2) times each texel's solid angle), as an
// equirectangular map `width` wide; RGB in, RGB out. Seamless across the
// image's left and right edges and round the poles, where a blur in the
// image's own rows and columns would not be.
Image blurredEquirectangular(const Image& radiance, int width, double sigmaDegrees);

// (u, v) in [0, 1) x [0, 1] of a unit direction: the inverse of
// equirectangularDirection (fur/lighting/spherical_harmonics.hpp).
glm::dvec2 equirectangularCoordinates(const glm::dvec3& direction);

// The turn by `degrees` about the stage's up (its Z), X towards Y: it takes
// a feature of the environment at d to where it lies once the environment
// is rotated by `degrees`.
glm::dmat3 turnAboutUp(double degrees);

namespace limits {
constexpr Range kEnvironmentRotation{-360.0, 360.0}; // degrees about the stage's up (the mesh's)
} // namespace limits

} // namespace fur
