// The CPU reference renderer against cases whose answer is known in closed
// form, plus the rasterizer's fill rule checked directly.

#include "reference/reference_raster.hpp"

#include <fur/material/material_textures.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/camera.hpp>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

namespace {

constexpr int kSize = 32;

// A quad o, o+u, o+u+v, o+v in two triangles, counter-clockwise seen from
// the side cross(u, v) points to. Every vertex gets `uv` unless `spanUv`.
fur::Mesh quad(glm::vec3 o, glm::vec3 u, glm::vec3 v, glm::vec2 uv = {0.5f, 0.5f}, bool spanUv = false)
{
    fur::Mesh m;
    m.positions = {o, o + u, o + u + v, o + v};
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    m.normals = {n, n, n, n};
    if (spanUv)
        m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    else
        m.uvs = {uv, uv, uv, uv};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

// A camera on the +Z axis (or -Z when `behind`) looking at the origin, its
// view filled by any plane through the origin wider than 12 units.
fur::FrameParams lookAlongZ(bool behind = false)
{
    fur::FrameParams params;
    params.camera.eye = glm::dvec3(0.0, 0.0, behind ? -10.0 : 10.0);
    params.camera.target = glm::dvec3(0.0);
    params.camera.up = glm::dvec3(0.0, 1.0, 0.0);
    params.camera.fovYDegrees = 60.0;
    params.camera.nearPlane = 1.0;
    params.camera.farPlane = 100.0;
    params.background = {0.2, 0.4, 0.6, 1.0};
    return params;
}

// No wind, thin shells: the fur stays a stack of planes parallel to the mesh.
fur::Preset stillPreset(int layers, const fur::ColourRamp& ramp)
{
    fur::Preset p;
    p.shells.layers = layers;
    p.shells.thickness = 0.1;
    p.wind.waveScale = 0.0;
    p.wind.strength = 0.0;
    p.ramp = ramp;
    return p;
}

fur::Image solid(int channels, std::vector<float> values)
{
    fur::Image image(1, 1, channels);
    image.pixels = std::move(values);
    return image;
}

glm::dvec4 pixel(const fur::Image& image, int x, int y)
{
    return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2), image.at(x, y, 3)};
}

// Every pixel equals `expected` (the image is stored in float).
void expectUniform(const fur::Image& image, const glm::dvec4& expected)
{
    ASSERT_EQ(image.channels, 4);
    int wrong = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 4; ++c)
                wrong += std::fabs(image.at(x, y, c) - expected[c]) > 1e-6;
    EXPECT_EQ(wrong, 0) << "pixel (0,0) " << image.at(0, 0, 0) << " " << image.at(0, 0, 1) << " "
                        << image.at(0, 0, 2) << " " << image.at(0, 0, 3);
}

fur::ReferenceOptions exact()
{
    fur::ReferenceOptions o;
    o.quantizeFramebuffer = false;
    return o;
}

glm::dvec4 blend(const glm::dvec4& dst, const glm::dvec4& src)
{
    const double a = std::clamp(src.a, 0.0, 1.0);
    return {src.r * a + dst.r * (1.0 - a), src.g * a + dst.g * (1.0 - a), src.b * a + dst.b * (1.0 - a),
            dst.a};
}

} // namespace

TEST(ReferenceRenderer, OnePlaneBlendsBaseAndShellsExactly)
{
    const fur::ColourRamp ramp = fur::ColourRamp::twoStop({1.0, 1.0, 1.0, 1.0}, {0.5, 0.5, 0.5, 0.5});
    const fur::Preset preset = stillPreset(2, ramp);
    fur::MaterialTextures textures;
    textures.diffuse = solid(4, {0.8f, 0.4f, 0.2f, 1.0f}); // all k/255: uploaded exactly
    textures.alpha = solid(1, {0.6f});
    const glm::dvec4 diffuse(0.8, 0.4, 0.2, 1.0);
    // Base: diffuse * ramp(0); shell i: diffuse * ramp(i / 2), alpha * mask.
    const glm::dvec4 base = diffuse * ramp.sample(0.0);
    glm::dvec4 expected = base;
    for (int i = 0; i < 2; ++i) {
        glm::dvec4 c = diffuse * ramp.sample(i / 2.0);
        c.a *= 0.6;
        expected = blend(expected, c);
    }
    EXPECT_NEAR(expected.r, 0.71, 1e-12); // worked by hand: shell 0 repeats the base colour
    EXPECT_NEAR(expected.a, 1.0, 1e-12);  // blending keeps the destination alpha
    // A plane split into 512 triangles: every pixel blended once per shell.
    const fur::Mesh plane = fur::makePlane(100.0, 16);
    expectUniform(fur::renderReference(preset, plane, textures, lookAlongZ(), kSize, kSize, exact()),
                  expected);

    // Quantized, each write is rounded as an RGBA8 target rounds it.
    const auto q = [](glm::dvec4 v) { return glm::round(glm::clamp(v, 0.0, 1.0) * 255.0) / 255.0; };
    glm::dvec4 stored = q(base);
    for (int i = 0; i < 2; ++i) {
        glm::dvec4 c = diffuse * ramp.sample(i / 2.0);
        c.a *= 0.6;
        stored = q(blend(stored, c));
    }
    expectUniform(fur::renderReference(preset, plane, textures, lookAlongZ(), kSize, kSize), stored);
}

