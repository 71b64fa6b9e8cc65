// Prefiltered shells (fur/render/prefiltered_shells.hpp): each layer holds
// its group's composite at every texel, as the reference composites it by
// its own code; each mip level composites the textures' own level; a frame
// of them matches the CPU reference; the layers are made once per count and
// again only when the textures, the ramp or the mipmaps change; and in the
// far view they keep the look by the criterion.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_support.hpp>

#include "reference/reference_prefiltered.hpp"
#include "reference/reference_sampling.hpp"
#include "render/gl/gpu_texture.hpp"
#include "render/gl/prefiltered_layers.hpp"
#include "render/gl/shell_programs.hpp"
#include "render/gl/state_guard.hpp"

#include <fur/image/image_metrics.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/shell_groups.hpp>
#include <fur/render/shell_plan.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <utility>

using furtest::GlTest;

namespace {

class Prefiltered : public GlTest {
protected:
    // `f` drawn as prefiltered shells, then as the same layers stacked
    // (asserting the renderer stacked them): the two frames.
    std::pair<fur::Image, fur::Image> separateAndStacked(fur::FrameParams f, int width, int height)
    {
        f.prefiltered = true;
        f.prefilteredStack = false;
        fur::Image separate = render(f, width, height);
        f.prefilteredStack = true;
        fur::FrameStats stats;
        fur::Image stacked = render(f, width, height, &stats);
        EXPECT_TRUE(stats.prefilteredStack);
        EXPECT_EQ(stats.shellsDrawn, 1);
        return {std::move(separate), std::move(stacked)};
    }
};

// A ramp whose colour and alpha change over the fur's height.
fur::ColourRamp changingRamp()
{
    fur::ColourRamp ramp;
    ramp.stops = {{0.0, {0.9, 0.2, 0.1, 0.9}}, {0.5, {0.3, 0.8, 0.4, 0.5}}, {1.0, {0.1, 0.3, 1.0, 0.15}}};
    return ramp;
}

struct MadeLayers {
    int width = 0, height = 0, layers = 0;
    std::vector<std::vector<float>> levels; // RGBA floats, every layer of a level
};

// Makes the layers for `drawn` shells of `preset` (its ramp and authored
// count) from the two images (uploaded with the preset's `mipmaps`) and
// reads every level back, and when asked the sources' levels.
MadeLayers makeLayers(const fur::Image& diffuseImage, const fur::Image& maskImage, const fur::Preset& preset,
                      int drawn, bool mipmaps, fur::gl::PrefilteredLayers& cache,
                      std::vector<std::vector<float>>* sourceLevels = nullptr)
{
    const fur::gl::StateGuard guard;
    const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    const fur::gl::Texture diffuse = fur::gl::uploadTexture(diffuseImage, mipmaps, white);
    const fur::gl::Texture mask = fur::gl::uploadTexture(maskImage, mipmaps, white);
    fur::gl::PrefilterContent content;
    content.width = std::max(diffuseImage.width, maskImage.width);
    content.height = std::max(diffuseImage.height, maskImage.height);
    content.colours = fur::authoredShellColours(preset.ramp, preset.shells.layers);
    std::vector<float> block = content.colours;
    block.resize(256 * 4, 0.0f);
    fur::gl::Buffer colours = fur::gl::createBuffer();
    glBindBuffer(GL_UNIFORM_BUFFER, colours.id());
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.size() * sizeof(float)), block.data(), GL_STATIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, fur::gl::kShellColoursBinding, colours.id());
    bool made = false;
    const fur::gl::Texture& layers = cache.get(content, drawn, diffuse.id(), mask.id(), mipmaps, made);
    EXPECT_TRUE(made);
    MadeLayers out;
    fur::gl::PrefilteredLayers::layerSize(content, drawn, out.width, out.height);
    out.layers = drawn;
    glActiveTexture(GL_TEXTURE0 + fur::gl::kPrefilteredUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, layers.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const int levels = fur::gl::PrefilteredLayers::levelCount(out.width, out.height);
    for (int level = 0; level < levels; ++level) {
        const int w = std::max(out.width >> level, 1), h = std::max(out.height >> level, 1);
        out.levels.emplace_back(std::size_t(w) * h * drawn * 4);
        glGetTexImage(GL_TEXTURE_2D_ARRAY, level, GL_RGBA, GL_FLOAT, out.levels.back().data());
    }
    glActiveTexture(GL_TEXTURE0);
    if (sourceLevels) {
        // The sources' own levels as the driver made them: diffuse, then mask.
        for (const fur::gl::Texture* t : {&diffuse, &mask}) {
            glBindTexture(GL_TEXTURE_2D, t->id());
            for (int level = 0; level < levels; ++level) {
                GLint w = 0, h = 0;
                glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
                glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
                sourceLevels->emplace_back(std::size_t(w) * h * 4);
                glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_FLOAT, sourceLevels->back().data());
            }
        }
    }
    return out;
}

