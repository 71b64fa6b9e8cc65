#include "bench_report.hpp"

#include "plot.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

namespace furcli {

std::string number(double v, int precision)
{
    if (std::isinf(v))
        return v > 0 ? "inf" : "-inf";
    if (std::isnan(v))
        return "nan"; // not measured
    std::ostringstream s;
    s << std::fixed << std::setprecision(precision) << v;
    return s.str();
}

namespace {

std::string csv(const BenchReport& r)
{
    std::ostringstream s;
    s << "preset,distance,fur_depth_px,shells,authored,adaptive,median_ms,min_ms,max_ms,rmse,psnr_db,ssim,"
         "psnr_cpu_db,psnr_float_db,prefiltered,psnr_authored_db,stacked\n";
    for (const BenchRow& row : r.rows)
        s << row.preset << "," << row.distance << "," << number(row.furDepthPixels, 2) << "," << row.shells
          << "," << (row.authored ? 1 : 0) << "," << (row.adaptive ? 1 : 0) << "," << number(row.medianMs, 3)
          << "," << number(row.minMs, 3) << "," << number(row.maxMs, 3) << "," << number(row.rmse, 6) << ","
          << number(row.psnr, 2) << "," << number(row.ssim, 5) << ","
          << (row.psnrCpu >= 0 ? number(row.psnrCpu, 2) : "") << ","
          << (row.adaptive || row.prefiltered ? "" : number(row.psnrFloat, 2)) << ","
          << (row.prefiltered ? 1 : 0) << "," << (row.psnrAuthored >= 0 ? number(row.psnrAuthored, 2) : "")
          << "," << (row.stacked ? 1 : 0) << "\n";
    return s.str();
}

std::string markdown(const BenchReport& r)
{
    std::ostringstream s;
    s << "# fur bench\n\nRenderer: " << r.renderer << "  \n"
      << r.width << "x" << r.height << ", median of " << r.frames
      << " frames after a warm-up, each finished with glFinish. Frames render into RGBA8; error is against "
      << "a 256-shell render of the same view (opacity corrected) blended in half float, the limit the "
         "shells "
      << "converge to; `float` is the same frame blended in half float and resolved with dithering "
         "(`--precision float`); `cpu` is the authored count against the CPU reference (both RGBA8).\n\n"
      << "| preset | distance | fur depth (px) | shells | median ms (min-max) | RMSE | PSNR dB | SSIM | "
         "float "
         "PSNR dB | cpu PSNR dB |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchRow& row : r.rows)
        s << "| " << row.preset << " | " << row.distance << " | " << number(row.furDepthPixels, 1) << " | "
          << row.shells << (row.prefiltered ? row.stacked ? " prefiltered stacked" : " prefiltered" : "")
          << (row.adaptive   ? " (auto)"
              : row.authored ? " (authored)"
                             : "")
          << " | " << number(row.medianMs, 2) << " (" << number(row.minMs, 2) << "-" << number(row.maxMs, 2)
          << ") | " << number(row.rmse, 5) << " | " << number(row.psnr, 2) << " | " << number(row.ssim, 4)
          << " | " << (row.adaptive || row.prefiltered ? "" : number(row.psnrFloat, 2)) << " | "
          << (row.psnrCpu >= 0 ? number(row.psnrCpu, 2) : "") << " |\n";
    const auto authoredOf = [&](const BenchRow& a) -> const BenchRow* {
        for (const BenchRow& n : r.rows)
            if (n.authored && !n.adaptive && n.preset == a.preset && n.distance == a.distance)
                return &n;
        return nullptr;
    };
    const auto floorOf = [&](const BenchRow& a) -> const FrameFloor* {
        for (const FrameFloor& f : r.floors)
            if (f.preset == a.preset && f.distance == a.distance)
                return &f;
        return nullptr;
    };
    // The criterion (docs/benchmarks.md): 45 dB against the converged fur and
    // against the authored count's frame.
    const auto keepsTheLook = [](const BenchRow& a) {
        return a.psnr >= kKeepsTheLookDb && a.psnrAuthored >= kKeepsTheLookDb ? "yes" : "no";
    };
    s << "\n## The adaptive shell count against the authored count\n\n"
      << "The preset's LOD rule switched on. Keeps the look: at least " << number(kKeepsTheLookDb, 0)
      << " dB against the converged fur and against the authored count's frame.\n\n"
      << "| preset | distance | fur depth (px) | auto shells | speed-up | PSNR dB | PSNR cost dB | "
         "PSNR to authored dB | keeps the look |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchRow& a : r.rows) {
        const BenchRow* n = a.adaptive ? authoredOf(a) : nullptr;
        if (n)
            s << "| " << a.preset << " | " << a.distance << " | " << number(a.furDepthPixels, 1) << " | "
              << a.shells << " of " << n->shells
              << (a.prefiltered ? a.stacked ? " prefiltered stacked" : " prefiltered" : "") << " | "
              << number(n->medianMs / std::max(a.medianMs, 1e-9), 2) << "x | " << number(a.psnr, 2) << " | "
              << number(n->psnr - a.psnr, 2) << " | " << number(a.psnrAuthored, 2) << " | " << keepsTheLook(a)
              << " |\n";
    }
    s << "\n## Prefiltered shells\n\n"
      << "Each drawn shell one read of its group's composite (fur/render/prefiltered_shells.hpp), at "
         "fixed counts in every view; the speed-up over the authored count, the frame against the "
         "view's floor (one uncorrected shell), and the error against the converged fur and against the "
         "authored count's frame.\n\n"
      << "| preset | distance | fur depth (px) | shells | median ms | speed-up | / floor | PSNR dB | PSNR to "
         "authored dB | keeps the look |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchRow& a : r.rows) {
        const BenchRow* n = a.prefiltered && !a.adaptive ? authoredOf(a) : nullptr;
        const FrameFloor* f = n ? floorOf(a) : nullptr;
        if (n)
            s << "| " << a.preset << " | " << a.distance << " | " << number(a.furDepthPixels, 1) << " | "
              << a.shells << " of " << n->shells << (a.stacked ? " stacked" : "") << " | "
              << number(a.medianMs, 2) << " | " << number(n->medianMs / std::max(a.medianMs, 1e-9), 2)
              << "x | " << (f ? number(a.medianMs / std::max(f->oneShellMs, 1e-9), 2) + "x" : "") << " | "
              << number(a.psnr, 2) << " | " << number(a.psnrAuthored, 2) << " | " << keepsTheLook(a)
              << " |\n";
    }
    s << "\n## The frame's floor: what any shell count could gain\n\n"
      << "The authored count's frame against the same frame without shells (clear and base mesh) and "
         "with one uncorrected shell (the cheapest frame that draws fur); authored / one shell is the "
         "largest speed-up any shell count can give in that view. Then the LOD rule's choice and the "
         "one-shell frame timed in turn (three rounds each, the median of their medians): the rule's "
         "frame against its floor.\n\n"
      << "| preset | distance | authored ms | no shells ms | one shell ms | largest speed-up | "
         "rule ms (in turn) | one shell ms (in turn) | rule / floor |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
    for (const FrameFloor& f : r.floors)
        s << "| " << f.preset << " | " << f.distance << " | " << number(f.authoredMs, 2) << " | "
          << number(f.noShellsMs, 2) << " | " << number(f.oneShellMs, 2) << " | "
          << number(f.authoredMs / std::max(f.oneShellMs, 1e-9), 2) << "x | " << number(f.ruleMs, 2) << " | "
          << number(f.ruleOneShellMs, 2) << " | " << number(f.ruleMs / std::max(f.ruleOneShellMs, 1e-9), 2)
          << "x |\n";
    s << "\n## Lit against unlit\n\n"
      << "The preset at its authored count under the default stage (key, fill and rim lights, a "
         "hemisphere; 3 lights), under its key light and hemisphere alone (1 light) and under the "
         "hemisphere alone (0 lights), lit by its own "
         "shading block or, for an unlit preset, Silky Fur's; against the same frame unlit. `cpu` is the "
         "lit frame against the CPU reference.\n\n"
      << "| preset | distance | shading | shells | lights | unlit ms | lit ms | lit / unlit | cpu PSNR dB |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
    for (const LitComparison& l : r.lit)
        s << "| " << l.preset << " | " << l.distance << " | " << l.shading << " | " << l.shells << " | "
          << l.lights << " | " << number(l.unlitMs, 2) << " | " << number(l.litMs, 2) << " | "
          << number(l.litMs / std::max(l.unlitMs, 1e-9), 2) << "x | " << number(l.psnrCpu, 2) << " |\n";
    s << "\n## Self-shadowing\n\n"
      << "Light through the fur (docs/shading.md): each preset lit as above, at its authored count, "
         "near, under the default stage (3 lights) and its key light alone (1 light), without "
         "self-shadowing and with it (strength 1, density 4), timed in turn. `cpu` is the self-shadowed "
         "frame against the CPU reference's trace, under the key light alone (the trace's 64 steps a light "
         "keep the bench's time).\n\n"
      << "| preset | distance | lights | lit ms | self-shadowed ms | self-shadowed / lit | cpu PSNR dB |\n"
      << "|---|---|---|---|---|---|---|\n";
    for (const ShadowComparison& c : r.selfShadows)
        s << "| " << c.preset << " | " << c.distance << " | " << c.lights << " | " << number(c.litMs, 2)
          << " | " << number(c.shadowedMs, 2) << " | " << number(c.shadowedMs / std::max(c.litMs, 1e-9), 2)
          << "x | " << number(c.psnrCpu, 2) << " |\n";
    s << "\n## Body shadows\n\n"
      << "The body's shadow (docs/shading.md): each preset lit as above, at its authored count, near, "
         "under the default stage (3 lights) and its key light alone (1 light), the key light casting no "
         "shadow and casting one (a 2048-texel shadow map), timed in turn. `cpu` is the shadowed frame "
         "against the CPU reference's ray trace through the mesh, under the key light alone.\n\n"
      << "| preset | distance | lights | lit ms | shadowed ms | shadowed / lit | cpu PSNR dB |\n"
      << "|---|---|---|---|---|---|---|\n";
    for (const ShadowComparison& c : r.bodyShadows)
        s << "| " << c.preset << " | " << c.distance << " | " << c.lights << " | " << number(c.litMs, 2)
          << " | " << number(c.shadowedMs, 2) << " | " << number(c.shadowedMs / std::max(c.litMs, 1e-9), 2)
          << "x | " << number(c.psnrCpu, 2) << " |\n";
    s << "\n## Skinned against static\n\n"
      << "A sphere of about 10k triangles skinned to two transforms (its upper half turned 30 degrees) "
         "against the same shape stored static; `cpu` is the skinned frame against the CPU reference.\n\n"
      << "| preset | triangles | shells | static ms | skinned ms | skinned / static | cpu PSNR dB |\n"
      << "|---|---|---|---|---|---|---|\n";
    for (const SkinComparison& k : r.skins)
        s << "| " << k.preset << " | " << k.triangles << " | " << k.shells << " | " << number(k.staticMs, 2)
          << " | " << number(k.skinnedMs, 2) << " | " << number(k.skinnedMs / std::max(k.staticMs, 1e-9), 2)
          << "x | " << number(k.psnrCpu, 2) << " |\n";
    s << "\n## Fins in the silhouette band\n\n"
      << "Each preset at its authored count with and without fins (its own, or strength 0.5 and fade 4 "
         "for a preset without), in the band where the fins change any pixel (its share of the frame); "
         "PSNR there against the 256-shell frame without fins and with the same fins; `cpu` is the frame "
         "with fins against the CPU reference.\n\n"
      << "| preset | distance | shells | strength | fade | band | PSNR without | PSNR with | PSNR with, "
         "against 256 with fins | ms without | ms with | with / without | cpu PSNR dB |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const FinComparison& f : r.fins)
        s << "| " << f.preset << " | " << f.distance << " | " << f.shells << " | " << number(f.strength, 2)
          << " | " << number(f.fade, 1) << " | " << number(f.bandShare * 100.0, 1) << "% | "
          << number(f.psnrWithout, 2) << " | " << number(f.psnrWith, 2) << " | "
          << number(f.psnrWithToFins, 2) << " | " << number(f.withoutMs, 2) << " | " << number(f.withMs, 2)
          << " | " << number(f.withMs / std::max(f.withoutMs, 1e-9), 2) << "x | " << number(f.psnrCpu, 2)
          << " |\n";
    s << "\n## Close-ups add shells\n\n"
      << "Each preset in a close view (the demo camera at 0.15 of its distance): the authored count blended "
         "in the 8-bit target against the close-up rule's count (lod.maxPixelsPerShell, blended in half "
         "float); PSNR against the 256-shell frame.\n\n"
      << "| preset | fur depth px | authored | rule's shells | authored ms | rule ms | rule / authored | "
         "authored PSNR dB | rule PSNR dB | gain dB |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const CloseUpComparison& c : r.closeUps)
        s << "| " << c.preset << " | " << number(c.furDepthPixels, 1) << " | " << c.authored << " | "
          << c.ruleShells << " | " << number(c.authoredMs, 2) << " | " << number(c.ruleMs, 2) << " | "
          << number(c.ruleMs / std::max(c.authoredMs, 1e-9), 2) << "x | " << number(c.psnrAuthored, 2)
          << " | " << number(c.psnrRule, 2) << " | " << number(c.psnrRule - c.psnrAuthored, 2) << " |\n";
    s << "\n## Tiled slots per UV, by real size and triplanar\n\n"
      << "Each preset on a UV sphere near, at its authored count: the tiled slots per UV (its uvScale), by "
         "real size at the UVs and projected triplanar (tileSize: what its uvScale gives on the demo box), "
         "timed in turn with the frame without shells; the shell pass is a frame less that one.\n\n"
      << "| preset | tile cm | no shells ms | per UV ms | by size ms | triplanar ms | triplanar / by size "
         "(shell pass) | triplanar / per UV (shell pass) | triplanar vs CPU dB |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
    for (const ProjectionComparison& c : r.projections)
        s << "| " << c.preset << " | " << number(c.tileSize, 2) << " | " << number(c.noShellsMs, 2) << " | "
          << number(c.perUvMs, 2) << " | " << number(c.bySizeMs, 2) << " | " << number(c.triplanarMs, 2)
          << " | " << number(c.passRatio(c.triplanarMs, c.bySizeMs), 2) << "x | "
          << number(c.passRatio(c.triplanarMs, c.perUvMs), 2) << "x | " << number(c.psnrCpu, 2) << " |\n";
    s << "\n## Where a shell fragment's time goes\n\n"
      << "Each preset's near frame at its authored count with one part of the shell pass taken out or "
         "changed, timed in turn with the frame as drawn (its time beside it); per shell fragment written "
         "against the plain blended textured fill; PSNR of the image against the frame as drawn.\n\n"
      << "| preset | probe | ms | as drawn ms | shell fragments | ns/fragment | / fill | PSNR to drawn |\n"
      << "|---|---|---|---|---|---|---|---|\n";
    for (const FragmentProbe& p : r.probes)
        s << "| " << p.preset << " | " << p.probe << " | " << number(p.ms, 2) << " | " << number(p.drawnMs, 2)
          << " | " << p.fragments << " | " << number(p.nsPerFragment, 2) << " | " << number(p.fillRatio, 2)
          << " | " << number(p.psnrToDrawn, 2) << " |\n";
    s << "\n## One instanced draw against one draw per shell; fill-rate ceiling\n\n"
      << "The frame per shell fragment, and the shell pass alone (the frame less the frame without "
         "shells, timed in turn) per shell fragment, against a plain blended textured fill.\n\n"
      << "| preset | shells | instanced ms | separate draws ms | identical | shell fragments | frame "
         "ns/fragment | blended fill ns/fragment | ratio | shell pass ns/fragment | pass ratio |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
    const auto toFill = [](const DrawComparison& d, double ns) {
        return number(ns / std::max(d.fillNsPerFragment, 1e-12), 2);
    };
    for (const DrawComparison& d : r.draws)
        s << "| " << d.preset << " | " << d.shells << " | " << number(d.instancedMs, 2) << " | "
          << number(d.separateMs, 2) << " | " << (d.identical ? "yes" : "NO") << " | " << d.shellFragments
          << " | " << number(d.frameNsPerFragment, 2) << " | " << number(d.fillNsPerFragment, 2) << " | "
          << toFill(d, d.frameNsPerFragment) << " | " << number(d.passNsPerFragment, 2) << " | "
          << toFill(d, d.passNsPerFragment) << " |\n";
    return s.str();
}

