#pragma once
// Fins for the CPU reference (docs/strand-shape.md, "Fins"), by the
// reference's own code: which edges have one, and what a fin fragment
// shows (gl/gpu_fins.cpp, fur/mesh/mesh_edges.hpp and fur.frag's
// finSideView are the GPU's).

#include "reference/reference_sampling.hpp"

#include <fur/preset/preset.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace fur::reference {

// Mask texels through the fur beside a fin's edge that it shows.
constexpr int kFinDepth = 8;
// A fin fragment whose alpha before the side view is below this is not
// drawn (it cannot change an 8-bit value).
constexpr double kFinCutoff = 1.0 / 1024.0;

// The edges of a mesh's triangles, each once across every call to add: an
// edge is known by the vertices its ends are welded to (either order), so
// vertices split at seams share it. Welded: each vertex, in index order, to
// the first earlier vertex welded to none within kWeldTolerance x the
// bounds' largest side on every axis (fur/mesh/mesh_edges.hpp's rule).
class EdgeSet {
public:
    explicit EdgeSet(const std::vector<glm::vec3>& positions);
    // Appends to `out` each new edge as (a, b) in its first triangle's
    // winding, triangles in order, their edges a->b, b->c, c->a.
    void add(const std::vector<std::uint32_t>& triangles, std::vector<std::array<std::uint32_t, 2>>& out);

private:
    std::vector<std::uint32_t> m_welded;
    std::set<std::pair<std::uint32_t, std::uint32_t>> m_seen;
};

// 1 - the light through kFinDepth mask texels, one texel apart, across the
// fin's edge at `uv` (centred on it), at height h; the edge's direction in
// the mask is the larger of the UV derivatives (the UV changes only along
// it on a fin). `shape` null: the mask's red, else the shaped strand.
double finSideView(const StrandSettings* shape, const Texture& mask, const glm::dvec2& uv,
                   const glm::dvec2& uvDx, const glm::dvec2& uvDy, double h);

} // namespace fur::reference
