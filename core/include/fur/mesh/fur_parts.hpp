#pragma once
// Which parts of an imported mesh grow fur (Mesh::parts): by default every
// one; a character's ground disc or prop can be switched off by the name of
// its node, its mesh or its material. Parts without fur draw with their
// material's base colour under the stage (FrameParams::bareParts).

#include <fur/mesh/mesh.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fur {

// The sorted indices of the parts without fur: with `furOn` non-empty only
// the parts one of its names matches keep fur; then every part a name in
// `furOff` matches loses it. A name matches a part's node, mesh or material
// name exactly. Throws fur::Error naming a name that matches no part, with
// the names there are (a mesh without parts has none).
std::vector<std::uint32_t> bareParts(const Mesh& mesh, const std::vector<std::string>& furOn,
                                     const std::vector<std::string>& furOff);

// Every name a part can be matched by (node, mesh and material names, each
// once, in the order the parts first use them).
std::vector<std::string> partNames(const Mesh& mesh);

} // namespace fur