std::string litCsv(const BenchReport& r)
{
    std::ostringstream s;
    s << "preset,distance,shading,shells,lights,unlit_ms,lit_ms,ratio,psnr_cpu_db\n";
    for (const LitComparison& l : r.lit)
        s << l.preset << "," << l.distance << "," << l.shading << "," << l.shells << "," << l.lights << ","
          << number(l.unlitMs, 3) << "," << number(l.litMs, 3) << ","
          << number(l.litMs / std::max(l.unlitMs, 1e-9), 3) << "," << number(l.psnrCpu, 2) << "\n";
    return s.str();
}

std::string shadowCsv(const std::vector<ShadowComparison>& rows, const char* shadowedColumn)
{
    std::ostringstream s;
    s << "preset,distance,lights,lit_ms," << shadowedColumn << ",ratio,psnr_cpu_db\n";
    for (const ShadowComparison& c : rows)
        s << c.preset << "," << c.distance << "," << c.lights << "," << number(c.litMs, 3) << ","
          << number(c.shadowedMs, 3) << "," << number(c.shadowedMs / std::max(c.litMs, 1e-9), 3) << ","
          << number(c.psnrCpu, 2) << "\n";
    return s.str();
}

std::string skinCsv(const BenchReport& r)
{
    std::ostringstream s;
    s << "preset,triangles,shells,static_ms,skinned_ms,ratio,psnr_cpu_db\n";
    for (const SkinComparison& k : r.skins)
        s << k.preset << "," << k.triangles << "," << k.shells << "," << number(k.staticMs, 3) << ","
          << number(k.skinnedMs, 3) << "," << number(k.skinnedMs / std::max(k.staticMs, 1e-9), 3) << ","
          << number(k.psnrCpu, 2) << "\n";
    return s.str();
}