fur::Preset groupedPreset(int authored)
{
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.shells.layers = authored;
    preset.ramp = changingRamp();
    return preset;
}

} // namespace

TEST_F(Prefiltered, EachLayerIsItsGroupsCompositeAtEveryTexel)
{
    // Face-on, a layer texel is exactly what N shells blend there: checked
    // against the reference's composite of its own samples. A 16 x 8
    // diffuse under a 32 x 16 mask: the layers take the mask's size and read
    // the diffuse between its texels (bilinear, as a shell would).
    const fur::Preset preset = groupedPreset(10);
    const fur::Image diffuse = furtest::patternedImage(16, 8, 4, 7u);
    const fur::Image mask = furtest::patternedImage(32, 16, 1, 11u);
    for (const int drawn : {1, 3, 7}) {
        SCOPED_TRACE(drawn);
        fur::gl::PrefilteredLayers cache;
        const MadeLayers made = makeLayers(diffuse, mask, preset, drawn, false, cache);
        ASSERT_EQ(made.width, 32);
        ASSERT_EQ(made.height, 16);
        const fur::reference::Texture d(diffuse), m(mask);
        const std::vector<glm::dvec4> colours = [&] {
            std::vector<glm::dvec4> c;
            for (int j = 0; j < 10; ++j)
                c.push_back(preset.ramp.sample(j / 10.0));
            return c;
        }();
        double worst = 0.0;
        for (int k = 0; k < drawn; ++k) {
            const std::pair<int, int> group{fur::shellGroupBegin(k, 10, drawn),
                                            fur::shellGroupBegin(k + 1, 10, drawn) - 1};
            for (int y = 0; y < made.height; ++y)
                for (int x = 0; x < made.width; ++x) {
                    const glm::dvec2 uv((x + 0.5) / made.width, (y + 0.5) / made.height);
                    const glm::dvec4 expected =
                        fur::reference::compositeGroup(d.sample(uv), m.sample(uv).r, colours, group);
                    const std::size_t at = ((std::size_t(k) * made.height + y) * made.width + x) * 4;
                    for (int c = 0; c < 4; ++c)
                        worst = std::max(worst, std::abs(made.levels[0][at + std::size_t(c)] - expected[c]));
                }
        }
        // The RGBA8 layer's rounding (0.5/255) and llvmpipe's 8-bit filter
        // weights on the diffuse read between its texels, carried through
        // the group's blend (measured up to 1.74/255).
        EXPECT_LE(worst, 2.0 / 255.0);
        std::cout << "[ prefilter] " << drawn << " of 10 shells: largest texel difference " << worst * 255.0
                  << "/255\n";
    }
}

