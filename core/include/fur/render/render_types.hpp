#pragma once
// What the caller hands the renderer each frame, and what it gets back.

#include <fur/lighting/stage.hpp>
#include <fur/mesh/pose.hpp>
#include <fur/render/camera.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fur {

// A framebuffer owned by the caller (Qt's defaultFramebufferObject(), an
// offscreen FBO, 0 for the default framebuffer) and the viewport in it.
struct RenderTarget {
    unsigned int framebuffer = 0;
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;

    bool operator==(const RenderTarget&) const = default;
};

// Where the shells blend. Target: in the caller's framebuffer, as the
// original demo (an 8-bit target rounds each blend to 1/255, so the error
// against the converged fur rises again above 16-64 shells). Float: in a
// half-float target of the renderer's own, resolved into the caller's with
// ordered dithering: the error falls with every shell added. A lit preset's
// frame blends in float whatever this says (linear light, docs/shading.md).
enum class BlendPrecision { Target, Float };

struct FrameParams {
    Camera camera = demoCamera();
    glm::dmat4 model{1.0};    // e.g. turntable(yaw); may mirror
    double timeSeconds = 0.0; // drives the wind only; kept in double
    int shellCount = 0;       // 0: the authored count, or the LOD rule's when the preset enables it; else M
    // With shellCount below the authored count, for a prefilterable preset
    // (fur/render/prefiltered_shells.hpp): prefiltered shells instead of the
    // view-ray groups. The LOD rule chooses by itself.
    bool prefiltered = false;
    // With `prefiltered`: one drawn shell reads all M layers along the view
    // ray (fur/render/prefiltered_shells.hpp), the triangles drawn once
    // instead of M times. The LOD rule chooses by itself.
    bool prefilteredStack = false;
    glm::dvec4 background{0.3, 0.3, 0.3, 1.0};
    bool clear = true; // clear colour and depth first
    BlendPrecision precision = BlendPrecision::Target;
    // The lights and ambient of lit presets (ShadingModel::Hair); unlit
    // presets ignore it (their image is the same under any stage).
    Stage stage = defaultStage();
    // Mesh units per preset length unit (fur/render/fur_scale.hpp): the
    // fur's lengths, bends and wind are the preset's times this. 1: the
    // preset's numbers in the mesh's units, as the demo.
    double furScale = 1.0;
    // The mesh's parts without fur (fur/mesh/fur_parts.hpp), sorted: drawn
    // in their material's base colour under the stage. Empty: fur on all.
    std::vector<std::uint32_t> bareParts;
    // Parts not drawn at all, fur or base (the editor's isolate), sorted;
    // a part both bare and hidden is hidden. Empty: every part drawn.
    std::vector<std::uint32_t> hiddenParts;
    // A deforming mesh's skin palette and morph weights (Rig::pose); empty:
    // the mesh as stored. Must fit the mesh (fur/mesh/pose.hpp).
    Pose pose;
    // The pose kMotionSampleSeconds (preset.hpp) before `pose`, for the
    // preset's motion bend; empty: no motion bend (fur/render/posed_frame.hpp).
    Pose pastPose;

    bool operator==(const FrameParams&) const = default;
};

struct FrameStats {
    int shellsAuthored = 0;        // N
    int shellCount = 0;            // M: the sampling of the fur (authored, overridden or adaptive)
    int shellsDrawn = 0;           // instances drawn: M less the trimmed ones (1 for stacked layers)
    int shellsTrimmed = 0;         // trailing shells that cannot show (alpha 0 everywhere)
    bool adaptive = false;         // M came from the preset's LOD rule
    bool addedShells = false;      // M > N from the close-up rule (docs/preset-format.md)
    bool floatBlended = false;     // the shells blended in half float (asked for, added shells, or lit)
    bool prefiltered = false;      // M < N prefiltered shells (fur/render/prefiltered_shells.hpp)
    bool prefilteredStack = false; // ... their M layers read by one drawn shell
    bool culled = false;           // the fur was outside the view: nothing drawn
    double furDepthPixels = 0.0;   // the fur's length on screen at its nearest point
    std::size_t triangles = 0;     // base + all shells + fins
    int drawCalls = 0;
    int instancedDrawCalls = 0;
    int finDrawCalls = 0;          // the fin pass's (FinSettings): one, or one per material run
    int shadowMapDraws = 0;        // the body's shadow maps drawn: one per shadowed light of a lit frame
    int furShadowMapDraws = 0;     // ... and the fur's (its depth and opacity layers): one per shadowed light
    std::string variant;           // shader features in use, e.g. "wind+correction"
    long long shellFragments = -1; // samples the shells wrote; -1 unless counting was asked for
};

} // namespace fur
