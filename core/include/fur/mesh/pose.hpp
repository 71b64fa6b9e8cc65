#pragma once
// A deforming mesh's state at one moment: the palette transforms its
// skinned vertices follow and its morph weights. An animation clip gives one
// per time (fur/mesh/rig.hpp); the renderer and the reference take it in
// FrameParams, so a frame depends only on the pose and never on the frames
// before it.

#include <fur/mesh/bounds.hpp>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace fur {

struct Mesh;

struct Pose {
    // Per palette entry: bound space to world (model) space, i.e. the joint's
    // world transform times its inverse bind matrix. In double: a character
    // far from the origin must not jitter.
    std::vector<glm::dmat4> palette;
    std::vector<double> morphWeights;

    bool empty() const { return palette.empty() && morphWeights.empty(); }
    bool operator==(const Pose&) const = default;
};

// Throws fur::Error naming `source` unless `pose` fits the mesh's
// deformation (palette and weight counts; every value finite). An empty
// pose fits any mesh: the mesh is drawn as stored (its bound shape).
void validatePose(const Mesh& mesh, const Pose& pose, const char* source);

// The mesh's vertices in `pose`, as the renderer draws them: morph deltas
// (bound space), then linear blend skinning, positions by the palette,
// normals (renormalised) by its inverse transpose and tangents by its linear
// part, made orthogonal to the posed normal (handedness kept). For CPU work
// on the posed surface: the comb brush picks and paints on it. (The
// reference renderer poses by its own code, the oracle's.) An empty pose
// gives the stored vertices, with tangentFrames().
struct PosedSurface {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals;
    std::vector<glm::vec4> tangents;
};
PosedSurface poseSurface(const Mesh& mesh, const Pose& pose);

// Bounds that enclose the mesh in every pose's shape without visiting the
// vertices: per palette entry, the bound-space box of the vertices it moves
// (grown by the largest morph deltas the weights allow) carried by its
// transform. Built once per mesh; at() is cheap enough for every frame.
// The renderer culls and chooses shell counts with it and the reference
// chooses the same counts, so both must use this one rule.
class DeformationBounds {
public:
    DeformationBounds() = default;
    explicit DeformationBounds(const Mesh& mesh);
    // The mesh's own bounds for an empty pose or a static mesh.
    Bounds at(const Pose& pose) const;

private:
    Bounds m_static;                // every vertex as stored
    std::vector<Bounds> m_perEntry; // vertices with a weight on entry i
    Bounds m_unskinned;             // vertices with no influence (morphs only)
    std::vector<double> m_maxDelta; // per morph weight: the longest position delta
    bool m_skinned = false;
    bool m_morphed = false;
};

} // namespace fur
