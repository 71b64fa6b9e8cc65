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

// What every pixel of one frame's backdrop reads, worked out once: the
// view's right, up and back, the half extents of its field of view, the
// stage's axes and the turn back by the rotation.
class BackdropView {
public:
    // `image` (the stage's, held by the caller) standing in the stage's
    // axes `stageAxes` (fur::stageFrame), turned by `rotationDegrees` about
    // their up, times `intensity`, seen by `camera` at `aspect`.
    BackdropView(const Image& image, double rotationDegrees, double intensity, const Camera& camera,
                 const glm::dmat3& stageAxes, double aspect);
    // The radiance the ray through `ndc` (x and y in [-1, 1]) meets.
    glm::dvec3 radiance(const glm::dvec2& ndc) const;

private:
    const Image& m_image;
    double m_intensity;
    glm::dvec3 m_right, m_up, m_back;
    double m_halfWidth, m_halfHeight;
    glm::dmat3 m_stageAxes;
    double m_cos, m_sin; // of minus the rotation
};

} // namespace fur::reference