TEST_F(Prefiltered, EachMipLevelCompositesTheTexturesOwnLevel)
{
    // Level L of a layer is the composite of the diffuse's and the mask's
    // level L (what N shells blend where a pixel spans that many texels),
    // not the level 0 composite filtered: a box filter of a composite is not
    // the composite of box-filtered textures, and the two differ measurably
    // here. The same whether the preset mipmaps its textures or not.
    const fur::Preset preset = groupedPreset(8);
    const fur::Image diffuse = furtest::patternedImage(32, 32, 4, 3u);
    const fur::Image mask = furtest::patternedImage(32, 32, 1, 5u);
    for (const bool presetMipmaps : {false, true}) {
        SCOPED_TRACE(presetMipmaps);
        fur::gl::PrefilteredLayers cache;
        std::vector<std::vector<float>> sources;
        const MadeLayers made = makeLayers(diffuse, mask, preset, 2, presetMipmaps, cache, &sources);
        ASSERT_EQ(made.levels.size(), 6u); // 32 .. 1
        ASSERT_EQ(sources.size(), 12u);
        std::vector<glm::dvec4> colours;
        for (int j = 0; j < 8; ++j)
            colours.push_back(preset.ramp.sample(j / 8.0));
        double worstOwnLevel = 0.0, largestToFilteredComposite = 0.0;
        for (int level = 1; level < 6; ++level) {
            const int w = 32 >> level;
            for (int k = 0; k < 2; ++k) {
                const std::pair<int, int> group{fur::shellGroupBegin(k, 8, 2),
                                                fur::shellGroupBegin(k + 1, 8, 2) - 1};
                for (int y = 0; y < w; ++y)
                    for (int x = 0; x < w; ++x) {
                        const std::size_t t = (std::size_t(y) * w + x) * 4;
                        const std::vector<float>& dl = sources[std::size_t(level)];
                        const std::vector<float>& ml = sources[std::size_t(6 + level)];
                        const glm::dvec4 expected = fur::reference::compositeGroup(
                            {dl[t], dl[t + 1], dl[t + 2], dl[t + 3]}, ml[t], colours, group);
                        // The level below's four texels of this layer, averaged.
                        glm::dvec4 filtered(0.0);
                        const int below = 32 >> (level - 1);
                        for (int dy = 0; dy < 2; ++dy)
                            for (int dx = 0; dx < 2; ++dx) {
                                const std::size_t b =
                                    ((std::size_t(k) * below + 2 * y + dy) * below + 2 * x + dx) * 4;
                                for (int c = 0; c < 4; ++c)
                                    filtered[c] +=
                                        0.25 * made.levels[std::size_t(level - 1)][b + std::size_t(c)];
                            }
                        const std::size_t at = ((std::size_t(k) * w + y) * w + x) * 4;
                        for (int c = 0; c < 4; ++c) {
                            const double got = made.levels[std::size_t(level)][at + std::size_t(c)];
                            worstOwnLevel = std::max(worstOwnLevel, std::abs(got - expected[c]));
                            largestToFilteredComposite =
                                std::max(largestToFilteredComposite, std::abs(got - filtered[c]));
                        }
                    }
            }
        }
        std::cout << "[ prefilter] mip levels: own level " << worstOwnLevel * 255.0
                  << "/255, filtered composite " << largestToFilteredComposite * 255.0 << "/255\n";
        EXPECT_LE(worstOwnLevel, 1.5 / 255.0);
        EXPECT_GT(largestToFilteredComposite, 8.0 / 255.0);
    }
}

TEST_F(Prefiltered, AFrameMatchesTheReference)
{
    // Forced counts and views: the reference makes its own layers and
    // places each drawn shell at its group's mean height, or (stacked) the
    // one drawn shell at the whole fur's and walks the view ray to each
    // layer, by its own code.
    for (const char* id : {"leopard", "moss", "timber-wolf"}) {
        const fur::Preset preset = *fur::findBuiltinPreset(id);
        load(preset);
        for (const int view : {0, 1, 2})
            for (const auto& [drawn, stacked] :
                 {std::pair{1, false}, std::pair{3, false}, std::pair{3, true}}) {
                const std::string name = std::string(id) + "-" + std::to_string(view) + "-" +
                                         std::to_string(drawn) + (stacked ? "-stacked" : "");
                SCOPED_TRACE(name);
                fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[view], drawn);
                f.prefiltered = true;
                f.prefilteredStack = stacked;
                fur::FrameStats stats;
                EXPECT_GE(
                    compareWithReference(preset, fur::makeRoundedBox(), f, "prefiltered-" + name, &stats),
                    fur::kReferenceMatchDb);
                EXPECT_TRUE(stats.prefiltered);
                EXPECT_EQ(stats.prefilteredStack, stacked);
                EXPECT_EQ(stats.shellsDrawn, stacked ? 1 : drawn);
                EXPECT_NE(stats.variant.find(stacked ? "+prefiltered-stack" : "+prefiltered"),
                          std::string::npos)
                    << stats.variant;
                EXPECT_EQ(stats.variant.find("+groups"), std::string::npos) << stats.variant;
            }
    }
}

