// The stage: SH irradiance worked by hand, light directions, stage files,
// the --light flag and environment images (docs/shading.md).

#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/lighting/stage_io.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>
#include <numbers>

using ::testing::HasSubstr;

namespace {

// Unit directions spread over the sphere, the poles and axes included.
std::vector<glm::dvec3> testDirections()
{
    std::vector<glm::dvec3> d = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int i = 0; i < 20; ++i) {
        const double z = -0.95 + 0.1 * i;
        const double phi = 2.4 * i;
        const double r = std::sqrt(1.0 - z * z);
        d.push_back({r * std::cos(phi), r * std::sin(phi), z});
    }
    return d;
}

// An equirectangular image whose texel radiance is f(direction).
template <class F> fur::Image equirectangular(int width, F f)
{
    fur::Image image(width, width / 2, 3);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::dvec3 rgb =
                f(fur::equirectangularDirection((x + 0.5) / image.width, (y + 0.5) / image.height));
            for (int c = 0; c < 3; ++c)
                image.at(x, y, c) = float(rgb[c]);
        }
    image.highDynamicRange = true;
    return image;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance)
{
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(a[c], b[c], tolerance) << c;
}

} // namespace

TEST(SphericalHarmonics, AConstantEnvironmentGivesThatConstant)
{
    const glm::dvec3 c(0.3, 1.7, 4.0);
    // Band 0 is exact (the solid angles are normalised to 4 pi); bands 1-2
    // of a constant are 0 up to the texel quadrature, which a 128 x 64 map
    // leaves at about 5e-4 of the value at the poles.
    const fur::IrradianceSH sh =
        fur::irradianceFromEquirectangular(equirectangular(128, [&](auto) { return c; }));
    for (const glm::dvec3& n : testDirections())
        expectNear(sh.evaluate(n), c, 1e-3 * 4.0);
}

TEST(SphericalHarmonics, ALinearEnvironmentIsConvolvedByTheCosineLobe)
{
    // Radiance 1 + z: the constant reflects as 1; for L = w.z a Lambertian
    // surface facing n gets (1/pi) int (w.z) max(n.w, 0) dw = (2/3) n.z
    // (the band-1 factor A_1 / pi). Band 1 holds it exactly: only the
    // texel quadrature errs.
    const fur::IrradianceSH sh = fur::irradianceFromEquirectangular(
        equirectangular(256, [](const glm::dvec3& w) { return glm::dvec3(1.0 + w.z); }));
    for (const glm::dvec3& n : testDirections())
        expectNear(sh.evaluate(n), glm::dvec3(1.0 + 2.0 / 3.0 * n.z), 2e-4);
}

TEST(SphericalHarmonics, ABrightSkyLightsUpwardFacesMore)
{
    // Radiance 1 above the horizon and 0 below: irradiance / pi at +Z is
    // (1/pi) int_hemisphere cos = 1 exactly, at -Z 0, at the horizon 1/2.
    // Nine coefficients approximate the step: Ramamoorthi and Hanrahan give
    // under 10 % error for such a sky.
    const fur::IrradianceSH sh = fur::irradianceFromEquirectangular(
        equirectangular(256, [](const glm::dvec3& w) { return glm::dvec3(w.z > 0.0 ? 1.0 : 0.0); }));
    EXPECT_NEAR(sh.evaluate({0, 0, 1}).r, 1.0, 0.1);
    EXPECT_NEAR(sh.evaluate({0, 0, -1}).r, 0.0, 0.1);
    EXPECT_NEAR(sh.evaluate({1, 0, 0}).r, 0.5, 0.02);
    EXPECT_NEAR(sh.evaluate({0, -1, 0}).r, 0.5, 0.02);
}

TEST(SphericalHarmonics, TheHemisphereIsExactlyItsSkyGroundMix)
{
    const glm::dvec3 sky(0.4, 0.5, 0.9), ground(0.3, 0.2, 0.1);
    const fur::IrradianceSH sh = fur::irradianceFromHemisphere(sky, ground);
    for (const glm::dvec3& n : testDirections())
        expectNear(sh.evaluate(n), glm::mix(ground, sky, (1.0 + n.z) / 2.0), 1e-12);
}

