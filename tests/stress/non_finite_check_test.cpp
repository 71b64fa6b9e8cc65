// The stress tests' check that a shader computes nothing non-finite. Their
// images cannot show it: fur.frag clamps its output to [0, 1] and GLSL leaves
// clamp of NaN undefined (llvmpipe returns a bound), so a NaN passes any
// range or finiteness check of a frame. Every render() of this binary is
// therefore drawn again with fur::ShaderChecks::flagNonFinite, which
// shows only the fragments not finite before the clamp; the tests here show
// the check sees a NaN the shader makes.

#include <furtest/gl_fixture.hpp>
#include <furtest/stress_support.hpp>

#include <fur/preset/builtin_presets.hpp>
#include <fur/render/camera.hpp>

#include <gtest/gtest.h>

#include <iostream>

namespace {

// Every render of the stress tests is checked (furtest::GlTest::render).
class CheckEveryRender : public ::testing::Environment {
public:
    void SetUp() override { furtest::GlTest::s_checkEveryRender = true; }
};
const ::testing::Environment* const kCheckEveryRender =
    ::testing::AddGlobalTestEnvironment(new CheckEveryRender);

class NonFiniteCheck : public furtest::GlTest {};

} // namespace

TEST_F(NonFiniteCheck, AFiniteFrameShowsNoFlaggedFragment)
{
    load(*fur::findBuiltinPreset("leopard"));
    fur::FrameParams f;
    f.model = fur::turntable(0.4);
    f.timeSeconds = 0.6;
    EXPECT_EQ(nonFiniteFragments(f), 0);
}

// The mutation: a NaN made at run time in every fragment's green. The
// clamped frame cannot show it (counted here, not asserted: what clamp does
// with NaN is the driver's); the check sees every fur fragment.
TEST_F(NonFiniteCheck, ANaNTheShaderMakesIsSeenThoughTheClampHidesIt)
{
    const bool wasChecking = s_checkEveryRender;
    s_checkEveryRender = false; // this test's own count, not the blanket check
    load(*fur::findBuiltinPreset("leopard"));
    fur::FrameParams f;
    f.model = fur::turntable(0.4);
    const fur::Image clean = render(f, 320, 180, nullptr, fur::ColourFormat::Rgba16F);
    fur::diagnostics(*m_renderer).setShaderChecks({false, true});
    const fur::Image mutated = render(f, 320, 180, nullptr, fur::ColourFormat::Rgba16F);
    std::cout
        << "[ nan      ] with a NaN in the shader: " << furtest::nonFinite(mutated)
        << " non-finite values in the clamped half-float frame, its largest difference to the clean frame " <<
        [&] {
            double d = 0.0;
            for (std::size_t i = 0; i < clean.pixels.size(); ++i)
                d = std::max(d, double(std::abs(clean.pixels[i] - mutated.pixels[i])));
            return d;
        }()
        << "\n";
    fur::diagnostics(*m_renderer).setShaderChecks({true, true});
    fur::OffscreenFramebuffer fb(320, 180, 0, fur::ColourFormat::Rgba8);
    m_renderer->render(f, {fb.framebuffer(), 0, 0, 320, 180});
    const long long flagged = flaggedPixels(fb.read());
    std::cout << "[ nan      ] flagged fragments: " << flagged << " of " << 320 * 180 << " pixels\n";
    // The box and its fur cover about a third of the frame: far more than a few stray pixels.
    EXPECT_GT(flagged, 320 * 180 / 10);
    s_checkEveryRender = wasChecking;
}
