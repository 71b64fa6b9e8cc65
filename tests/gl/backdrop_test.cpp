// The environment as the lit frame's backdrop (docs/shading.md, "The
// environment as backdrop"): where each pixel's ray points in the image,
// turned with the environment's rotation; against the CPU reference, and
// nothing drawn or uploaded for a frame that shows the colour.

#include <furtest/gl_fixture.hpp>

#include <fur/image/colour_space.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/lighting/stage.hpp>
#include <fur/lighting/stage_io.hpp>
#include <fur/reference/reference_renderer.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <numbers>

using furtest::GlTest;

namespace {

constexpr double kPi = std::numbers::pi;

// An environment whose colour says where it is: red the azimuth (u), green
// the polar angle (v), blue 0.25; within [0, 1] so no frame clips.
fur::Image coordinateEnvironment(int width)
{
    fur::Image env(width, width / 2, 3);
    env.highDynamicRange = true;
    for (int y = 0; y < env.height; ++y)
        for (int x = 0; x < env.width; ++x) {
            env.at(x, y, 0) = float((x + 0.5) / env.width);
            env.at(x, y, 1) = float((y + 0.5) / env.height);
            env.at(x, y, 2) = 0.25f;
        }
    return env;
}

// A stage with `env` as its environment, shown behind the fur.
fur::Stage environmentStage(const fur::Image& env, fur::Backdrop backdrop, double rotation)
{
    fur::Stage s = fur::defaultStage();
    s.ambient = {};
    s.ambient.kind = fur::AmbientKind::Environment;
    s.ambient.environmentFile = "made-by-the-test.exr";
    s.ambient.environment = fur::irradianceFromEquirectangular(env);
    s.ambient.environmentLinear = s.ambient.environment; // radiance, linear already
    s.ambient.picture = std::make_shared<const fur::EnvironmentPicture>(fur::environmentPicture(env));
    s.ambient.rotationDegrees = rotation;
    s.ambient.intensity = 0.8;
    s.backdrop = backdrop;
    return s;
}

} // namespace

TEST_F(GlTest, TheBackdropShowsWhereEachRayPointsTurnedByTheRotation)
{
    // Worked by hand: the view's centre ray runs from the eye to the
    // target; the pixel there shows the texel of that direction turned
    // back by the rotation (u = azimuth / 360 degrees, v = polar angle /
    // 180 degrees), times the ambient's intensity. The centre pixel is on
    // the fur, so the view looks past the model at the demo's sphere.
    const fur::Preset silky = *fur::findBuiltinPreset("silky-fur");
    load(silky, fur::makeUvSphere());
    const fur::Image env = coordinateEnvironment(512);
    for (const double rotation : {0.0, 90.0, -135.0}) {
        SCOPED_TRACE(rotation);
        fur::FrameParams f;
        f.camera.eye = {190.0, 0.0, 270.0};
        f.camera.target = {190.0 - 330.0, 0.0, 270.0 + 60.0}; // away from the model
        f.camera.up = {0.0, 0.0, 1.0};
        f.stage = environmentStage(env, fur::Backdrop::Environment, rotation);
        fur::FrameStats stats;
        const fur::Image image = render(f, 64, 64, &stats);
        EXPECT_TRUE(stats.culled); // nothing of the fur is in view; the backdrop still is
        const glm::dvec3 d = glm::normalize(f.camera.target - f.camera.eye);
        const double azimuth = std::atan2(d.y, d.x) - rotation * kPi / 180.0;
        const double u = std::fmod(-azimuth / (2.0 * kPi) + 2.0, 1.0); // clockwise seen from above
        const double v = std::acos(d.z) / kPi;
        // The centre of a 64-pixel frame falls between four pixels: their mean.
        double red = 0.0, green = 0.0, blue = 0.0;
        for (const int y : {31, 32})
            for (const int x : {31, 32}) {
                red += image.at(x, y, 0) / 4.0;
                green += image.at(x, y, 1) / 4.0;
                blue += image.at(x, y, 2) / 4.0;
            }
        // Lit fur's frame is in linear light: the radiance shows encoded.
        EXPECT_NEAR(red, fur::linearToSrgb(0.8 * u), 2.0 / 255.0);
        EXPECT_NEAR(green, fur::linearToSrgb(0.8 * v), 2.0 / 255.0);
        EXPECT_NEAR(blue, fur::linearToSrgb(0.8 * 0.25), 1.0 / 255.0);
    }
}

