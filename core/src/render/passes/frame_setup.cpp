#include "render/passes/frame_setup.hpp"

#include <fur/base/error.hpp>
#include <fur/render/hidden_shells.hpp>
#include <fur/render/renderer.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace fur {

void FrameSetup::bindRun(const RendererState& state, const gl::GpuMesh::MaterialRange& run) const
{
    if (meshColour) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, state.materialColour(run.material, lit));
    }
}

const void* firstIndex(const gl::GpuMesh::MaterialRange& range)
{
    return reinterpret_cast<const void*>(std::size_t(range.first) * sizeof(std::uint32_t));
}

void beginTarget(const FrameParams& params, const RenderTarget& target)
{
    // An empty target has nothing to clear (and its framebuffer may be none
    // at all: 0 in a surfaceless context is incomplete).
    if (target.width <= 0 || target.height <= 0)
        return;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
    glViewport(target.x, target.y, target.width, target.height);
    if (params.clear) {
        // Scissor so a viewport inside a larger framebuffer clears only itself.
        glEnable(GL_SCISSOR_TEST);
        glScissor(target.x, target.y, target.width, target.height);
        glClearColor(float(params.background.r), float(params.background.g), float(params.background.b),
                     float(params.background.a));
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
    }
}

namespace {

void checkFrameInputs(const gl::GpuMesh& mesh, const FrameParams& params, bool posed)
{
    if (posed && ((mesh.skinned && params.pose.palette.size() != mesh.paletteSize) ||
                  (mesh.morphed && params.pose.morphWeights.size() != mesh.morphWeightCount)))
        throw Error::at("renderer", "pose",
                        std::to_string(params.pose.palette.size()) + " palette transforms and " +
                            std::to_string(params.pose.morphWeights.size()) +
                            " morph weights for a mesh with " + std::to_string(mesh.paletteSize) + " and " +
                            std::to_string(mesh.morphWeightCount));
    if (!(params.furScale > 0.0 && std::isfinite(params.furScale)))
        throw Error::at("renderer", "fur scale",
                        std::to_string(params.furScale) + " is not a finite value > 0");
}

// Units 0-3: the preset's diffuse (decoded in a lit frame), strand mask,
// length and direction maps, with no host sampler overriding their own
// filtering.
void bindSlotTextures(const RendererState& state, bool lit)
{
    const GLuint slots[4] = {state.diffuseTexture(lit), state.alpha.id(), state.length.id(),
                             state.direction.id()};
    for (int unit = 0; unit < 4; ++unit) {
        glActiveTexture(GL_TEXTURE0 + GLenum(unit));
        glBindTexture(GL_TEXTURE_2D, slots[unit]);
        glBindSampler(GLuint(unit), 0);
    }
}

// The palette and weights only: the mesh stays on the GPU.
void bindPose(gl::GpuMesh& mesh, const FrameSetup& setup)
{
    mesh.uploadPose(setup.params.pose, setup.motion ? &setup.params.pastPose : nullptr);
    const auto bindBuffer = [](GLuint unit, const gl::Texture& t) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_BUFFER, t.id());
    };
    if (setup.skin)
        bindBuffer(gl::kPaletteUnit, mesh.paletteTexture);
    if (setup.morph) {
        bindBuffer(gl::kMorphDeltaUnit, mesh.morphDeltaTexture);
        bindBuffer(gl::kMorphWeightUnit, mesh.morphWeightTexture);
    }
    glActiveTexture(GL_TEXTURE0);
}