TEST(SphericalHarmonics, TheEquirectangularMapIsZUpFromPlusX)
{
    expectNear(fur::equirectangularDirection(0.0, 0.5), {1, 0, 0}, 1e-12);
    // Clockwise seen from above, as a panorama seen from inside: a quarter
    // of the way along the image is -Y, three quarters +Y.
    expectNear(fur::equirectangularDirection(0.25, 0.5), {0, -1, 0}, 1e-12);
    expectNear(fur::equirectangularDirection(0.75, 0.5), {0, 1, 0}, 1e-12);
    expectNear(fur::equirectangularDirection(0.3, 0.0), {0, 0, 1}, 1e-12);
    expectNear(fur::equirectangularDirection(0.8, 1.0), {0, 0, -1}, 1e-12);
}

TEST(LightDirection, WorldAndCameraFramesAsDocumented)
{
    using fur::DirectionalLight;
    using fur::LightSpace;
    const glm::dvec3 eye(190, 0, 270), target(0.0), up(0, 0, 1); // the demo camera
    const auto dir = [&](double az, double el, LightSpace space) {
        return fur::lightDirection({az, el, glm::dvec3(1.0), 1.0, space}, eye, target, up, glm::dmat3(1.0));
    };
    expectNear(dir(0, 0, LightSpace::World), {1, 0, 0}, 1e-12);
    expectNear(dir(90, 0, LightSpace::World), {0, 1, 0}, 1e-12);
    expectNear(dir(17, 90, LightSpace::World), {0, 0, 1}, 1e-12);
    // Camera (0, 0) is a light at the eye; azimuth 90 the view's right,
    // elevation 90 its up; 180 from behind the model.
    const glm::dvec3 back = glm::normalize(eye - target);
    expectNear(dir(0, 0, LightSpace::Camera), back, 1e-12);
    expectNear(dir(180, 0, LightSpace::Camera), -back, 1e-12);
    // Looking down the -X side from +X, the right is -Y... worked out: the
    // view's right is up x back normalised, here (0, 1, 0) x back.
    const glm::dvec3 right = glm::normalize(glm::cross(up, back));
    EXPECT_NEAR(right.y, 1.0, 1e-12); // eye on +X looking at the origin: +Y is to the right
    expectNear(dir(90, 0, LightSpace::Camera), right, 1e-12);
    expectNear(dir(0, 90, LightSpace::Camera), glm::cross(back, right), 1e-12);
}

TEST(LightDirection, ADirectionGivesBackTheAnglesThatMakeIt)
{
    using fur::LightSpace;
    const glm::dvec3 eye(3, -4, 2), target(0.5, 0.25, 0.0), up(0, 0, 1);
    for (const LightSpace space : {LightSpace::World, LightSpace::Camera})
        for (const double az : {-170.0, -40.0, 0.0, 60.0, 135.0})
            for (const double el : {-80.0, -10.0, 0.0, 35.0, 89.0}) {
                const fur::DirectionalLight light{az, el, glm::dvec3(0.5), 2.0, space};
                const glm::dvec3 d = fur::lightDirection(light, eye, target, up, glm::dmat3(1.0));
                // Any length: the direction counts, not its size.
                const fur::DirectionalLight back = fur::lightFromDirection(
                    {0.0, 0.0, glm::dvec3(0.5), 2.0, space}, 3.0 * d, eye, target, up, glm::dmat3(1.0));
                EXPECT_NEAR(back.azimuthDegrees, az, 1e-9) << az << ", " << el;
                EXPECT_NEAR(back.elevationDegrees, el, 1e-9) << az << ", " << el;
                EXPECT_EQ(back.intensity, 2.0);
                EXPECT_EQ(back.space, space);
            }
    // Worked by hand, world: from (1, 1, 0) is azimuth 45, elevation 0;
    // from straight above, elevation 90 and the azimuth as it was.
    const fur::DirectionalLight world{10.0, 20.0, glm::dvec3(1.0), 1.0, LightSpace::World};
    EXPECT_NEAR(fur::lightFromDirection(world, {1, 1, 0}, eye, target, up, glm::dmat3(1.0)).azimuthDegrees,
                45.0, 1e-12);
    EXPECT_NEAR(fur::lightFromDirection(world, {1, 1, 0}, eye, target, up, glm::dmat3(1.0)).elevationDegrees,
                0.0, 1e-12);
    const fur::DirectionalLight above =
        fur::lightFromDirection(world, {0, 0, 2}, eye, target, up, glm::dmat3(1.0));
    EXPECT_EQ(above.azimuthDegrees, 10.0);
    EXPECT_NEAR(above.elevationDegrees, 90.0, 1e-12);
    // Camera: from the eye is (0, 0); a zero direction changes nothing.
    const fur::DirectionalLight camera{10.0, 20.0, glm::dvec3(1.0), 1.0, LightSpace::Camera};
    const fur::DirectionalLight atEye =
        fur::lightFromDirection(camera, eye - target, eye, target, up, glm::dmat3(1.0));
    EXPECT_NEAR(atEye.azimuthDegrees, 0.0, 1e-12);
    EXPECT_NEAR(atEye.elevationDegrees, 0.0, 1e-12);
    EXPECT_EQ(fur::lightFromDirection(camera, glm::dvec3(0.0), eye, target, up, glm::dmat3(1.0)), camera);
}