TEST_F(GlTest, TheBackdropMatchesTheReferenceSharpBlurredTurnedAndGraded)
{
    // The coordinates' ramps and, below the horizon (what the demo's
    // camera looks at behind the model), a checker of 10 degree cells
    // above 1: edges for the filtering, and values the grade must keep.
    fur::Image env = coordinateEnvironment(256);
    for (int y = env.height / 2; y < env.height; ++y)
        for (int x = 0; x < env.width; ++x)
            if ((x * 36 / env.width + y * 18 / env.height) % 2 == 0)
                for (int c = 0; c < 3; ++c)
                    env.at(x, y, c) = 3.0f;
    const fur::Preset silky = *fur::findBuiltinPreset("silky-fur");
    const fur::Mesh sphere = fur::makeUvSphere();
    const fur::MaterialTextures textures = fur::loadMaterialTextures(silky.textures, "");
    load(silky, sphere);
    struct Case {
        const char* name;
        fur::Backdrop backdrop;
        double rotation, exposure;
        fur::ToneMapping curve;
    };
    const Case cases[] = {
        {"sharp", fur::Backdrop::Environment, 0.0, 0.0, fur::ToneMapping::None},
        {"blurred-turned", fur::Backdrop::BlurredEnvironment, 70.0, 0.0, fur::ToneMapping::None},
        {"sharp-graded", fur::Backdrop::Environment, -30.0, -1.0, fur::ToneMapping::Filmic},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
        f.stage = environmentStage(env, c.backdrop, c.rotation);
        f.stage.exposure = c.exposure;
        f.stage.toneMapping = c.curve;
        fur::FrameStats stats;
        const fur::Image gpu = render(f, 256, 256, &stats);
        const fur::Image cpu = fur::renderReference(silky, sphere, textures, f, 256, 256);
        const double psnr = fur::compareImages(gpu, cpu).psnr;
        std::cout << "[ psnr     ] backdrop " << c.name << ": " << psnr << " dB\n";
        if (psnr < fur::kReferenceMatchDb || std::getenv("FUR_SAVE_TEST_IMAGES")) {
            save(gpu, std::string("backdrop-") + c.name + "-gpu");
            save(cpu, std::string("backdrop-") + c.name + "-cpu");
        }
        EXPECT_GE(psnr, fur::kReferenceMatchDb);
        // The backdrop changes the frame: it is not the colour's.
        fur::FrameParams colour = f;
        colour.stage.backdrop = fur::Backdrop::Colour;
        EXPECT_GT(furtest::maxAbsDifference(gpu, render(colour, 256, 256)), 0.2);
    }
}

TEST_F(GlTest, AFrameShowingTheColourDrawsAndUploadsNoBackdrop)
{
    // The default stage, an environment without the backdrop, and an unlit
    // preset under a stage that asks for it: the same draws and image as
    // before, no image uploaded. Then shown: one draw more, one upload,
    // and none again for the next frame of the same image.
    const fur::Image env = coordinateEnvironment(128);
    const fur::Preset silky = *fur::findBuiltinPreset("silky-fur");
    load(silky, fur::makeUvSphere());
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::FrameStats plain, hidden, shown, again;
    render(f, 128, 128, &plain);
    fur::FrameParams environment = f;
    environment.stage = environmentStage(env, fur::Backdrop::Colour, 0.0);
    render(environment, 128, 128, &hidden);
    EXPECT_EQ(hidden.drawCalls, plain.drawCalls);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).backdrops, 0);
    fur::FrameParams backdrop = environment;
    backdrop.stage.backdrop = fur::Backdrop::BlurredEnvironment;
    render(backdrop, 128, 128, &shown);
    EXPECT_EQ(shown.drawCalls, plain.drawCalls + 1);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).backdrops, 1);
    backdrop.camera.eye *= 1.2;
    render(backdrop, 128, 128, &again);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).backdrops, 1);
    // Another image (sharp after blurred, then another picture): uploaded again.
    backdrop.stage.backdrop = fur::Backdrop::Environment;
    render(backdrop, 128, 128);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).backdrops, 2);
    backdrop.stage = environmentStage(coordinateEnvironment(64), fur::Backdrop::Environment, 0.0);
    render(backdrop, 128, 128);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).backdrops, 3);
    // A collapsed viewport draws nothing, backdrop included.
    fur::FrameStats empty;
    EXPECT_NO_THROW(empty = m_renderer->render(backdrop, {0, 0, 0, 0, 0}));
    EXPECT_EQ(empty.drawCalls, 0);

    const fur::Preset leopard = *fur::findBuiltinPreset("leopard");
    load(leopard, fur::makeUvSphere());
    fur::FrameStats unlit, unlitAsked;
    const fur::Image imageUnlit = render(f, 128, 128, &unlit);
    fur::FrameParams asked = f;
    asked.stage = backdrop.stage;
    EXPECT_EQ(furtest::maxAbsDifference(imageUnlit, render(asked, 128, 128, &unlitAsked)), 0.0);
    EXPECT_EQ(unlitAsked.drawCalls, unlit.drawCalls);
}

