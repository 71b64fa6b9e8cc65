#pragma once
// A mesh's material colours as the renderer and the reference draw them:
// per Mesh::materials entry an RGBA image, the base colour factor times the
// base colour texture (decoded as a diffuse map: the size and bad-file rules
// of fur/image/image_io.hpp), or the factor alone as one texel. Values as
// stored: a lit frame decodes a textured material's colour from sRGB on the
// GPU and in the reference, a factor's never (docs/shading.md, "Linear light").
// Textures are decoded only for the materials a frame shows with them.

#include <fur/image/image.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/preset/preset.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace fur {

// Per material, whether a frame shows its colour: the materials of parts
// without fur (`bareParts`, FrameParams'), and with a diffuse slot of source
// "mesh" those of the furred parts.
std::vector<char> baseColoursInUse(const Mesh& mesh, const Preset& preset,
                                   const std::vector<std::uint32_t>& bareParts);

// The material's factor as one texel (the colour of a material without a
// texture, or of one not decoded), values rounded to k/255 as an 8-bit
// texture holds them.
Image baseColourTexel(const MeshMaterial& material);

// `decoded` (RGBA, a diffuse map) times the material's factor, rounded to
// k/255 again unless `decoded` is high dynamic range.
Image tintedBaseColour(const Image& decoded, const MeshMaterial& material);

// Decodes a mesh image as a diffuse map: from its bytes (PNG or JPEG) or its
// file (any format OpenImageIO reads). Throws fur::Error naming the image's
// label for a missing, corrupt or oversized image.
LoadedImage loadMeshImage(const MeshImage& image, int maxSize = 16384);

// Every material's colour, `decode` giving the decoded texture (RGBA) of a
// material `inUse` that has one, the factor texel for the rest: the rule
// loadBaseColours and the texture cache share.
std::vector<Image> baseColours(const Mesh& mesh, const std::vector<char>& inUse,
                               const std::function<Image(const MeshImage&)>& decode);

// Every material's colour: tinted textures for the materials `inUse` that
// have one, the factor texel for the rest. Warnings (downscaled, ...) carry
// the image's label. Throws as loadMeshImage.
std::vector<Image> loadBaseColours(const Mesh& mesh, const std::vector<char>& inUse, int maxSize = 16384,
                                   std::vector<std::string>* warnings = nullptr);

} // namespace fur
