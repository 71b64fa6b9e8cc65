#pragma once
// What fur bench measured, and how it is written: CSV, Markdown and a plot.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace furcli {

// Keeps the look (issue 18, docs/benchmarks.md): PSNR at least this against
// the converged fur and against the authored count's frame of the same view.
inline constexpr double kKeepsTheLookDb = 45.0;

struct BenchRow {
    std::string preset;
    std::string distance;
    double furDepthPixels = 0.0; // the fur's length on screen at its nearest point
    int shells = 0;
    bool authored = false;
    bool adaptive = false;    // the preset's LOD rule chose `shells`
    bool prefiltered = false; // prefiltered shells (fur/render/prefiltered_shells.hpp), forced or the rule's
    bool stacked = false;     // ... their layers read by one drawn shell (FrameParams::prefilteredStack)
    double medianMs = 0.0, minMs = 0.0, maxMs = 0.0;
    double rmse = 0.0, psnr = 0.0, ssim = 0.0; // against the 256-shell render of the same view
    double psnrCpu = -1.0;                     // against the CPU reference; authored rows only, else < 0
    double psnrFloat =
        0.0; // the same frame blended in half float (BlendPrecision::Float), against the 256 shells
    double psnrAuthored = -1.0; // against the authored count's frame; prefiltered and adaptive rows, else < 0
};

struct DrawComparison {
    std::string preset;
    int shells = 0;
    double instancedMs = 0.0, separateMs = 0.0;
    bool identical = false;
    long long shellFragments = 0;
    double frameNsPerFragment = 0.0; // whole frame time / shell fragments
    // The shell pass alone: the frame less the same frame without shells
    // (clear and base pass), the two timed in turn, over the shell fragments.
    double passNsPerFragment = 0.0;
    double fillNsPerFragment = 0.0; // plain blended textured fill
};

// What no shell count can go below in one view: the frame without any
// shell (clear and base mesh) and with one uncorrected shell, the cheapest
// frame that draws fur at all.
struct FrameFloor {
    std::string preset;
    std::string distance;
    double authoredMs = 0.0;
    double noShellsMs = 0.0;
    double oneShellMs = 0.0;
    // The LOD rule's choice and the one-shell frame timed in turn (three
    // rounds each, the median of their medians): their ratio is not at the
    // mercy of the machine's pace between two rows measured minutes apart.
    double ruleMs = 0.0;
    double ruleOneShellMs = 0.0;
};

// The hair shading's cost: the preset at its authored count lit (its own
// shading, or for an unlit preset Silky Fur's shading block) under the
// default stage against the same frame unlit.
struct LitComparison {
    std::string preset;
    std::string distance;
    std::string shading; // whose shading block lit it
    int shells = 0;
    int lights = 0;
    double unlitMs = 0.0, litMs = 0.0;
    double psnrCpu = 0.0; // the lit frame against the CPU reference
};

// A shadow's cost: the preset lit as in LitComparison, at its authored
// count, without it and with it, timed in turn. Light through the fur
// (ShadingSettings::selfShadow at strength 1, density 4), or the body's
// shadow from the stage's key light (DirectionalLight::shadows).
struct ShadowComparison {
    std::string preset;
    std::string distance;
    int lights = 0;
    double litMs = 0.0, shadowedMs = 0.0;
    double psnrCpu = std::nan(""); // under one light: the shadowed frame against the CPU reference
};

// Skinning's cost: one preset at its authored count on a mesh of about
// 10k triangles skinned to two palette entries (its upper half bent),
// against the same mesh static in the same bent shape.
struct SkinComparison {
    std::string preset;
    std::size_t triangles = 0;
    int shells = 0;
    double staticMs = 0.0, skinnedMs = 0.0;
    double psnrCpu = 0.0; // the skinned frame against the CPU reference
};

// Fins' effect where they draw: the preset at its authored count with and
// without fins (its own, or the bench's for a preset without), in the
// silhouette band, the pixels the fins change; errors against the 256-shell
// frame of the view without fins and with the same fins.
struct FinComparison {
    std::string preset;
    std::string distance;
    int shells = 0;
    double strength = 0.0, fade = 0.0;
    double bandShare = 0.0;      // of the frame's pixels
    double psnrWithout = 0.0;    // band, no fins, against 256 shells
    double psnrWith = 0.0;       // band, fins, against 256 shells
    double psnrWithToFins = 0.0; // band, fins, against 256 shells with the same fins
    double withoutMs = 0.0, withMs = 0.0;
    double psnrCpu = 0.0; // the frame with fins against the CPU reference
};

// Close-ups: the preset in a view nearer than the near one, at its
// authored count (blended in the 8-bit target) and with the close-up
// rule's added shells (blended in half float); each against the 256-shell
// frame of the view.
struct CloseUpComparison {
    std::string preset;
    double furDepthPixels = 0.0;
    int authored = 0, ruleShells = 0;
    double authoredMs = 0.0, ruleMs = 0.0;
    double psnrAuthored = 0.0, psnrRule = 0.0;
};

// The tiled slots' three layouts on a sphere (every normal, so every
// blend of the triplanar planes) near, at the authored count: per UV, by
// real size at the UVs and triplanar, each timed in turn with the frame
// without shells; the shell pass is a frame less that one.
struct ProjectionComparison {
    std::string preset;
    double tileSize = 0.0; // cm a repeat: what the preset's uvScale gives on the demo box
    double noShellsMs = 0.0, perUvMs = 0.0, bySizeMs = 0.0, triplanarMs = 0.0;
    double psnrCpu = 0.0; // the triplanar frame against the CPU reference
    double passRatio(double ms, double baseMs) const
    {
        return (ms - noShellsMs) / std::max(baseMs - noShellsMs, 1e-9);
    }
};

// Where a shell fragment's time goes: the preset's near frame at its
// authored count with one part of the shell pass taken out
// (ShellPassProbe) or changed, timed in turn with the frame as
// drawn; per shell fragment (counted for that frame) against the plain
// blended fill.
struct FragmentProbe {
    std::string preset;
    std::string probe;
    double ms = 0.0, drawnMs = 0.0; // median frame time, and the frame as drawn's in the same rounds
    long long fragments = 0;        // shell samples written
    double nsPerFragment = 0.0;     // frame time / shell fragments
    double fillRatio = 0.0;         // nsPerFragment / the plain blended fill's
    double psnrToDrawn = 0.0;       // the image against the frame as drawn
};

struct BenchReport {
    std::string renderer;
    int width = 0, height = 0, frames = 0;
    std::vector<BenchRow> rows;
    std::vector<DrawComparison> draws;
    std::vector<FrameFloor> floors;
    std::vector<LitComparison> lit;
    std::vector<ShadowComparison> selfShadows;
    std::vector<ShadowComparison> bodyShadows;
    std::vector<SkinComparison> skins;
    std::vector<FinComparison> fins;
    std::vector<FragmentProbe> probes;
    std::vector<CloseUpComparison> closeUps;
    std::vector<ProjectionComparison> projections;
};

// Writes results.csv, floors.csv, lit.csv, selfshadow.csv, shadowmap.csv, skin.csv, fins.csv, probes.csv,
// closeup.csv, projection.csv, results.md and time-vs-error.png into `folder` (created if needed); returns
// the paths written.
std::vector<std::string> writeBenchReport(const BenchReport& report, const std::string& folder);

// `v` with `precision` decimals, as the tables write it ("inf", "-inf"; "nan": not measured).
std::string number(double v, int precision);

} // namespace furcli
