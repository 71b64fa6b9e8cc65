#pragma once
// The edges of a mesh's triangles, each once: where fins stand
// (docs/strand-shape.md, "Fins").

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fur {

struct MeshEdge {
    std::uint32_t a = 0, b = 0; // vertex indices, in the winding of the first triangle that has the edge
    std::uint32_t triangle = 0; // that triangle, counted in `indices`
};

// Vertices closer than this share a position (a fraction of the largest
// side of the positions' bounds): the copies a seam splits, which generated
// shapes and exporters often leave a rounding apart.
constexpr double kWeldTolerance = 1e-5;

// kWeldTolerance x the largest side of the positions' bounds.
double weldTolerance(const std::vector<glm::vec3>& positions);

// For each vertex, the one it is welded to: the first vertex by index,
// itself welded to none earlier, within weldTolerance on every axis; a
// vertex with none such is its own.
std::vector<std::uint32_t> weldedVertices(const std::vector<glm::vec3>& positions);

// Every edge of the triangles `indices` once, in the order their first
// triangle comes. Two triangles share an edge when its ends are welded to
// the same vertices (weldedVertices), so vertices split at UV or normal
// seams do not double it; an edge whose ends are welded to one vertex is
// none. Indices are not checked against `positions` (validateMesh does).
std::vector<MeshEdge> meshEdges(const std::vector<glm::vec3>& positions,
                                std::span<const std::uint32_t> indices);

} // namespace fur
