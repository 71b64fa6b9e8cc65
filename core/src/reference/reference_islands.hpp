#pragma once
// The CPU reference's own UV islands (docs/meshes.md, "Tiling by real
// size"), found by a flood fill over the corners of the UV layout rather
// than the renderer's disjoint sets (fur/mesh/uv_islands.hpp), so that a
// mistake in one does not pass for the other.

#include <fur/mesh/mesh.hpp>

#include <vector>

namespace fur::reference {

// Per vertex, the mesh units on the surface per UV unit of its island:
// sqrt(surface area / UV area) over the island, 0 where the island has no
// UV area (or the vertex is in no triangle). Two triangles of one part are
// in one island when they share two corners of one position and one UV,
// or a vertex. Positions are compared exactly: the tests' meshes repeat a
// seam's position bit for bit (the renderer welds within a tolerance).
std::vector<double> islandUnitsPerUv(const Mesh& mesh);

} // namespace fur::reference
