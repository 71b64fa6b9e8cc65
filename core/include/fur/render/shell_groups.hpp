#pragma once
// Fewer shells that keep the authored look (docs/design.md, "The fur model": opacity correction
// carried to the ramp and the textures). When M < N shells are drawn for a
// preset authored with N (ShellFrame::grouped), drawn shell k stands for the
// authored shells j in
// [shellGroupBegin(k), shellGroupBegin(k + 1)). It lies where the outermost
// of them lies, and each of its fragments composites the group's shells,
// inner first, as the N shell draw blends them: shell j with the ramp at
// j / N, its diffuse and mask read where the view ray through the fragment
// meets shell j. That point is found from the group's span on screen (the
// innermost shell's vertex projected, minus the drawn one's) and the UV
// derivatives; so the skipped shells cost texture reads but no triangles,
// rasterisation, depth tests or blending of their own.
//
// With a ramp that is constant over a group of g shells and no parallax
// (face-on fur) this is 1 - (1 - a)^g, the plain opacity correction (g =
// N / M when M divides N); the differences to the N shell draw left are the
// parallax's linearisation within a group, the outline (the outermost
// shell covers pixels its inner shells do not reach), the depth test
// between groups and one 8-bit rounding per group instead of per shell.

#include <fur/preset/colour_ramp.hpp>

#include <vector>

namespace fur {

// First authored shell of drawn shell k's group: ceil(k N / M). The groups
// partition the authored shells; shellGroupBegin(M) = N.
int shellGroupBegin(int k, int authored, int drawn);

// The ramp at j / N for j = 0..N-1, RGBA floats: what the grouped shells
// composite (the N shell draw's per-shell colours).
std::vector<float> authoredShellColours(const ColourRamp& ramp, int authored);

} // namespace fur
