// One read for a plain shell's diffuse and strand mask
// (core/src/render/packed_shell_texels.hpp): the packed image holds what GL
// reads from each texture; where it applies the frame is the two reads'
// frame to the last byte (every built-in preset, drawn and fewer shells,
// mipmapped or not), and where it would change a read (a translucent
// diffuse, a mask of another size, strands shaped) the shells read the two
// textures as before.

#include <furtest/gl_fixture.hpp>

#include "render/packed_shell_texels.hpp"

#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <string>

using furtest::GlTest;

namespace {

class PackedTexels : public GlTest {
protected:
    // The frame twice: as drawn, and with the probe that keeps the two reads.
    struct Pair {
        fur::Image drawn, unpacked;
        std::string drawnVariant, unpackedVariant;
    };
    Pair renderBoth(const fur::FrameParams& f, int size = 96)
    {
        Pair p;
        fur::FrameStats stats;
        m_renderer->setShellPassProbe({});
        p.drawn = render(f, size, size, &stats);
        p.drawnVariant = stats.variant;
        fur::Renderer::ShellPassProbe probe;
        probe.unpackedReads = true;
        m_renderer->setShellPassProbe(probe);
        p.unpacked = render(f, size, size, &stats);
        p.unpackedVariant = stats.variant;
        m_renderer->setShellPassProbe({});
        return p;
    }
};

bool packed(const std::string& variant)
{
    return variant.find("+packed") != std::string::npos;
}

} // namespace

TEST(PackDiffuseAndMask, HoldsWhatEachTextureReadsAndRefusesWhatWouldChangeARead)
{
    fur::Image diffuse = furtest::patternedImage(3, 2, 4, 1u);
    for (std::size_t i = 3; i < diffuse.pixels.size(); i += 4)
        diffuse.pixels[i] = 1.0f;
    const fur::Image mask = furtest::patternedImage(3, 2, 1, 2u);
    const std::optional<fur::Image> p = fur::packDiffuseAndMask(diffuse, mask);
    ASSERT_TRUE(p);
    ASSERT_EQ(p->channels, 4);
    ASSERT_EQ(p->width, 3);
    ASSERT_EQ(p->height, 2);
    EXPECT_FALSE(p->highDynamicRange);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(p->at(x, y, c), diffuse.at(x, y, c));
            EXPECT_EQ(p->at(x, y, 3), mask.at(x, y));
        }
    // GL reads a one-channel diffuse as grey, a two-channel one as (r, g, 0);
    // a mask's red is its first channel whatever it has.
    const fur::Image grey = furtest::patternedImage(3, 2, 1, 3u);
    const fur::Image rg = furtest::patternedImage(3, 2, 2, 4u);
    const fur::Image rgbaMask = furtest::patternedImage(3, 2, 4, 5u);
    const std::optional<fur::Image> fromGrey = fur::packDiffuseAndMask(grey, rgbaMask);
    const std::optional<fur::Image> fromRg = fur::packDiffuseAndMask(rg, mask);
    ASSERT_TRUE(fromGrey && fromRg);
    EXPECT_EQ(fromGrey->at(2, 1, 0), grey.at(2, 1));
    EXPECT_EQ(fromGrey->at(2, 1, 1), grey.at(2, 1));
    EXPECT_EQ(fromGrey->at(2, 1, 2), grey.at(2, 1));
    EXPECT_EQ(fromGrey->at(2, 1, 3), rgbaMask.at(2, 1, 0));
    EXPECT_EQ(fromRg->at(1, 0, 0), rg.at(1, 0, 0));
    EXPECT_EQ(fromRg->at(1, 0, 1), rg.at(1, 0, 1));
    EXPECT_EQ(fromRg->at(1, 0, 2), 0.0f);
    // One texel not quite opaque: the shell's alpha is diffuse alpha x mask,
    // and filtered products are not products of filtered values.
    fur::Image translucent = diffuse;
    translucent.at(2, 1, 3) = 254.0f / 255.0f;
    EXPECT_FALSE(fur::packDiffuseAndMask(translucent, mask));
    EXPECT_FALSE(fur::packDiffuseAndMask(diffuse, furtest::patternedImage(3, 3, 1, 2u))); // another size
    fur::Image hdr = diffuse;
    hdr.highDynamicRange = true;
    EXPECT_FALSE(fur::packDiffuseAndMask(hdr, mask));
    fur::Image hdrMask = mask;
    hdrMask.highDynamicRange = true;
    EXPECT_FALSE(fur::packDiffuseAndMask(diffuse, hdrMask));
    EXPECT_FALSE(fur::packDiffuseAndMask(diffuse, fur::Image()));
    EXPECT_FALSE(fur::packDiffuseAndMask(fur::Image(), mask));
}

