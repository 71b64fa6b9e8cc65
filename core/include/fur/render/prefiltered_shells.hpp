#pragma once
// Far fur at one texture read per drawn shell (docs/design.md, "The fur model", docs/benchmarks.md).
// Where M < N shells are drawn for a preset authored with N (opacity
// correction on), drawn shell k stands for the authored shells of its group
// (fur/render/shell_groups.hpp). The view-ray groups read the diffuse and
// the strand mask once per authored shell of the group at every fragment;
// prefiltered shells read one texel of a layer made once: the group's
// authored shells composited inner first at each texel of the textures'
// own space, as N shells blend there when seen along the normal (each with
// the ramp at j / N, its colour diffuse x ramp and its alpha diffuse alpha x
// ramp alpha x the mask's red, clamped as a shell fragment clamps them),
// stored premultiplied. The drawn shell lies at its group's mean height.
//
// What that gives up is the parallax inside a group: an authored shell
// seen at an angle shows the texel the view ray meets on it, while the
// layer shows every shell of the group at the same texel. Where a group's
// depth on screen is below a pixel or two (far fur) that is below what a
// pixel resolves; the LOD rule (fur/render/shell_plan.hpp) draws them only
// there.
//
// The layers are mipmapped whatever the preset's textures are, each level
// the composite of the textures' own level there (the composite of the
// filtered textures), not a filtered composite. A group's N shells seen at
// an angle read texels their parallax spreads along a line: the group's
// span on screen, taken into texels by the UV derivatives. A drawn shell
// reads its layer at the level whose texel is kPrefilterSpanFilter of that
// spread (face-on: level 0, exact), and with the preset's mipmaps on never
// finer than the pixel's footprint (what each shell reads then). Read at
// level 0 instead, a group shows one texel's composite g times over; at the
// pixel's footprint it is smoother than shells that read texels on one line
// only, by more the smaller the frame; over the spread it comes closest to
// the converged fur at every frame size (docs/benchmarks.md, "Prefiltered
// shells", has the figures).
//
// Stacked (FrameParams::prefilteredStack; the LOD rule's choice from
// kStackedFromLayers on), one drawn shell at the whole fur's mean height reads all M
// layers, each where the view ray meets its own group's mean height (the
// window span of the whole fur, taken into texels by the UV derivatives,
// as the view-ray groups walk it) and filtered over its group's spread,
// composited inner first in the shader. The M layers cost M reads of one
// fragment instead of M shells' triangles and fragments: far away, where
// a shell's cost is its triangles, that is most of what M shells cost over
// one. What it gives up is the outline: beyond the middle shell's outline
// the layers above it are not drawn (as with one prefiltered shell there),
// while inside it every layer is (docs/benchmarks.md).
//
// Plain shells only: lit shells are shaded per fragment with the view,
// shaped strands change with the height inside a group, and a mesh's own
// colour is read with the mesh's UVs; those keep the view-ray groups.

#include <fur/preset/preset.hpp>

namespace fur {

// Whether prefiltered shells can stand for the preset's groups: opacity
// correction on, unlit, strands not shaped, the preset's own diffuse.
bool prefilterable(const Preset& preset);

// The LOD rule stacks its prefiltered layers from this many on: from 2
// layers on, one stacked shell was faster than the separate shells in fur
// bench's far view for every preset while still keeping the look (the
// criterion of docs/benchmarks.md; its "Prefiltered shells" section has
// the timings and figures).
inline constexpr int kStackedFromLayers = 2;

// A layer's filter width per texel of its group's spread (see above): of
// 0.25, 0.5, 1 and 2, 0.5 came closest to the converged fur in the far view
// at 1280 x 720, 640 x 360 and 320 x 180 (Leopard, Chick, Moss).
inline constexpr double kPrefilterSpanFilter = 0.5;

} // namespace fur