// The shells hidden behind a closed mesh's near side are clipped away
// (fur/render/hidden_shells.hpp), as every shell pass variant allows.
bool hiddenShellsClipped(const RendererState& state, const FrameSetup& setup)
{
    const gl::GpuMesh& mesh = *state.mesh;
    const Preset& preset = state.preset;
    HiddenShellScene scene;
    // Parts may leave triangles out; with bare parts the base draws only theirs and the fur's.
    scene.clippableMesh = mesh.hiddenShellMesh && mesh.arrangedIndices.size() == mesh.storedIndices.size();
    scene.bendRadius = mesh.bendRadius;
    // The fur's reach (its longest strand and the wind's sway, as its bounds
    // grow by) in the mesh's units: the fur grows in preset units, furScale
    // of the mesh's each.
    scene.furLength = furReach(preset, state.maxima().length, setup.params.furScale);
    scene.posed = setup.posed;
    scene.bent = preset.groom.combs() || preset.groom.hangs() || preset.wind.strength > 0.0;
    scene.model = glm::dmat3(setup.model);
    scene.eyeOutsideFur = setup.plan.eyeOutsideFur;
    scene.depthTested = !state.probe.noDepthTest;
    return hiddenShellsClippable(scene) && !state.probe.drawHiddenShells;
}

} // namespace

namespace {

bool posedFrame(const gl::GpuMesh& mesh, const FrameParams& params)
{
    return !params.pose.empty() && (mesh.skinned || mesh.morphed);
}

} // namespace

std::optional<ShellPlan> planFrame(const RendererState& state, const FrameParams& params,
                                   const RenderTarget& target)
{
    if (!state.mesh || target.width <= 0 || target.height <= 0)
        return std::nullopt;
    const gl::GpuMesh& mesh = *state.mesh;
    const bool posed = posedFrame(mesh, params);
    checkFrameInputs(mesh, params, posed);
    // The posed mesh's bounds decide culling, the posed furred parts' the
    // fur's depth on screen (the shell count) and whether the eye is outside it.
    const Bounds bounds = posed ? mesh.deformationBounds.at(params.pose) : mesh.bounds;
    const Bounds furred =
        mesh.furredBounds(params.bareParts, params.hiddenParts, posed ? &params.pose : nullptr);
    return planShells(state.preset, params, bounds, furred, state.maxima(), target.width, target.height);
}

