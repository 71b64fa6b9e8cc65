#pragma once
// The project's own character (docs/meshes.md, "The critter"): a small
// skinned quadruped made by formula, no file, for the tests, the README and
// a user trying fur on a character without one. A body, four legs, a head
// and a tail, each a tube of its own UV island (five texel densities)
// (the body's seam runs along its back), skinned to a root, four hips, a
// neck and a tail joint, with a 1 s walk clip "Walk"; it stands on an
// unskinned display base (node "Base"), so its fur goes on the body alone
// by default (fur/mesh/fur_parts.hpp). Centimetres, +Z up, the built-in
// shapes' units: 88 cm from nose to tail tip, its back 30 cm above the base.

#include <fur/mesh/gltf_import.hpp>

namespace fur {

ImportedMesh makeCritter();

} // namespace fur
