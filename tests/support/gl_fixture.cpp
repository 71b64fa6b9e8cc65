#include <furtest/gl_fixture.hpp>

#include <fur/image/image_io.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/shell_plan.hpp>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace furtest {

std::unique_ptr<fur::OffscreenContext> GlTest::s_context;

void GlTest::SetUpTestSuite()
{
    if (!s_context)
        s_context = std::make_unique<fur::OffscreenContext>();
}

void GlTest::TearDownTestSuite() {}

bool GlTest::s_checkEveryRender = false;

namespace {

bool injectNaN()
{
    const char* v = std::getenv("FUR_TEST_INJECT_NAN");
    return v && std::string(v) == "1";
}

} // namespace

void GlTest::SetUp()
{
    s_context->makeCurrent();
    m_renderer = std::make_unique<fur::Renderer>();
    fur::diagnostics(*m_renderer).setShaderChecks({false, injectNaN()});
}

void GlTest::load(const fur::Preset& preset, const fur::Mesh& mesh)
{
    m_renderer->setPreset(preset);
    m_renderer->setMesh(mesh);
    m_renderer->setTextures(fur::loadMaterialTextures(preset.textures, ""));
}

fur::Image GlTest::render(const fur::FrameParams& params, int width, int height, fur::FrameStats* stats,
                          fur::ColourFormat format)
{
    fur::OffscreenFramebuffer fb(width, height, 0, format);
    const fur::FrameStats s = m_renderer->render(params, {fb.framebuffer(), 0, 0, width, height});
    if (stats)
        *stats = s;
    fur::Image image = fb.read();
    if (s_checkEveryRender) {
        EXPECT_EQ(nonFiniteFragments(params, width, height), 0)
            << "fragments whose colour is not finite before the shader's clamp";
    }
    return image;
}

long long GlTest::nonFiniteFragments(const fur::FrameParams& params, int width, int height)
{
    fur::diagnostics(*m_renderer).setShaderChecks({true, injectNaN()});
    fur::OffscreenFramebuffer fb(width, height, 0, fur::ColourFormat::Rgba8);
    m_renderer->render(params, {fb.framebuffer(), 0, 0, width, height});
    fur::diagnostics(*m_renderer).setShaderChecks({false, injectNaN()});
    return flaggedPixels(fb.read());
}

long long GlTest::flaggedPixels(const fur::Image& image)
{
    long long flagged = 0;
    for (std::size_t i = 0; i + 2 < image.pixels.size(); i += std::size_t(image.channels))
        flagged += image.pixels[i] == 1.0f && image.pixels[i + 1] == 0.0f && image.pixels[i + 2] == 1.0f;
    return flagged;
}

double GlTest::compareWithReference(const fur::Preset& preset, const fur::Mesh& mesh,
                                    const fur::FrameParams& frame, const std::string& name,
                                    fur::FrameStats* stats, int size)
{
    const fur::Image gpu = render(frame, size, size, stats);
    const fur::Image cpu =
        fur::renderReference(preset, mesh, fur::loadMaterialTextures(preset.textures, ""), frame, size, size);
    const double psnr = fur::compareImages(gpu, cpu).psnr;
    std::cout << "[ psnr     ] " << name << ": " << psnr << " dB\n";
    const float background[3] = {float(frame.background.r), float(frame.background.g),
                                 float(frame.background.b)};
    const fur::FurPixelDifference fd = fur::compareFurPixels(gpu, cpu, background);
    std::cout << "[ fur-psnr ] " << name << ": " << fd.within.psnr << " dB, p99.9 " << fd.p999 * 255.0
              << "/255, " << fd.pixels << " px\n";
    if (psnr < fur::kReferenceMatchDb || std::getenv("FUR_SAVE_TEST_IMAGES")) {
        save(gpu, name + "-gpu");
        save(cpu, name + "-cpu");
    }
    return psnr;
}

::testing::AssertionResult GlTest::furMatchesReference(const fur::Preset& preset, const fur::Mesh& mesh,
                                                       const fur::MaterialTextures& textures,
                                                       const fur::FrameParams& frame, const std::string& name,
                                                       fur::FrameStats* stats, int size)
{
    const fur::Image gpu = render(frame, size, size, stats);
    const fur::Image cpu = fur::renderReference(preset, mesh, textures, frame, size, size);
    const float background[3] = {float(frame.background.r), float(frame.background.g),
                                 float(frame.background.b)};
    const fur::FurPixelDifference fd = fur::compareFurPixels(gpu, cpu, background);
    std::cout << "[ fur-psnr ] " << name << ": " << fd.within.psnr << " dB, p99.9 " << fd.p999 * 255.0
              << "/255, " << fd.pixels << " px\n";
    const bool match = fd.within.psnr >= fur::kReferenceFurMatchDb &&
                       fd.p999 <= fur::kReferenceFurMatchP999 && fd.pixels > 500;
    if (!match || std::getenv("FUR_SAVE_TEST_IMAGES"))
        saveComparison(gpu, cpu, name);
    if (match)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << name << ": fur pixels at " << fd.within.psnr << " dB (at least " << fur::kReferenceFurMatchDb
           << "), p99.9 " << fd.p999 * 255.0 << "/255 (at most " << fur::kReferenceFurMatchP999 * 255.0
           << "), " << fd.pixels << " px (over 500)";
}

