#include "render/passes/pass_uniforms.hpp"

#include "render/passes/frame_setup.hpp"
#include "render/renderer_state.hpp"

#include <fur/image/colour_space.hpp>
#include <fur/render/prefiltered_shells.hpp>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace fur {

namespace {

void put(float (&to)[3][4], const glm::mat3& m)
{
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            to[c][r] = m[c][r];
}

template <std::size_t N> void putVec3s(float (&to)[N][4], const float* from, std::size_t count)
{
    for (std::size_t i = 0; i < std::min(count, N); ++i)
        for (int c = 0; c < 3; ++c)
            to[i][c] = from[i * 3 + std::size_t(c)];
}

void put(float (&to)[3], const glm::dvec3& v)
{
    for (int c = 0; c < 3; ++c)
        to[c] = float(v[c]);
}

void put(float (&to)[2], const glm::dvec2& v)
{
    to[0] = float(v.x);
    to[1] = float(v.y);
}

} // namespace

LightingUniforms lightingUniforms(const FrameParams& params, const glm::dmat4& model, const glm::dmat3& stage,
                                  bool linearLight)
{
    LightingUniforms u;
    const glm::dmat3 linear(model);
    const double det = glm::determinant(linear);
    u.linear = glm::mat3(linear);
    u.normalMatrix = glm::mat3(std::abs(det) > 1e-300 ? glm::transpose(glm::inverse(linear)) : linear);
    u.eyeFromOrigin = glm::vec3(params.camera.eye - glm::dvec3(model[3]));
    const IrradianceSH sh = params.stage.ambient.irradiance(stage, linearLight);
    for (int i = 0; i < 9; ++i)
        for (int c = 0; c < 3; ++c)
            u.ambient[i * 3 + c] = float(sh.coefficients[std::size_t(i)][c]);
    const int lights = std::min(int(params.stage.lights.size()), kMaxStageLights);
    for (int i = 0; i < lights; ++i) {
        const DirectionalLight& light = params.stage.lights[std::size_t(i)];
        const glm::dvec3 l =
            lightDirection(light, params.camera.eye, params.camera.target, params.camera.up, stage);
        const glm::dvec3 e = (linearLight ? srgbToLinear(light.colour) : light.colour) * light.intensity;
        for (int c = 0; c < 3; ++c) {
            u.directions[i * 3 + c] = float(l[c]);
            u.radiance[i * 3 + c] = float(e[c]);
        }
    }
    return u;
}

gl::FrameBlock frameBlock(const RendererState& state, const FrameSetup& frame)
{
    gl::FrameBlock b;
    std::memcpy(b.modelViewProjection, glm::value_ptr(frame.mvp), sizeof b.modelViewProjection);
    b.meshToFur = float(1.0 / frame.params.furScale);
    if (frame.lighting) {
        const LightingUniforms& u = *frame.lighting;
        put(b.modelLinear, u.linear);
        put(b.normalMatrix, u.normalMatrix);
        for (int c = 0; c < 3; ++c)
            b.eyeFromOrigin[c] = u.eyeFromOrigin[c];
        putVec3s(b.ambientSH, u.ambient, 9);
        putVec3s(b.lightDirection, u.directions, kMaxStageLights);
        putVec3s(b.lightRadiance, u.radiance, kMaxStageLights);
    }
    const ShellFrame& f = frame.frame;
    put(b.bend, f.bend);
    b.phase = float(f.phase);
    b.waveScale = float(f.waveScaleNow);
    // Gravity is a world direction (the mesh's down by default), taken into
    // the mesh's space through the model matrix: fur hangs down as the
    // model turns.
    const GroomSettings& groom = state.preset.groom;
    const glm::dvec3 world =
        groom.gravityDirection == glm::dvec3(0.0) ? -state.mesh->up : glm::normalize(groom.gravityDirection);
    const glm::dmat3 linear(frame.model);
    put(b.gravity,
        std::abs(glm::determinant(linear)) > 1e-300 ? glm::normalize(glm::inverse(linear) * world) : world);
    for (std::size_t i = 0; i < frame.shadows.lights.size(); ++i) {
        const ShadowView& view = frame.shadows.lights[i];
        const glm::mat4 m(view.fromWorld);
        std::memcpy(b.shadowFromWorld[i], glm::value_ptr(m), sizeof b.shadowFromWorld[i]);
        b.shadowMap[i][0] = float(view.layer);
        b.shadowMap[i][1] = float(view.texel);
        b.shadowMap[i][2] = float(kShadowNormalOffsetTexels);
        b.furShadow[i][0] = float(frame.shadows.furLayer * view.depthPerWorld);
        b.furShadow[i][1] = float(state.preset.shading.selfShadowDensity);
        b.furShadow[i][2] = float(view.depthPerWorld);
        b.furShadow[i][3] = float(furCasterShells(frame.plan.instances));
    }
    b.viewportHalf[0] = float(frame.target.width) * 0.5f;
    b.viewportHalf[1] = float(frame.target.height) * 0.5f;
    return b;
}

