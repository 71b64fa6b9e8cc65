#pragma once
// A frame's set-up: what every pass of one frame draws from, worked out once
// (the shell plan, the matrices, the pose, the parts, the hidden-shell rule,
// the lighting), and the GL state they all start from (the target, the
// mesh's vertex array, the textures on units 0-3, the pose's buffers).
// The passes then draw in order: the shadow maps (render/passes/
// shadow_pass.hpp), base (render/passes/base_pass.hpp), bare parts, fins,
// shells.

#include "render/passes/pass_uniforms.hpp"
#include "render/passes/shadow_views.hpp"
#include "render/renderer_state.hpp"

#include <fur/render/render_types.hpp>
#include <fur/render/shell_model.hpp>
#include <fur/render/shell_plan.hpp>

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace fur {

struct FrameSetup {
    const FrameParams& params;
    RenderTarget target;
    ShellPlan plan{};
    ShellFrame frame{};
    bool prefiltered = false; // fewer shells than authored read prefiltered layers
    bool stacked = false;     // ... all of them in one drawn shell
    // Model, view and projection composed in double, the mesh's origin and
    // the fur scale folded in (the fur grows in preset units).
    glm::dmat4 model{1.0};
    glm::mat4 mvp{1.0f};
    bool mirrored = false; // the model turns the winding over
    bool posed = false, skin = false, morph = false;
    bool motion = false; // the pose a moment ago is there for the motion bend
    // A lit preset's frame, lit in linear light (docs/shading.md): its
    // colours decoded, blended in the float target, encoded at the resolve.
    bool lit = false;
    // The frame is graded at the resolve (Stage::graded, a lit preset, a
    // cleared frame): its colours are kept above 1.
    bool graded = false;
    int lights = 0;                             // the stage's lights a lit program loops over (0 unlit)
    bool bare = false;                          // parts without fur are drawn
    bool clipHidden = false;                    // the shells hidden behind a closed mesh are clipped
    bool meshColour = false;                    // the diffuse slot reads each material's colour
    std::optional<LightingUniforms> lighting{}; // lit, bare parts, fins or the hidden clip
    FrameShadows shadows{};                     // the shadowed lights' maps (lit frames only)
    // The furred triangles: one run per material with a mesh colour, else one.
    std::vector<gl::GpuMesh::MaterialRange> furRuns{};

    // Unit 0 gets the run's material colour where the diffuse is the mesh's.
    void bindRun(const RendererState& state, const gl::GpuMesh::MaterialRange& run) const; // its colour
};

// What every pass draws from: the renderer's state and the frame's set-up.
class Pass {
protected:
    Pass(RendererState& state, const FrameSetup& frame) : m_state(state), m_frame(frame) {}
    RendererState& m_state;
    const FrameSetup& m_frame;
};

// The byte offset of a range's first index, as glDrawElements takes it.
const void* firstIndex(const gl::GpuMesh::MaterialRange& range);

// Binds the target and clears it (depth too) where the frame asks; an empty
// target is left alone.
void beginTarget(const FrameParams& params, const RenderTarget& target);

// The frame's shell plan (fur/render/shell_plan.hpp), made once a frame:
// it also decides the blending (a close-up's added shells blend in half
// float: each is fainter than 8 bits keep, docs/preset-format.md, "Close-ups
// add shells"). nullopt where nothing is drawn (no mesh, an empty target).
// Throws fur::Error for a pose that is not the mesh's or a fur scale that
// is not finite and positive.
std::optional<ShellPlan> planFrame(const RendererState& state, const FrameParams& params,
                                   const RenderTarget& target);

// Sets the frame up by `plan` (planFrame's for it) into `stats` and, where
// anything of it is in view, binds what the passes read and returns what
// they draw from; nullopt when nothing is drawn (no plan, the fur outside
// the view).
std::optional<FrameSetup> setUpFrame(RendererState& state, const FrameParams& params,
                                     const RenderTarget& target, const std::optional<ShellPlan>& plan,
                                     FrameStats& stats);

} // namespace fur
