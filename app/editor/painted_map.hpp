#pragma once
// Maps painted with the brush (docs/grooming.md, "The comb brush"): a
// direction map combed, or a length map lengthened, shortened or cut, in the
// mesh's own UV space. They live in memory while the author paints; the
// preset's slot names the file each becomes, a 16-bit PNG beside the preset,
// written when the preset is saved (Save, Save As) and baked into an export.
// Until then nothing on disk is read for that slot.
#include <fur/image/image.hpp>
#include <fur/preset/preset.hpp>
#include <fur/render/renderer.hpp>

#include <QString>
#include <memory>
#include <string>
#include <vector>

namespace furstudio {

using PaintableMap = fur::Renderer::PaintableMap;

struct PaintedMap {
    PaintableMap which = PaintableMap::Direction;
    std::string file; // as the preset's slot names it: a file name beside the preset
    fur::Image image; // 2 channels (red along +T, green along +B) or 1 (length factor)
};

// A new map's size when the slot had no image to start from.
constexpr int kPaintedMapSize = 1024;

const fur::TextureSlot& paintedSlot(const fur::Preset& preset, PaintableMap which);
fur::TextureSlot& paintedSlot(fur::Preset& preset, PaintableMap which);
// "direction" or "length": the slot's name in the preset and in messages.
const char* paintedSlotName(PaintableMap which);

// The map of `maps` that `preset`'s slot names (the latest added: a map
// painted again after its slot changed away and back), or null.
std::shared_ptr<PaintedMap> findPaintedMap(const std::vector<std::shared_ptr<PaintedMap>>& maps,
                                           const fur::Preset& preset, PaintableMap which);

// The file a map is saved as: "<preset file's stem>-direction.png" (or
// "-length.png"), beside it; an unsaved preset's stem is its name, file-safe.
std::string paintedFileName(const QString& presetPath, const fur::Preset& preset, PaintableMap which);

// The preset as it must be to show a painted map named `file`: the slot
// names the file; a length map becomes the length source, read with the
// mesh's UVs; a preset that combed nothing (strength 0) combs at full strength.
fur::Preset withPaintedMap(const fur::Preset& preset, PaintableMap which, const std::string& file);

// A map to start painting on that shows what the slot shows now: `shown` is
// the slot's image as loaded (empty when the slot is empty). A direction map
// is taken as it is; a length map read with the mesh's UVs too; a tiled one
// is resampled once over the mesh's UV space, and one the preset does not
// use (another length source) gives way to full length, as does a tiled one
// tiled by real size (each UV island at its own rate). Without an image,
// no bend (0.5, 0.5) or full length (1), kPaintedMapSize square.
// Never larger than `maxSize` a side (the GL's texture limit).
fur::Image startingMap(const fur::Preset& preset, PaintableMap which, const fur::Image& shown,
                       int maxSize = 16384);

} // namespace furstudio