TEST(ReferenceRenderer, OpacityCorrectionFollowsTheFormula)
{
    const fur::ColourRamp ramp = fur::ColourRamp::twoStop({1.0, 0.0, 0.0, 1.0}, {0.0, 0.0, 1.0, 1.0});
    const fur::Preset preset = stillPreset(4, ramp); // N = 4
    fur::MaterialTextures textures;
    textures.alpha = solid(1, {0.6f});
    fur::FrameParams params = lookAlongZ();
    params.shellCount = 8; // M = 8: more shells than authored, each fainter
    const fur::Mesh plane = quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0});
    const fur::Image image = fur::renderReference(preset, plane, textures, params, kSize, kSize, exact());

    // Shell i (layerCoeff i / 8) has alpha 1 - (1 - 0.6)^(4/8) = 0.3675.
    const double a = 1.0 - std::pow(1.0 - 0.6, 4.0 / 8.0);
    EXPECT_NEAR(a, 0.3675, 1e-4);
    glm::dvec4 expected{1.0, 0.0, 0.0, 1.0};
    for (int i = 0; i < 8; ++i)
        expected = blend(expected, glm::dvec4(glm::dvec3(ramp.sample(i / 8.0)), a));
    expectUniform(image, expected);

    fur::Preset uncorrected = preset;
    uncorrected.shells.opacityCorrection = false;
    glm::dvec4 plain{1.0, 0.0, 0.0, 1.0};
    for (int i = 0; i < 8; ++i)
        plain = blend(plain, glm::dvec4(glm::dvec3(ramp.sample(i / 8.0)), 0.6));
    expectUniform(fur::renderReference(uncorrected, plane, textures, params, kSize, kSize, exact()), plain);
}

TEST(ReferenceRenderer, GroupedShellsBlendLikeTheAuthoredOnes)
{
    // Ramp alpha from 2 (legal: values reach 16) down to 0.2: the mask of
    // 0.4 (102/255, exact in 8 bits) gives alphas 0.8 .. 0.08, clamped only
    // after the mask as one authored shell's fragment is.
    const fur::ColourRamp ramp = fur::ColourRamp::twoStop({1.0, 0.0, 0.0, 2.0}, {0.0, 0.0, 1.0, 0.2});
    const fur::Preset preset = stillPreset(4, ramp); // N = 4
    fur::MaterialTextures textures;
    textures.alpha = solid(1, {0.4f});
    fur::FrameParams params = lookAlongZ();
    const fur::Mesh plane = quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0});

    // The 4 authored shells one over the other: ramp j / 4, alpha 0.4 x its alpha.
    glm::dvec4 authored{1.0, 0.0, 0.0, 1.0};
    for (int j = 0; j < 4; ++j) {
        const glm::dvec4 c = ramp.sample(j / 4.0);
        authored = blend(authored, glm::dvec4(glm::dvec3(c), 0.4 * c.a));
    }
    expectUniform(fur::renderReference(preset, plane, textures, params, kSize, kSize, exact()), authored);
    // 2 drawn shells stand for shells 0-1 and 2-3: compositing each pair and
    // blending the pairs is the same as blending the four, face-on.
    for (int m : {1, 2, 3}) { // groups of 4; of 2; of 2, 1 and 1
        SCOPED_TRACE(m);
        params.shellCount = m;
        expectUniform(fur::renderReference(preset, plane, textures, params, kSize, kSize, exact()), authored);
    }

    // Uncorrected, 2 shells are 2 plain shells at heights 0 and 1/2.
    fur::Preset uncorrected = preset;
    uncorrected.shells.opacityCorrection = false;
    params.shellCount = 2;
    glm::dvec4 plain{1.0, 0.0, 0.0, 1.0};
    for (int i = 0; i < 2; ++i) {
        const glm::dvec4 c = ramp.sample(i / 2.0);
        plain = blend(plain, glm::dvec4(glm::dvec3(c), 0.4 * c.a));
    }
    expectUniform(fur::renderReference(uncorrected, plane, textures, params, kSize, kSize, exact()), plain);
}

