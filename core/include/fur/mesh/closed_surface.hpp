#pragma once
// Whether a mesh's triangles close around a volume, facing out: what lets
// the renderer skip the shells hidden behind its near side
// (docs/benchmarks.md, "Hidden shells").

#include <fur/mesh/mesh.hpp>

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace fur {

// True when every edge of the triangles `indices` is shared by exactly two
// of them running it in opposite directions: a watertight, consistently
// wound surface. Vertices are compared welded (weldedVertices in
// mesh_edges.hpp), so copies split at UV or normal seams close the seam;
// triangles with two corners welded together have no area and are left
// out. An edge with one triangle (a hole, a border), three or more (a fin
// of faces), or two wound the same way (a flipped face) opens it; so does
// having no triangle. Indices are not checked against `positions`
// (validateMesh does).
bool closedSurface(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> indices);

// The volume the triangles enclose, signed: positive when they wind
// counter-clockwise seen from outside (the divergence theorem over the
// triangles' tetrahedra from the origin; meaningful for a closed surface).
double enclosedVolume(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> indices);

// cos 30 degrees: how far a vertex normal may lean off the face of a
// triangle using it in a closed outward surface (below).
constexpr double kMaxNormalLean = 0.8660254037844386;

// A closed surface (closedSurface) wound outward (enclosedVolume > 0)
// whose vertex normals lie within 30 degrees of the face normal of every
// triangle using them (a smooth-shaded cube's corners, 54.7 degrees off,
// do not): its base pass culls exactly the faces turned away from the eye,
// from outside every one of those lies behind a face turned towards it,
// and a clip by vertex normals at n.v < -0.5 (fur/render/hidden_shells.hpp)
// takes only faces turned away.
bool closedOutwardSurface(const Mesh& mesh);

} // namespace fur
