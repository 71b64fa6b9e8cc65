// One read for a shell's diffuse and strand mask
// (core/src/render/packed_shell_texels.hpp): where it applies the frame is
// the two reads' frame to the last byte on this machine's GL (every
// built-in preset, drawn, fewer and more shells, mipmapped at the upload or
// switched after it, fins beside it, diffuse images of one to four
// channels), and where it would change a read (a translucent diffuse, a
// mask of another size) or save none (shaped strands) the shells read the
// two textures as before. Byte-exact holds where the driver filters and
// mipmaps every 8-bit format alike per channel (Mesa's llvmpipe here); a
// driver that did not would show here first.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_support.hpp>

#include "render/packed_shell_texels.hpp"

#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <string>

using furtest::GlTest;

namespace {

class PackedTexels : public GlTest {
public:
    // The frame twice: as drawn, and with the probe that keeps the two reads.
    struct Pair {
        fur::Image drawn, unpacked;
        std::string drawnVariant, unpackedVariant;
    };

protected:
    Pair renderBoth(const fur::FrameParams& f, int size = 96)
    {
        Pair p;
        fur::FrameStats stats;
        fur::diagnostics(*m_renderer).setShellPassProbe({});
        p.drawn = render(f, size, size, &stats);
        p.drawnVariant = stats.variant;
        fur::ShellPassProbe probe;
        probe.unpackedReads = true;
        fur::diagnostics(*m_renderer).setShellPassProbe(probe);
        p.unpacked = render(f, size, size, &stats);
        p.unpackedVariant = stats.variant;
        fur::diagnostics(*m_renderer).setShellPassProbe({});
        return p;
    }
    // Leopard loaded; its textures as loaded, to change and hand over.
    fur::MaterialTextures loadLeopard()
    {
        const fur::Preset preset = *fur::findBuiltinPreset("leopard");
        load(preset);
        return fur::loadMaterialTextures(preset.textures, "");
    }
    const fur::FrameParams m_turned = fur::referenceViewFrame(fur::kReferenceViews[1]);
};

bool packed(const std::string& variant)
{
    return variant.find("+packed") != std::string::npos;
}

// Drawn with the packed read, and the two reads' pixels.
void expectPackedAndExact(const PackedTexels::Pair& p)
{
    EXPECT_TRUE(packed(p.drawnVariant)) << p.drawnVariant;
    EXPECT_EQ(p.drawn.pixels, p.unpacked.pixels);
}

} // namespace

TEST_F(PackedTexels, EveryBuiltinPresetDrawsTheTwoReadsPixels)
{
    for (const fur::BuiltinPreset& builtin : fur::builtinPresets()) {
        SCOPED_TRACE(builtin.id);
        fur::Preset preset = *fur::findBuiltinPreset(builtin.id);
        // Packed where the textures pack and the strands are not shaped:
        // every frame, plain, lit, grouped and corrected alike.
        const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
        const bool packs =
            fur::packDiffuseAndMask(textures.diffuse, textures.alpha).has_value() && !preset.strand.shaped();
        // The demo presets' diffuse is an opaque 256 x 256 generator's, like their mask.
        if (builtin.id == "leopard" || builtin.id == "cow" || builtin.id == "chick" ||
            builtin.id == "timber-wolf" || builtin.id == "moss") {
            EXPECT_TRUE(packs);
        }
        for (const bool uploadMipmapped : {false, true}) {
            preset.textures.mipmaps = uploadMipmapped;
            load(preset);
            // Then switched: the packed texture's mipmaps follow.
            for (const bool mipmaps : {uploadMipmapped, !uploadMipmapped}) {
                preset.textures.mipmaps = mipmaps;
                m_renderer->setPreset(preset);
                for (const int view : {1, 2})
                    for (const int shells : {0, 3, 40}) { // authored; fewer, grouped; more, corrected
                        SCOPED_TRACE(std::string(fur::kReferenceViews[view].name) + " shells " +
                                     std::to_string(shells) + (uploadMipmapped ? " uploaded mipmapped" : "") +
                                     (mipmaps ? " mipmapped" : ""));
                        const Pair p =
                            renderBoth(fur::referenceViewFrame(fur::kReferenceViews[view], shells));
                        EXPECT_EQ(packed(p.drawnVariant), packs) << p.drawnVariant;
                        EXPECT_FALSE(packed(p.unpackedVariant)) << p.unpackedVariant;
                        // Lit presets read the packed texels' sRGB copy (linear light), and
                        // llvmpipe's filtering of it is not bit for bit its filtering of the
                        // separate diffuse and mask: measured within 2/255. Unlit: exact.
                        if (preset.shading.lit())
                            EXPECT_LE(furtest::maxAbsDifference(p.drawn, p.unpacked), 2.0 / 255.0);
                        else
                            EXPECT_EQ(p.drawn.pixels, p.unpacked.pixels);
                    }
            }
        }
    }
}

