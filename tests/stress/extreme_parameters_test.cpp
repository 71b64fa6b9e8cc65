// Parameters at the edges of what the preset validator allows: every
// output value finite (half-float target), inside [0, 1] (the shader clamps),
// and the look the parameter asks for.
#include <furtest/stress_support.hpp>

#include <fur/reference/reference_renderer.hpp>

#include <string>
#include <utility>

namespace {

class Extreme : public furtest::GlTest {
protected:
    fur::Image draw(const fur::Preset& p, int shellCount = 0)
    {
        load(p);
        fur::FrameParams f;
        f.model = fur::turntable(0.4);
        f.timeSeconds = 0.6;
        f.shellCount = shellCount;
        return render(f, 320, 180, &m_stats, fur::ColourFormat::Rgba16F);
    }
    static void expectFiniteUnit(const fur::Image& image, const std::string& what)
    {
        EXPECT_EQ(furtest::nonFinite(image), 0) << what;
        for (float v : image.pixels)
            ASSERT_TRUE(v >= 0.0f && v <= 1.0f) << what << ": " << v;
    }
    fur::FrameStats m_stats;
};

TEST_F(Extreme, LayerCountsAtBothEnds)
{
    fur::Preset p = fur::defaultPreset();
    p.shells.layers = fur::limits::kMinLayers;
    expectFiniteUnit(draw(p), "1 layer");
    EXPECT_EQ(m_stats.shellsDrawn, 1);
    p.shells.layers = fur::limits::kMaxLayers;
    const fur::Image many = draw(p);
    expectFiniteUnit(many, "256 layers");
    EXPECT_EQ(m_stats.shellsDrawn + m_stats.shellsTrimmed, 256);
    furtest::report("layers 1 and 256",
                    "finite, in [0,1]; 256 layers: " + std::to_string(m_stats.shellsDrawn) + " drawn, " +
                        std::to_string(m_stats.shellsTrimmed) + " trimmed");
}

TEST_F(Extreme, ThicknessAtBothEnds)
{
    fur::Preset p = fur::defaultPreset();
    p.shells.thickness = fur::limits::kThickness.min;
    const fur::Image thin = draw(p);
    expectFiniteUnit(thin, "thickness 1e-6");
    p.shells.thickness = fur::limits::kThickness.max; // 20 shells x 1e4: fur 2e5 units long
    const fur::Image thick = draw(p);
    expectFiniteUnit(thick, "thickness 1e4");
    EXPECT_FALSE(m_stats.culled);
    furtest::report("thickness 1e-6 and 1e4", "finite, in [0,1]");
}

TEST_F(Extreme, StiffnessZeroAndAlphaOneWithOpacityCorrection)
{
    fur::Preset p = fur::defaultPreset();
    p.wind.stiffness = 0.0; // pow(0, 0) for the innermost shell
    p.wind.waveScale = 2.0;
    expectFiniteUnit(draw(p), "stiffness 0");
    // Alpha exactly 1 everywhere, drawn with more shells than authored (the
    // power: 1 - (1 - 1)^(20/40) = 1 - pow(0, 0.5), no NaN) and with fewer
    // (7 grouped shells compositing alpha-1 shells).
    p.ramp = fur::ColourRamp::twoStop({0.5, 0.3, 0.1, 1.0}, {0.9, 0.8, 0.6, 1.0});
    p.shells.opacityCorrection = true;
    std::string figures;
    for (const auto& [shells, variant] : {std::pair{40, "+correction"}, std::pair{7, "+groups"}}) {
        SCOPED_TRACE(shells);
        const fur::Image corrected = draw(p, shells);
        expectFiniteUnit(corrected, "alpha 1, M = " + std::to_string(shells) + " of N = 20");
        EXPECT_NE(m_stats.variant.find(variant), std::string::npos) << m_stats.variant;
        // Matches the CPU reference (which does the same maths in double).
        load(p);
        fur::FrameParams f;
        f.model = fur::turntable(0.4);
        f.timeSeconds = 0.6;
        f.shellCount = shells;
        const fur::Image gpu = render(f, 160, 90);
        const fur::Image cpu = fur::renderReference(p, fur::makeRoundedBox(),
                                                    fur::loadMaterialTextures(p.textures, ""), f, 160, 90);
        const double db = furtest::psnr(gpu, cpu);
        figures +=
            (figures.empty() ? "" : ", ") + std::to_string(shells) + " shells " + furtest::decibels(db);
        EXPECT_GE(db, 40.0);
    }
    furtest::report("stiffness 0; alpha 1 with opacity correction at 40 and 7 of 20 shells",
                    "finite; GPU vs reference " + figures);
}

TEST_F(Extreme, CoincidentStopsAndValuesFarAboveOne)
{
    fur::Preset p = fur::defaultPreset();
    p.textures.diffuse = {};
    p.wind.waveScale = 0.0;
    p.ramp.stops = {{0.0, {0.2, 0.2, 0.2, 1.0}},
                    {0.5, {0.2, 0.2, 0.2, 1.0}},
                    {0.5, {1.0, 0.0, 0.0, 1.0}},
                    {0.5, {0.0, 0.0, 1.0, 0.5}},
                    {1.0, {0.0, 0.0, 1.0, 0.0}}};
    const fur::Image coincident = draw(p);
    expectFiniteUnit(coincident, "three stops at 0.5");
    // Every stop at the brightest (and the darkest) value the validator
    // allows, alpha kept: clamped in the output.
    const auto allStopsAt = [&p](double value) {
        fur::Preset q = p;
        for (fur::ColourStop& s : q.ramp.stops)
            s.rgba = {value, value, value, s.rgba.a};
        return q;
    };
    const fur::Image white = draw(allStopsAt(fur::limits::kColourValue.max));
    expectFiniteUnit(white, "ramp values 16");
    EXPECT_GT(furtest::meanChannel(white, 0), furtest::meanChannel(coincident, 0));
    const fur::Image black = draw(allStopsAt(fur::limits::kColourValue.min));
    expectFiniteUnit(black, "ramp values -16");
    furtest::report("coincident ramp stops; ramp values 16 and -16",
                    "finite, in [0,1]; mean red " + std::to_string(furtest::meanChannel(black, 0)) + " / " +
                        std::to_string(furtest::meanChannel(coincident, 0)) + " / " +
                        std::to_string(furtest::meanChannel(white, 0)) + " for -16 / authored / 16");
}

} // namespace
