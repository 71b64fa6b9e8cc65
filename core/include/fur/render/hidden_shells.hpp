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
// direction v from the base to the eye, interpolated, give n.v < -c
// (gl_ClipDistance in shaders/modules/hidden_shells.glsl; c per vertex from hiddenShellClipFacing of
// its normal's deviation from its faces, attribute 10): no fragment
// there is rasterised, shaded or depth-tested. The rule is the base's: fur
// much longer than the mesh's bends are tight reaches further past the
// outline, so the clip is off under fur reaching further than
// kHiddenShellMaxLengthPerBendRadius times the tightest bend, and the
// facing margin below is what was measured to cover the rest
// (docs/benchmarks.md); strands bent sideways (a comb, gravity, a steady
// wind) are not clipped at all, as nothing measured them.

#include <fur/mesh/mesh.hpp>

#include <glm/mat3x3.hpp>

#include <vector>

namespace fur {

// The faces clipped: turned more than 30 degrees past edge-on (f.v < -0.5
// for the face normal f and the direction v to the eye).
// In fur bench's three views of the built-in presets on the rounded box,
// sphere and torus the frames with and without the clip differ by at most
// a few 1/255 steps at a few pixels (tests/gl/hidden_shells_test.cpp).
constexpr double kHiddenShellFacing = 0.5;

// The c of n.v < -c at a vertex whose normal leans up to `normalDeviation`
// radians off the faces using it (fur/mesh/closed_surface.hpp,
// vertexNormalDeviations): the clip keeps every face turned less than 30
// degrees past edge-on whatever its vertex normals, so c = cos(60 degrees -
// deviation); 0.5 for normals on their faces, 1 (never clipped there) from
// a lean of 60 degrees on.
double hiddenShellClipFacing(double normalDeviation);

// 30 degrees: the sharpest crease (largestCreaseAngle) a mesh may have for
// its hidden shells to be clipped. A face sharing an edge with one turned
// towards the eye is then turned at most 30 degrees past edge-on, which the
// clip never takes: nothing is clipped at an outline. At a sharper crease
// the face behind the outline is clipped whole while its fur leans out past
// the outline further than the front face's does (a cube's 90 degrees seen
// 35 degrees off one face: the fur of the face above out to 0.82 of its
// length, the front face's to 0.57), and that fur would be lost.
// The built-in rounded box's creases measure 26.8 degrees.
constexpr double kHiddenShellMaxCrease = 0.5235987755982988;

// Whether a mesh's hidden shells may be clipped at all: closed and facing
// out (closedOutwardSurface) with no crease sharper than
// kHiddenShellMaxCrease.
bool hiddenShellMesh(const Mesh& mesh);

// 3: the furthest reach of fur (furReach: the longest strand and the
// wind's sway) a mesh's hidden shells may be clipped under, per unit of its
// tightest bend (SurfaceShape::smallestBendRadius). Fur much
// longer than a thin part is thick leans out past the outline from surface
// turned well away: on thin tori and a flat ellipsoid, fur up to twice the
// bend radius long changed nothing visible when clipped and fur 8 times
// as long did (docs/benchmarks.md, "Hidden shells", has the figures), so 3
// keeps a margin below the first visible change; the rounded box's edges
// keep the demo presets' fur clipped.
constexpr double kHiddenShellMaxLengthPerBendRadius = 3.0;

// What a mesh upload keeps for the clip, from one surfaceShape (one weld):
// hiddenShellMesh, the tightest bend, and each vertex's c
// (hiddenShellClipFacing of its normal's deviation; hidden_shells.glsl's attribute 10).
struct HiddenShellSurface {
    bool clippable = false;
    double bendRadius = 0.0;       // SurfaceShape::smallestBendRadius
    std::vector<float> clipFacing; // per vertex
};
HiddenShellSurface hiddenShellSurface(const Mesh& mesh);

// What decides whether a frame may clip them.
struct HiddenShellScene {
    bool clippableMesh = false; // hiddenShellMesh, over the triangles the base draws
    double bendRadius = 0.0;    // its HiddenShellSurface::bendRadius, in the mesh's units
    double furLength = 0.0;     // the fur's reach (furReach), in the mesh's units
    bool posed = false;         // skinned or morphed: the bind pose's check says nothing of the pose
    // Strands bent sideways by a comb, gravity or a steady wind: they may
    // lean past the outline from surface turned well away (not measured).
    bool bent = false;
    glm::dmat3 model{1.0};      // the model matrix's linear part (times the fur scale)
    bool eyeOutsideFur = false; // ShellPlan::eyeOutsideFur (the near plane's reach included)
    bool depthTested = true;    // the shells tested against depth
};

// True when the mesh may be clipped (hiddenShellMesh) under fur at most
// kHiddenShellMaxLengthPerBendRadius times its tightest bend, it is not posed, its strands
// are not bent sideways (the wind's sway alone is measured), the model turns, mirrors
// or scales it alike on every axis (an uneven scale turns normals against
// faces), the eye and the near plane are outside the fur's bounds (inside
// a closed mesh the base pass culls what faces the eye, so nothing hides
// the shells), and the shells are depth-tested.
bool hiddenShellsClippable(const HiddenShellScene& scene);

} // namespace fur