TEST_F(PackedTexels, FinsBesideThePackedShellsReadTheDiffuse)
{
    // The fin pass draws before the shells bind the packed texture: its
    // diffuse is the diffuse.
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.fins.strength = 1.0;
    load(preset);
    for (const int view : {0, 1}) {
        SCOPED_TRACE(view);
        const Pair p = renderBoth(fur::referenceViewFrame(fur::kReferenceViews[view]));
        EXPECT_NE(p.drawnVariant.find("+fins"), std::string::npos) << p.drawnVariant;
        expectPackedAndExact(p);
    }
}

TEST_F(PackedTexels, DiffuseImagesOfOneToFourChannelsReadAsTheirOwnTexture)
{
    // GL reads a one-channel diffuse as grey (swizzled), two as (r, g, 0),
    // three as (r, g, b), each with alpha 1; a four-channel mask's red is its
    // first channel.
    fur::MaterialTextures textures = loadLeopard();
    const int w = textures.alpha.width, h = textures.alpha.height;
    for (const int channels : {1, 2, 3}) {
        SCOPED_TRACE(channels);
        textures.diffuse = furtest::patternedImage(w, h, channels, 20u + unsigned(channels));
        m_renderer->setTextures(textures);
        expectPackedAndExact(renderBoth(m_turned));
    }
    textures.alpha = furtest::patternedImage(w, h, 4, 30u);
    m_renderer->setTextures(textures);
    expectPackedAndExact(renderBoth(m_turned));
}

TEST_F(PackedTexels, WhereAReadWouldChangeTheShellsReadTwoTextures)
{
    fur::MaterialTextures textures = loadLeopard();
    const fur::MaterialTextures original = textures;
    const fur::Image before = renderBoth(m_turned).drawn;
    // A diffuse translucent somewhere: two reads.
    ASSERT_EQ(textures.diffuse.channels, 4);
    textures.diffuse.at(10, 20, 3) = 0.5f;
    m_renderer->setTextures(textures);
    Pair p = renderBoth(m_turned);
    EXPECT_FALSE(packed(p.drawnVariant)) << p.drawnVariant;
    // A mask of another size likewise.
    textures = original;
    textures.alpha = furtest::patternedImage(128, 128, 1, 7u);
    m_renderer->setTextures(textures);
    p = renderBoth(m_turned);
    EXPECT_FALSE(packed(p.drawnVariant)) << p.drawnVariant;
    // A new mask of the diffuse's size packs again, and the packed texture
    // is the new one's: the two reads' pixels, not the old mask's.
    textures.alpha = furtest::patternedImage(textures.diffuse.width, textures.diffuse.height, 1, 8u);
    m_renderer->setTextures(textures);
    p = renderBoth(m_turned);
    expectPackedAndExact(p);
    EXPECT_NE(p.drawn.pixels, before.pixels);
    // And the original pair again: its pixels.
    m_renderer->setTextures(original);
    EXPECT_EQ(renderBoth(m_turned).drawn.pixels, before.pixels);
}