std::string finsCsv(const BenchReport& r)
{
    std::ostringstream s;
    s << "preset,distance,shells,strength,fade,band_share,psnr_without_db,psnr_with_db,psnr_with_to_fins_db,"
         "without_ms,with_ms,ratio,psnr_cpu_db\n";
    for (const FinComparison& f : r.fins)
        s << f.preset << "," << f.distance << "," << f.shells << "," << number(f.strength, 3) << ","
          << number(f.fade, 3) << "," << number(f.bandShare, 5) << "," << number(f.psnrWithout, 2) << ","
          << number(f.psnrWith, 2) << "," << number(f.psnrWithToFins, 2) << "," << number(f.withoutMs, 3)
          << "," << number(f.withMs, 3) << "," << number(f.withMs / std::max(f.withoutMs, 1e-9), 3) << ","
          << number(f.psnrCpu, 2) << "\n";
    return s.str();
}

std::string closeUpCsv(const BenchReport& r)
{
    std::ostringstream s;
    s << "preset,fur_depth_px,authored,rule_shells,authored_ms,rule_ms,ratio,psnr_authored_db,psnr_rule_db\n";
    for (const CloseUpComparison& c : r.closeUps)
        s << c.preset << "," << number(c.furDepthPixels, 2) << "," << c.authored << "," << c.ruleShells << ","
          << number(c.authoredMs, 3) << "," << number(c.ruleMs, 3) << ","
          << number(c.ruleMs / std::max(c.authoredMs, 1e-9), 3) << "," << number(c.psnrAuthored, 2) << ","
          << number(c.psnrRule, 2) << "\n";
    return s.str();
}