TEST_F(GlTest, OnAYUpMeshTheSkyIsAboveAndTheLightAsTheReferenceLightsIt)
{
    // The sphere stood on +Y, as a glTF model is: the stage's Z is the
    // mesh's up, so a view along +Z (towards where the model faces) shows
    // the environment's horizon, where a +Z-up stage would show its zenith;
    // and the world light, the hemisphere's sky and the environment all
    // stand on +Y in the reference too.
    const fur::Preset silky = *fur::findBuiltinPreset("silky-fur");
    fur::Mesh sphere = fur::makeUvSphere();
    sphere.up = {0.0, 1.0, 0.0};
    load(silky, sphere);
    const fur::Image env = coordinateEnvironment(512);
    fur::FrameParams away;
    away.camera.eye = {0.0, 0.0, 300.0};
    away.camera.target = {0.0, 0.0, 600.0}; // looking along +Z, away from the model
    away.camera.up = {0.0, 1.0, 0.0};
    away.stage = environmentStage(env, fur::Backdrop::Environment, 0.0);
    const fur::Image image = render(away, 64, 64);
    // Along +Z: the stage's +X, on the horizon (v = 0.5; azimuth 0 is where
    // the red ramp's ends meet, so only green is worked out).
    const auto centre = [](const fur::Image& im, int channel) {
        double sum = 0.0;
        for (const int y : {31, 32})
            for (const int x : {31, 32})
                sum += im.at(x, y, channel) / 4.0;
        return sum;
    };
    EXPECT_NEAR(centre(image, 1), fur::linearToSrgb(0.8 * 0.5), 2.0 / 255.0); // radiance, encoded
    // Along +X: the stage's +Y (the glTF frame's Y is the world's X),
    // azimuth 90 degrees, a quarter turn clockwise from above: u = 0.75.
    away.camera.target = away.camera.eye + glm::dvec3(300.0, 0.0, 0.0);
    const fur::Image side = render(away, 64, 64);
    EXPECT_NEAR(centre(side, 0), fur::linearToSrgb(0.8 * 0.75), 2.0 / 255.0);
    EXPECT_NEAR(centre(side, 1), fur::linearToSrgb(0.8 * 0.5), 2.0 / 255.0);

    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    f.camera.up = {0.0, 1.0, 0.0};
    f.camera.eye = {60.0, 120.0, 300.0};
    f.stage = environmentStage(env, fur::Backdrop::BlurredEnvironment, 25.0);
    f.stage.lights.push_back({30.0, 50.0, {1.0, 0.9, 0.8}, 1.2, fur::LightSpace::World});
    const fur::MaterialTextures textures = fur::loadMaterialTextures(silky.textures, "");
    const fur::Image gpu = render(f, 256, 256);
    const fur::Image cpu = fur::renderReference(silky, sphere, textures, f, 256, 256);
    const double psnr = fur::compareImages(gpu, cpu).psnr;
    std::cout << "[ psnr     ] backdrop y-up: " << psnr << " dB\n";
    if (psnr < fur::kReferenceMatchDb || std::getenv("FUR_SAVE_TEST_IMAGES")) {
        save(gpu, "backdrop-y-up-gpu");
        save(cpu, "backdrop-y-up-cpu");
    }
    EXPECT_GE(psnr, fur::kReferenceMatchDb);
    fur::FrameParams hemisphere = f;
    hemisphere.stage.ambient = fur::defaultStage().ambient;
    hemisphere.stage.backdrop = fur::Backdrop::Colour;
    EXPECT_GE(fur::compareImages(render(hemisphere, 256, 256),
                                 fur::renderReference(silky, sphere, textures, hemisphere, 256, 256))
                  .psnr,
              fur::kReferenceMatchDb);
}
