#pragma once
// The fur's shadow for the CPU reference (docs/shading.md, "Shadows cast by
// the fur"), by the reference's own code: every drawn shell of the posed
// fur as triangles in the frame's world, and the optical depth a ray meets
// crossing them, each crossing found by the reference's own intersection
// (MeshPicker) in double. The GPU's estimate is the deep opacity map
// (render/passes/fur_shadow_pass.hpp).

#include <fur/mesh/mesh_picker.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace fur::reference {

class FurOccluder {
public:
    // A shell vertex: world (from the mesh origin), the surface's normal
    // there (world), its tiled UV, and under triplanar its rest point in
    // tiles and its planes' shares.
    struct Vertex {
        glm::dvec3 position{0.0};
        glm::dvec3 normal{0.0, 0.0, 1.0};
        glm::dvec2 uv{0.0};
        glm::dvec3 triplanarPoint{0.0};
        glm::dvec3 triplanarWeights{0.0};
    };
    // The fur's coverage at a tiled UV and a shell's height in [0, 1): the
    // strand (shaped or the mask's red) times the ramp's alpha.
    using Coverage = std::function<double(const glm::dvec2& uv, double h)>;

    // `triangles` index `vertices` three a triangle, `heights` one per
    // triangle (its shell's layer coefficient); `shells` the drawn count M.
    // `triplanar`: the coverage is blended over the axis planes (at each
    // plane's coordinates plus `uvOffset`), not read at the UV.
    FurOccluder(std::vector<Vertex> vertices, const std::vector<std::uint32_t>& triangles,
                std::vector<double> heights, int shells, Coverage coverage, bool triplanar,
                const glm::dvec2& uvOffset);

    // The optical depth (before the density) the ray from `from` towards
    // the light along unit `l` meets: over every shell it crosses, the
    // coverage there over M max(|N.L|, kGrazingCos), the share of the fur's
    // length the ray spends in that shell's slice.
    double opticalDepth(const glm::dvec3& from, const glm::dvec3& l) const;

private:
    std::vector<Vertex> m_vertices;
    std::vector<std::uint32_t> m_indices;
    std::vector<double> m_heights;
    int m_shells = 1;
    Coverage m_coverage;
    bool m_triplanar = false;
    glm::dvec2 m_uvOffset{0.0};
    MeshPicker m_picker;
};

} // namespace fur::reference
