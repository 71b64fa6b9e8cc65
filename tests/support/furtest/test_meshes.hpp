#pragma once
// glTF test scenes the tests write themselves (docs/design.md, "Test meshes": test meshes are
// written by the tests), with their layouts stated so that expectations can
// be worked by hand. All are glTF's +Y up, in metres.

#include "furtest/gltf_writer.hpp"

#include <fur/image/image.hpp>
#include <fur/mesh/mesh.hpp>

#include <array>
#include <string>

namespace furtest {

// A tube of radius 0.25 from y = 0 to y = 2 (17 rings of 16 vertices,
// UVs (segment / 16, ring / 16)), skinned to two joints: "Root" at the
// origin and its child "Elbow" at (0, 1, 0). Joint 1's weight is
// smoothstep(0.75, 1.25, y), joint 0 has the rest: vertices above y = 1.25
// follow the elbow alone. The mesh node "Body" carries a transform (scale
// 0.0254, 90 degrees about X) that glTF says to ignore for a skinned mesh.
// Clips:
//   0 "Bend": Elbow rotation LINEAR, keys 0, 1, 2 s: identity, 90 degrees
//     about +Z, identity.
//   1 "Sway": Root rotation CUBICSPLINE, keys 0, 1 s: identity and 30
//     degrees about +Z, every in/out tangent (0, 0, 0.2, 0) (x y z w).
//   2 "Hop": Root translation STEP, keys 0, 0.5, 1 s: 0, (0, 0.5, 0), 0.
struct CylinderOptions {
    int jointComponent = 5121;  // JOINTS_0: unsigned byte, unsigned short or float
    int weightComponent = 5126; // WEIGHTS_0: float, or normalised unsigned byte / short
    bool secondSet = false;     // put joint 1's weight in JOINTS_1/WEIGHTS_1 instead
    int extraJoints = 0;        // unused joint nodes listed first in the skin (the real ones follow)
    // An unskinned display base beside it: node "Platform", mesh "Base", a
    // 40 x 40 square in y = -0.1 centred under the tube (a character's prop).
    bool platform = false;
    // The Body a root node without a transform of its own, so that the
    // Khronos validator has nothing to warn of (it warns of a skinned
    // node's transform, which glTF ignores, and of its parent's).
    bool strict = false;
};
std::string writeBendingCylinder(const std::string& path, const CylinderOptions& options = {});

// A 2 x 2 plane in y = 0 (9 x 9 vertices, normal +Y, UVs across it) with 8
// morph targets: target k raises a bump of height 0.4 around (0.6 cos(k pi/4),
// 0.6 sin(k pi/4)) in x, z (a Gaussian of radius 0.35), with its normal
// delta. The mesh's default weights are 0.5 for target 0 and 0 for the
// rest. Clip 0 "Ripple" animates all eight weights LINEAR at 0, 1, 2 s:
// key j gives target k the weight ((k + j) mod 3) / 2.
std::string writeMorphingPlane(const std::string& path);

// A box 1 wide (x), 3 tall (y), 1 deep (z), centred on the origin, with
// face normals and UVs: a tall Y-up mesh.
std::string writeTallBox(const std::string& path);

// The tall box (node "Tower", mesh "TowerMesh", material "Coat", white)
// standing on a ground plane 4 x 4 at y = -1.5 (node "Ground", mesh
// "Disc", material "Floor" with base colour (0.2, 0.5, 0.3, 1)): a
// character exported with the floor it stands on.
std::string writeTowerOnGround(const std::string& path);

// The same with base colour textures (PNG): the Coat a 4 x 4 checker of
// kCoatTexelA and B (texel (0, 0) is A) at factor 1, stored in a buffer view;
// the Floor a 2 x 2 checker of kFloorTexelA and B at factor kFloorFactor,
// stored as a data URI or as the file "floor tex.png" beside the glTF (its
// URI "floor%20tex.png"). The tower's UVs span each face once, the
// ground's (0, 0) to (1, 1).
enum class FloorImage { DataUri, FileBeside };
inline constexpr std::array<int, 3> kCoatTexelA{230, 120, 40}, kCoatTexelB{240, 220, 180};
inline constexpr std::array<int, 3> kFloorTexelA{40, 60, 200}, kFloorTexelB{250, 250, 250};
inline constexpr std::array<double, 4> kFloorFactor{0.5, 1.0, 1.0, 1.0};
std::string writeTexturedTowerOnGround(const std::string& path, Storage storage = Storage::Glb,
                                       FloorImage floor = FloorImage::DataUri);
fur::Image coatTexture(); // the Coat's texture as written (RGB)

// Two unit quads in z = 0 (normal +Z) meeting at x = 0, y in [0, 1], in two
// UV islands: the left one (vertices 0-3, x in [-1, 0]) at u in [0, 0.5]
// running with +X, the right one (vertices 4-7, x in [0, 1]) at u in
// [0.5, 1] mirrored (u falls as x grows); v runs with +Y on both. No
// tangents: tests make them.
fur::Mesh mirroredUvQuads();
fur::Image floorTexture(); // the Floor's

// A 50 x 50 square in z = 0 (normal +Z, x and y in [-25, 25], the built-in
// shapes' preset units) in two UV islands of 8 x 8 quads each, split at
// x = 0 (the seam's vertices twice): the left half at UV (x, y) / 50, the
// right half at rightDensity x (x, y) / 50 + (2, 0): rightDensity times the
// left's texels per unit on the surface. The left island is 25 x 50 units
// over 0.5 x 1 of UV (50 units per UV unit), the right 50 / rightDensity.
fur::Mesh twoDensityIslands(double rightDensity);

} // namespace furtest