std::optional<FrameSetup> setUpFrame(RendererState& state, const FrameParams& params,
                                     const RenderTarget& target, const std::optional<ShellPlan>& planned,
                                     FrameStats& stats)
{
    if (!planned)
        return std::nullopt;
    const Preset& preset = state.preset;
    gl::GpuMesh& mesh = *state.mesh;
    FrameSetup setup{params, target};
    setup.posed = posedFrame(mesh, params);
    ShellPlan& plan = setup.plan;
    plan = *planned;
    if (!state.skipInvisible) {
        plan.culled = false;
        plan.instances = plan.drawn;
    }
    const ShellFrame& frame = setup.frame = shellFrame(preset, params.timeSeconds, plan.drawn);
    stats.shellsAuthored = frame.authored;
    stats.shellCount = frame.drawn;
    stats.shellsTrimmed = plan.culled ? 0 : frame.drawn - plan.instances;
    stats.adaptive = plan.adaptive;
    stats.addedShells = plan.added;
    // Planned only for a prefilterable preset, so always with fewer shells grouped.
    setup.prefiltered = plan.prefiltered && frame.grouped;
    stats.prefiltered = setup.prefiltered;
    // Stacked, the M layers are one drawn shell's reads: one instance.
    setup.stacked = setup.prefiltered && plan.prefilteredStack;
    stats.prefilteredStack = setup.stacked;
    if (setup.stacked)
        plan.instances = std::min(plan.instances, 1);
    stats.shellsDrawn = plan.instances;
    stats.culled = plan.culled;
    stats.furDepthPixels = plan.furDepthPixels;
    if (plan.culled)
        return std::nullopt; // nothing of the fur or its mesh is in view
    if (setup.prefiltered && plan.instances > 0) {
        state.bindPrefilteredLayers(frame.authored, frame.drawn);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer);
        glViewport(target.x, target.y, target.width, target.height);
    }

    // The mesh's own origin is folded in here so the float matrix only
    // carries eye-relative values. The fur is grown in preset units: the
    // mesh is taken there by 1 / furScale in the vertex shader (deform()) and brought back by
    // the model matrix.
    setup.model = params.model * glm::translate(glm::dmat4(1.0), mesh.origin) *
                  glm::scale(glm::dmat4(1.0), glm::dvec3(params.furScale));
    const double aspect = double(target.width) / double(target.height);
    setup.mvp = glm::mat4(params.camera.projection(aspect) * params.camera.view() * setup.model);
    setup.mirrored = glm::determinant(glm::dmat3(params.model)) < 0.0;

    // Tiled by real size: the islands' sizes, made once; fins doubled before
    // they were are made again with them.
    if (preset.textures.tilesByIsland() && mesh.ensureUnitsPerUv()) {
        ++state.uploads.islandSizes;
        state.fins.reset();
    }
    glBindVertexArray(mesh.vertexArray.id());
    // A lit preset is lit in linear light (docs/shading.md): its colours
    // decoded where they enter, the frame encoded at the resolve.
    setup.lit = preset.shading.lit();
    if (setup.lit)
        state.prepareLinearColours();
    bindSlotTextures(state, setup.lit);
    setup.skin = setup.posed && mesh.skinned;
    setup.morph = setup.posed && mesh.morphed;
    // The motion bend needs the pose a moment ago, of the same shape.
    setup.motion =
        setup.posed && preset.motion.on() && params.pastPose.palette.size() == params.pose.palette.size() &&
        params.pastPose.morphWeights.size() == params.pose.morphWeights.size() && !params.pastPose.empty();
    if (setup.posed)
        bindPose(mesh, setup);

    setup.graded = setup.lit && params.clear && params.stage.graded();
    setup.lights = setup.lit ? std::min(int(params.stage.lights.size()), kMaxStageLights) : 0;
    // Parts without fur: the index buffer arranged with the furred
    // triangles first, hidden parts left out (uploaded only when the choice
    // changes).
    if (mesh.arrangeParts(params.bareParts, params.hiddenParts))
        ++state.uploads.partArrangements;
    setup.bare = !mesh.bareRanges.empty();
    setup.clipHidden = hiddenShellsClipped(state, setup);
    // The fins' fade and the hidden shells' clip need the eye and the
    // normal matrix, lit or not.
    if (setup.lit || setup.bare || preset.fins.on() || setup.clipHidden)
        setup.lighting = lightingUniforms(params, setup.model, stageFrame(mesh.up), setup.lit);
    // The shadow maps span the posed furred parts grown by the fur's reach
    // (a character's, not the large ground it stands on), their depth the
    // whole shown mesh, turned by the model about the mesh origin (the
    // frame's world from it).
    if (setup.lit && setup.lights > 0 && params.stage.anyShadows()) {
        const double reach = furReach(preset, state.maxima().length, params.furScale);
        const Bounds posedBounds = setup.posed ? mesh.deformationBounds.at(params.pose) : mesh.bounds;
        const Bounds furred = mesh.furredBounds(setup.posed ? &params.pose : nullptr);
        const glm::dmat4 turn =
            glm::dmat4(glm::dmat3(params.model)) * glm::translate(glm::dmat4(1.0), -mesh.origin);
        setup.shadows = frameShadows(params, furred.grown(reach).transformed(turn),
                                     posedBounds.grown(reach).transformed(turn), stageFrame(mesh.up),
                                     Renderer::maxTextureSize());
        // The model's scale (its linear part's volume factor) takes the
        // reach into world units.
        setup.shadows.furLayer = reach * std::cbrt(std::abs(glm::determinant(glm::dmat3(params.model))));
        setup.shadows.furSize = furShadowSize(setup.shadows.size, std::max(target.width, target.height));
    }
    // A diffuse slot of source "mesh": each run of one material's furred
    // triangles with that material's colour (its own draws, shells and
    // all); otherwise one run, the preset's diffuse.
    setup.meshColour = preset.textures.diffuse.kind == TextureSlot::Kind::Mesh;
    if (setup.meshColour)
        setup.furRuns = mesh.furRanges;
    else if (mesh.furIndexCount > 0)
        setup.furRuns.push_back({0, mesh.furIndexCount, -1});
    return setup;
}

} // namespace fur