::testing::AssertionResult GlTest::bendingTubeMatchesReference(fur::Preset preset,
                                                               const fur::ImportedMesh& tube,
                                                               const std::string& name)
{
    preset.shells.thickness *= 0.02;
    preset.wind.waveScale *= 0.02;
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    load(preset, tube.mesh);
    for (const double time : {0.0, 0.7}) {
        const fur::Pose pose = tube.rig.pose(0, time);
        const fur::FrameParams f = posedOrbitFramed(preset, tube.mesh, pose, time, 0.7, 0.3);
        fur::FrameStats stats;
        const std::string frame = name + "-" + std::to_string(int(time * 10));
        if (::testing::AssertionResult r = furMatchesReference(preset, tube.mesh, textures, f, frame, &stats);
            !r)
            return r;
        if (stats.variant.find("+skin") == std::string::npos)
            return ::testing::AssertionFailure() << frame << ": not skinned (" << stats.variant << ")";
    }
    return ::testing::AssertionSuccess();
}

void GlTest::saveComparison(const fur::Image& gpu, const fur::Image& cpu, const std::string& name)
{
    save(gpu, name + "-gpu");
    save(cpu, name + "-cpu");
    save(fur::differenceImage(gpu, cpu, 8.0), name + "-diff");
}

std::string GlTest::save(const fur::Image& image, const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() / "fur-gl-test-output";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / (name + ".png")).string();
    fur::writePng(image, path);
    return path;
}

fur::Preset matteLitMoss()
{
    fur::Preset p = *fur::findBuiltinPreset("lit-moss");
    p.textures.diffuse = fur::TextureSlot{};
    p.textures.alpha = fur::TextureSlot{};
    p.ramp.stops = {{0.0, {1.0, 1.0, 1.0, 1.0}}};
    p.shells.layers = 8;
    p.shells.opacityCorrection = false;
    p.shading.normalBlend = 1.0;
    p.shading.wrap = 0.0;
    p.shading.occlusion = 0.0;
    return p;
}

fur::FrameParams orbitFramed(const fur::Preset& preset, const fur::Bounds& meshBounds, const glm::dvec3& up,
                             double furScale, double yaw, double pitch, double aspect)
{
    fur::FrameParams f;
    f.furScale = furScale;
    const fur::Bounds bounds = fur::furBounds(preset, meshBounds, 1.0, furScale);
    fur::OrbitCamera orbit;
    orbit.up = up;
    orbit.yaw = yaw;
    orbit.pitch = pitch;
    orbit.frame(bounds, aspect);
    f.camera = orbit.toCamera(bounds);
    return f;
}

fur::FrameParams posedOrbitFramed(const fur::Preset& preset, const fur::Mesh& mesh, const fur::Pose& pose,
                                  double time, double yaw, double pitch)
{
    fur::FrameParams f =
        orbitFramed(preset, fur::DeformationBounds(mesh).at(pose), glm::dvec3(mesh.up), 1.0, yaw, pitch);
    f.pose = pose;
    f.timeSeconds = time;
    return f;
}

std::string testNamePart(std::string id)
{
    std::replace(id.begin(), id.end(), '-', '_');
    return id;
}

double maxAbsDifference(const fur::Image& a, const fur::Image& b)
{
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        return 1e9;
    double m = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        m = std::max(m, double(std::abs(a.pixels[i] - b.pixels[i])));
    return m;
}

double sphereRadiusPixels(const fur::FrameParams& frame, double radius, int height)
{
    const double distance = glm::length(frame.camera.eye - frame.camera.target);
    return height / 2.0 * std::tan(std::asin(radius / distance)) /
           std::tan(glm::radians(frame.camera.fovYDegrees) / 2.0);
}

CentredDifference centredDifference(const fur::Image& a, const fur::Image& b, double radius)
{
    CentredDifference d;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            double sum = 0.0;
            for (int c = 0; c < 3; ++c)
                sum += std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c)));
            d.total += sum;
            if (std::hypot(x + 0.5 - a.width / 2.0, y + 0.5 - a.height / 2.0) < radius)
                d.inside += sum;
        }
    return d;
}

double meanChannel(const fur::Image& image, int channel)
{
    double s = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            s += image.at(x, y, channel);
    return s / (double(image.width) * image.height);
}

fur::Image opacityFrom(const fur::Image& onBlack, const fur::Image& onWhite)
{
    fur::Image out(onBlack.width, onBlack.height, 1);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            double d = 0.0;
            for (int c = 0; c < 3; ++c)
                d += onWhite.at(x, y, c) - onBlack.at(x, y, c);
            out.at(x, y) = float(std::clamp(1.0 - d / 3.0, 0.0, 1.0));
        }
    return out;
}

double mean(const fur::Image& single)
{
    return meanChannel(single, 0);
}

double fractionInside(const fur::Image& single, double lo, double hi)
{
    std::size_t n = 0;
    for (float v : single.pixels)
        n += v >= lo && v <= hi;
    return double(n) / double(single.pixels.size());
}

} // namespace furtest