TEST(ReferenceRenderer, SamplesBilinearlyWithRepeatAndRowZeroAtVZero)
{
    // 4 x 2 texels, values in float (high dynamic range: uploaded as is).
    fur::Image diffuse(4, 2, 4);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < 4; ++c)
                diffuse.at(x, y, c) = float(0.1 * x + 0.4 * y + 0.01 * c);
    diffuse.highDynamicRange = true;
    const auto texel = [&](int x, int y) { return pixel(diffuse, x, y); };
    fur::MaterialTextures textures;
    textures.diffuse = diffuse;
    textures.alpha = solid(1, {0.0f}); // shells invisible: the base shows the sample
    const fur::Preset preset = stillPreset(1, fur::ColourRamp::twoStop(glm::dvec4(1.0), glm::dvec4(1.0)));

    struct Case {
        glm::vec2 uv;
        glm::dvec4 expected;
    };
    const Case cases[] = {
        {{0.5f / 4, 0.5f / 2}, texel(0, 0)},                                            // texel centres
        {{2.5f / 4, 1.5f / 2}, texel(2, 1)},                                            // row 1 at v = 3/4
        {{0.0f, 0.5f / 2}, (texel(3, 0) + texel(0, 0)) * 0.5},                          // across the u wrap
        {{0.5f / 4, 0.0f}, (texel(0, 1) + texel(0, 0)) * 0.5},                          // across the v wrap
        {{1.25f / 4 + 2.0f, 0.5f / 2 - 3.0f}, texel(0, 0) * 0.25 + texel(1, 0) * 0.75}, // tiled far out
    };
    for (const Case& c : cases) {
        const fur::Mesh plane = quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0}, c.uv);
        const fur::Image image = fur::renderReference(preset, plane, textures, lookAlongZ(), 8, 8, exact());
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(image.at(4, 4, k), c.expected[k], 1e-6)
                << c.uv.x << " " << c.uv.y << " channel " << k;
    }
}

TEST(ReferenceRenderer, OneChannelTexturesReadAsGrey)
{
    fur::MaterialTextures textures;
    textures.diffuse = solid(1, {0.6f}); // the mask swizzle: (r, r, r, 1)
    textures.alpha = solid(1, {0.0f});
    const fur::Preset preset = stillPreset(1, fur::ColourRamp::twoStop(glm::dvec4(1.0), glm::dvec4(1.0)));
    const fur::Mesh plane = quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0});
    expectUniform(fur::renderReference(preset, plane, textures, lookAlongZ(), 8, 8, exact()),
                  {0.6, 0.6, 0.6, 1.0});
}

TEST(ReferenceRenderer, ShellsSitOneSpacingTimesTheLengthAboveTheBase)
{
    // A 4 x 4 quad 10 in front of the eye fills |x_ndc| < 2 / (10 tan 30°) =
    // 0.35; a shell at height h fills 2 / ((10 - h) tan 30°): 0.69 at h = 5,
    // under 0.47 at h <= 2.5. The pixel probed sits at x_ndc = 0.48.
    fur::Mesh plane = quad({-2, -2, 0}, {4, 0, 0}, {0, 4, 0});
    plane.lengthFactors = {0.5f, 0.5f, 0.5f, 0.5f};
    fur::Preset preset = stillPreset(1, fur::ColourRamp::twoStop({0, 1, 0, 1}, {0, 1, 0, 1}));
    preset.shells.thickness = 5.0;
    fur::MaterialTextures textures;
    textures.length = solid(1, {0.4f});
    struct Case {
        fur::LengthSource source;
        double scale;
        bool covered;
    };
    const Case cases[] = {
        {fur::LengthSource::None, 1.0, true},     // h = (0 + 1) * 5
        {fur::LengthSource::Vertex, 1.0, false},  // h = 5 * 0.5
        {fur::LengthSource::Vertex, 2.0, true},   // h = 5 * 0.5 * 2
        {fur::LengthSource::Texture, 1.0, false}, // h = 5 * 0.4
        {fur::LengthSource::Texture, 2.5, true},  // h = 5 * 0.4 * 2.5
    };
    const fur::FrameParams params = lookAlongZ();
    for (const Case& c : cases) {
        preset.length.source = c.source;
        preset.length.scale = c.scale;
        const fur::Image image = fur::renderReference(preset, plane, textures, params, 64, 64, exact());
        const glm::dvec4 expected = c.covered ? glm::dvec4(0, 1, 0, 1) : params.background;
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(image.at(47, 31, k), expected[k], 1e-6) << int(c.source) << " " << c.scale;
    }
}

