#pragma once
// A vertex duplicated with every per-vertex attribute (position, normal,
// UV, tangent, length factor, skin influences, morph deltas), appended: what
// a seam needs when one vertex must carry two values of one attribute (box
// UVs of two axes, MikkTSpace tangents of two groups).

#include <fur/mesh/mesh.hpp>

#include <cstdint>

namespace fur {

// The new vertex's index.
std::uint32_t appendVertexCopy(Mesh& mesh, std::uint32_t vertex);

} // namespace fur