std::string projectionCsv(const BenchReport& r)
{
    std::ostringstream s;
    s << "preset,tile_cm,no_shells_ms,per_uv_ms,by_size_ms,triplanar_ms,pass_ratio_to_by_size,"
         "pass_ratio_to_per_uv,psnr_cpu_db\n";
    for (const ProjectionComparison& c : r.projections)
        s << c.preset << "," << number(c.tileSize, 3) << "," << number(c.noShellsMs, 3) << ","
          << number(c.perUvMs, 3) << "," << number(c.bySizeMs, 3) << "," << number(c.triplanarMs, 3) << ","
          << number(c.passRatio(c.triplanarMs, c.bySizeMs), 3) << ","
          << number(c.passRatio(c.triplanarMs, c.perUvMs), 3) << "," << number(c.psnrCpu, 2) << "\n";
    return s.str();
}

std::string probesCsv(const BenchReport& r)
{
    std::ostringstream s;
    s << "preset,probe,ms,drawn_ms,shell_fragments,ns_per_fragment,fill_ratio,psnr_to_drawn_db\n";
    for (const FragmentProbe& p : r.probes)
        s << p.preset << "," << p.probe << "," << number(p.ms, 3) << "," << number(p.drawnMs, 3) << ","
          << p.fragments << "," << number(p.nsPerFragment, 3) << "," << number(p.fillRatio, 3) << ","
          << number(p.psnrToDrawn, 2) << "\n";
    return s.str();
}