TEST(StageFile, RoundTripsAndReadsTheDefault)
{
    const fur::Stage stage = fur::defaultStage();
    ASSERT_EQ(stage.lights.size(), 3u);
    const std::string text = fur::stageToJson(stage);
    EXPECT_EQ(fur::parseStage(text, "default", ""), stage);
    EXPECT_EQ(fur::stageToJson(fur::parseStage(text, "default", "")), text);
}

TEST(StageFile, AnEnvironmentIsReadRelativeToTheStageFile)
{
    furtest::TempDir dir;
    fur::writeImage(equirectangular(128, [](auto) { return glm::dvec3(0.5, 0.25, 2.0); }),
                    dir.file("sky.exr"));
    furtest::writeFile(dir.file("stage.json"),
                       R"({"format": "fur-studio-stage", "version": 1, "lights": [],
                           "ambient": {"type": "environment", "file": "sky.exr", "intensity": 2}})");
    const fur::Stage stage = fur::loadStageFile(dir.file("stage.json"));
    EXPECT_EQ(stage.ambient.kind, fur::AmbientKind::Environment);
    // The constant environment's value times the intensity (quadrature: see above).
    expectNear(stage.ambient.irradiance(glm::dmat3(1.0), false).evaluate({0, 0, 1}), {1.0, 0.5, 4.0}, 4e-3);
    // Writing it keeps the file as written (relative), not the coefficients.
    EXPECT_THAT(fur::stageToJson(stage), HasSubstr("\"file\": \"sky.exr\""));
}

TEST(StageFile, AnEnvironmentGoesAbsoluteAndBackRelativeToAFolder)
{
    fur::Stage stage = fur::defaultStage();
    stage.ambient.kind = fur::AmbientKind::Environment;
    stage.ambient.environmentFile = "hdr/sky.exr";
    const fur::Stage absolute = fur::withEnvironmentAbsolute(stage, "/looks/studio");
    EXPECT_EQ(absolute.ambient.environmentFile, "/looks/studio/hdr/sky.exr");
    EXPECT_EQ(absolute.lights, stage.lights);
    // Written beside the image, below it, or above it: the shortest climb.
    EXPECT_EQ(fur::withEnvironmentRelative(absolute, "/looks/studio").ambient.environmentFile, "hdr/sky.exr");
    EXPECT_EQ(fur::withEnvironmentRelative(absolute, "/looks/studio/hdr").ambient.environmentFile, "sky.exr");
    EXPECT_EQ(fur::withEnvironmentRelative(absolute, "/looks/other").ambient.environmentFile,
              "../studio/hdr/sky.exr");
    // Only an environment's file is a path: a hemisphere's stage is as it was.
    fur::Stage hemisphere = fur::defaultStage();
    hemisphere.ambient.environmentFile = "left/over.exr";
    EXPECT_EQ(fur::withEnvironmentAbsolute(hemisphere, "/looks"), hemisphere);
}