TEST_F(Prefiltered, OneLayerStackedIsTheOnePrefilteredShell)
{
    // One layer: the stacked shell stands where the one prefiltered shell
    // does, reads its layer at the same texel (no step back) filtered over
    // the same span (the whole fur's): the same frame.
    for (const char* id : {"leopard", "chick"}) {
        SCOPED_TRACE(id);
        load(*fur::findBuiltinPreset(id));
        for (const int view : {0, 2}) {
            const auto [one, stacked] =
                separateAndStacked(fur::referenceViewFrame(fur::kReferenceViews[view], 1), 160, 160);
            EXPECT_LE(furtest::maxAbsDifference(one, stacked), 1.0 / 255.0);
        }
    }
}

TEST_F(Prefiltered, PresetsThatCannotBePrefilteredKeepTheViewRayGroups)
{
    for (const char* id : {"silky-fur", "shaggy-fur"}) { // lit; lit and shaped
        SCOPED_TRACE(id);
        load(*fur::findBuiltinPreset(id));
        fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1], 3);
        f.prefiltered = true;
        fur::FrameStats stats;
        render(f, 64, 64, &stats);
        EXPECT_FALSE(stats.prefiltered);
        EXPECT_NE(stats.variant.find("+groups"), std::string::npos) << stats.variant;
        EXPECT_EQ(fur::uploadCounts(*m_renderer).prefilteredLayers, 0);
    }
}

TEST_F(Prefiltered, LayersAreMadeOncePerCountAndAgainOnlyWhenTheirContentChanges)
{
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset);
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1], 3);
    f.prefiltered = true;
    const auto made = [&] { return fur::uploadCounts(*m_renderer).prefilteredLayers; };
    render(f, 64, 64);
    EXPECT_EQ(made(), 1);
    // The view, the time and the wind: nothing new.
    f.timeSeconds = 2.0;
    f.model = fur::turntable(1.3);
    preset.wind.waveScale *= 2.0;
    m_renderer->setPreset(preset);
    render(f, 64, 64);
    EXPECT_EQ(made(), 1);
    // Another count makes its own; going back finds the first kept.
    f.shellCount = 4;
    render(f, 64, 64);
    EXPECT_EQ(made(), 2);
    f.shellCount = 3;
    render(f, 64, 64);
    EXPECT_EQ(made(), 2);
    // Frames without prefiltering make none.
    f.prefiltered = false;
    render(f, 64, 64);
    f.shellCount = 0;
    render(f, 64, 64);
    EXPECT_EQ(made(), 2);
    // The ramp: made again.
    f.shellCount = 3;
    f.prefiltered = true;
    preset.ramp.stops[0].rgba.r *= 0.5;
    m_renderer->setPreset(preset);
    render(f, 64, 64);
    EXPECT_EQ(made(), 3);
    // A new strand mask: made again; the same mask handed over again: not.
    fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    textures.alpha = furtest::patternedImage(64, 64, 1, 9u);
    m_renderer->setTextures(textures);
    render(f, 64, 64);
    EXPECT_EQ(made(), 4);
    m_renderer->setTextures(textures);
    render(f, 64, 64);
    EXPECT_EQ(made(), 4);
    // Mipmaps on: the layers are mipmapped either way; not made again.
    preset.textures.mipmaps = true;
    m_renderer->setPreset(preset);
    render(f, 64, 64);
    EXPECT_EQ(made(), 4);
}

