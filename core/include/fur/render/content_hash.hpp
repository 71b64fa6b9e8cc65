#pragma once
// 64-bit hashes (XXH3, libxxhash) of what the renderer uploads, so an upload happens once per
// content change whoever calls (the editor may hand the same mesh again).

#include <fur/image/image.hpp>
#include <fur/mesh/mesh.hpp>

#include <cstdint>

namespace fur {

std::uint64_t contentHash(const Mesh& mesh);
std::uint64_t contentHash(const Image& image);

} // namespace fur
