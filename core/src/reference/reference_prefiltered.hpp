#pragma once
// The reference's prefiltered shells (fur/render/prefiltered_shells.hpp), by
// its own code: for each drawn shell, its group's authored shells
// composited inner first at every texel centre of every level of the
// layers (level 0 the larger of the diffuse and the mask on each axis),
// each texture read there trilinearly with that level's texel as the
// footprint from its own box-filtered chain, stored premultiplied as an
// RGBA8 level holds it, and read back trilinearly with REPEAT. Always at
// full size: the GPU halves the layers where one array would pass its
// 64 MiB bound (gl/prefiltered_layers.hpp: a 4096² texture, or 2048² with
// four or more drawn shells), and there the two differ. The mip chains
// are 2 x 2 means (an odd size repeating its last texel), which is what
// llvmpipe's glGenerateMipmap gives for the power-of-two textures tested;
// other sizes and drivers may filter differently.
#include "reference/reference_sampling.hpp"
#include "reference/reference_shells.hpp"

#include <glm/vec4.hpp>

#include <vector>

namespace fur::reference {

// Premultiplied colour and alpha of `group` (inclusive authored shells)
// at one texel: the N shell blend of diffuse x ramp with alpha
// diffuse alpha x ramp alpha x mask, each clamped, inner first.
glm::dvec4 compositeGroup(const glm::dvec4& diffuse, double mask,
                          const std::vector<glm::dvec4>& authoredColours, std::pair<int, int> group);

// One layer per drawn shell of `shells` (which must be grouped).
std::vector<MipmappedTexture> prefilteredLayers(const Image& diffuse, const Image& mask,
                                                const ShellSet& shells,
                                                const std::vector<glm::dvec4>& authoredColours);

} // namespace fur::reference
