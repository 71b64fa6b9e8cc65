#pragma once
// The uniforms every fur program takes (the matrix, the tiling, the ramp)
// and a lit program's (the stage and the shading block), set the same way
// by every pass.

#include "render/gl/shell_programs.hpp"

#include <fur/lighting/stage.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/render_types.hpp>

#include <glm/glm.hpp>

namespace fur {

// The stage and the shading block as a lit program's uniform values:
// light directions in world space for this camera, the model's linear
// part and the eye relative to the mesh origin, composed in double once
// a frame for the base and the shell programs.
struct LightingUniforms {
    glm::mat3 linear{1.0f}, normalMatrix{1.0f};
    glm::vec3 eyeFromOrigin{0.0f};
    float ambient[27] = {};
    float directions[kMaxStageLights * 3] = {};
    float radiance[kMaxStageLights * 3] = {};
};

LightingUniforms lightingUniforms(const FrameParams& params, const glm::dmat4& model);
void setLightingUniforms(const gl::ShellProgram& program, const LightingUniforms& lighting,
                         const ShadingSettings& shading);
// The model-view-projection, the tiled slots' scale and offset (and their
// inverse for mesh-UV reads) and the colour ramp's stops.
void setCommonUniforms(const gl::ShellProgram& program, const glm::mat4& mvp, const Preset& preset);

} // namespace fur
