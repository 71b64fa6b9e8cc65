#pragma once
// Whether a mesh's triangles close around a volume, facing out: what lets
// the renderer skip the shells hidden behind its near side
// (fur/render/hidden_shells.hpp, docs/benchmarks.md, "Hidden shells").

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
// triangles' tetrahedra from the first vertex, which keeps the sum exact
// enough far from the origin; meaningful for a closed surface).
double enclosedVolume(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> indices);

// Per vertex, the largest angle (radians) between its normal and the face
// normal of a triangle using it, over the triangles closedSurface counts
// (two corners welded together: none); 0 for a vertex no such triangle
// uses, pi for a zero normal, every vertex pi when the mesh has no normals
// for its positions. 0 on flat-shaded faces; a smooth-shaded cube's
// corners are 54.7 degrees off each face.
std::vector<double> vertexNormalDeviations(const Mesh& mesh);
// The largest of them (0 for no vertex).
double largestNormalDeviation(const Mesh& mesh);

// The largest angle (radians) between the face normals of two triangles
// sharing an edge (welded ends, as closedSurface counts them; triangles
// without area left out): 0 for a plane, pi / 2 at a cube's edges, a
// little over the step between two rings of a tessellated round.
double largestCreaseAngle(const Mesh& mesh);

// A closed surface (closedSurface) each of whose connected pieces
// (triangles joined across shared edges, welded) encloses a positive
// volume (wound outward; an inside-out piece inside an outward one, or
// touching it at one corner, does not pass), with every vertex normal within 90 degrees of
// its triangles' faces (largestNormalDeviation): from outside, every face
// turned away from the eye lies behind a face turned towards it, which the
// base pass draws opaque.
bool closedOutwardSurface(const Mesh& mesh);

// All of the above from one weld of the positions and one pass over the
// edges (what a mesh upload asks; each function above welds on its own).
struct SurfaceShape {
    bool closed = false;                  // closedSurface
    bool outward = false;                 // closedOutwardSurface
    std::vector<double> normalDeviations; // vertexNormalDeviations
    double largestCrease = 0.0;           // largestCreaseAngle
    // The vertex normals' tightest bend (the strands grow along them): over
    // the edges of the triangles closedSurface counts, the edge's length
    // over the angle between its two ends' normals, and across each hard
    // edge (its two triangles give an end different normals, as flat
    // shading does) their mean height above it over the angle between
    // their faces; about a sphere's radius, a torus's minor radius, a
    // rounded edge's radius, smooth or flat-shaded; infinity where nothing
    // turns (a plane); 0 without normals or with a zero normal.
    double smallestBendRadius = 0.0;
};
SurfaceShape surfaceShape(const Mesh& mesh);

} // namespace fur
