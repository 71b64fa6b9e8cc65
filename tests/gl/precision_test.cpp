// BlendPrecision::Float: shells blend in half float and the frame resolves
// into the 8-bit target with ordered dithering (issue 13, part 6).
#include <furtest/gl_fixture.hpp>

#include <fur/image/image_metrics.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

using furtest::GlTest;

namespace {

fur::FrameParams flat(double grey, fur::BlendPrecision precision)
{
    fur::FrameParams f;
    f.background = {grey, grey, grey, 1.0};
    f.precision = precision;
    return f;
}

std::set<int> levels(const fur::Image& image, int channel)
{
    std::set<int> out;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            out.insert(int(std::lround(image.at(x, y, channel) * 255.0f)));
    return out;
}

} // namespace

TEST_F(GlTest, FloatBlendingDithersAValueBetweenLevelsWithoutBias)
{
    // No mesh: the frame is the clear colour alone. 0.3 is 76.5 levels and
    // 0.7017 is 178.93: an 8-bit clear rounds every pixel the same way, the
    // dithered resolve mixes the two neighbouring levels in proportion.
    for (const double grey : {0.3, 0.7017}) {
        SCOPED_TRACE(grey);
        const fur::Image rounded = render(flat(grey, fur::BlendPrecision::Target), 64, 48);
        const fur::Image dithered = render(flat(grey, fur::BlendPrecision::Float), 64, 48);
        // What the half-float target holds of the value (0.3 is not a half).
        const double held =
            render(flat(grey, fur::BlendPrecision::Target), 8, 8, nullptr, fur::ColourFormat::Rgba16F)
                .at(0, 0, 0);
        const int below = int(std::floor(held * 255.0));
        EXPECT_EQ(levels(rounded, 0).size(), 1u);
        EXPECT_EQ(levels(dithered, 0), (std::set<int>{below, below + 1}));
        // 64x48 is 48 whole 8x8 tiles: the mean is the value to 1/128 of a level.
        EXPECT_NEAR(furtest::meanChannel(dithered, 0), held, 1.0 / (128.0 * 255.0));
        EXPECT_GT(std::abs(furtest::meanChannel(rounded, 0) - held), 0.05 / 255.0);
    }
}

TEST_F(GlTest, FloatBlendingResolvesIntoTheViewportOnly)
{
    fur::OffscreenFramebuffer fb(64, 48);
    m_renderer->render(flat(0.0, fur::BlendPrecision::Target), {fb.framebuffer(), 0, 0, 64, 48});
    // An 8x8-aligned viewport at (8, 16): its pattern is the one a frame of
    // its own would get, and nothing outside it changes.
    m_renderer->render(flat(0.3, fur::BlendPrecision::Float), {fb.framebuffer(), 8, 16, 32, 24});
    const fur::Image image = fb.read(); // top row first: GL rows 16..39 are image rows 8..31
    const fur::Image alone = render(flat(0.3, fur::BlendPrecision::Float), 32, 24);
    for (int y = 0; y < 48; ++y) {
        for (int x = 0; x < 64; ++x) {
            const bool inside = x >= 8 && x < 40 && y >= 8 && y < 32;
            const float expected = inside ? alone.at(x - 8, y - 8, 0) : 0.0f;
            ASSERT_EQ(image.at(x, y, 0), expected) << x << " " << y;
        }
    }
}

TEST_F(GlTest, FloatBlendingWithoutAClearBlendsOverWhatTheTargetHeld)
{
    fur::OffscreenFramebuffer fb(160, 90);
    fur::Renderer().render(flat(0.8, fur::BlendPrecision::Target),
                           {fb.framebuffer(), 0, 0, 160, 90}); // no mesh
    load(*fur::findBuiltinPreset("leopard"));
    fur::FrameParams f;
    f.clear = false;
    f.precision = fur::BlendPrecision::Float;
    m_renderer->render(f, {fb.framebuffer(), 0, 0, 160, 90});
    const fur::Image over = fb.read();
    EXPECT_FLOAT_EQ(over.at(0, 0, 0), std::round(0.8f * 255.0f) / 255.0f) << "the corner keeps its colour";
    f.clear = true;
    f.background = {0.8, 0.8, 0.8, 1.0};
    EXPECT_GE(fur::compareImages(over, render(f, 160, 90)).psnr, 45.0);
}

TEST_F(GlTest, FloatBlendingIntoAMultisampledTarget)
{
    load(*fur::findBuiltinPreset("leopard"));
    fur::FrameParams f;
    f.timeSeconds = 0.3;
    fur::OffscreenFramebuffer ms8(320, 180, 4), msFloat(320, 180, 4);
    m_renderer->render(f, {ms8.framebuffer(), 0, 0, 320, 180});
    f.precision = fur::BlendPrecision::Float;
    m_renderer->render(f, {msFloat.framebuffer(), 0, 0, 320, 180});
    const fur::Image a = ms8.read(), b = msFloat.read();
    const double psnr = fur::compareImages(a, b).psnr;
    std::cout << "[ precision] 4x MSAA, float blending against 8-bit: " << psnr << " dB\n";
    EXPECT_GE(psnr, 40.0);
    EXPECT_NE(a.pixels, b.pixels);
}

class FloatConvergence : public GlTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(FloatConvergence, ErrorFallsWithEveryShellCountUpTo256)
{
    fur::Preset preset = *fur::findBuiltinPreset(GetParam());
    preset.shells.opacityCorrection = true;
    load(preset);
    fur::FrameParams f;
    f.model = fur::turntable(0.5);
    f.timeSeconds = 0.3;
    f.shellCount = 256;
    // The converged fur: 256 shells blended and read back in half float.
    const fur::Image converged = render(f, 320, 180, nullptr, fur::ColourFormat::Rgba16F);
    double previous = 0.0, rounded256 = 0.0, roundedBest = 0.0;
    for (int m : {2, 4, 8, 16, 32, 64, 128, 256}) {
        f.shellCount = m;
        f.precision = fur::BlendPrecision::Float;
        const double dithered = fur::compareImages(render(f, 320, 180), converged).psnr;
        f.precision = fur::BlendPrecision::Target;
        const double rounded = fur::compareImages(render(f, 320, 180), converged).psnr;
        std::cout << "[ precision] " << GetParam() << " " << m << " shells: float " << dithered
                  << " dB, 8-bit " << rounded << " dB\n";
        EXPECT_GT(dithered, previous) << m << " shells";
        previous = dithered;
        roundedBest = std::max(roundedBest, rounded);
        rounded256 = rounded;
    }
    // At 256 only the resolve is left (dither and half-float rounding: 54.6 dB
    // for every preset here). The 8-bit target rounds each shell's blend and
    // ends lower, after a best between 16 and 32 shells.
    EXPECT_GT(previous, 50.0);
    EXPECT_GT(previous, rounded256);
    std::cout << "[ precision] " << GetParam() << ": 8-bit best " << roundedBest << " dB, at 256 "
              << rounded256 << " dB\n";
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, FloatConvergence, furtest::kBuiltinPresetIds, furtest::PresetIdName());