TEST(ReferenceRenderer, WindMovesTheShellsOnlyWhenItBlows)
{
    const fur::Mesh plane = quad({-2, -2, 0}, {4, 0, 0}, {0, 4, 0});
    fur::Preset preset = stillPreset(1, fur::ColourRamp::twoStop({0, 1, 0, 1}, {0, 1, 0, 1}));
    preset.shells.thickness = 5.0;
    const auto at = [&](double t) {
        fur::FrameParams params = lookAlongZ();
        params.timeSeconds = t;
        return fur::renderReference(preset, plane, {}, params, 48, 48, exact()).pixels;
    };
    EXPECT_EQ(at(0.0), at(0.4));
    preset.wind.waveScale = 1.0;
    preset.wind.stiffness = 0.0; // pow(0, 0) counts as 1: the one shell sways fully
    EXPECT_NE(at(0.0), at(0.4));
}

TEST(ReferenceRenderer, DepthLessHidesTheFartherShellAndBaseBackFacesAreCulled)
{
    // Seen from behind the base is culled and shell 0 is the nearest; drawn
    // first with depth writes on, it hides shell 1 behind it.
    const fur::Preset preset = stillPreset(2, fur::ColourRamp::twoStop({1, 0, 0, 0.5}, {0, 1, 0, 0.5}));
    const fur::Mesh plane = quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0});
    const fur::FrameParams params = lookAlongZ(true);
    const fur::Image image = fur::renderReference(preset, plane, {}, params, kSize, kSize, exact());
    expectUniform(image, blend(params.background, {1.0, 0.0, 0.0, 0.5}));
}

TEST(ReferenceRenderer, BaseCullsBackFacesAndFlipsWindingForMirroredModels)
{
    fur::Preset preset = stillPreset(1, fur::ColourRamp::twoStop({0.9, 0.1, 0.3, 1.0}, {0.9, 0.1, 0.3, 1.0}));
    fur::MaterialTextures textures;
    textures.alpha = solid(1, {0.0f}); // shells invisible
    const fur::Mesh plane = quad({-50, -50, 0}, {100, 0, 0}, {0, 100, 0});
    const glm::dvec4 front(0.9, 0.1, 0.3, 1.0);
    const glm::dmat4 mirror = glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0));
    for (const bool mirrored : {false, true}) {
        fur::FrameParams params = lookAlongZ(false);
        if (mirrored)
            params.model = mirror; // still faces +Z, but its winding on screen flips
        expectUniform(fur::renderReference(preset, plane, textures, params, kSize, kSize, exact()), front);
        params = lookAlongZ(true);
        if (mirrored)
            params.model = mirror;
        expectUniform(fur::renderReference(preset, plane, textures, params, kSize, kSize, exact()),
                      params.background);
    }
}

TEST(ReferenceRenderer, ClipsAtTheNearPlane)
{
    // A floor 5 below the eye from 50 behind it to 50 ahead: it crosses the
    // near plane, and its far edge sits at y_ndc = -(5 / 50) / tan(15°).
    const fur::Mesh floor = quad({-50, -5, 50}, {100, 0, 0}, {0, 0, -100});
    fur::Preset preset = stillPreset(1, fur::ColourRamp::twoStop({0.5, 0.5, 0.5, 1.0}, {0.5, 0.5, 0.5, 1.0}));
    fur::MaterialTextures textures;
    textures.alpha = solid(1, {0.0f});
    fur::FrameParams params;
    params.camera.eye = glm::dvec3(0.0);
    params.camera.target = glm::dvec3(0.0, 0.0, -1.0);
    params.camera.up = glm::dvec3(0.0, 1.0, 0.0);
    params.camera.fovYDegrees = 30.0;
    params.camera.nearPlane = 1.0;
    params.camera.farPlane = 1000.0;
    params.background = {0.0, 0.0, 0.0, 1.0};
    const int size = 64;
    const fur::Image image = fur::renderReference(preset, floor, textures, params, size, size, exact());

    const double yNdc = -(5.0 / 50.0) / std::tan(glm::radians(15.0));
    const double edge = (yNdc + 1.0) / 2.0 * size; // GL window y of the far edge: 20.06
    for (int y = 0; y < size; ++y) {
        const int glRow = size - 1 - y; // the image is top row first
        const bool covered = glRow + 0.5 < edge;
        for (int x = 0; x < size; ++x) {
            for (int c = 0; c < 4; ++c)
                ASSERT_TRUE(std::isfinite(image.at(x, y, c)));
            EXPECT_NEAR(image.at(x, y, 0), covered ? 0.5 : 0.0, 1e-6) << x << " " << y;
        }
    }
}

