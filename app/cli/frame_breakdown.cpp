#include "frame_breakdown.hpp"

#include "bench_report.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/renderer.hpp>
#include <fur/render/renderer_diagnostics.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <optional>
#include <sstream>

namespace furcli {

namespace {

// One way of drawing the frame: a probe of the shell pass, the box
// tessellated with this many segments a side (the built-in box has 10), or
// a lit preset's stage without its shadows.
struct Variation {
    const char* name;
    fur::ShellPassProbe probe;
    int boxSegments = 10;
    bool shadows = true;
};

std::vector<Variation> variations(bool lit)
{
    fur::ShellPassProbe culled, hidden, noReads, noDepth;
    culled.cullBackFaces = true;
    hidden.drawHiddenShells = true;
    noReads.noDiffuseRead = true;
    noReads.noMaskRead = true;
    noDepth.noDepthTest = true;
    std::vector<Variation> all = {{"as drawn", {}},
                                  {"back faces culled", culled},
                                  {"hidden shells drawn", hidden},
                                  {"no texture reads", noReads},
                                  {"no depth test", noDepth},
                                  {"box of 4 segments", {}, 4},
                                  {"box of 20 segments", {}, 20}};
    if (lit) {
        // The default stage's key light casts: the body's map, the fur's two
        // passes and every receiver's reads, then without each fur pass.
        fur::ShellPassProbe noStart, noCoverage, neither;
        noStart.noFurShadowStart = neither.noFurShadowStart = true;
        noCoverage.noFurShadowCoverage = neither.noFurShadowCoverage = true;
        all.push_back({"no shadows", {}, 10, false});
        all.push_back({"no fur shadow start", noStart});
        all.push_back({"no fur shadow coverage", noCoverage});
        all.push_back({"neither fur shadow pass", neither});
    }
    return all;
}

double cpuMilliseconds(clockid_t clock)
{
    timespec t{};
    clock_gettime(clock, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

struct Row {
    std::string preset, variation;
    double medianMs = 0.0, mainCpuMs = 0.0, allCpuMs = 0.0;
    long long shellFragments = 0;
    std::size_t triangles = 0;
    double psnrToDrawn = 0.0; // infinity: the same image
};

} // namespace

void keepFreedHeapForTiming()
{
#if defined(__GLIBC__)
    // Setting one threshold stops glibc moving the other with the sizes it
    // sees: large blocks (from 128 KiB) would go to mmap and back every
    // frame. Both at what the dynamic rule would reach (32 MiB for mmap).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

int frameBreakdown(const BreakdownOptions& o)
{
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec)
        throw fur::Error::at(o.out, "fur bench --breakdown", "cannot create the folder: " + ec.message());
    fur::OffscreenContext context;
    fur::Renderer renderer;
    fur::OffscreenFramebuffer fb(o.width, o.height);
    const fur::RenderTarget target{fb.framebuffer(), 0, 0, o.width, o.height};
    std::vector<Row> rows;
    for (const std::string& id : o.presets) {
        const std::optional<fur::Preset> preset = fur::findBuiltinPreset(id);
        if (!preset)
            throw fur::Error::at(id, "fur bench --presets", "no built-in preset of that id");
        renderer.setPreset(*preset);
        renderer.setTextures(fur::loadMaterialTextures(preset->textures, ""));
        fur::Image drawn;
        for (const Variation& v : variations(preset->shading.lit())) {
            renderer.setMesh(fur::makeRoundedBox(25.0, 5.0, v.boxSegments));
            fur::diagnostics(renderer).setShellPassProbe(v.probe);
            fur::FrameParams frame; // the demo camera, the authored count, the default stage
            if (!v.shadows)
                for (fur::DirectionalLight& light : frame.stage.lights)
                    light.shadows = false;
            // The fragments first, in a frame of their own (the query waits).
            fur::diagnostics(renderer).setCountShellFragments(true);
            const fur::FrameStats counted = renderer.render(frame, target);
            fur::diagnostics(renderer).setCountShellFragments(false);
            renderer.render(frame, target); // warm
            std::vector<double> ms;
            fur::Renderer::finish();
            const double main0 = cpuMilliseconds(CLOCK_THREAD_CPUTIME_ID);
            const double all0 = cpuMilliseconds(CLOCK_PROCESS_CPUTIME_ID);
            for (int i = 0; i < o.frames; ++i) {
                // The wind moves, as in the editor's animated view.
                frame.timeSeconds = 0.016 * (i + 1);
                const auto start = std::chrono::steady_clock::now();
                renderer.render(frame, target);
                fur::Renderer::finish();
                ms.push_back(
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                        .count());
            }
            Row row;
            row.mainCpuMs = (cpuMilliseconds(CLOCK_THREAD_CPUTIME_ID) - main0) / o.frames;
            row.allCpuMs = (cpuMilliseconds(CLOCK_PROCESS_CPUTIME_ID) - all0) / o.frames;
            std::sort(ms.begin(), ms.end());
            row.medianMs = ms[ms.size() / 2];
            row.preset = preset->name;
            row.variation = v.name;
            row.shellFragments = counted.shellFragments;
            row.triangles = counted.triangles;
            // The image at the first frame's time, against the frame as drawn.
            frame.timeSeconds = 0.0;
            renderer.render(frame, target);
            const fur::Image image = fb.read();
            if (drawn.empty())
                drawn = image;
            row.psnrToDrawn = fur::compareImages(image, drawn).psnr;
            rows.push_back(row);
        }
        fur::diagnostics(renderer).setShellPassProbe({});
    }
    std::ostringstream csv, md;
    csv << "preset,variation,median_ms,main_cpu_ms,all_cpu_ms,shell_fragments,triangles,psnr_to_drawn\n";
    md << "| preset | variation | ms | main thread CPU ms | all threads CPU ms | shell fragments | triangles "
          "| PSNR to drawn dB |\n|---|---|---|---|---|---|---|---|\n";
    for (const Row& r : rows) {
        const std::string psnr = number(r.psnrToDrawn, 2);
        csv << r.preset << ',' << r.variation << ',' << number(r.medianMs, 3) << ',' << number(r.mainCpuMs, 3)
            << ',' << number(r.allCpuMs, 3) << ',' << r.shellFragments << ',' << r.triangles << ',' << psnr
            << '\n';
        md << "| " << r.preset << " | " << r.variation << " | " << number(r.medianMs, 2) << " | "
           << number(r.mainCpuMs, 2) << " | " << number(r.allCpuMs, 2) << " | " << r.shellFragments << " | "
           << r.triangles << " | " << psnr << " |\n";
    }
    fur::writeFileAtomically((std::filesystem::path(o.out) / "breakdown.csv").string(), csv.str());
    fur::writeFileAtomically((std::filesystem::path(o.out) / "breakdown.md").string(), md.str());
    std::cout << md.str();
    return 0;
}

} // namespace furcli