TEST_F(PackedTexels, EveryBuiltinPresetDrawsTheTwoReadsPixels)
{
    for (const fur::BuiltinPreset& builtin : fur::builtinPresets()) {
        SCOPED_TRACE(builtin.id);
        fur::Preset preset = *fur::findBuiltinPreset(builtin.id);
        load(preset);
        bool anyPacked = false;
        for (const bool mipmaps : {false, true}) {
            preset.textures.mipmaps = mipmaps;
            m_renderer->setPreset(preset); // toggled after the upload: the packed texture follows
            for (const fur::ReferenceView& view : fur::kReferenceViews)
                for (const int shells : {0, 3}) { // authored; fewer, grouped
                    SCOPED_TRACE(std::string(view.name) + " shells " + std::to_string(shells) +
                                 (mipmaps ? " mipmapped" : ""));
                    const Pair p = renderBoth(fur::referenceViewFrame(view, shells));
                    EXPECT_FALSE(packed(p.unpackedVariant)) << p.unpackedVariant;
                    EXPECT_EQ(p.drawn.pixels, p.unpacked.pixels);
                    // Shaped strands read the mask's green and elsewhere: never packed.
                    if (preset.strand.shaped()) {
                        EXPECT_FALSE(packed(p.drawnVariant)) << p.drawnVariant;
                    }
                    anyPacked = anyPacked || packed(p.drawnVariant);
                }
        }
        // The demo presets' diffuse is an opaque 256 x 256 generator's, like their mask.
        const bool demo = builtin.id == "leopard" || builtin.id == "cow" || builtin.id == "chick" ||
                          builtin.id == "timber-wolf" || builtin.id == "moss";
        if (demo) {
            EXPECT_TRUE(anyPacked);
        }
    }
}

TEST_F(PackedTexels, WhereAReadWouldChangeTheShellsReadTwoTextures)
{
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset);
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    const fur::MaterialTextures original = textures;
    ASSERT_TRUE(packed(renderBoth(f).drawnVariant));
    // A diffuse translucent somewhere: two reads, the pixels of the probe's.
    ASSERT_EQ(textures.diffuse.channels, 4);
    textures.diffuse.at(10, 20, 3) = 0.5f;
    m_renderer->setTextures(textures);
    Pair p = renderBoth(f);
    EXPECT_FALSE(packed(p.drawnVariant)) << p.drawnVariant;
    EXPECT_EQ(p.drawn.pixels, p.unpacked.pixels);
    // A mask of another size likewise.
    textures = original;
    textures.alpha = furtest::patternedImage(128, 128, 1, 7u);
    m_renderer->setTextures(textures);
    p = renderBoth(f);
    EXPECT_FALSE(packed(p.drawnVariant)) << p.drawnVariant;
    // A new mask of the diffuse's size packs again, and the packed texture
    // is the new one's: the same pixels as the two textures.
    textures.alpha = furtest::patternedImage(textures.diffuse.width, textures.diffuse.height, 1, 8u);
    m_renderer->setTextures(textures);
    p = renderBoth(f);
    EXPECT_TRUE(packed(p.drawnVariant)) << p.drawnVariant;
    EXPECT_EQ(p.drawn.pixels, p.unpacked.pixels);
    const fur::Image newMask = p.drawn;
    m_renderer->setTextures(original);
    EXPECT_NE(renderBoth(f).drawn.pixels, newMask.pixels);
}
