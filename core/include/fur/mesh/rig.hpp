#pragma once
// The node tree, skins and animation clips of an imported scene: what turns
// a time into a Pose (fur/mesh/pose.hpp). glTF 2.0's rules (§3.7.3 skins,
// §3.11 animations): a joint's world transform times its inverse bind matrix
// moves a skinned vertex; channels animate a node's translation, rotation,
// scale or its mesh's morph weights with LINEAR (slerp the short way for
// rotations), STEP or CUBICSPLINE (Hermite with the stored tangents)
// samplers.

#include <fur/mesh/pose.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace fur {

struct RigNode {
    std::string name;
    int parent = -1; // index into Rig::nodes, always below this node's own
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0}; // w, x, y, z; unit
    glm::dvec3 scale{1.0};
    std::optional<glm::dmat4> matrix; // a node given by a matrix is never animated (glTF)
};

enum class AnimatedProperty { Translation, Rotation, Scale, Weights };
enum class Interpolation { Linear, Step, CubicSpline };

struct AnimationChannel {
    int node = 0; // index into Rig::nodes
    AnimatedProperty property = AnimatedProperty::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<double> times; // seconds, strictly increasing, at least one
    // Per key `components` values (3, 4 as x y z w, or the morph weight
    // count); CUBICSPLINE stores in-tangent, value, out-tangent per key.
    std::vector<double> values;
    int components = 0;

    // The property's value at `time` (clamped to the first and last keys);
    // rotations come back unit length.
    std::vector<double> sample(double time) const;
};

struct AnimationClip {
    std::string name;
    double duration = 0.0; // the last key time over every channel
    std::vector<AnimationChannel> channels;
};

// A skinned vertex follows world(node) * inverseBind; a rigidly animated
// node's vertices follow world(node) (identity inverse bind, the vertices
// stored in the node's own space).
struct PaletteEntry {
    int node = 0;
    glm::dmat4 inverseBind{1.0};
};

// The morph weights of one mesh instance: pose weights [first, first +
// defaults.size()), animated by Weights channels on `node`.
struct MorphWeightSet {
    int node = 0;
    std::size_t first = 0;
    std::vector<double> defaults; // the node's weights, else the mesh's, else 0
};

struct Rig {
    std::vector<RigNode> nodes;
    std::vector<PaletteEntry> palette;
    std::vector<MorphWeightSet> morphSets;
    std::vector<AnimationClip> clips;

    bool deforms() const { return !palette.empty() || !morphSets.empty(); }
    std::size_t morphWeightCount() const;

    // The clip named `nameOrIndex` ("Walk", or "0" for the first); nullopt
    // when there is no such clip.
    std::optional<int> findClip(const std::string& nameOrIndex) const;
    // `time` wrapped into the clip's [0, duration) in double (0 for a clip of
    // no duration): a preview running for days loops exactly.
    double wrappedTime(int clip, double time) const;
    // How a time beyond the clip is read: looped (wrapped into [0,
    // duration)), or held (clamped to [0, duration]: the end is the last key).
    enum class Playback { Loop, Hold };
    // The pose at `time` into clip `clip`, or the rest pose for clip -1
    // (every node as the file places it, the default weights).
    Pose pose(int clip, double time, Playback playback = Playback::Loop) const;
    // World transforms of every node for that pose (parents first).
    std::vector<glm::dmat4> worldTransforms(int clip, double time, Playback playback = Playback::Loop) const;

private:
    double clipTime(int clip, double time, Playback playback) const;
};

} // namespace fur
