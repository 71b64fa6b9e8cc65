#include "render/passes/pass_uniforms.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fur {

LightingUniforms lightingUniforms(const FrameParams& params, const glm::dmat4& model)
{
    LightingUniforms u;
    const glm::dmat3 linear(model);
    const double det = glm::determinant(linear);
    u.linear = glm::mat3(linear);
    u.normalMatrix = glm::mat3(std::abs(det) > 1e-300 ? glm::transpose(glm::inverse(linear)) : linear);
    u.eyeFromOrigin = glm::vec3(params.camera.eye - glm::dvec3(model[3]));
    const IrradianceSH sh = params.stage.ambient.irradiance();
    for (int i = 0; i < 9; ++i)
        for (int c = 0; c < 3; ++c)
            u.ambient[i * 3 + c] = float(sh.coefficients[std::size_t(i)][c]);
    const int lights = std::min(int(params.stage.lights.size()), kMaxStageLights);
    for (int i = 0; i < lights; ++i) {
        const DirectionalLight& light = params.stage.lights[std::size_t(i)];
        const glm::dvec3 l = lightDirection(light, params.camera.eye, params.camera.target, params.camera.up);
        const glm::dvec3 e = light.colour * light.intensity;
        for (int c = 0; c < 3; ++c) {
            u.directions[i * 3 + c] = float(l[c]);
            u.radiance[i * 3 + c] = float(e[c]);
        }
    }
    return u;
}

void setLightingUniforms(const gl::ShellProgram& p, const LightingUniforms& u, const ShadingSettings& s)
{
    glUniformMatrix3fv(p.modelLinear, 1, GL_FALSE, glm::value_ptr(u.linear));
    glUniformMatrix3fv(p.normalMatrix, 1, GL_FALSE, glm::value_ptr(u.normalMatrix));
    glUniform3f(p.eyeFromOrigin, u.eyeFromOrigin.x, u.eyeFromOrigin.y, u.eyeFromOrigin.z);
    glUniform3fv(p.ambientSH, 9, u.ambient);
    glUniform3fv(p.lightDirection, kMaxStageLights, u.directions);
    glUniform3fv(p.lightRadiance, kMaxStageLights, u.radiance);
    glUniform1f(p.occlusion, float(s.occlusion));
    glUniform1f(p.occlusionCurve, float(s.occlusionCurve));
    glUniform1f(p.normalBlend, float(s.normalBlend));
    glUniform1f(p.wrap, float(s.wrap));
    const auto lobe = [](GLint colour, GLint exponent, GLint shift, const SpecularLobe& l) {
        const glm::vec3 c(l.colour * l.strength);
        glUniform3f(colour, c.r, c.g, c.b);
        glUniform1f(exponent, float(l.exponent));
        glUniform1f(shift, float(l.shift));
    };
    lobe(p.primaryColour, p.primaryExponent, p.primaryShift, s.primary);
    lobe(p.secondaryColour, p.secondaryExponent, p.secondaryShift, s.secondary);
    const glm::vec3 rim(s.rimColour * s.rimStrength);
    glUniform3f(p.rimColour, rim.r, rim.g, rim.b);
    glUniform1f(p.rimPower, float(s.rimPower));
    glUniform1f(p.rimFocus, float(s.rimFocus));
    glUniform1f(p.maskScale, float(s.maskScale));
    glUniform1ui(p.maskSeed, s.maskSeed);
}

void setCommonUniforms(const gl::ShellProgram& p, const glm::mat4& mvp, const Preset& preset)
{
    glUniformMatrix4fv(p.modelViewProjection, 1, GL_FALSE, glm::value_ptr(mvp));
    glUniform2f(p.uvScale, float(preset.textures.uvScale.x), float(preset.textures.uvScale.y));
    glUniform2f(p.uvOffset, float(preset.textures.uvOffset.x), float(preset.textures.uvOffset.y));
    if (p.meshUvScale >= 0) {
        // The tiling undone in double: mesh UV = (uv - offset) / scale.
        const glm::dvec2 scale = 1.0 / preset.textures.uvScale;
        const glm::dvec2 offset = -preset.textures.uvOffset * scale;
        glUniform2f(p.meshUvScale, float(scale.x), float(scale.y));
        glUniform2f(p.meshUvOffset, float(offset.x), float(offset.y));
    }
    const std::vector<ColourStop> stops = preset.ramp.sortedStops();
    const int count = std::clamp(int(stops.size()), 0, kMaxRampStops);
    float positions[kMaxRampStops] = {};
    float colours[kMaxRampStops * 4] = {};
    for (int i = 0; i < count; ++i) {
        positions[i] = float(stops[std::size_t(i)].position);
        for (int c = 0; c < 4; ++c)
            colours[i * 4 + c] = float(stops[std::size_t(i)].rgba[c]);
    }
    if (count == 0) { // no stops: white, as ColourRamp::sample
        std::fill(colours, colours + 4, 1.0f);
    }
    glUniform1i(p.rampCount, std::max(count, 1));
    glUniform1i(p.rampMode, int(preset.ramp.interpolation));
    glUniform1fv(p.rampPosition, kMaxRampStops, positions);
    glUniform4fv(p.rampColour, kMaxRampStops, colours);
}

} // namespace fur
