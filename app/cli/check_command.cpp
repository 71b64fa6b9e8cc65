// check: every built-in preset on the GPU against the CPU reference, with
// the threshold the tests hold the GPU path to: a user's way to see that
// their driver draws the fur right.

#include "commands.hpp"

#include <fur/image/image_metrics.hpp>
#include <fur/material/material_textures.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/offscreen.hpp>
#include <fur/render/renderer.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>

namespace furcli {

namespace {

struct CheckOptions {
    std::string size = "256x256";
    std::vector<std::string> presets;
    double threshold = fur::kReferenceFurMatchDb;
    double p999 = fur::kReferenceFurMatchP999 * 255.0; // in 1/255 steps
};

int run(const CheckOptions& o)
{
    const auto [width, height] = parseSize(o.size, "--size");
    std::vector<fur::Preset> presets;
    if (o.presets.empty()) {
        for (const fur::BuiltinPreset& b : fur::builtinPresets())
            presets.push_back(*fur::findBuiltinPreset(b.id));
    }
    for (const std::string& id : o.presets) {
        const auto p = fur::findBuiltinPreset(id);
        if (!p)
            throw UsageError("no built-in preset '" + id + "'");
        presets.push_back(*p);
    }

    fur::OffscreenContext context;
    fur::Renderer renderer;
    fur::OffscreenFramebuffer framebuffer(width, height);
    std::cout << "GPU: " << fur::Renderer::contextDescription() << "\n"
              << "Each preset on the rounded box and the sphere in " << std::size(fur::kReferenceViews)
              << " views at " << width << "x" << height
              << ", GPU against the CPU reference on the pixels either draws (fur and mesh, not the "
                 "background): the lowest PSNR must reach "
              << o.threshold << " dB and the 99.9th percentile of a pixel's difference stay within " << o.p999
              << "/255.\n\n";
    int failed = 0;
    for (const fur::Preset& preset : presets) {
        const fur::MaterialTextures textures =
            fur::loadMaterialTextures(preset.textures, "", fur::Renderer::maxTextureSize());
        renderer.setPreset(preset);
        renderer.setTextures(textures);
        double lowest = std::numeric_limits<double>::infinity();
        double largest = 0.0;
        std::string where;
        for (const char* shape : {"box", "sphere"}) {
            const fur::Mesh mesh = *fur::makeBuiltinShape(shape);
            renderer.setMesh(mesh);
            for (const fur::ReferenceView& v : fur::kReferenceViews) {
                const fur::FrameParams f = fur::referenceViewFrame(v);
                renderer.render(f, {framebuffer.framebuffer(), 0, 0, width, height});
                const float background[3] = {float(f.background.r), float(f.background.g),
                                             float(f.background.b)};
                const fur::FurPixelDifference d = fur::compareFurPixels(
                    framebuffer.read(), fur::renderReference(preset, mesh, textures, f, width, height),
                    background);
                if (d.within.psnr < lowest) {
                    lowest = d.within.psnr;
                    where = std::string(shape) + ", " + v.name;
                }
                largest = std::max(largest, d.p999 * 255.0);
            }
        }
        const bool ok = lowest >= o.threshold && largest <= o.p999 + 1e-6;
        failed += ok ? 0 : 1;
        char line[200];
        std::snprintf(line, sizeof line, "%-12s %6.2f dB (lowest: %s), p99.9 %4.1f/255  %s\n",
                      preset.name.c_str(), lowest, where.c_str(), largest, ok ? "ok" : "BELOW THE THRESHOLD");
        std::cout << line;
    }
    std::cout << "\n"
              << (failed == 0 ? "every preset draws as the reference does\n"
                              : std::to_string(failed) + " preset(s) below the threshold: this GL draws the "
                                                         "fur differently from the reference\n");
    return failed == 0 ? 0 : 1;
}

} // namespace

Command addCheckCommand(CLI::App& fur)
{
    auto o = std::make_shared<CheckOptions>();
    CLI::App* app = fur.add_subcommand(
        "check", "check that this machine's GL draws the built-in presets as the reference");
    app->footer("Renders every built-in preset on the GPU and with the CPU reference renderer (the tests' "
                "oracle) and prints, over the pixels either draws, the lowest PSNR and the largest 99.9th "
                "percentile of a pixel's difference per preset against the thresholds the tests use. Exit "
                "code 0 when every preset meets both, 1 when one falls short.");
    app->add_option("--size", o->size, "image size")
        ->check(sizeCheck())
        ->type_name("WxH")
        ->capture_default_str();
    app->add_option("--presets", o->presets, "built-in ids (default all five)")
        ->delimiter(',')
        ->type_name("LIST");
    app->add_option("--threshold", o->threshold, "lowest PSNR that passes, dB")
        ->check(CLI::Range(0.0, 200.0))
        ->capture_default_str();
    app->add_option("--p999", o->p999, "largest 99.9th percentile of a pixel's difference that passes, 1/255")
        ->check(CLI::Range(0.0, 255.0))
        ->capture_default_str();
    return {app, [o] { return run(*o); }};
}

} // namespace furcli