gl::MaterialBlock materialBlock(const RendererState& state)
{
    const Preset& preset = state.preset;
    gl::MaterialBlock b;
    put(b.uvScale, preset.textures.uvScale);
    put(b.uvOffset, preset.textures.uvOffset);
    // The tiling undone in double: mesh UV = (uv - offset) / scale.
    const glm::dvec2 scale = 1.0 / preset.textures.uvScale;
    put(b.meshUvScale, scale);
    put(b.meshUvOffset, -preset.textures.uvOffset * scale);

    // A lit preset's colours in linear light (docs/shading.md): the ramp's
    // stops and the lobes' and rim's colours decoded.
    const bool linear = preset.shading.lit();
    const auto colour = [linear](const glm::dvec3& c) { return linear ? srgbToLinear(c) : c; };
    const std::vector<ColourStop> stops = (linear ? linearRamp(preset.ramp) : preset.ramp).sortedStops();
    const int count = std::clamp(int(stops.size()), 0, kMaxRampStops);
    for (int i = 0; i < count; ++i) {
        b.rampPosition[i][0] = float(stops[std::size_t(i)].position);
        for (int c = 0; c < 4; ++c)
            b.rampColour[i][c] = float(stops[std::size_t(i)].rgba[c]);
    }
    if (count == 0) // no stops: white, as ColourRamp::sample
        std::fill(b.rampColour[0], b.rampColour[0] + 4, 1.0f);
    b.rampCount = std::max(count, 1);
    b.rampMode = int(preset.ramp.interpolation);

    b.lengthScale = float(preset.length.scale);
    b.stiffness = float(preset.wind.stiffness);
    b.motionScale = float(-preset.motion.strength / kMotionSampleSeconds);
    b.motionMaxBend = float(preset.motion.maxBend);

    const GroomSettings& groom = preset.groom;
    b.groomAngle = float(state.combsWithMap() ? groom.strength * std::numbers::pi / 2.0 : 0.0);
    b.groomProfile = float(groom.profile);
    b.gravityStrength = float(groom.gravity);

    const StrandSettings& s = preset.strand;
    b.strandDensity = float(s.density);
    put(b.taper, glm::dvec2(s.rootThickness, s.tipThickness));
    b.lengthVariation = float(s.lengthVariation);
    put(b.curl, glm::dvec2(s.curlRadius, s.curlTurns));
    b.clumping = float(s.clumping);
    b.clumps = float(s.clumps);

    const ShadingSettings& shading = preset.shading;
    b.occlusionCurve = float(shading.occlusionCurve);
    b.normalBlend = float(shading.normalBlend);
    b.wrap = float(shading.wrap);
    put(b.primaryColour, colour(shading.primary.colour) * shading.primary.strength);
    b.primaryExponent = float(shading.primary.exponent);
    b.primaryShift = float(shading.primary.shift);
    put(b.secondaryColour, colour(shading.secondary.colour) * shading.secondary.strength);
    b.secondaryExponent = float(shading.secondary.exponent);
    b.secondaryShift = float(shading.secondary.shift);
    put(b.rimColour, colour(shading.rimColour) * shading.rimStrength);
    b.rimPower = float(shading.rimPower);
    b.rimFocus = float(shading.rimFocus);
    b.maskScale = float(shading.maskScale);
    b.maskSeed = shading.maskSeed;
    b.selfShadow = float(shading.selfShadow);
    b.selfShadowDensity = float(shading.selfShadowDensity);

    b.finStrength = float(preset.fins.strength);
    b.finFade = float(preset.fins.fade);
    b.authoredSpacing = float(preset.shells.thickness);
    b.spanFilter = float(kPrefilterSpanFilter);
    b.clumpSeed = std::uint32_t(preset.strand.clumpSeed);
    b.tileScale = float(preset.textures.tilesBySize() ? 1.0 / preset.textures.tileSize : 0.0);
    b.triplanarSharpness = float(preset.textures.triplanarSharpness);
    b.footprintFilter = state.texturesMipmapped ? 1u : 0u;
    return b;
}

gl::PassBlock passBlock(const RendererState& state, const FrameSetup& frame)
{
    gl::PassBlock b;
    const ShellFrame& f = frame.frame;
    b.shellSpacing = float(f.spacing);
    b.shellCount = float(f.layerDivisor);
    b.authored = f.authored;
    b.opacityExponent = float(f.opacityExponent);
    b.occlusion = float(state.preset.shading.occlusion);
    b.paletteSize = GLint(state.mesh->paletteSize);
    b.morphWeightCount = GLint(state.mesh->morphWeightCount);
    return b;
}

} // namespace fur
