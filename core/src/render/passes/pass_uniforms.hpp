#pragma once
// The fur programs' uniform blocks' contents (render/gl/uniform_blocks.hpp):
// FurFrame from the frame's set-up, FurMaterial from the preset, FurPass
// from the shell plan, each pass adding its own.

#include "render/gl/uniform_blocks.hpp"

#include <fur/lighting/stage.hpp>
#include <fur/render/render_types.hpp>

#include <glm/glm.hpp>

namespace fur {

struct FrameSetup;
struct RendererState;

// The stage as a lit program reads it: light directions in world space for
// this camera, the model's linear part and the eye relative to the mesh
// origin, composed in double once a frame for every pass.
struct LightingUniforms {
    glm::mat3 linear{1.0f}, normalMatrix{1.0f};
    glm::vec3 eyeFromOrigin{0.0f};
    float ambient[27] = {};
    float directions[kMaxStageLights * 3] = {};
    float radiance[kMaxStageLights * 3] = {};
};

// `stage`: the scene's stage frame (fur::stageFrame of the mesh's up).
// `linearLight`: a lit preset's frame, whose light colours and ambient are
// decoded from sRGB (docs/shading.md, "Linear light"); an unlit preset's
// bare parts are lit by the values as they are.
LightingUniforms lightingUniforms(const FrameParams& params, const glm::dmat4& model, const glm::dmat3& stage,
                                  bool linearLight);

gl::FrameBlock frameBlock(const RendererState& state, const FrameSetup& frame);
gl::MaterialBlock materialBlock(const RendererState& state);
// The shell plan's spacing, count and opacity exponent, the root's
// occlusion and the pose's sizes: what every pass starts its block from.
gl::PassBlock passBlock(const RendererState& state, const FrameSetup& frame);

} // namespace fur
