// fur::ShellPassProbe, fur bench's account of a shell fragment's cost:
// each switch takes out what it names (the variant says so), off draws the
// pixels of before, and culling the shells of back-facing triangles on a
// closed mesh changes only the outline's ring.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_metrics.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <iostream>

using furtest::GlTest;

namespace {

class ShellProbe : public GlTest {};

} // namespace

TEST_F(ShellProbe, EachSwitchTakesOutWhatItNamesAndOffDrawsAsBefore)
{
    load(*fur::findBuiltinPreset("leopard"));
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::FrameStats stats;
    const fur::Image drawn = render(f, 128, 128, &stats);
    EXPECT_NE(stats.variant.find("+wind"), std::string::npos) << stats.variant;
    fur::ShellPassProbe probe;
    probe.noDiffuseRead = true;
    fur::diagnostics(*m_renderer).setShellPassProbe(probe);
    const fur::Image noDiffuse = render(f, 128, 128, &stats);
    EXPECT_NE(stats.variant.find("+probe-no-diffuse"), std::string::npos) << stats.variant;
    EXPECT_LT(fur::compareImages(noDiffuse, drawn).psnr, 30.0);
    probe.noMaskRead = true;
    probe.noVertexWind = true;
    fur::diagnostics(*m_renderer).setShellPassProbe(probe);
    render(f, 128, 128, &stats);
    EXPECT_NE(stats.variant.find("+probe-no-mask"), std::string::npos) << stats.variant;
    EXPECT_EQ(stats.variant.find("+wind"), std::string::npos) << stats.variant;
    probe = {};
    probe.noDepthTest = true;
    fur::diagnostics(*m_renderer).setShellPassProbe(probe);
    EXPECT_NE(render(f, 128, 128).pixels, drawn.pixels); // shells behind the box show
    fur::diagnostics(*m_renderer).setShellPassProbe({});
    EXPECT_EQ(render(f, 128, 128, &stats).pixels, drawn.pixels);
    EXPECT_EQ(stats.variant.find("probe"), std::string::npos) << stats.variant;
}

TEST_F(ShellProbe, ThePresetsCullingOfBackFacingShellsMatchesTheReference)
{
    // The preset's shells.cullBackFaces draws what the probe does, and the
    // reference culls the same triangles by its own rasteriser.
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.shells.cullBackFaces = true;
    for (const int view : {1, 2}) {
        SCOPED_TRACE(view);
        load(preset);
        const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[view]);
        EXPECT_GE(compareWithReference(preset, fur::makeRoundedBox(), f, "cull-" + std::to_string(view)),
                  fur::kReferenceMatchDb);
        const fur::Image culled = render(f, 128, 128);
        load(*fur::findBuiltinPreset("leopard"));
        fur::ShellPassProbe probe;
        probe.cullBackFaces = true;
        fur::diagnostics(*m_renderer).setShellPassProbe(probe);
        EXPECT_EQ(render(f, 128, 128).pixels, culled.pixels);
    }
    // Grouped shells are culled alike.
    preset.shells.count = 6;
    load(preset);
    EXPECT_GE(compareWithReference(preset, fur::makeRoundedBox(),
                                   fur::referenceViewFrame(fur::kReferenceViews[1]), "cull-grouped"),
              fur::kReferenceMatchDb);
}

TEST_F(ShellProbe, CullingBackFacingShellsChangesOnlyTheOutlinesRing)
{
    // A sphere straight ahead: the shells of its far side lie behind the
    // near side's surface except where they stick out past the outline.
    const fur::Mesh sphere = fur::makeUvSphere();
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    const fur::FrameParams f =
        furtest::orbitFramed(preset, sphere.bounds(), glm::dvec3(sphere.up), 1.0, 0.0, 0.0);
    const int size = 256;
    load(preset, sphere);
    fur::diagnostics(*m_renderer).setCountShellFragments(true);
    fur::FrameStats all, culled;
    const fur::Image drawn = render(f, size, size, &all);
    fur::ShellPassProbe probe;
    probe.cullBackFaces = true;
    fur::diagnostics(*m_renderer).setShellPassProbe(probe);
    const fur::Image cut = render(f, size, size, &culled);
    EXPECT_LT(culled.shellFragments, all.shellFragments);
    const auto [inside, total] =
        furtest::centredDifference(cut, drawn, 0.9 * furtest::sphereRadiusPixels(f, 25.0, size));
    std::cout << "[ probe    ] back faces culled: " << culled.shellFragments << " of " << all.shellFragments
              << " shell fragments; difference inside 0.9 of the radius " << inside << " of " << total << "; "
              << fur::compareImages(cut, drawn).psnr << " dB\n";
    EXPECT_EQ(inside, 0.0);
    EXPECT_GT(total, 0.0);
}
