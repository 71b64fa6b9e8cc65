#pragma once
// fur bench --breakdown: where a demo preset's frame goes (docs/benchmarks.md,
// "Where the demo frame goes"). Each preset on the rounded box under the
// original demo's camera, as drawn, then with one part of the shell pass
// taken out or changed (fur::ShellPassProbe) or the box tessellated more
// coarsely or finely, each timed (median of N frames, each finished with
// glFinish) with the CPU time the calling thread and the whole process spent
// per frame: on a software rasteriser the first is the driver's vertex work
// and binning, the rest its rasteriser threads.

#include <string>
#include <vector>

namespace furcli {

struct BreakdownOptions {
    std::string out; // DIR: breakdown.csv and breakdown.md
    int width = 1240, height = 680;
    int frames = 9;
    std::vector<std::string> presets; // built-in ids
};

// Writes DIR/breakdown.csv and DIR/breakdown.md, prints the table; 0.
int frameBreakdown(const BreakdownOptions& options);

// Keeps the heap's freed top in the process (glibc's trim threshold raised
// to 256 MiB, its mmap threshold held at 32 MiB) for the rest of its life,
// so timed frames are the editor's:
// llvmpipe builds each frame's bins in heap blocks it frees when the frame
// is done, and with the default threshold glibc hands that memory back and
// the next frame faults it in again. Measured on Leopard's demo frame
// (1240 x 680): 12 ms of the calling thread's CPU per frame instead of 5,
// 43 ms a frame instead of 34; the editor's frames measure the same either
// way (docs/benchmarks.md, "Where the demo frame goes"). A no-op elsewhere.
void keepFreedHeapForTiming();

} // namespace furcli