TEST(StageFile, ExposureAndToneMappingAreWrittenOnlyWhenSet)
{
    fur::Stage stage = fur::defaultStage();
    const std::string plain = fur::stageToJson(stage);
    EXPECT_EQ(plain.find("exposure"), std::string::npos);
    EXPECT_EQ(plain.find("toneMapping"), std::string::npos);
    stage.exposure = -1.5;
    stage.toneMapping = fur::ToneMapping::Filmic;
    const std::string graded = fur::stageToJson(stage);
    EXPECT_THAT(graded, HasSubstr("\"exposure\": -1.5"));
    EXPECT_THAT(graded, HasSubstr("\"toneMapping\": \"filmic\""));
    EXPECT_EQ(fur::parseStage(graded, "graded", ""), stage);
    EXPECT_TRUE(stage.graded());
    EXPECT_FALSE(fur::defaultStage().graded());
    const auto failure = [](const std::string& text) {
        try {
            fur::parseStage(text, "look.json", "");
        } catch (const fur::Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    const std::string head = R"({"format": "fur-studio-stage", "version": 1, "lights": [],
                                 "ambient": {"type": "none", "sky": [0, 0, 0], "ground": [0, 0, 0]}, )";
    EXPECT_THAT(failure(head + R"("exposure": 9})"), HasSubstr("/exposure"));
    EXPECT_THAT(failure(head + R"("toneMapping": "aces"})"), HasSubstr("/toneMapping"));
}

TEST(StageFile, BadInputNamesTheFileAndThePlace)
{
    const auto failure = [](const std::string& text) {
        try {
            fur::parseStage(text, "bad.json", "/nonexistent");
        } catch (const fur::Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    const std::string head = R"({"format": "fur-studio-stage", "version": 1, )";
    const std::string light =
        R"({"azimuth": 0, "elevation": 10, "colour": [1, 1, 1], "intensity": 1, "space": "world"})";
    EXPECT_THAT(failure(head + R"("lights": [)" + light + "," + light + "," + light + "," + light + "," +
                        light + R"(], "ambient": {"type": "none"}})"),
                HasSubstr("5 lights; a stage has 0 to 4"));
    EXPECT_THAT(
        failure(head + R"("lights": [{"azimuth": 0, "elevation": 95, "colour": [1, 1, 1], "intensity": 1,
                        "space": "world"}], "ambient": {"type": "none"}})"),
        HasSubstr("/lights/0/elevation"));
    EXPECT_THAT(
        failure(head + R"("lights": [{"azimuth": 0, "elevation": 5, "colour": [1, 1, 1], "intensity": 1,
                        "space": "table"}], "ambient": {"type": "none"}})"),
        HasSubstr("/lights/0/space"));
    EXPECT_THAT(failure(head + R"("lights": [], "ambient": {"type": "environment", "file": "missing.hdr",
                        "intensity": 1}})"),
                HasSubstr("missing.hdr"));
    EXPECT_THAT(failure(head + R"("lights": [], "ambient": {"type": "sun"}})"), HasSubstr("/ambient/type"));
    EXPECT_THAT(
        failure(R"({"format": "fur-studio-stage", "version": 7, "lights": [], "ambient": {"type": "none"}})"),
        HasSubstr("version 7"));
    EXPECT_THAT(
        failure(
            R"({"format": "fur-studio-preset", "version": 1, "lights": [], "ambient": {"type": "none"}})"),
        HasSubstr("/format"));
    EXPECT_THAT(failure("{\"lights\": [" + std::string(1000, '[')), HasSubstr("nested deeper"));
    EXPECT_THAT(failure("{"), HasSubstr("bad.json"));
}

TEST(Environment, NonFiniteTexelsFollowTheFloatTextureRule)
{
    // NaN becomes 0 and +infinity 65504 (loadImage's rule), negative
    // radiance 0; the irradiance stays finite and each is reported.
    furtest::TempDir dir;
    fur::Image image = equirectangular(32, [](auto) { return glm::dvec3(1.0); });
    image.at(3, 3, 0) = std::numeric_limits<float>::quiet_NaN();
    image.at(4, 3, 1) = std::numeric_limits<float>::infinity();
    image.at(5, 3, 2) = -5.0f;
    fur::writeImage(image, dir.file("odd.exr"));
    const fur::LoadedEnvironment env = fur::loadEnvironment(dir.file("odd.exr"));
    for (const glm::dvec3& c : env.irradiance.coefficients)
        for (int k = 0; k < 3; ++k)
            EXPECT_TRUE(std::isfinite(c[k]));
    ASSERT_EQ(env.warnings.size(), 2u);
    EXPECT_THAT(env.warnings[0], HasSubstr("1 NaN values set to 0"));
    EXPECT_THAT(env.warnings[1], HasSubstr("1 negative values set to 0"));
    // The infinite texel (65504 over one texel's solid angle) dominates green.
    EXPECT_GT(env.irradiance.evaluate({0, 0, 1}).g, 10.0);
}

TEST(Environment, AnImageThatIsNotEquirectangularIsRefused)
{
    furtest::TempDir dir;
    fur::writeImage(fur::Image(40, 40, 3), dir.file("square.exr"));
    try {
        fur::loadEnvironment(dir.file("square.exr"));
        FAIL() << "no error";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("square.exr"));
        EXPECT_THAT(e.what(), HasSubstr("twice as wide as tall, got 40x40"));
    }
}

