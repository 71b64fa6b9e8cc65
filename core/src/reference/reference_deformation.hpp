#pragma once
// The CPU reference's own skinning and morphing, in double: what deformation.glsl's
// FUR_MORPH and FUR_SKIN do, written plainly from glTF's definitions
// (§3.7.2.2 morph targets, §3.7.3 skins) so that a mistake in the shader
// cannot hide behind a shared one.

#include <fur/mesh/mesh.hpp>
#include <fur/mesh/pose.hpp>

#include <glm/vec3.hpp>

#include <vector>

namespace fur::reference {

struct PosedVertices {
    std::vector<glm::dvec3> positions; // model space
    std::vector<glm::dvec3> normals;   // unit
    // Skinned by the palette's linear part (a tangent goes with the
    // surface), not yet made orthogonal to the posed normal.
    std::vector<glm::dvec3> tangents;
};

// Every vertex of `mesh` in `pose`: morph deltas added (bound space), then
// p = sum_i w_i P_i p and n = normalize(sum_i w_i N_i n) with N_i the
// inverse transpose of P_i's linear part; a vertex without weights keeps
// its place. The pose must fit the mesh (validatePose).
// `tangents` (one per vertex, xyz) are posed alongside when given.
PosedVertices poseVertices(const Mesh& mesh, const Pose& pose,
                           const std::vector<glm::vec4>* tangents = nullptr);

} // namespace fur::reference
