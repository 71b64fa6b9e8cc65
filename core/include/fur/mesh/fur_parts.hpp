#pragma once
// Which parts of an imported mesh grow fur (Mesh::parts): by default every
// one; a character's ground disc or prop can be switched off by the name of
// its node, its mesh or its material. Parts without fur draw with their
// material's base colour under the stage (FrameParams::bareParts).

#include <fur/mesh/bounds.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/mesh/pose.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace fur {

// The sorted indices of the parts without fur: with `furOn` non-empty only
// the parts one of its names matches keep fur; then every part a name in
// `furOff` matches loses it. A name matches a part's node, mesh or material
// name exactly. Throws fur::Error naming a name that matches no part, with
// the names there are (a mesh without parts has none). With neither list,
// the default: defaultBareParts.
std::vector<std::uint32_t> bareParts(const Mesh& mesh, const std::vector<std::string>& furOn,
                                     const std::vector<std::string>& furOff);

// Whether any vertex of part `part` has a skin weight: it moves with the
// skeleton (a character's body), where an unskinned part is a prop.
bool partSkinned(const Mesh& mesh, std::size_t part);

// The parts without fur when no one said: a file with skinned parts and
// unskinned ones is a character with props (the display base it stands on,
// a sword), so fur goes on the skinned parts only; otherwise on every part.
std::vector<std::uint32_t> defaultBareParts(const Mesh& mesh);

// The bounds of the parts with fur (`bare` sorted, as bareParts gives it): what the
// fitted fur scale and the framing go by. The whole mesh's when every part
// is bare or the mesh has no parts.
Bounds furredBounds(const Mesh& mesh, const std::vector<std::uint32_t>& bare);
// ... in `pose` (DeformationBounds of the furred parts' vertices alone).
Bounds furredBounds(const Mesh& mesh, const std::vector<std::uint32_t>& bare, const Pose& pose);

// The bounds of the vertices of the parts `included` says (one flag per
// part) in any pose: DeformationBounds of those vertices alone, with their
// influences and morphs. The whole mesh's when it includes none.
DeformationBounds partsDeformationBounds(const Mesh& mesh, const std::vector<char>& included);

// Every name a part can be matched by (node, mesh and material names, each
// once, in the order the parts first use them).
std::vector<std::string> partNames(const Mesh& mesh);

} // namespace fur
