// fur bench: run time against error for every built-in preset (docs/design.md, "Accuracy and speed are
// measured").

#include "bench_report.hpp"
#include "commands.hpp"
#include "frame_breakdown.hpp"

#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/mesh/uv_islands.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fill_rate.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/prefiltered_shells.hpp>
#include <fur/render/renderer.hpp>
#include <fur/render/renderer_diagnostics.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>

namespace furcli {

namespace {

// The converged fur every error is measured against: this many shells,
// opacity corrected, blended in half float.
constexpr int kReferenceShells = 256;
// The close-up view: the demo camera at this fraction of its distance, nearer
// than the near rows (0.6), where the close-up rule adds shells.
constexpr double kCloseUpFactor = 0.15;

struct Distance {
    const char* name;
    double factor; // times the original demo's eye distance
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

class Bench {
public:
    Bench(int width, int height, int frames)
        : m_width(width), m_height(height), m_frames(frames), m_fb(width, height),
          m_referenceFb(width, height, 0, fur::ColourFormat::Rgba16F)
    {
    }

    fur::Renderer& renderer() { return m_renderer; }

    // Median frame time in milliseconds (and the spread), the last frame's image.
    fur::Image timed(const fur::FrameParams& params, BenchRow& row)
    {
        std::vector<double> ms;
        render(params); // warm-up: shader variant, caches
        for (int i = 0; i < m_frames; ++i) {
            fur::Renderer::finish();
            const auto start = std::chrono::steady_clock::now();
            render(params);
            fur::Renderer::finish();
            ms.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        row.medianMs = median(ms);
        row.minMs = *std::min_element(ms.begin(), ms.end());
        row.maxMs = *std::max_element(ms.begin(), ms.end());
        return m_fb.read();
    }
    fur::Image read() const { return m_fb.read(); }

    fur::FrameStats render(const fur::FrameParams& params)
    {
        return m_renderer.render(params, {m_fb.framebuffer(), 0, 0, m_width, m_height});
    }
    // The limit the shell sampling converges to, blended in half float so
    // 256 faint shells are not rounded to 1/255 each.
    fur::Image referenceImage(const fur::FrameParams& params)
    {
        m_renderer.render(params, {m_referenceFb.framebuffer(), 0, 0, m_width, m_height});
        return m_referenceFb.read();
    }
    unsigned int framebuffer() const { return m_fb.framebuffer(); }

private:
    int m_width, m_height, m_frames;
    fur::OffscreenContext m_context;
    fur::Renderer m_renderer;
    fur::OffscreenFramebuffer m_fb;
    fur::OffscreenFramebuffer m_referenceFb;
};

// Two frames (each of its own preset) timed in turn, three rounds of each,
// so that a slow spell of the machine does not fall on one side: each one's
// median and last image.
struct Alternated {
    double firstMs = 0.0, secondMs = 0.0;
    fur::Image first, second;
};

Alternated alternated(Bench& bench, const fur::Preset& first, const fur::FrameParams& firstFrame,
                      const fur::Preset& second, const fur::FrameParams& secondFrame)
{
    BenchRow timing;
    std::vector<double> firstMs, secondMs;
    Alternated a;
    for (int round = 0; round < 3; ++round) {
        bench.renderer().setPreset(first);
        a.first = bench.timed(firstFrame, timing);
        firstMs.push_back(timing.medianMs);
        bench.renderer().setPreset(second);
        a.second = bench.timed(secondFrame, timing);
        secondMs.push_back(timing.medianMs);
    }
    a.firstMs = median(firstMs);
    a.secondMs = median(secondMs);
    return a;
}

// The preset with every shell trimmed: a ramp transparent everywhere (the
// base mesh keeps its colour), so the frame is the clear and the base pass.
fur::Preset withoutShells(const fur::Preset& preset)
{
    fur::Preset bare = preset;
    glm::dvec4 root = preset.ramp.sample(0.0);
    root.a = 0.0;
    bare.ramp.stops = {{0.0, root}};
    return bare;
}

// The view's floor: the frame with every shell trimmed (withoutShells:
// clear and base mesh only) and with one shell
// without opacity correction, timed like the other rows; then the LOD
// rule's choice and the one-shell frame in turn.
FrameFloor frameFloor(Bench& bench, const fur::Preset& preset, const std::string& distance,
                      fur::FrameParams frame, const std::vector<BenchRow>& rows)
{
    FrameFloor floor;
    floor.preset = preset.name;
    floor.distance = distance;
    for (const BenchRow& row : rows)
        if (row.authored && !row.adaptive && row.preset == preset.name && row.distance == distance)
            floor.authoredMs = row.medianMs;
    BenchRow timing;
    bench.renderer().setPreset(withoutShells(preset));
    frame.shellCount = 0;
    bench.timed(frame, timing);
    floor.noShellsMs = timing.medianMs;
    fur::Preset plain = preset;
    plain.shells.opacityCorrection = false;
    bench.renderer().setPreset(plain);
    fur::FrameParams oneShell = frame;
    oneShell.shellCount = 1;
    bench.timed(oneShell, timing);
    floor.oneShellMs = timing.medianMs;
    fur::Preset adaptive = preset;
    adaptive.lod.enabled = true;
    fur::FrameParams rule = frame;
    rule.shellCount = 0;
    const Alternated inTurn = alternated(bench, adaptive, rule, plain, oneShell);
    floor.ruleMs = inTurn.firstMs;
    floor.ruleOneShellMs = inTurn.secondMs;
    bench.renderer().setPreset(preset);
    return floor;
}

// The preset lit and unlit at its authored count in one view under
// `frame.stage` (LitComparison).
LitComparison litComparison(Bench& bench, const fur::Preset& preset, const std::string& distance,
                            fur::FrameParams frame, const fur::Mesh& mesh, int width, int height)
{
    // The body's shadow off: this compares the shading alone (bodyShadowComparison times the shadow).
    for (fur::DirectionalLight& light : frame.stage.lights)
        light.shadows = false;
    LitComparison c;
    c.preset = preset.name;
    c.distance = distance;
    c.shells = preset.shells.layers;
    c.lights = int(frame.stage.lights.size());
    fur::Preset lit = preset;
    c.shading = preset.name;
    if (!lit.shading.lit()) {
        lit.shading = fur::findBuiltinPreset("silky-fur")->shading;
        c.shading = "Silky Fur";
    }
    fur::Preset unlit = preset;
    unlit.shading.model = fur::ShadingModel::Unlit;
    frame.shellCount = 0;
    const Alternated timed = alternated(bench, unlit, frame, lit, frame);
    c.unlitMs = timed.firstMs;
    c.litMs = timed.secondMs;
    const fur::Image& litImage = timed.second;
    const fur::MaterialTextures textures = fur::loadMaterialTextures(lit.textures, "");
    c.psnrCpu =
        fur::compareImages(litImage, fur::renderReference(lit, mesh, textures, frame, width, height)).psnr;
    bench.renderer().setPreset(preset);
    return c;
}

// The preset lit (as litComparison lights it, the body's shadow off) at its
// authored count in one view, then as `shadow` shadows it, timed in turn
// (ShadowComparison); under one light, the shadowed frame against the CPU
// reference (light through the fur traced in 64 steps a light, the body's
// shadow through the mesh: one light keeps the bench's time).
ShadowComparison shadowComparison(Bench& bench, const fur::Preset& preset, const std::string& distance,
                                  fur::FrameParams frame, const fur::Mesh& mesh, int width, int height,
                                  const std::function<void(fur::Preset&, fur::FrameParams&)>& shadow)
{
    for (fur::DirectionalLight& light : frame.stage.lights)
        light.shadows = false;
    ShadowComparison c;
    c.preset = preset.name;
    c.distance = distance;
    c.lights = int(frame.stage.lights.size());
    fur::Preset lit = preset;
    if (!lit.shading.lit())
        lit.shading = fur::findBuiltinPreset("silky-fur")->shading;
    lit.shading.selfShadow = 0.0;
    frame.shellCount = 0;
    fur::Preset shadowed = lit;
    fur::FrameParams shadowedFrame = frame;
    shadow(shadowed, shadowedFrame);
    const Alternated timed = alternated(bench, lit, frame, shadowed, shadowedFrame);
    c.litMs = timed.firstMs;
    c.shadowedMs = timed.secondMs;
    if (c.lights == 1) {
        const fur::MaterialTextures textures = fur::loadMaterialTextures(shadowed.textures, "");
        c.psnrCpu = fur::compareImages(timed.second, fur::renderReference(shadowed, mesh, textures,
                                                                          shadowedFrame, width, height))
                        .psnr;
    }
    bench.renderer().setPreset(preset);
    return c;
}

// Light through the fur at strength 1, density 4.
ShadowComparison selfShadowComparison(Bench& bench, const fur::Preset& preset, const std::string& distance,
                                      const fur::FrameParams& frame, const fur::Mesh& mesh, int width,
                                      int height)
{
    return shadowComparison(bench, preset, distance, frame, mesh, width, height,
                            [](fur::Preset& p, fur::FrameParams&) {
                                p.shading.selfShadow = 1.0;
                                p.shading.selfShadowDensity = 4.0;
                            });
}

// The stage's key light casting the body's shadow.
ShadowComparison bodyShadowComparison(Bench& bench, const fur::Preset& preset, const std::string& distance,
                                      const fur::FrameParams& frame, const fur::Mesh& mesh, int width,
                                      int height)
{
    return shadowComparison(bench, preset, distance, frame, mesh, width, height,
                            [](fur::Preset&, fur::FrameParams& f) { f.stage.lights[0].shadows = true; });
}

// The preset at its authored count with and without fins in one view
// (FinComparison).
FinComparison finComparison(Bench& bench, const fur::Preset& preset, const std::string& distance,
                            fur::FrameParams frame, const fur::Mesh& mesh, int width, int height)
{
    fur::Preset without = preset;
    without.fins = {};
    fur::Preset with = preset;
    if (!with.fins.on())
        with.fins = {0.5, 4.0}; // the bench's fins for a preset without its own
    FinComparison c;
    c.preset = preset.name;
    c.distance = distance;
    c.shells = preset.shells.layers;
    c.strength = with.fins.strength;
    c.fade = with.fins.fade;
    frame.shellCount = 0;
    const Alternated timed = alternated(bench, without, frame, with, frame);
    c.withoutMs = timed.firstMs;
    c.withMs = timed.secondMs;
    const fur::Image& withoutImage = timed.first;
    const fur::Image& withImage = timed.second;
    fur::FrameParams convergedFrame = frame;
    convergedFrame.shellCount = kReferenceShells;
    const fur::Image convergedWithFins = bench.referenceImage(convergedFrame); // `with` is set
    bench.renderer().setPreset(without);
    const fur::Image converged = bench.referenceImage(convergedFrame);
    const std::vector<unsigned char> band = fur::differingPixels(withImage, withoutImage, 0.5 / 255.0);
    std::size_t inBand = 0;
    for (const unsigned char b : band)
        inBand += b;
    c.bandShare = double(inBand) / double(band.size());
    c.psnrWithout = fur::compareImagesWithin(withoutImage, converged, band).psnr;
    c.psnrWith = fur::compareImagesWithin(withImage, converged, band).psnr;
    c.psnrWithToFins = fur::compareImagesWithin(withImage, convergedWithFins, band).psnr;
    const fur::MaterialTextures textures = fur::loadMaterialTextures(with.textures, "");
    c.psnrCpu =
        fur::compareImages(withImage, fur::renderReference(with, mesh, textures, frame, width, height)).psnr;
    bench.renderer().setPreset(preset);
    return c;
}

// The preset close up (CloseUpComparison): the authored count and the
// close-up rule's, timed in turn, each against the converged frame.
CloseUpComparison closeUpComparison(Bench& bench, const fur::Preset& preset, const fur::Bounds& furBounds)
{
    fur::FrameParams frame;
    frame.camera = fur::demoCamera();
    frame.camera.eye *= kCloseUpFactor;
    fur::fitClipPlanes(frame.camera, furBounds);
    frame.model = fur::turntable(0.5);
    frame.timeSeconds = 0.3;
    CloseUpComparison c;
    c.preset = preset.name;
    c.authored = preset.shells.layers;
    fur::FrameParams authored = frame;
    authored.shellCount = preset.shells.layers;
    const fur::FrameStats stats = bench.render(frame);
    c.furDepthPixels = stats.furDepthPixels;
    c.ruleShells = stats.shellCount;
    const Alternated timed = alternated(bench, preset, authored, preset, frame);
    c.authoredMs = timed.firstMs;
    c.ruleMs = timed.secondMs;
    fur::FrameParams converged = frame;
    converged.shellCount = kReferenceShells;
    const fur::Image reference = bench.referenceImage(converged);
    c.psnrAuthored = fur::compareImages(timed.first, reference).psnr;
    c.psnrRule = fur::compareImages(timed.second, reference).psnr;
    return c;
}

// The tiled slots per UV, by real size and triplanar on a sphere
// (ProjectionComparison), with the frame without shells, timed in turn.
ProjectionComparison projectionComparison(Bench& bench, const fur::Preset& preset, fur::FrameParams frame,
                                          int width, int height)
{
    const fur::Mesh sphere = fur::makeUvSphere();
    ProjectionComparison c;
    c.preset = preset.name;
    // The tile the editor starts from: a demo box face's preset units per
    // UV unit over uvScale's U, so the strands are the size they are there.
    c.tileSize =
        fur::findUvIslands(fur::makeRoundedBox()).islands[0].unitsPerUv() / preset.textures.uvScale.x;
    fur::Preset bySize = preset;
    bySize.textures.tileSize = c.tileSize;
    fur::Preset triplanar = bySize;
    triplanar.textures.projection = fur::TextureProjection::Triplanar;
    const fur::Preset layouts[] = {withoutShells(preset), preset, bySize, triplanar};
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    bench.renderer().setMesh(sphere);
    bench.renderer().setTextures(textures);
    frame.shellCount = 0;
    std::vector<double> ms[4];
    fur::Image triplanarImage;
    for (int round = 0; round < 3; ++round)
        for (int k = 0; k < 4; ++k) {
            BenchRow timing;
            bench.renderer().setPreset(layouts[k]);
            const fur::Image image = bench.timed(frame, timing);
            ms[k].push_back(timing.medianMs);
            if (k == 3)
                triplanarImage = image;
        }
    c.noShellsMs = median(ms[0]);
    c.perUvMs = median(ms[1]);
    c.bySizeMs = median(ms[2]);
    c.triplanarMs = median(ms[3]);
    c.psnrCpu = fur::compareImages(triplanarImage,
                                   fur::renderReference(triplanar, sphere, textures, frame, width, height))
                    .psnr;
    return c;
}

// Where a shell fragment's time goes (FragmentProbe): the frame with each
// probe, timed in turn with the frame as drawn; `fillNs` is the plain
// blended fill's time per fragment.
std::vector<FragmentProbe> fragmentProbes(Bench& bench, const fur::Preset& preset, fur::FrameParams frame,
                                          double fillNs)
{
    using Probe = fur::ShellPassProbe;
    struct Case {
        const char* name;
        Probe probe;
        bool mipmaps = false; // the preset's textures mipmapped (trilinear reads)
    };
    Probe hidden, unpacked, noDiffuse, noReads, noDepth, noWind, culled, bare;
    hidden.drawHiddenShells = true;
    unpacked.unpackedReads = true;
    noDiffuse.noDiffuseRead = true;
    noReads.noDiffuseRead = noReads.noMaskRead = true;
    noDepth.noDepthTest = true;
    noWind.noVertexWind = true;
    culled.cullBackFaces = true;
    bare = noReads;
    bare.noDepthTest = bare.noVertexWind = true;
    const Case cases[] = {{"as drawn", {}},
                          {"hidden shells drawn", hidden},
                          {"two reads (unpacked)", unpacked},
                          {"no diffuse read", noDiffuse},
                          {"no texture reads", noReads},
                          {"no depth test", noDepth},
                          {"no vertex wind", noWind},
                          {"back faces culled", culled},
                          {"mipmapped textures", {}, true},
                          {"no reads/depth test/wind", bare}};
    frame.shellCount = 0;
    fur::Renderer& renderer = bench.renderer();
    const auto set = [&](const Case& c) {
        fur::Preset p = preset;
        p.textures.mipmaps = p.textures.mipmaps || c.mipmaps;
        renderer.setPreset(p);
        fur::diagnostics(renderer).setShellPassProbe(c.probe);
    };
    set(cases[0]);
    BenchRow warm;
    const fur::Image drawn = bench.timed(frame, warm);
    std::vector<FragmentProbe> rows;
    // The reads come out of plain shells only (not lit, shaped or grouped);
    // the packed read is lit shells' too, never shaped ones'.
    const bool plain = !preset.shading.lit() && !preset.strand.shaped();
    for (const Case& c : cases) {
        if (!plain && (c.probe.noDiffuseRead || c.probe.noMaskRead))
            continue;
        if (preset.strand.shaped() && c.probe.unpackedReads)
            continue;
        FragmentProbe row;
        row.preset = preset.name;
        row.probe = c.name;
        set(c);
        fur::diagnostics(renderer).setCountShellFragments(true);
        row.fragments = bench.render(frame).shellFragments;
        fur::diagnostics(renderer).setCountShellFragments(false);
        // Alternated with the frame as drawn, so a slow spell falls on both.
        std::vector<double> probeMs, drawnMs;
        fur::Image image;
        BenchRow timing;
        for (int round = 0; round < 3; ++round) {
            set(cases[0]);
            bench.timed(frame, timing);
            drawnMs.push_back(timing.medianMs);
            set(c);
            image = bench.timed(frame, timing);
            probeMs.push_back(timing.medianMs);
        }
        row.ms = median(probeMs);
        row.drawnMs = median(drawnMs);
        row.nsPerFragment = row.ms * 1e6 / double(std::max(1LL, row.fragments));
        row.fillRatio = row.nsPerFragment / std::max(fillNs, 1e-12);
        row.psnrToDrawn = fur::compareImages(image, drawn).psnr;
        rows.push_back(row);
        std::cerr << "probe, " << preset.name << " " << c.name << ": " << row.ms << " ms (as drawn "
                  << row.drawnMs << "), " << row.fillRatio << "x the fill\n";
    }
    fur::diagnostics(renderer).setShellPassProbe({});
    renderer.setPreset(preset);
    return rows;
}

struct BenchOptions {
    std::string out;
    bool quick = false;
    std::string size; // default by --quick
    int frames = 0;   // default by --quick
    std::vector<std::string> presets;
    bool breakdown = false; // only where the demo frame goes (frame_breakdown.hpp)
};

// A UV sphere of about 10k triangles skinned to two palette entries: weight
// on entry 1 rises smoothly across the equator (z from -0.3 r to 0.3 r).
fur::Mesh skinnedSphere()
{
    fur::Mesh mesh = fur::makeUvSphere(25.0, 72, 70);
    fur::MeshDeformation& d = mesh.deformation;
    d.paletteSize = 2;
    d.influences.resize(mesh.vertexCount());
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        const double t = std::clamp((mesh.positions[v].z / 25.0 + 0.3) / 0.6, 0.0, 1.0);
        const double w = t * t * (3.0 - 2.0 * t);
        d.influences[v].joints = {0, 1};
        d.influences[v].weights = {float(1.0 - w), float(w)};
    }
    return mesh;
}

// The skinned sphere posed against the same shape baked into a static mesh.
SkinComparison skinComparison(Bench& bench, const fur::Preset& preset, const fur::FrameParams& view,
                              int width, int height)
{
    const fur::Mesh skinned = skinnedSphere();
    fur::Pose pose;
    pose.palette = {glm::dmat4(1.0),
                    glm::rotate(glm::dmat4(1.0), glm::radians(30.0), glm::dvec3(1.0, 0.0, 0.0))};
    fur::Mesh baked = skinned;
    baked.deformation = {};
    for (std::size_t v = 0; v < baked.vertexCount(); ++v) {
        glm::dvec3 p(0.0);
        glm::dvec3 n(0.0);
        for (int k = 0; k < 2; ++k) {
            const double w = skinned.deformation.influences[v].weights[std::size_t(k)];
            p += w *
                 glm::dvec3(pose.palette[std::size_t(k)] * glm::dvec4(glm::dvec3(skinned.positions[v]), 1.0));
            n += w * (glm::dmat3(pose.palette[std::size_t(k)]) * glm::dvec3(skinned.normals[v]));
        }
        baked.positions[v] = glm::vec3(p);
        baked.normals[v] = glm::vec3(glm::normalize(n));
    }
    SkinComparison c;
    c.preset = preset.name;
    c.triangles = skinned.triangleCount();
    c.shells = preset.shells.layers;
    fur::FrameParams frame = view;
    frame.shellCount = 0;
    bench.renderer().setPreset(preset);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    bench.renderer().setTextures(textures);
    // Alternated, so a drift of the machine's speed falls on both.
    std::vector<double> staticMs, skinnedMs;
    fur::Image skinnedImage;
    for (int round = 0; round < 3; ++round) {
        BenchRow timing;
        bench.renderer().setMesh(baked);
        frame.pose = {};
        bench.timed(frame, timing);
        staticMs.push_back(timing.medianMs);
        bench.renderer().setMesh(skinned);
        frame.pose = pose;
        skinnedImage = bench.timed(frame, timing);
        skinnedMs.push_back(timing.medianMs);
    }
    c.staticMs = median(staticMs);
    c.skinnedMs = median(skinnedMs);
    c.psnrCpu = fur::compareImages(skinnedImage,
                                   fur::renderReference(preset, skinned, textures, frame, width, height))
                    .psnr;
    return c;
}

int bench(const BenchOptions& o)
{
    const bool quick = o.quick;
    keepFreedHeapForTiming();
    if (o.breakdown) {
        // The editor's side-by-side size (docs/benchmarks.md, "Against the original demo").
        const auto [w, h] = parseSize(o.size.empty() ? "1240x680" : o.size, "--size");
        return frameBreakdown(
            {o.out, w, h,
             o.frames > 0 ? o.frames
             : quick      ? 3
                          : 9,
             o.presets.empty() ? std::vector<std::string>{"leopard", "cow", "chick", "timber-wolf", "moss"}
                               : o.presets});
    }
    const auto [width, height] = parseSize(!o.size.empty() ? o.size
                                           : quick         ? "640x360"
                                                           : "1280x720",
                                           "--size");
    const int frames = o.frames > 0 ? o.frames : quick ? 3 : 9;
    std::vector<std::string> presets = o.presets;
    if (presets.empty()) {
        if (quick)
            presets = {"leopard", "moss"};
        else
            for (const fur::BuiltinPreset& b : fur::builtinPresets())
                presets.push_back(b.id);
    }
    const std::vector<int> fixedCounts =
        quick ? std::vector<int>{4, 16, 64} : std::vector<int>{2, 4, 8, 16, 32, 64, 128};
    const Distance distances[] = {{"near", 0.6}, {"medium", 2.0}, {"far", 6.0}};

    Bench bench(width, height, frames);
    BenchReport report;
    report.renderer = fur::Renderer::contextDescription();
    report.width = width;
    report.height = height;
    report.frames = frames;
    const fur::Mesh mesh = fur::makeRoundedBox();
    bench.renderer().setMesh(mesh);

    // The fixed counts, the authored count and half of it, each once.
    const auto countsFor = [&](int authored) {
        std::vector<int> counts = fixedCounts;
        counts.push_back(authored);
        counts.push_back(std::max(1, authored / 2)); // the most the LOD rule ever draws grouped
        std::sort(counts.begin(), counts.end());
        counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
        return counts;
    };
    // Prefiltered shells at fixed counts below the authored one (the LOD
    // rule's own choice is the adaptive row).
    const std::vector<int> prefilteredCounts =
        quick ? std::vector<int>{1, 3} : std::vector<int>{1, 2, 3, 4, 8};
    const auto prefilteredFor = [&](const fur::Preset& preset) {
        std::vector<int> counts;
        if (fur::prefilterable(preset))
            for (int m : prefilteredCounts)
                if (m < preset.shells.layers)
                    counts.push_back(m);
        return counts;
    };
    std::size_t total = 0;
    for (const std::string& id : presets) {
        const auto preset = fur::findBuiltinPreset(id);
        if (!preset)
            throw UsageError("no built-in preset '" + id + "'");
        // + adaptive row, two floor rows, lit
        const std::vector<int> prefiltered = prefilteredFor(*preset);
        const auto stacks =
            std::count_if(prefiltered.begin(), prefiltered.end(), [](int m) { return m > 1; });
        total += 3 * (countsFor(preset->shells.layers).size() + prefiltered.size() + std::size_t(stacks) + 4);
    }
    std::size_t done = 0;
    for (const std::string& id : presets) {
        const auto preset = fur::findBuiltinPreset(id); // every id was checked above
        const fur::MaterialTextures textures = fur::loadMaterialTextures(preset->textures, "");
        bench.renderer().setPreset(*preset);
        bench.renderer().setTextures(textures);
        const fur::Bounds furBounds = bench.renderer().furBounds();

        for (const Distance& d : distances) {
            fur::FrameParams frame;
            frame.camera = fur::demoCamera();
            frame.camera.eye *= d.factor;
            fur::fitClipPlanes(frame.camera, furBounds);
            frame.model = fur::turntable(0.5);
            frame.timeSeconds = 0.3;
            // The fur's depth on screen as the LOD rule measures it.
            frame.shellCount = 0;
            const double depthPx = bench.render(frame).furDepthPixels;

            fur::FrameParams refFrame = frame;
            refFrame.shellCount = kReferenceShells;
            const fur::Image reference = bench.referenceImage(refFrame);

            // A row of this view: `params` timed, its last image against the converged fur.
            const auto measured = [&](const fur::FrameParams& params, BenchRow& row) {
                row.preset = preset->name;
                row.distance = d.name;
                row.furDepthPixels = depthPx;
                const fur::Image image = bench.timed(params, row);
                const fur::ImageDifference diff = fur::compareImages(image, reference);
                row.rmse = diff.rmse;
                row.psnr = diff.psnr;
                row.ssim = diff.ssim;
                return image;
            };
            fur::Image authoredImage;
            for (int count : countsFor(preset->shells.layers)) {
                BenchRow row;
                row.shells = count;
                row.authored = count == preset->shells.layers;
                frame.shellCount = count;
                const fur::Image image = measured(frame, row);
                {
                    fur::FrameParams floatFrame = frame;
                    floatFrame.precision = fur::BlendPrecision::Float;
                    bench.render(floatFrame);
                    row.psnrFloat = fur::compareImages(bench.read(), reference).psnr;
                }
                if (row.authored) {
                    authoredImage = image;
                    const fur::Image cpu =
                        fur::renderReference(*preset, mesh, textures, frame, width, height);
                    row.psnrCpu = fur::compareImages(image, cpu).psnr;
                }
                report.rows.push_back(row);
                ++done;
                std::cerr << "[" << done << "/" << total << "] " << row.preset << " " << row.distance << " "
                          << count << " shells: " << row.medianMs << " ms, " << row.psnr << " dB\n";
            }
            // Each count as M drawn shells, and (from 2) as one drawn shell
            // reading the M layers (stacked).
            for (int count : prefilteredFor(*preset))
                for (const bool stacked : {false, true}) {
                    if (stacked && count < 2)
                        continue;
                    BenchRow row;
                    row.shells = count;
                    row.prefiltered = true;
                    row.stacked = stacked;
                    fur::FrameParams prefiltered = frame;
                    prefiltered.shellCount = count;
                    prefiltered.prefiltered = true;
                    prefiltered.prefilteredStack = stacked;
                    row.psnrAuthored = fur::compareImages(measured(prefiltered, row), authoredImage).psnr;
                    report.rows.push_back(row);
                    ++done;
                    std::cerr << "[" << done << "/" << total << "] " << row.preset << " " << row.distance
                              << " " << count << (stacked ? " prefiltered stacked: " : " prefiltered: ")
                              << row.medianMs << " ms, " << row.psnr << " dB, " << row.psnrAuthored
                              << " dB to the authored frame\n";
                }
            // The preset's LOD rule (as `fur render --shells auto`).
            {
                fur::Preset adaptive = *preset;
                adaptive.lod.enabled = true;
                bench.renderer().setPreset(adaptive);
                BenchRow row;
                row.adaptive = true;
                frame.shellCount = 0;
                const fur::FrameStats stats = bench.render(frame);
                row.shells = stats.shellCount;
                row.prefiltered = stats.prefiltered;
                row.stacked = stats.prefilteredStack;
                row.psnrAuthored = fur::compareImages(measured(frame, row), authoredImage).psnr;
                report.rows.push_back(row);
                bench.renderer().setPreset(*preset);
                ++done;
                std::cerr << "[" << done << "/" << total << "] " << row.preset << " " << row.distance
                          << " auto (" << row.shells << (row.prefiltered ? " prefiltered" : "")
                          << " shells): " << row.medianMs << " ms, " << row.psnr << " dB\n";
            }
            report.floors.push_back(frameFloor(bench, *preset, d.name, frame, report.rows));
            done += 2;
            // Under the default stage, its key light alone, and its ambient alone.
            report.lit.push_back(litComparison(bench, *preset, d.name, frame, mesh, width, height));
            fur::FrameParams fewer = frame;
            fewer.stage.lights.resize(1);
            report.lit.push_back(litComparison(bench, *preset, d.name, fewer, mesh, width, height));
            fewer.stage.lights.clear();
            report.lit.push_back(litComparison(bench, *preset, d.name, fewer, mesh, width, height));
            if (&d == &distances[0]) {
                // Self-shadowing near, under the default stage and its key light alone.
                report.selfShadows.push_back(
                    selfShadowComparison(bench, *preset, d.name, frame, mesh, width, height));
                fewer.stage.lights = frame.stage.lights;
                fewer.stage.lights.resize(1);
                report.selfShadows.push_back(
                    selfShadowComparison(bench, *preset, d.name, fewer, mesh, width, height));
                const ShadowComparison& s = report.selfShadows.back();
                std::cerr << "self-shadow, " << preset->name << ": " << s.shadowedMs << " ms against "
                          << s.litMs << " ms lit (1 light), " << s.psnrCpu << " dB\n";
                // The key light's body shadow, under the default stage and the key light alone.
                report.bodyShadows.push_back(
                    bodyShadowComparison(bench, *preset, d.name, frame, mesh, width, height));
                report.bodyShadows.push_back(
                    bodyShadowComparison(bench, *preset, d.name, fewer, mesh, width, height));
                const ShadowComparison& b = report.bodyShadows.back();
                std::cerr << "body shadow, " << preset->name << ": " << b.shadowedMs << " ms against "
                          << b.litMs << " ms lit (1 light), " << b.psnrCpu << " dB\n";
            }
            report.fins.push_back(finComparison(bench, *preset, d.name, frame, mesh, width, height));
            std::cerr << "fins, " << preset->name << " " << d.name << ": band "
                      << report.fins.back().bandShare * 100.0 << "%, " << report.fins.back().psnrWithout
                      << " dB without, " << report.fins.back().psnrWith << " dB with\n";
            ++done;
        }

        // One instanced draw against one draw per shell, at the authored count, near.
        fur::FrameParams frame;
        frame.camera = fur::demoCamera();
        frame.camera.eye *= distances[0].factor;
        fur::fitClipPlanes(frame.camera, furBounds);
        frame.model = fur::turntable(0.5);
        frame.timeSeconds = 0.3;
        DrawComparison draws;
        draws.preset = preset->name;
        draws.shells = preset->shells.layers;
        BenchRow instanced, separate;
        const fur::Image a = bench.timed(frame, instanced);
        fur::diagnostics(bench.renderer()).setSeparateShellDraws(true);
        const fur::Image b = bench.timed(frame, separate);
        fur::diagnostics(bench.renderer()).setSeparateShellDraws(false);
        draws.instancedMs = instanced.medianMs;
        draws.separateMs = separate.medianMs;
        draws.identical = a.pixels == b.pixels;
        if (!draws.identical)
            throw fur::Error::at("fur bench", preset->name,
                                 "one draw per shell gave a different image than one instanced draw");

        // The shell pass per fragment against the machine's blended fill.
        fur::diagnostics(bench.renderer()).setCountShellFragments(true);
        const long long fragments = bench.render(frame).shellFragments;
        fur::diagnostics(bench.renderer()).setCountShellFragments(false);
        draws.shellFragments = fragments;
        const fur::FillRate fill =
            fur::measureBlendedFill(bench.framebuffer(), width, height, fragments, frames);
        draws.fillNsPerFragment = fill.secondsPerFragment * 1e9;
        draws.frameNsPerFragment = instanced.medianMs * 1e6 / double(std::max(1LL, fragments));
        {
            // The clear and the base pass are not a shell fragment's: the
            // frame without shells timed in turn with the frame as drawn.
            const Alternated pass = alternated(bench, *preset, frame, withoutShells(*preset), frame);
            draws.passNsPerFragment =
                std::max(0.0, pass.firstMs - pass.secondMs) * 1e6 / double(std::max(1LL, fragments));
            bench.renderer().setPreset(*preset);
        }
        report.draws.push_back(draws);
        const std::vector<FragmentProbe> probes =
            fragmentProbes(bench, *preset, frame, draws.fillNsPerFragment);
        report.probes.insert(report.probes.end(), probes.begin(), probes.end());
        report.closeUps.push_back(closeUpComparison(bench, *preset, furBounds));
        std::cerr << "close-up, " << preset->name << ": " << report.closeUps.back().ruleShells
                  << " shells at " << report.closeUps.back().furDepthPixels
                  << " px: " << report.closeUps.back().psnrRule << " dB (authored "
                  << report.closeUps.back().psnrAuthored << " dB)\n";
    }
    // Skinning's cost on the first preset, near.
    {
        const auto preset = fur::findBuiltinPreset(presets.front());
        fur::FrameParams frame;
        frame.camera = fur::demoCamera();
        frame.camera.eye *= distances[0].factor;
        fur::fitClipPlanes(frame.camera, fur::makeUvSphere().bounds().grown(10.0));
        frame.model = fur::turntable(0.5);
        frame.timeSeconds = 0.3;
        report.skins.push_back(skinComparison(bench, *preset, frame, width, height));
        // Each preset's tiled slots per UV, by real size and triplanar.
        for (const std::string& id : presets) {
            report.projections.push_back(
                projectionComparison(bench, *fur::findBuiltinPreset(id), frame, width, height));
            const ProjectionComparison& c = report.projections.back();
            std::cerr << "triplanar, " << c.preset << ": " << c.triplanarMs << " ms (by size " << c.bySizeMs
                      << ", per UV " << c.perUvMs << ", no shells " << c.noShellsMs << ")\n";
        }
        std::cerr << "skinned against static (" << report.skins.back().triangles
                  << " triangles): " << report.skins.back().skinnedMs << " / " << report.skins.back().staticMs
                  << " ms\n";
    }
    const std::vector<std::string> written = writeBenchReport(report, o.out);
    for (const std::string& f : written)
        std::cout << "wrote " << f << "\n";
    return 0;
}

} // namespace

Command addBenchCommand(CLI::App& fur)
{
    auto o = std::make_shared<BenchOptions>();
    CLI::App* app = fur.add_subcommand("bench", "run time against error for the built-in presets");
    app->footer(R"(For each built-in preset on the rounded box, at three camera distances (fur depth on
screen large, medium, small), renders with fixed shell counts 2..128 (opacity corrected;
fewer than authored are grouped), half the authored count and the authored count, times
each (median of N frames after a warm-up, each finished with glFinish) and measures its
error against a 256-shell render of the same view blended in half float (RMSE, PSNR,
SSIM), both as the 8-bit target blends and with float blending (--precision float);
prefiltered shells at 1, 2, 3, 4 and 8 (below the authored count, unlit unshaped presets),
also against the authored count's frame (keeps the look: 45 dB against both); the
preset's adaptive shell count (its LOD rule) against the authored one; the authored count
against the CPU reference renderer; and the view's floor (the frame without shells and
with one uncorrected shell: the most any shell count can gain). Also: one instanced draw
against one draw per shell (the images must be identical) and the shell pass's time per
fragment against a plain blended textured fill (the fill-rate ceiling); and each preset lit
against unlit at its authored count under the default light stage, its key light alone and
its ambient alone (an unlit preset lit by Silky Fur's shading block), and near under the
default stage and its key light alone without and with self-shadowing, and without and with the key
light casting the body's shadow; and the first
preset on a 10k-triangle sphere skinned to two transforms against the same shape static;
and each preset with and without fins (its own, or strength 0.5 fade 4) in the silhouette band
(the pixels the fins change), against 256 shells without and with the same fins; and each
preset close up (the demo camera at 0.15 of its distance) at its authored count
against the close-up rule's added shells, both against 256 shells; and each preset on a UV
sphere with its tiled slots per UV, by real size and triplanar (the tile its uvScale gives
on the demo box), each against the frame without shells.

Writes DIR/results.csv, DIR/floors.csv, DIR/lit.csv, DIR/selfshadow.csv, DIR/shadowmap.csv, DIR/skin.csv, DIR/fins.csv, DIR/probes.csv,
DIR/closeup.csv, DIR/projection.csv, DIR/results.md and DIR/time-vs-error.png.)");
    app->add_option("--out", o->out, "results folder")->required()->type_name("DIR");
    app->add_flag("--quick", o->quick, "Leopard and Moss, 640x360, shell counts 4/16/64, 3 frames");
    app->add_option("--size", o->size, "image size (default 1280x720)")->check(sizeCheck())->type_name("WxH");
    app->add_option("--frames", o->frames, "timed frames per row (default 9)")->check(CLI::Range(1, 1000));
    app->add_flag(
        "--breakdown", o->breakdown,
        "only where the demo frame goes: each demo preset (or --presets) on the box under the demo "
        "camera at 1240x680 (or --size), as drawn, with back faces culled, hidden shells drawn, no "
        "texture reads, no depth test, and on the box of 4 and 20 segments (a lit preset also without "
        "its shadows and without each of the fur's shadow passes); each with its time, the "
        "CPU the calling thread and all threads spent per frame, its shell fragments and its PSNR to "
        "the frame as drawn; writes DIR/breakdown.csv and DIR/breakdown.md");
    app->add_option("--presets", o->presets, "built-in ids (default all eight)")
        ->delimiter(',')
        ->type_name("LIST");
    return {app, [o] { return bench(*o); }};
}

} // namespace furcli