TEST_F(Prefiltered, TheFarViewKeepsTheLook)
{
    // The criterion in the bench's far view (the rounded box at 6x
    // the demo distance, turned 0.5, t = 0.3 s), here at 640 x 360 (fur
    // bench measures it at 1280 x 720): the LOD rule draws prefiltered
    // shells, at least 45 dB from the converged fur (256 shells blended in
    // half float) and from the authored count's frame.
    for (const char* id : {"leopard", "cow", "chick", "timber-wolf", "moss"}) {
        SCOPED_TRACE(id);
        fur::Preset preset = *fur::findBuiltinPreset(id);
        load(preset);
        fur::FrameParams f;
        f.camera.eye *= 6.0;
        fur::fitClipPlanes(f.camera, m_renderer->furBounds());
        f.model = fur::turntable(0.5);
        f.timeSeconds = 0.3;
        const fur::Image authored = render(f, 640, 360);
        fur::FrameParams converged = f;
        converged.shellCount = 256;
        const fur::Image limit = render(converged, 640, 360, nullptr, fur::ColourFormat::Rgba16F);
        preset.lod.enabled = true;
        m_renderer->setPreset(preset);
        fur::FrameStats stats;
        const fur::Image far = render(f, 640, 360, &stats);
        EXPECT_TRUE(stats.prefiltered);
        EXPECT_LT(stats.shellCount, preset.shells.layers);
        const double toLimit = fur::compareImages(far, limit).psnr;
        const double toAuthored = fur::compareImages(far, authored).psnr;
        std::cout << "[ prefilter] " << id << " far (" << stats.furDepthPixels << " px): " << stats.shellCount
                  << " of " << preset.shells.layers
                  << (stats.prefilteredStack ? " prefiltered stacked, " : " prefiltered, ") << toLimit
                  << " dB to the converged fur (" << fur::compareImages(authored, limit).psnr
                  << " for the authored count), " << toAuthored << " dB to the authored frame\n";
        EXPECT_GE(toLimit, 45.0);
        EXPECT_GE(toAuthored, 45.0);
    }
}

TEST_F(Prefiltered, StackedLayersStayCloseToTheSeparateShellsFarAway)
{
    // The far view of TheFarViewKeepsTheLook at 640 x 360 with 3 layers
    // forced: one drawn shell reading the 3 layers against 3 prefiltered
    // shells, both against the converged fur. What the stack gives up is the
    // outline above its middle shell (measured here: Leopard 0.3 dB less
    // than the separate shells, Timber Wolf 0.4, Chick's fluffy outline
    // 1.3); it still keeps the look, against the converged fur and against
    // the separate shells' frame.
    for (const char* id : {"leopard", "chick", "timber-wolf"}) {
        SCOPED_TRACE(id);
        load(*fur::findBuiltinPreset(id));
        fur::FrameParams f;
        f.camera.eye *= 6.0;
        fur::fitClipPlanes(f.camera, m_renderer->furBounds());
        f.model = fur::turntable(0.5);
        f.timeSeconds = 0.3;
        fur::FrameParams converged = f;
        converged.shellCount = 256;
        const fur::Image limit = render(converged, 640, 360, nullptr, fur::ColourFormat::Rgba16F);
        f.shellCount = 3;
        const auto [separate, stacked] = separateAndStacked(f, 640, 360);
        const double separateToLimit = fur::compareImages(separate, limit).psnr;
        const double stackedToLimit = fur::compareImages(stacked, limit).psnr;
        const double between = fur::compareImages(stacked, separate).psnr;
        std::cout << "[ stacked  ] " << id << " far, 3 layers: " << stackedToLimit
                  << " dB to the converged fur (3 prefiltered shells " << separateToLimit << "), " << between
                  << " dB to their frame\n";
        EXPECT_GE(stackedToLimit, 45.0);
        EXPECT_GE(between, 45.0);
    }
}
