#pragma once
// Shells hidden behind a closed mesh (docs/benchmarks.md, "Hidden shells").
//
// On a closed mesh seen from outside, a face turned away from the eye lies
// behind a face turned towards it, and the opaque base pass (depth write
// on) hides what is there: the shells grown from such a face are drawn and
// then fail the depth test, except where they reach past the mesh's
// outline, and there the shells of the faces in front, drawn inner first
// with depth write on as the demo draws them, cover most of them. Culling
// every back face (ShellSettings::cullBackFaces) loses those that show
// near the outline; clipping only the surface turned well away keeps them.
// The shell pass clips each shell triangle where its base normal n and the
// direction v from the base to the eye, interpolated, give
// n.v < -kHiddenShellFacing (gl_ClipDistance in fur.vert): no fragment
// there is rasterised, shaded or depth-tested.

namespace fur {

// 0.5: surface turned more than 30 degrees past edge-on. In fur bench's
// three views of the built-in presets on the rounded box, sphere and torus
// the frames with and without the clip differ by at most a few 1/255
// steps at a few pixels (tests/gl/hidden_shells_test.cpp).
constexpr double kHiddenShellFacing = 0.5;

// Whether a frame may clip them: the mesh closed and facing out
// (fur/mesh/closed_surface.hpp), the eye outside the fur's bounds (inside
// a closed mesh the base pass culls what faces the eye, so nothing hides
// the shells), and the shells depth-tested.
constexpr bool hiddenShellsClippable(bool closedOutwardMesh, bool eyeOutsideFur, bool depthTested)
{
    return closedOutwardMesh && eyeOutsideFur && depthTested;
}

} // namespace fur
