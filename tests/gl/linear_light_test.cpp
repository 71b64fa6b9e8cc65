// Linear light (docs/shading.md, "Linear light"): a lit preset's colours
// decoded from sRGB where they enter, the frame encoded at the resolve,
// worked out by hand on an opaque plane; the background and a held colour
// come out as they went in; unlit presets untouched. (Every lit test
// against the CPU reference checks the rest: the reference decodes and
// encodes by its own code.)

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/colour_space.hpp>
#include <fur/image/image_io.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/offscreen.hpp>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using furtest::GlTest;

namespace {

class LinearLight : public GlTest {
protected:
    furtest::TempDir m_dir;

    // A constant grey diffuse of `level`/255 as a PNG.
    std::string greyFile(int level)
    {
        fur::Image grey(8, 8, 3);
        for (float& v : grey.pixels)
            v = float(level) / 255.0f;
        const std::string path = m_dir.file("grey" + std::to_string(level) + ".png");
        fur::writePng(grey, path);
        return path;
    }
};

// One world light at 30 degrees above the plane (n.l = 1/2), no ambient.
fur::Stage halfLight(const glm::dvec3& colour)
{
    fur::Stage s;
    s.lights = {{30.0, 30.0, colour, 1.0, fur::LightSpace::World}};
    s.ambient.kind = fur::AmbientKind::None;
    return s;
}

glm::dvec3 centre(const fur::Image& image)
{
    const int x = image.width / 2, y = image.height / 2;
    return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

} // namespace

TEST_F(LinearLight, AGreyAtHalfTheLightShowsItsDecodedLambertEncoded)
{
    const fur::Mesh plane = fur::makePlane();
    fur::Preset p = furtest::matteLitMoss();
    const fur::FrameParams base = furtest::orbitFramed(p, plane.bounds(), glm::dvec3(0, 0, 1), 1.0, 0.3, 1.2);

    // The diffuse's grey 128/255 decodes to 0.2159; half of it, 0.1079,
    // encodes to 0.3622 (the encoded arithmetic gave 0.2510). Read as
    // linear values: half of 0.5020, 0.2510, encodes to 0.5388.
    p.textures.diffuse = fur::TextureSlot::fromFile(greyFile(128));
    fur::FrameParams f = base;
    f.shellCount = 8;
    f.stage = halfLight(glm::dvec3(1.0));
    load(p, plane);
    fur::FrameStats stats;
    const double decoded = fur::linearToSrgb(fur::srgbToLinear(128.0 / 255.0) * 0.5);
    const glm::dvec3 srgb = centre(render(f, 64, 64, &stats));
    EXPECT_TRUE(stats.floatBlended);
    p.textures.diffuse.colourSpace = fur::ColourSpace::Linear;
    load(p, plane);
    const double asStored = fur::linearToSrgb(128.0 / 255.0 * 0.5);
    const glm::dvec3 linear = centre(render(f, 64, 64));
    std::cout << "[ measure  ] grey 128 at n.l 1/2: " << srgb.g * 255.0 << "/255 (by hand " << decoded * 255.0
              << "), read as linear " << linear.g * 255.0 << "/255 (by hand " << asStored * 255.0 << ")\n";
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(srgb[c], decoded, 1.5 / 255.0);
        EXPECT_NEAR(linear[c], asStored, 1.5 / 255.0);
    }

    // The ramp's colour and the light's are decoded alike: a ramp of
    // (0.5, 1, 1) under a light of (1, 0.5, 1) shows red and green at
    // encode(decode(0.5) / 2) = 0.3608 and blue at encode(1/2) = 0.7354.
    p = furtest::matteLitMoss();
    p.ramp.stops = {{0.0, {0.5, 1.0, 1.0, 1.0}}};
    f.stage = halfLight({1.0, 0.5, 1.0});
    load(p, plane);
    const glm::dvec3 tinted = centre(render(f, 64, 64));
    const double half = fur::linearToSrgb(fur::srgbToLinear(0.5) * 0.5);
    EXPECT_NEAR(tinted.r, half, 1.5 / 255.0);
    EXPECT_NEAR(tinted.g, half, 1.5 / 255.0);
    EXPECT_NEAR(tinted.b, fur::linearToSrgb(0.5), 1.5 / 255.0);
}

TEST_F(LinearLight, TheBackgroundAndWhatAFrameBlendsOverComeOutAsTheyWentIn)
{
    const fur::Preset silky = *fur::findBuiltinPreset("silky-fur");
    const fur::Mesh sphere = fur::makeUvSphere();
    load(silky, sphere);
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    f.background = {0.3, 0.55, 0.8, 1.0};
    const int w = 96, h = 96;
    const fur::Image cleared = render(f, w, h);
    // The corner is background: cleared to its decoded value, encoded back.
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(cleared.at(0, 0, c), f.background[c], 1.0 / 255.0) << c;

    // The same frame blended over a target that holds the background: the
    // held colour is decoded before the fur blends over it, so the frame
    // is the cleared one, within the dither's level.
    fur::OffscreenFramebuffer fb(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fb.framebuffer());
    glViewport(0, 0, w, h);
    glClearColor(float(f.background.r), float(f.background.g), float(f.background.b), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    fur::FrameParams over = f;
    over.clear = false;
    m_renderer->render(over, {fb.framebuffer(), 0, 0, w, h});
    const double difference = furtest::maxAbsDifference(cleared, fb.read());
    std::cout << "[ measure  ] a lit frame over its background against the cleared one: "
              << difference * 255.0 << "/255\n";
    EXPECT_LE(difference, 1.5 / 255.0);
}

TEST_F(LinearLight, AnUnlitPresetIsNeitherDecodedNorBlendedInFloat)
{
    // The original demo has no colour management: an unlit frame is drawn
    // straight into its target, its diffuse read as stored whatever the
    // slot's colour space says.
    fur::Preset leopard = *fur::findBuiltinPreset("leopard");
    const fur::Mesh sphere = fur::makeUvSphere();
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    load(leopard, sphere);
    fur::FrameStats stats;
    const fur::Image srgb = render(f, 128, 128, &stats);
    EXPECT_FALSE(stats.floatBlended);
    leopard.textures.diffuse.colourSpace = fur::ColourSpace::Linear;
    load(leopard, sphere);
    EXPECT_EQ(render(f, 128, 128).pixels, srgb.pixels);
}
