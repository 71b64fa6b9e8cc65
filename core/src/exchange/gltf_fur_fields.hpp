#pragma once
// Internal to the glTF fur export and import: the names they share
// (docs/gltf-extension.md).

namespace fur {

// In the extension's preset, a texture slot names its image by this key
// ({"texture": {"index": N}}) where a preset file has "file".
inline constexpr const char* kFurSlotTexture = "texture";
inline constexpr const char* kFurSlotNames[] = {"diffuse", "alpha", "length", "direction"};

} // namespace fur
