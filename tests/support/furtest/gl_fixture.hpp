#pragma once
// The one fixture every GL test derives from: a surfaceless EGL context made
// once per test program, and a renderer set up with a preset and a mesh.

#include <fur/image/image.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/renderer.hpp>
#include <fur/render/renderer_diagnostics.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace furtest {

class GlTest : public ::testing::Test {
public:
    // Set by the stress tests' binary: every render() also counts the
    // fragments nonFiniteFragments() finds and fails on any.
    // FUR_TEST_INJECT_NAN=1 in the environment makes every frame's shader
    // compute a NaN (the mutation the check must see).
    static bool s_checkEveryRender;

protected:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    void SetUp() override;

    // Sets preset, textures and mesh on the renderer.
    void load(const fur::Preset& preset, const fur::Mesh& mesh = fur::makeRoundedBox());
    // Renders one frame into a fresh w x h framebuffer and reads it back.
    fur::Image render(const fur::FrameParams& params, int width = 320, int height = 180,
                      fur::FrameStats* stats = nullptr, fur::ColourFormat format = fur::ColourFormat::Rgba8);

    // The fragments of that frame whose colour is not finite before the fur
    // shader's final clamp (fur::ShaderChecks), counted as the magenta
    // pixels they leave; the rest of the frame does not show.
    long long nonFiniteFragments(const fur::FrameParams& params, int width = 320, int height = 180);
    // The magenta pixels a frame drawn with ShaderChecks::flagNonFinite shows.
    static long long flaggedPixels(const fur::Image& image);

    // One frame on the GPU (the renderer as loaded) and by the CPU reference
    // (`preset` on `mesh` with its textures), size x size; prints the PSNR
    // as "[ psnr ] name: ..." and saves both images (name-gpu, name-cpu)
    // when it is under kReferenceMatchDb or FUR_SAVE_TEST_IMAGES is set.
    double compareWithReference(const fur::Preset& preset, const fur::Mesh& mesh,
                                const fur::FrameParams& frame, const std::string& name,
                                fur::FrameStats* stats = nullptr, int size = 256);

    // The oracle's measure (compareFurPixels) of one frame on the GPU against
    // the reference with `textures`: success when the fur pixels' PSNR is at
    // least kReferenceFurMatchDb and their 99.9th percentile at most
    // kReferenceFurMatchP999, and the frame shows fur (over 500 pixels).
    // Prints "[ fur-psnr ] name: ..." and saves the images (and their
    // difference) on failure or when FUR_SAVE_TEST_IMAGES is set.
    ::testing::AssertionResult furMatchesReference(const fur::Preset& preset, const fur::Mesh& mesh,
                                                   const fur::MaterialTextures& textures,
                                                   const fur::FrameParams& frame, const std::string& name,
                                                   fur::FrameStats* stats = nullptr, int size = 256);

    // The bending tube (`tube`: an ImportedMesh from writeBendingCylinder)
    // under its clip at 0 and 0.7 s, `preset` with its fur and sway made to
    // the tube's size (x 0.02): furMatchesReference at both, each frame
    // skinned, named name-0 and name-7.
    ::testing::AssertionResult bendingTubeMatchesReference(fur::Preset preset, const fur::ImportedMesh& tube,
                                                           const std::string& name);

    // Saves the image to the test output folder for a person to look at
    // when a comparison fails; returns the path.
    static std::string save(const fur::Image& image, const std::string& name);
    // The GPU's and the reference's frames and their difference (x 8),
    // named name-gpu, name-cpu and name-diff.
    static void saveComparison(const fur::Image& gpu, const fur::Image& cpu, const std::string& name);

    static std::unique_ptr<fur::OffscreenContext> s_context;
    std::unique_ptr<fur::Renderer> m_renderer;
};

// The five demo presets' ids (unlit, the original demo's), for parameterised tests.
inline const auto kBuiltinPresetIds = ::testing::Values("leopard", "cow", "chick", "timber-wolf", "moss");
// The built-in presets lit by the hair model.
inline const auto kLitPresetIds = ::testing::Values("silky-fur", "velvet-plush", "lit-moss");
// A preset id as a test-name part ("timber-wolf" -> "timber_wolf").
std::string testNamePart(std::string id);
// Names a test by its preset id parameter.
struct PresetIdName {
    std::string operator()(const ::testing::TestParamInfo<std::string>& info) const
    {
        return testNamePart(info.param);
    }
};

// The orbit camera about `up` at `yaw`, `pitch` framing `meshBounds` grown
// by the preset's fur at `furScale` (as fur render frames a mesh); the frame
// carries that fur scale.
fur::FrameParams orbitFramed(const fur::Preset& preset, const fur::Bounds& meshBounds, const glm::dvec3& up,
                             double furScale, double yaw, double pitch, double aspect = 1.0);
// The same framing `mesh` posed (its fur at scale 1), the frame in that pose at `time`.
fur::FrameParams posedOrbitFramed(const fur::Preset& preset, const fur::Mesh& mesh, const fur::Pose& pose,
                                  double time, double yaw, double pitch = 0.35);

// Lit Moss made a matte test surface: mask, ramp and diffuse white and
// opaque, 8 shells (drawn all, only the outermost shows), wrapped Lambert
// alone (normalBlend 1, wrap 0), no occlusion: a plane under one light
// shows the light's colour x intensity x n.l (tests worked by hand).
fur::Preset matteLitMoss();

// Image measures used by the GL tests.
double maxAbsDifference(const fur::Image& a, const fur::Image& b);
double meanChannel(const fur::Image& image, int channel);
// The radius in pixels of a sphere of `radius` centred on the camera's
// target, in a frame `height` pixels high.
double sphereRadiusPixels(const fur::FrameParams& frame, double radius, int height);
// Two frames' summed RGB difference, and the part of it within `radius`
// pixels of the frame's centre.
struct CentredDifference {
    double inside = 0.0;
    double total = 0.0;
};
CentredDifference centredDifference(const fur::Image& a, const fur::Image& b, double radius);
// Per-pixel opacity from two renders over black and white backgrounds:
// 1 - (onWhite - onBlack), averaged over RGB.
fur::Image opacityFrom(const fur::Image& onBlack, const fur::Image& onWhite);
double mean(const fur::Image& single);
double fractionInside(const fur::Image& single, double lo, double hi);

} // namespace furtest
