// Long sessions: the animation clock after an hour, a day, a year and 1e9 s
// gives the frame of the same phase near t = 0. Time stays in double on the
// CPU and is wrapped to phases before it reaches a shader (docs/design.md, "Numerical stability").
#include <furtest/stress_support.hpp>

#include <fur/reference/reference_renderer.hpp>

#include <cmath>

namespace {

class LongSession : public furtest::GlTest {
protected:
    // Periods that divide every session length below exactly, so t and
    // T + t have the same wave and gust phase.
    static fur::Preset windyPreset()
    {
        fur::Preset p = furtest::withDirectionalWind();
        p.wind.waveScale = 2.0;
        p.wind.wavePeriod = 2.0;
        p.wind.gustPeriod = 8.0;
        return p;
    }
    static fur::FrameParams at(double t)
    {
        fur::FrameParams f;
        f.model = fur::turntable(0.4);
        f.timeSeconds = t;
        return f;
    }
};

constexpr double kSessions[] = {3600.0, 86400.0, 365.0 * 86400.0, 1e9};
constexpr const char* kSessionNames[] = {"1 hour", "1 day", "1 year", "1e9 s"};

TEST_F(LongSession, GpuFrameAfterHoursDaysAndYearsMatchesTheFirstMinute)
{
    load(windyPreset());
    const double t0 = 0.37;
    const fur::Image first = render(at(t0), 320, 180);
    // The wind really moves at this size (otherwise the test proves nothing).
    ASSERT_GT(furtest::maxAbsDifference(first, render(at(t0 + 0.5), 320, 180)), 0.1);
    for (std::size_t i = 0; i < std::size(kSessions); ++i) {
        const fur::Image later = render(at(kSessions[i] + t0), 320, 180);
        const double db = furtest::psnr(later, first);
        furtest::report(std::string("GPU frame at ") + kSessionNames[i] + " + 0.37 s vs 0.37 s",
                        furtest::decibels(db) + ", max difference " +
                            std::to_string(int(std::lround(furtest::maxAbsDifference(later, first) * 255))) +
                            "/255");
        EXPECT_GE(db, 60.0) << kSessionNames[i];
    }
}

TEST_F(LongSession, ReferenceFrameAfterAYearAnd1e9SecondsMatchesTheFirstMinute)
{
    const fur::Preset p = windyPreset();
    const fur::MaterialTextures textures = fur::loadMaterialTextures(p.textures, "");
    const fur::Mesh box = fur::makeRoundedBox();
    const fur::Image first = fur::renderReference(p, box, textures, at(0.37), 160, 90);
    for (std::size_t i = 2; i < std::size(kSessions); ++i) {
        const fur::Image later = fur::renderReference(p, box, textures, at(kSessions[i] + 0.37), 160, 90);
        const double db = furtest::psnr(later, first);
        furtest::report(std::string("CPU reference at ") + kSessionNames[i] + " + 0.37 s vs 0.37 s",
                        furtest::decibels(db));
        EXPECT_GE(db, 60.0) << kSessionNames[i];
    }
}

} // namespace