TEST(ReferenceRenderer, ThreadCountDoesNotChangeTheImage)
{
    const fur::Preset preset = fur::defaultPreset();
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    const fur::Mesh box = fur::makeRoundedBox();
    fur::FrameParams params;
    params.camera = fur::demoCamera();
    params.model = fur::turntable(0.5);
    params.timeSeconds = 0.3;
    fur::ReferenceOptions options;
    options.threads = 1;
    const fur::Image one = fur::renderReference(preset, box, textures, params, 96, 72, options);
    int furPixels = 0;
    for (int y = 0; y < one.height; ++y)
        for (int x = 0; x < one.width; ++x) {
            furPixels += pixel(one, x, y) != pixel(one, 0, 0);
            for (int c = 0; c < 4; ++c) { // quantized: every value an exact k/255
                const double k = one.at(x, y, c) * 255.0;
                ASSERT_NEAR(k, std::round(k), 1e-4);
            }
        }
    EXPECT_GT(furPixels, 96 * 72 / 10);
    for (const int threads : {2, 3}) {
        options.threads = threads;
        EXPECT_EQ(fur::renderReference(preset, box, textures, params, 96, 72, options).pixels, one.pixels)
            << threads << " threads";
    }
}

TEST(ReferenceRaster, TopLeftRuleCoversEverySampleOnSharedEdgesOnce)
{
    // A fan of 8 triangles around a pixel centre; every vertex and edge runs
    // through pixel centres (horizontal, vertical and diagonal edges), half
    // the triangles given clockwise as the shell pass may get them.
    using fur::reference::ClipVertex;
    const int size = 8;
    const auto at = [&](double x, double y) {
        ClipVertex v;
        v.position = glm::dvec4(2.0 * x / size - 1.0, 2.0 * y / size - 1.0, 0.0, 1.0); // exact in binary
        return v;
    };
    const ClipVertex centre = at(4.5, 4.5);
    const ClipVertex ring[8] = {at(0.5, 0.5), at(4.5, 0.5), at(7.5, 0.5), at(7.5, 4.5),
                                at(7.5, 7.5), at(4.5, 7.5), at(0.5, 7.5), at(0.5, 4.5)};
    std::vector<fur::reference::ScreenTriangle> triangles;
    for (int i = 0; i < 8; ++i) {
        const ClipVertex& a = ring[i];
        const ClipVertex& b = ring[(i + 1) % 8];
        if (i % 2 == 0)
            fur::reference::setupTriangle(centre, a, b, size, size, {}, triangles);
        else
            fur::reference::setupTriangle(centre, b, a, size, size, {}, triangles);
    }
    ASSERT_EQ(triangles.size(), 8u);
    std::vector<int> hits(size * size, 0);
    for (const fur::reference::ScreenTriangle& t : triangles)
        fur::reference::rasterize(t, 0, size,
                                  [&](const fur::reference::Fragment& f) { ++hits[f.y * size + f.x]; });
    for (int y = 1; y < 7; ++y) // inside the outline: exactly once, the shared centre vertex included
        for (int x = 1; x < 7; ++x)
            EXPECT_EQ(hits[y * size + x], 1) << x << " " << y;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            EXPECT_LE(hits[y * size + x], 1) << x << " " << y;

    // Culling: the same triangle counter-clockwise is kept, clockwise dropped.
    std::vector<fur::reference::ScreenTriangle> kept;
    const fur::reference::FaceCulling cullBack{true, false};
    fur::reference::setupTriangle(ring[0], ring[2], ring[4], size, size, cullBack, kept);
    fur::reference::setupTriangle(ring[0], ring[4], ring[2], size, size, cullBack, kept);
    EXPECT_EQ(kept.size(), 1u);
}