std::string floorsCsv(const BenchReport& r)
{
    std::ostringstream s;
    s << "preset,distance,authored_ms,no_shells_ms,one_shell_ms,rule_ms,rule_one_shell_ms\n";
    for (const FrameFloor& f : r.floors)
        s << f.preset << "," << f.distance << "," << number(f.authoredMs, 3) << "," << number(f.noShellsMs, 3)
          << "," << number(f.oneShellMs, 3) << "," << number(f.ruleMs, 3) << ","
          << number(f.ruleOneShellMs, 3) << "\n";
    return s.str();
}

// One panel per preset; in each, a line per distance through the shell
// counts (labelled), frame time against error on axes every panel shares.
fur::Image plot(const BenchReport& r)
{
    const std::map<std::string, std::array<float, 3>> kDistanceColours = {
        {"near", {0.80f, 0.33f, 0.0f}}, {"medium", {0.0f, 0.45f, 0.70f}}, {"far", {0.0f, 0.62f, 0.45f}}};
    std::vector<PlotPanel> panels;
    std::map<std::string, std::size_t> panelIndex;
    for (const BenchRow& row : r.rows) {
        auto [it, added] = panelIndex.try_emplace(row.preset, panels.size());
        if (added)
            panels.push_back({row.preset, {}});
        std::vector<PlotSeries>& series = panels[it->second].series;
        // Prefiltered shells: a line of their own per distance, darker.
        const std::string name =
            row.distance + (row.prefiltered ? row.stacked ? " prefiltered stacked" : " prefiltered" : "");
        auto s =
            std::find_if(series.begin(), series.end(), [&](const PlotSeries& x) { return x.name == name; });
        if (s == series.end()) {
            PlotSeries fresh;
            fresh.name = name;
            const auto colour = kDistanceColours.find(row.distance);
            if (colour != kDistanceColours.end())
                fresh.colour = colour->second;
            if (row.prefiltered)
                for (float& c : fresh.colour)
                    c *= 0.55f;
            series.push_back(fresh);
            s = series.end() - 1;
        }
        if (!row.adaptive) // the adaptive row repeats one of the counts
            s->points.push_back({row.medianMs, row.psnr, std::to_string(row.shells)});
    }
    for (PlotPanel& panel : panels)
        for (PlotSeries& s : panel.series)
            std::sort(s.points.begin(), s.points.end(), [](const PlotPoint& a, const PlotPoint& b) {
                return std::stoi(a.label) < std::stoi(b.label);
            });
    PlotAxes axes;
    axes.title = "Frame time against error, " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                 " (labels: shells drawn)";
    axes.xLabel = "median frame time (ms)";
    axes.yLabel = "PSNR against 256 shells (dB)";
    axes.logX = true;
    return plotPanels(panels, axes, 1200, 800).image;
}

} // namespace

