#pragma once
// Internal to the glTF importer: the scene's node tree flattened into mesh
// instances with their world transforms.

#include "mesh/gltf_model.hpp"

#include <fur/mesh/rig.hpp>

#include <glm/mat4x4.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace fur::gltf {

struct Instance {
    int node;
    int mesh;
    glm::dmat4 world; // accumulated in double: far-from-origin parts must not lose precision
};

struct SceneTree {
    std::vector<Instance> instances;
    // The scene's nodes depth first (parents before children) as rig nodes,
    // with their rest transforms; rigIndex maps a glTF node to its place
    // here (-1: not in the scene).
    std::vector<RigNode> nodes;
    std::vector<int> rigIndex;
    std::vector<int> gltfIndex; // per rig node, its glTF node
};

// The default scene, else scene 0, else every root node, depth first in
// file order. Matrix or TRS per node; every index and value is checked and a
// node reached twice (cycle or shared child) is an error. Throws fur::Error
// naming `path`.
SceneTree flattenScene(const tinygltf::Model& model, const std::string& path);

// "mesh 3 'Body'" (the name only where the file has one), for messages.
std::string named(const char* kind, std::size_t index, const std::string& name);

} // namespace fur::gltf
