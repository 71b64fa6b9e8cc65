#pragma once
// The environment behind the lit fur (docs/shading.md, "The environment as
// backdrop") for the CPU reference, by its own code: the pixel's ray from
// the view's frame and field of view (the GPU inverts its matrices), the
// equirectangular lookup from atan2 and acos, bilinear between texel
// centres, repeating round the azimuth and clamped at the poles.

#include <fur/image/image.hpp>
#include <fur/lighting/stage.hpp>
#include <fur/render/camera.hpp>

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace fur::reference {

// The radiance the ray through `ndc` (x and y in [-1, 1]) of a view with
// `aspect` meets in `image`, the environment standing in the stage's axes
// `stageAxes` (fur::stageFrame) and turned by `rotationDegrees` about
// their up, times `intensity`.
glm::dvec3 backdropRadiance(const Image& image, double rotationDegrees, double intensity,
                            const Camera& camera, const glm::dmat3& stageAxes, double aspect,
                            const glm::dvec2& ndc);

} // namespace fur::reference
