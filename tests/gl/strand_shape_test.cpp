// Shaped strands on the GPU (fur.frag's FUR_STRAND_SHAPE: taper, length
// variation, density, curl, clumping) against the CPU reference's own code,
// each alone and all together with grouped shells and the hair model; what
// an unshaped preset pays (nothing: the same pixels, no variant); and that
// the filtered taper does not shimmer as the view moves by half a pixel.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_metrics.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <iostream>

using furtest::GlTest;

namespace {

class StrandShapeTest : public GlTest {
protected:
    double compare(const fur::Preset& preset, const std::string& name, int view = 1,
                   fur::FrameStats* stats = nullptr)
    {
        load(preset);
        return compareWithReference(preset, fur::makeRoundedBox(),
                                    fur::referenceViewFrame(fur::kReferenceViews[view]), "strand-" + name,
                                    stats);
    }
};

fur::Preset leopard()
{
    return *fur::findBuiltinPreset("leopard");
}

// Even strands (the generator's uneven 0): their length is the shape's to vary.
fur::Preset evenLeopard()
{
    fur::Preset p = leopard();
    p.textures.alpha.generator.numbers["uneven"] = 0.0;
    return p;
}

// The view moved sideways by half a pixel at the target (size x size).
fur::FrameParams shiftedHalfAPixel(fur::FrameParams f, int size)
{
    const glm::dvec3 forward = glm::normalize(f.camera.target - f.camera.eye);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, f.camera.up));
    const double distance = glm::length(f.camera.target - f.camera.eye);
    const double pixel = 2.0 * distance * std::tan(glm::radians(f.camera.fovYDegrees) / 2.0) / size;
    f.camera.eye += right * (0.5 * pixel);
    f.camera.target += right * (0.5 * pixel);
    return f;
}

} // namespace

TEST_F(StrandShapeTest, TaperMatchesTheReferenceAndThinsTheStrands)
{
    fur::Preset p = evenLeopard();
    p.strand.tipThickness = 0.2;
    fur::FrameStats stats;
    EXPECT_GE(compare(p, "taper", 1, &stats), fur::kReferenceMatchDb);
    EXPECT_NE(stats.variant.find("+strand-shape"), std::string::npos) << stats.variant;
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    const fur::Image tapered = render(f, 256, 256);
    fur::Preset flat = evenLeopard();
    m_renderer->setPreset(flat);
    const fur::Image untapered = render(f, 256, 256);
    // Thinner strands let more of the dark inner shells through.
    EXPECT_LT(fur::compareImages(tapered, untapered).psnr, 35.0);
}

TEST_F(StrandShapeTest, LengthVariationDensityCurlAndClumpingEachMatchTheReference)
{
    struct Case {
        const char* name;
        fur::StrandSettings shape;
    };
    fur::StrandSettings varied, dense, curled, clumped;
    varied.lengthVariation = 0.7;
    dense.density = 2.0;
    curled.curlRadius = 2.5;
    curled.curlTurns = 1.5;
    clumped.clumping = 0.7;
    clumped.clumps = 12.0;
    for (const Case& c : {Case{"length-variation", varied}, Case{"density", dense}, Case{"curl", curled},
                          Case{"clumping", clumped}}) {
        fur::Preset p = evenLeopard();
        p.strand = c.shape;
        EXPECT_GE(compare(p, c.name), fur::kReferenceMatchDb) << c.name;
        // ... and it shows: another image than the unshaped strands.
        const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
        const fur::Image shaped = render(f, 256, 256);
        m_renderer->setPreset(evenLeopard());
        EXPECT_LT(fur::compareImages(shaped, render(f, 256, 256)).psnr, 40.0) << c.name;
    }
}

TEST_F(StrandShapeTest, AllTogetherLitAndInGroupedShellsMatchTheReference)
{
    fur::Preset p = *fur::findBuiltinPreset("silky-fur");
    p.textures.alpha.generator.numbers["uneven"] = 0.0;
    p.strand = {1.0, 0.35, 0.5, 1.5, 2.0, 1.0, 0.5, 10.0};
    for (int view = 0; view < 3; ++view)
        EXPECT_GE(compare(p, "all-" + std::string(fur::kReferenceViews[view].name), view),
                  fur::kReferenceMatchDb)
            << view;
    // Fewer shells than authored: each drawn shell walks its group, each
    // authored shell shaped at its own height.
    p.shells.count = std::max(p.shells.layers / 3, 2);
    fur::FrameStats stats;
    EXPECT_GE(compare(p, "all-grouped", 1, &stats), fur::kReferenceMatchDb);
    EXPECT_NE(stats.variant.find("+groups"), std::string::npos) << stats.variant;
}

TEST_F(StrandShapeTest, AnUnshapedPresetDrawsTheDemosPixelsWithoutTheVariant)
{
    // The strands generator's extra channels are there, and unread.
    const fur::Preset p = leopard();
    fur::FrameStats stats;
    load(p);
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    const fur::Image withChannels = render(f, 200, 150, &stats);
    EXPECT_EQ(stats.variant.find("strand-shape"), std::string::npos) << stats.variant;
    fur::MaterialTextures redOnly = fur::loadMaterialTextures(p.textures, "");
    ASSERT_EQ(redOnly.alpha.channels, 3);
    redOnly.alpha = fur::keepChannels(redOnly.alpha, 1);
    m_renderer->setTextures(redOnly);
    EXPECT_EQ(furtest::maxAbsDifference(render(f, 200, 150), withChannels), 0.0);
}

TEST_F(StrandShapeTest, TheFilteredTaperMovesWithTheViewNoMoreThanTheFlatMaskDoes)
{
    // Half a pixel sideways changes a frame. The taper's threshold is
    // filtered (a smoothstep a quarter of the pixel's footprint wide), so
    // its change stays within 2 dB of the flat mask's, whose alpha is the
    // bilinear profile itself. Measured (docs/strand-shape.md): flat 27.3 dB,
    // filtered taper 25.8 dB; the same taper with the narrowest band
    // everywhere (a threshold, fur.frag edited) 24.8 dB, which fails here.
    const int size = 256;
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    const auto shimmer = [&](const fur::Preset& p) {
        load(p);
        return fur::compareImages(render(f, size, size), render(shiftedHalfAPixel(f, size), size, size)).psnr;
    };
    fur::Preset tapered = evenLeopard();
    tapered.strand.rootThickness = 0.8;
    tapered.strand.tipThickness = 0.3;
    const double flat = shimmer(evenLeopard()), shaped = shimmer(tapered);
    std::cout << "[ psnr     ] half a pixel: flat mask " << flat << " dB, tapered " << shaped << " dB\n";
    EXPECT_GE(shaped, flat - 2.0);
}

TEST_F(StrandShapeTest, TheShapedBuiltInPresetsMatchTheReference)
{
    for (const char* id : {"curly-wool", "shaggy-fur"}) {
        const fur::Preset p = *fur::findBuiltinPreset(id);
        ASSERT_TRUE(p.strand.shaped()) << id;
        for (int view = 0; view < 2; ++view)
            EXPECT_GE(compare(p, std::string(id) + "-" + fur::kReferenceViews[view].name, view),
                      fur::kReferenceMatchDb)
                << id;
    }
}
