#pragma once
// The strand's shape for the CPU reference (docs/strand-shape.md): what a
// shell fragment of height h covers, from the strand mask's channels, by
// the reference's own code (fur.frag's shapedStrand is the GPU's).

#include "reference/reference_sampling.hpp"

#include <fur/preset/preset.hpp>

#include <glm/vec2.hpp>

namespace fur::reference {

// Where clump cell `cell` (in cells of the clumps x clumps grid over a tile)
// has its centre, in cells: a random place in the cell from the preset's
// clump seed, by the lattice hash of the value noise (a Worley pattern).
glm::dvec2 clumpCentre(const StrandSettings& shape, const glm::ivec2& cell);

// Mask texels one pixel spans at a fragment whose UV changes by uvDx, uvDy
// per pixel (the larger axis), at the shape's density.
double strandFootprint(const StrandSettings& shape, const Texture& mask, const glm::dvec2& uvDx,
                       const glm::dvec2& uvDy);

// The coverage at the tiled UV `uv` on a shell of height h in [0, 1): the
// mask read where the strand rooted under it has moved (clumping, curl),
// nothing above the strand's end (length variation), nothing from a root
// outside the fragment's clump, the profile above the taper's threshold (a
// smoothstep as wide as a quarter of the footprint; the whole profile where
// the thickness is 1).
double shapedStrand(const StrandSettings& shape, const Texture& mask, const glm::dvec2& uv, double h,
                    double footprint);

} // namespace fur::reference