std::vector<std::string> writeBenchReport(const BenchReport& report, const std::string& folder)
{
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec)
        throw fur::Error::at(folder, "fur bench", "cannot create the folder: " + ec.message());
    const std::string csvPath = (std::filesystem::path(folder) / "results.csv").string();
    const std::string mdPath = (std::filesystem::path(folder) / "results.md").string();
    const std::string pngPath = (std::filesystem::path(folder) / "time-vs-error.png").string();
    const std::string floorsPath = (std::filesystem::path(folder) / "floors.csv").string();
    const std::string litPath = (std::filesystem::path(folder) / "lit.csv").string();
    fur::writeFileAtomically(csvPath, csv(report));
    fur::writeFileAtomically(floorsPath, floorsCsv(report));
    fur::writeFileAtomically(litPath, litCsv(report));
    const std::string selfShadowPath = (std::filesystem::path(folder) / "selfshadow.csv").string();
    fur::writeFileAtomically(selfShadowPath, shadowCsv(report.selfShadows, "self_shadowed_ms"));
    const std::string shadowMapPath = (std::filesystem::path(folder) / "shadowmap.csv").string();
    fur::writeFileAtomically(shadowMapPath, shadowCsv(report.bodyShadows, "shadowed_ms"));
    const std::string skinPath = (std::filesystem::path(folder) / "skin.csv").string();
    fur::writeFileAtomically(skinPath, skinCsv(report));
    const std::string finsPath = (std::filesystem::path(folder) / "fins.csv").string();
    fur::writeFileAtomically(finsPath, finsCsv(report));
    const std::string probesPath = (std::filesystem::path(folder) / "probes.csv").string();
    fur::writeFileAtomically(probesPath, probesCsv(report));
    const std::string closeUpPath = (std::filesystem::path(folder) / "closeup.csv").string();
    fur::writeFileAtomically(closeUpPath, closeUpCsv(report));
    const std::string projectionPath = (std::filesystem::path(folder) / "projection.csv").string();
    fur::writeFileAtomically(projectionPath, projectionCsv(report));
    fur::writeFileAtomically(mdPath, markdown(report));
    fur::writePng(plot(report), pngPath);
    return {csvPath,  floorsPath, litPath,     selfShadowPath, shadowMapPath, skinPath,
            finsPath, probesPath, closeUpPath, projectionPath, mdPath,        pngPath};
}

} // namespace furcli
