#pragma once
// The UV islands of a mesh (docs/meshes.md, "Tiling by real size"): the
// connected pieces of its UV layout, each with its surface and UV areas, so
// a preset's tiled slots can show strands of one size on the surface
// whatever each island's texel density (TextureSettings::tileSize).

#include <fur/mesh/mesh.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fur {

struct UvIsland {
    std::uint32_t part = 0;    // the part its triangles are in (0 for a mesh without parts)
    std::size_t triangles = 0; // how many
    double surfaceArea = 0.0;  // mesh units squared, as the mesh stores its positions (the rest pose)
    double uvArea = 0.0;       // UV units squared
    // Mesh units on the surface per UV unit, sqrt(surfaceArea / uvArea);
    // 0 for an island without UV area (a mesh without UVs: every corner at
    // one UV), whose tiled slots then read one place.
    double unitsPerUv() const;
};

struct UvIslands {
    std::vector<UvIsland> islands;           // in the order their first triangle comes
    std::vector<std::uint32_t> vertexIsland; // per vertex, into islands; kNoIsland for one in no triangle
    static constexpr std::uint32_t kNoIsland = ~0u;

    // Per vertex, its island's unitsPerUv (0 for a vertex in no triangle):
    // the renderer's attribute 11.
    std::vector<float> vertexUnitsPerUv() const;
};

// The islands of `mesh`: two triangles of one part are in one island when
// they share an edge whose two ends are welded in position
// (fur/mesh/mesh_edges.hpp, weldedVertices) and have the same UVs in both,
// or when they share a vertex (so every vertex is in one island). Parts
// never share an island but through a shared vertex.
UvIslands findUvIslands(const Mesh& mesh);
// ... from a mesh's arrays (Mesh's fields of those names; no parts: one).
UvIslands findUvIslands(const std::vector<glm::vec3>& positions, const std::vector<glm::vec2>& uvs,
                        const std::vector<std::uint32_t>& indices, const std::vector<MeshPart>& parts);

} // namespace fur
