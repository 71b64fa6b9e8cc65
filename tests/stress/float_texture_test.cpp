// Float textures (EXR, HDR) with values above 1, negative values, NaN and
// infinities follow one documented rule (fur/image_io.hpp): NaN -> 0,
// +-infinity -> +-65504, masks never below 0, everything else kept; the
// renders stay finite and match the CPU reference.
#include <furtest/stress_support.hpp>

#include <furtest/test_support.hpp>

#include <fur/image/image_io.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <cmath>
#include <limits>

namespace {

class FloatTextures : public furtest::GlTest {};

// 8x8 RGBA; rows of 4.0 (brighter than white), -2.0, NaN and +infinity
// in the red and alpha channels, the rest mid grey.
fur::Image wildTexels()
{
    fur::Image image(8, 8, 4);
    image.highDynamicRange = true;
    const float values[] = {4.0f,
                            -2.0f,
                            std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(),
                            0.5f,
                            0.5f,
                            0.5f,
                            0.5f};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            image.at(x, y, 0) = values[y];
            image.at(x, y, 1) = 0.5f;
            image.at(x, y, 2) = 0.5f;
            image.at(x, y, 3) = values[(y + x) % 8];
        }
    return image;
}

TEST_F(FloatTextures, NonFiniteAndOutOfRangeTexelsFollowTheRule)
{
    furtest::TempDir dir;
    const std::string exr = dir.file("wild.exr");
    fur::writeImage(wildTexels(), exr);

    const fur::LoadedImage diffuse = fur::loadDiffuseMap(exr);
    ASSERT_TRUE(diffuse.image.highDynamicRange);
    EXPECT_EQ(diffuse.image.at(0, 0, 0), 4.0f);  // above 1 kept
    EXPECT_EQ(diffuse.image.at(0, 1, 0), -2.0f); // negative kept in a diffuse map
    EXPECT_EQ(diffuse.image.at(0, 2, 0), 0.0f);  // NaN -> 0
    EXPECT_EQ(diffuse.image.at(0, 3, 0), 65504.0f);
    EXPECT_EQ(furtest::nonFinite(diffuse.image), 0);
    ASSERT_FALSE(diffuse.warnings.empty());
    EXPECT_NE(diffuse.warnings.front().find("NaN values set to 0"), std::string::npos)
        << diffuse.warnings.front();

    const fur::LoadedImage mask = fur::loadMaskMap(exr, fur::MaskChannel::Red);
    EXPECT_EQ(mask.image.at(0, 0), 4.0f);
    EXPECT_EQ(mask.image.at(0, 1), 0.0f); // masks never below 0
    EXPECT_EQ(mask.image.at(0, 2), 0.0f);
    EXPECT_EQ(mask.image.at(0, 3), 65504.0f);

    // Rendered as diffuse, alpha and length maps at once.
    fur::Preset p = fur::defaultPreset();
    p.textures.diffuse = fur::TextureSlot::fromFile(exr);
    p.textures.alpha = fur::TextureSlot::fromFile(exr);
    p.textures.alpha.channel = fur::MaskChannel::Alpha;
    p.textures.length = fur::TextureSlot::fromFile(exr);
    p.textures.length.channel = fur::MaskChannel::Green; // 0.5: half-length fur
    p.length.source = fur::LengthSource::Texture;
    p.wind.waveScale = 0.0;
    const fur::MaterialTextures textures = fur::loadMaterialTextures(p.textures, "");
    m_renderer->setPreset(p);
    m_renderer->setMesh(fur::makeRoundedBox());
    m_renderer->setTextures(textures);
    fur::FrameParams f;
    f.model = fur::turntable(0.4);
    const fur::Image half = render(f, 320, 180, nullptr, fur::ColourFormat::Rgba16F);
    EXPECT_EQ(furtest::nonFinite(half), 0);
    for (float v : half.pixels)
        ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << v;
    const fur::Image gpu = render(f, 160, 90);
    const fur::Image cpu = fur::renderReference(p, fur::makeRoundedBox(), textures, f, 160, 90);
    const double db = furtest::psnr(gpu, cpu);
    furtest::report("EXR with 4.0, -2.0, NaN and +inf texels as diffuse, alpha and length maps",
                    "0 non-finite output values; GPU vs reference " + furtest::decibels(db));
    EXPECT_GE(db, 40.0);
}

} // namespace