TEST(LightFlag, ParsesAndRefuses)
{
    const fur::DirectionalLight l = fur::parseLightFlag("30,45,2");
    EXPECT_EQ(l.azimuthDegrees, 30.0);
    EXPECT_EQ(l.elevationDegrees, 45.0);
    EXPECT_EQ(l.intensity, 2.0);
    EXPECT_EQ(l.colour, glm::dvec3(1.0));
    EXPECT_EQ(l.space, fur::LightSpace::World);
    EXPECT_EQ(fur::parseLightFlag("0,0,1,0.5,0.25,1").colour, glm::dvec3(0.5, 0.25, 1.0));
    const auto failure = [](const char* text) {
        try {
            fur::parseLightFlag(text);
        } catch (const fur::Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_THAT(failure("30,45"), HasSubstr("3 or 6 numbers, got 2"));
    EXPECT_THAT(failure("30,,1"), HasSubstr("\"\" is not a number"));
    EXPECT_THAT(failure("30,95,1"), HasSubstr("elevation"));
    EXPECT_THAT(failure("30,45,nan"), HasSubstr("not a number"));
    EXPECT_THAT(failure("30,45,1,1,1"), HasSubstr("got 5"));
    EXPECT_THAT(failure("30,45,-1"), HasSubstr("intensity"));
}

TEST(EnvironmentRotation, TurnedCoefficientsLightAsTheEnvironmentTurnedBack)
{
    // Every coefficient different in every channel: a pair mixed the wrong
    // way, or a wrong m, shows at some direction.
    fur::IrradianceSH sh;
    for (int i = 0; i < 9; ++i)
        sh.coefficients[std::size_t(i)] = {0.1 * (i + 1), -0.07 * i + 0.3, 0.05 * (i % 4) - 0.1};
    for (const double degrees : {0.0, 30.0, 90.0, -145.0, 360.0}) {
        const fur::IrradianceSH turned = sh.rotated(fur::turnAboutUp(degrees));
        const double a = -degrees * std::numbers::pi / 180.0;
        for (const glm::dvec3& n : testDirections()) {
            const glm::dvec3 back{std::cos(a) * n.x - std::sin(a) * n.y,
                                  std::sin(a) * n.x + std::cos(a) * n.y, n.z};
            expectNear(turned.evaluate(n), sh.evaluate(back), 1e-12);
        }
    }
    // And against a projection of the turned image: a sky bright towards
    // +X seen turned by 90 degrees is bright towards +Y.
    const fur::Image towardsX = equirectangular(
        128, [](const glm::dvec3& d) { return glm::dvec3(1.0 + 0.8 * d.x + 0.5 * d.x * d.z); });
    const fur::Image towardsY = equirectangular(
        128, [](const glm::dvec3& d) { return glm::dvec3(1.0 + 0.8 * d.y + 0.5 * d.y * d.z); });
    const fur::IrradianceSH turned =
        fur::irradianceFromEquirectangular(towardsX).rotated(fur::turnAboutUp(90.0));
    const fur::IrradianceSH direct = fur::irradianceFromEquirectangular(towardsY);
    for (const glm::dvec3& n : testDirections())
        expectNear(turned.evaluate(n), direct.evaluate(n), 2e-3);
    // The ambient applies its rotation; a hemisphere is the same at any.
    fur::Ambient ambient;
    ambient.kind = fur::AmbientKind::Environment;
    ambient.environment = sh;
    ambient.rotationDegrees = 30.0;
    expectNear(ambient.irradiance(glm::dmat3(1.0), false).evaluate({0.6, 0.0, 0.8}),
               sh.rotated(fur::turnAboutUp(30.0)).evaluate({0.6, 0.0, 0.8}), 1e-15);
    fur::Ambient hemisphere = fur::defaultStage().ambient;
    const glm::dvec3 before = hemisphere.irradiance(glm::dmat3(1.0), false).evaluate({0.6, 0.0, 0.8});
    hemisphere.rotationDegrees = 75.0;
    expectNear(hemisphere.irradiance(glm::dmat3(1.0), false).evaluate({0.6, 0.0, 0.8}), before, 1e-15);
}

TEST(EnvironmentBackdrop, CoordinatesInvertTheMapsDirections)
{
    for (const double u : {0.0, 0.125, 0.5, 0.74, 0.999})
        for (const double v : {0.01, 0.3, 0.5, 0.9, 0.99}) {
            const glm::dvec2 uv = fur::equirectangularCoordinates(fur::equirectangularDirection(u, v));
            EXPECT_NEAR(uv.x, u, 1e-12) << u << " " << v;
            EXPECT_NEAR(uv.y, v, 1e-12) << u << " " << v;
        }
    // Straight up and down: the top and bottom edges.
    EXPECT_NEAR(fur::equirectangularCoordinates({0, 0, 1}).y, 0.0, 1e-15);
    EXPECT_NEAR(fur::equirectangularCoordinates({0, 0, -1}).y, 1.0, 1e-15);
    // A rotation by 90 degrees takes +X to +Y, and -90 back.
    expectNear(fur::turnAboutUp(90.0) * glm::dvec3(1, 0, 0), {0, 1, 0}, 1e-15);
    expectNear(fur::turnAboutUp(-90.0) * glm::dvec3(0, 1, 0.5), {1, 0, 0.5}, 1e-15);
}

TEST(EnvironmentBackdrop, TheBlurIsASphericalGaussianWithoutSeams)
{
    // A constant stays that constant (the weights are normalised).
    const fur::Image grey = equirectangular(64, [](auto) { return glm::dvec3(0.5, 1.5, 3.0); });
    const fur::Image blurredGrey = fur::blurredEquirectangular(grey, 64, 6.0);
    ASSERT_EQ(blurredGrey.width, 64);
    ASSERT_EQ(blurredGrey.height, 32);
    const float levels[3] = {0.5f, 1.5f, 3.0f};
    for (int y = 0; y < blurredGrey.height; ++y)
        for (int x = 0; x < blurredGrey.width; ++x)
            for (int c = 0; c < 3; ++c)
                ASSERT_NEAR(blurredGrey.at(x, y, c), levels[c], 1e-5f) << x << " " << y << " " << c;
    // A narrow spot on the seam (u = 0) spreads by the Gaussian, evenly to
    // both edges of the image: at the texels either side of it, and along
    // its row as exp(-angle^2 / 2 sigma^2) of the angle (within a texel's
    // quadrature: 2.8 degrees against sigma 6 degrees).
    const glm::dvec3 spot = fur::equirectangularDirection(0.0, 0.5);
    const fur::Image spotted = equirectangular(
        128, [&](const glm::dvec3& d) { return glm::dvec3(glm::dot(d, spot) > 0.999 ? 1.0 : 0.0); });
    const double sigma = 6.0 * std::numbers::pi / 180.0;
    const fur::Image blurred = fur::blurredEquirectangular(spotted, 128, 6.0);
    const int row = 32; // the texel row just below the equator
    EXPECT_NEAR(blurred.at(0, row, 0), blurred.at(127, row, 0), 1e-6);
    EXPECT_NEAR(blurred.at(3, row, 0), blurred.at(124, row, 0), 1e-6);
    const auto angleTo = [&](int x) {
        return std::acos(
            glm::dot(spot, fur::equirectangularDirection((x + 0.5) / 128.0, (row + 0.5) / 64.0)));
    };
    const double centre = blurred.at(0, row, 0);
    ASSERT_GT(centre, 0.0);
    for (const int x : {1, 2, 3, 4, 5}) {
        const double expected =
            std::exp(-(angleTo(x) * angleTo(x) - angleTo(0) * angleTo(0)) / (2.0 * sigma * sigma));
        EXPECT_NEAR(blurred.at(x, row, 0) / centre, expected, 0.06) << x;
    }
    // Nothing beyond the Gaussian's reach (4 sigma, 24 degrees).
    EXPECT_EQ(blurred.at(64, row, 0), 0.0f);
    // Round the pole: a spot straight up blurs into the top row evenly.
    const fur::Image top =
        equirectangular(128, [](const glm::dvec3& d) { return glm::dvec3(d.z > 0.999 ? 1.0 : 0.0); });
    const fur::Image topBlurred = fur::blurredEquirectangular(top, 128, 6.0);
    for (int x = 1; x < 128; ++x)
        EXPECT_NEAR(topBlurred.at(x, 0, 0), topBlurred.at(0, 0, 0), 1e-6) << x;
}

TEST(StageFile, TheRotationAndTheBackdropAreWrittenOnlyWhenSetAndRead)
{
    furtest::TempDir dir;
    fur::writeImage(
        equirectangular(64, [](const glm::dvec3& d) { return glm::dvec3(0.5 + 0.4 * d.x, 0.5, 1.0); }),
        dir.file("sky.exr"));
    const std::string head = R"({"format": "fur-studio-stage", "version": 1, "lights": [],
        "ambient": {"type": "environment", "file": "sky.exr", "intensity": 1)";
    furtest::writeFile(dir.file("plain.json"), head + "}}");
    const fur::Stage plain = fur::loadStageFile(dir.file("plain.json"));
    EXPECT_EQ(plain.backdrop, fur::Backdrop::Colour);
    EXPECT_EQ(plain.ambient.rotationDegrees, 0.0);
    EXPECT_EQ(plain.backdropImage(), nullptr);
    const std::string plainText = fur::stageToJson(plain);
    EXPECT_EQ(plainText.find("rotation"), std::string::npos);
    EXPECT_EQ(plainText.find("backdrop"), std::string::npos);
    // The picture is the image as read (RGB, under the backdrop's width).
    ASSERT_TRUE(plain.ambient.picture);
    EXPECT_EQ(plain.ambient.picture->sharp.width, 64);
    EXPECT_NEAR(plain.ambient.picture->sharp.at(0, 16, 0), 0.5 + 0.4 * std::cos(std::numbers::pi / 64.0),
                2e-3);
    EXPECT_EQ(plain.ambient.picture->blurred.width, fur::kBlurredBackdropWidth);

    furtest::writeFile(dir.file("turned.json"),
                       head + R"(, "rotation": -40}, "backdrop": "blurred environment"})");
    const fur::Stage turned = fur::loadStageFile(dir.file("turned.json"));
    EXPECT_EQ(turned.ambient.rotationDegrees, -40.0);
    EXPECT_EQ(turned.backdrop, fur::Backdrop::BlurredEnvironment);
    EXPECT_EQ(turned.backdropImage(), &turned.ambient.picture->blurred);
    const std::string turnedText = fur::stageToJson(turned);
    EXPECT_THAT(turnedText, HasSubstr("\"rotation\": -40"));
    EXPECT_THAT(turnedText, HasSubstr("\"backdrop\": \"blurred environment\""));
    // Two reads of one file are the same stage (the pictures compare by value).
    EXPECT_EQ(fur::parseStage(turnedText, "again", dir.path().string()), turned);
    // A backdrop without an environment is kept but shows the colour.
    fur::Stage hemisphere = fur::defaultStage();
    hemisphere.backdrop = fur::Backdrop::Environment;
    EXPECT_EQ(hemisphere.backdropImage(), nullptr);
    EXPECT_EQ(fur::parseStage(fur::stageToJson(hemisphere), "kept", ""), hemisphere);

    const auto failure = [&](const std::string& text) {
        try {
            fur::parseStage(text, "look.json", dir.path().string());
        } catch (const fur::Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_THAT(failure(head + R"(, "rotation": 400}})"), HasSubstr("/ambient/rotation"));
    EXPECT_THAT(failure(head + R"(}, "backdrop": "sky"})"), HasSubstr("/backdrop"));
}

TEST(StageFile, ShadowsAndTheMapSizeAreWrittenOnlyWhenSetAndRead)
{
    // A stage without a casting light at the default size writes neither:
    // a stage file from before reads and writes as it was. The default
    // stage's key light casts; its fill and rim do not.
    fur::Stage open = fur::defaultStage();
    EXPECT_TRUE(open.lights[0].shadows && !open.lights[1].shadows && !open.lights[2].shadows);
    EXPECT_TRUE(open.anyShadows());
    open.lights[0].shadows = false;
    EXPECT_FALSE(open.anyShadows());
    EXPECT_EQ(fur::stageToJson(open).find("shadow"), std::string::npos);
    fur::Stage cast = open;
    cast.lights[1].shadows = true;
    cast.shadowMapSize = 1024;
    EXPECT_TRUE(cast.anyShadows());
    const std::string text = fur::stageToJson(cast);
    EXPECT_THAT(text, HasSubstr("\"shadows\": true"));
    EXPECT_THAT(text, HasSubstr("\"shadowMapSize\": 1024"));
    const fur::Stage read = fur::parseStage(text, "cast.json", "");
    EXPECT_EQ(read, cast);
    EXPECT_FALSE(read.lights[0].shadows);
    EXPECT_TRUE(read.lights[1].shadows);
    // A fifth light past the stage's four is never drawn, so never casts.
    fur::Stage many = open;
    many.lights.resize(5);
    many.lights[4].shadows = true;
    EXPECT_FALSE(many.anyShadows());

    const auto failure = [&](const std::string& file) {
        try {
            fur::parseStage(file, "cast.json", "");
        } catch (const fur::Error& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    const std::string light = R"({"format": "fur-studio-stage", "version": 1,
        "lights": [{"azimuth": 0, "elevation": 20, "colour": [1, 1, 1], "intensity": 1, "space": "world",
                    "shadows": SHADOWS}], "ambient": {"type": "none"}, "shadowMapSize": SIZE})";
    const auto with = [&](const std::string& shadows, const std::string& size) {
        std::string t = light;
        t.replace(t.find("SHADOWS"), 7, shadows);
        t.replace(t.find("SIZE"), 4, size);
        return t;
    };
    EXPECT_EQ(fur::parseStage(with("true", "512"), "ok.json", "").shadowMapSize, 512);
    EXPECT_THAT(failure(with("1", "512")), HasSubstr("/lights/0/shadows"));
    EXPECT_THAT(failure(with("true", "100")), HasSubstr("/shadowMapSize"));
    EXPECT_THAT(failure(with("true", "1000.5")), HasSubstr("/shadowMapSize"));
}

TEST(StageFrame, TheMeshsUpIsTheStagesZAndItsFrontItsX)
{
    // +Z up (the demo's shapes): the stage as it always was.
    EXPECT_EQ(fur::stageFrame({0, 0, 1}), glm::dmat3(1.0));
    // +Y up (glTF): Z to +Y, X to the model's front +Z, Y to +X.
    const glm::dmat3 gltf = fur::stageFrame({0, 2, 0});
    expectNear(gltf[0], {0, 0, 1}, 0.0);
    expectNear(gltf[1], {1, 0, 0}, 0.0);
    expectNear(gltf[2], {0, 1, 0}, 0.0);
    // Any up, a little off an axis too: orthonormal and right-handed, Z along it.
    std::vector<glm::dvec3> ups = testDirections();
    ups.push_back(glm::normalize(glm::dvec3(0.01, 0.02, 1.0)));
    ups.push_back(glm::normalize(glm::dvec3(0.02, -1.0, 0.01)));
    for (const glm::dvec3& up : ups) {
        const glm::dmat3 f = fur::stageFrame(up);
        EXPECT_NEAR(glm::determinant(f), 1.0, 1e-12);
        expectNear(glm::transpose(f) * f * glm::dvec3(1, 2, 3), {1, 2, 3}, 1e-12);
        expectNear(f[2], up, 1e-12);
    }
    // A world light straight up comes from the mesh's up; one at azimuth
    // 0 on the horizon from the glTF model's front, where an orbit's yaw 0 looks from.
    const glm::dvec3 eye{0, 0, 10}, target{0, 0, 0}, viewUp{0, 1, 0};
    const fur::DirectionalLight zenith{0.0, 90.0, glm::dvec3(1.0), 1.0, fur::LightSpace::World};
    const fur::DirectionalLight front{0.0, 0.0, glm::dvec3(1.0), 1.0, fur::LightSpace::World};
    expectNear(fur::lightDirection(zenith, eye, target, viewUp, gltf), {0, 1, 0}, 1e-12);
    expectNear(fur::lightDirection(front, eye, target, viewUp, gltf), {0, 0, 1}, 1e-12);
    const fur::DirectionalLight back = fur::lightFromDirection(front, {1, 0, 0}, eye, target, viewUp, gltf);
    EXPECT_NEAR(back.azimuthDegrees, 90.0, 1e-12);
    EXPECT_NEAR(back.elevationDegrees, 0.0, 1e-12);
    // The hemisphere's sky faces the mesh's up: a +Y-up scene's top gets the sky.
    const fur::Ambient sky = fur::defaultStage().ambient;
    expectNear(sky.irradiance(gltf, false).evaluate({0, 1, 0}), sky.sky, 1e-12);
    expectNear(sky.irradiance(gltf, false).evaluate({0, 0, 1}), 0.5 * (sky.sky + sky.ground), 1e-12);
}

TEST(EnvironmentRotation, AnyRotationTurnsTheCoefficientsExactly)
{
    fur::IrradianceSH sh;
    for (int i = 0; i < 9; ++i)
        sh.coefficients[std::size_t(i)] = {0.1 * (i + 1), -0.07 * i + 0.3, 0.05 * (i % 4) - 0.1};
    // A turn about an oblique axis and the glTF frame.
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
    const double a = 1.1;
    const glm::dmat3 k(glm::dvec3(0, axis.z, -axis.y), glm::dvec3(-axis.z, 0, axis.x),
                       glm::dvec3(axis.y, -axis.x, 0)); // cross-product matrix, columns
    const glm::dmat3 oblique = glm::dmat3(1.0) + std::sin(a) * k + (1.0 - std::cos(a)) * (k * k);
    for (const glm::dmat3& r : {oblique, fur::stageFrame({0, 1, 0})}) {
        const fur::IrradianceSH turned = sh.rotated(r);
        for (const glm::dvec3& n : testDirections())
            expectNear(turned.evaluate(n), sh.evaluate(glm::transpose(r) * n), 1e-12);
    }
}
