#pragma once
// What a mesh carries to move with a Pose (fur/mesh/pose.hpp): per-vertex
// skin influences into a palette of transforms, and morph target deltas.
// The glTF importer fills it; both renderers apply it (the GPU in shaders/modules/deformation.glsl,
// the CPU reference in double), so the mesh uploads once and only the pose
// changes per frame.

#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fur {

// glTF's JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1: up to eight palette
// entries per vertex. Weights are >= 0 and sum to 1 (the importer
// renormalises); a vertex whose weights are all 0 is not skinned and stays
// where it is.
inline constexpr int kMaxInfluences = 8;
struct SkinInfluences {
    std::array<std::uint16_t, kMaxInfluences> joints{}; // palette indices
    std::array<float, kMaxInfluences> weights{};

    bool operator==(const SkinInfluences&) const = default;
};

// A vertex's morph targets: `count` deltas from `firstDelta` in the delta
// arrays, weighted by pose weights `firstWeight` .. firstWeight + count.
struct MorphRange {
    std::uint32_t firstDelta = 0;
    std::uint32_t firstWeight = 0;
    std::uint32_t count = 0;

    bool operator==(const MorphRange&) const = default;
};

struct MeshDeformation {
    std::vector<SkinInfluences> influences; // empty, or one per vertex
    std::size_t paletteSize = 0;            // a Pose's palette must have this many transforms
    std::vector<MorphRange> morphs;         // empty, or one per vertex
    std::vector<glm::vec3> positionDeltas;  // bound space
    std::vector<glm::vec3> normalDeltas;    // bound space; added, then the normal renormalised
    std::size_t morphWeightCount = 0;       // a Pose's morph weights must have this many

    bool skinned() const { return !influences.empty(); }
    bool morphed() const { return !morphs.empty(); }
    bool any() const { return skinned() || morphed(); }
    bool operator==(const MeshDeformation&) const = default;
};

} // namespace fur
