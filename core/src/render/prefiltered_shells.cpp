#include <fur/render/prefiltered_shells.hpp>

namespace fur {

bool prefilterable(const Preset& preset)
{
    return preset.shells.opacityCorrection && !preset.shading.lit() && !preset.strand.shaped() &&
           preset.textures.diffuse.kind != TextureSlot::Kind::Mesh;
}

} // namespace fur
