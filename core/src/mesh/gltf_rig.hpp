#pragma once
// Internal to the glTF importer: skins and animation clips read into the
// rig (fur/mesh/rig.hpp), every index and count checked.

#include "mesh/gltf_scene.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fur::gltf {

// The animation clips of the file, channels on nodes of the scene only.
// A channel that cannot be used (a node outside the scene or given by a
// matrix, an output of the wrong size, key times that go back) is skipped
// with a warning naming it. Accessors that lie about their buffers throw
// fur::Error naming `path`.
std::vector<AnimationClip> readClips(const tinygltf::Model& model, const SceneTree& tree,
                                     const std::string& path, std::vector<std::string>& warnings);

// Per rig node: whether a clip moves it or one of its ancestors (its world
// transform changes with the time).
std::vector<char> movingNodes(const SceneTree& tree, const std::vector<AnimationClip>& clips);

// A skin's joints as palette entries (appended to `palette`), or nullopt
// with a warning when the skin cannot be used (a joint out of range or not
// in the scene, too few inverse bind matrices); its meshes then stay in the
// rest pose.
struct SkinPalette {
    std::size_t first = 0;  // the skin's joint 0 in the palette
    std::size_t joints = 0; // joint count
};
std::optional<SkinPalette> readSkin(const tinygltf::Model& model, int skin, const SceneTree& tree,
                                    std::vector<PaletteEntry>& palette, const std::string& path,
                                    std::vector<std::string>& warnings);

} // namespace fur::gltf
