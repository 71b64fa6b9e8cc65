#pragma once
// Built-in meshes, the embedded defaults that need no file. All are centred
// on the origin, have unit normals, UVs and counter-clockwise front faces.

#include <fur/mesh/mesh.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fur {

// The original demo's cube with rounded edges: spans -halfSize..halfSize on
// every axis, each face a (segments x segments) grid with UVs 0..1, the grid
// lines packed into the rounded band so the edges stay smooth.
Mesh makeRoundedBox(double halfSize = 25.0, double edgeRadius = 5.0, int segments = 10);
Mesh makeUvSphere(double radius = 25.0, int slices = 48, int stacks = 24);
// Around the Z axis.
Mesh makeTorus(double majorRadius = 20.0, double minorRadius = 8.0, int majorSegments = 64,
               int minorSegments = 24);
// In the XY plane facing +Z, spanning -halfSize..halfSize.
Mesh makePlane(double halfSize = 25.0, int subdivisions = 16);

// "box", "sphere", "torus", "plane", "critter" (fur/mesh/critter.hpp: here its
// rest pose alone; loadMeshByNameOrFile gives it with its rig and walk).
const std::vector<std::string>& builtinShapeNames();
std::optional<Mesh> makeBuiltinShape(std::string_view name);

} // namespace fur
