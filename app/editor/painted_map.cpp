#include "painted_map.hpp"

#include <fur/material/preset_export.hpp>

#include <QFileInfo>
#include <algorithm>
#include <cmath>

namespace furstudio {

namespace {

// Bilinear, repeating: how the GPU reads a tiled map (GL_REPEAT, linear).
float sampleRepeat(const fur::Image& image, double u, double v)
{
    const double x = u * image.width - 0.5, y = v * image.height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const auto at = [&](double i, double j) {
        const int xi = int(((long long)(i) % image.width + image.width) % image.width);
        const int yj = int(((long long)(j) % image.height + image.height) % image.height);
        return double(image.at(xi, yj, 0));
    };
    const double tx = x - fx, ty = y - fy;
    return float((at(fx, fy) * (1 - tx) + at(fx + 1, fy) * tx) * (1 - ty) +
                 (at(fx, fy + 1) * (1 - tx) + at(fx + 1, fy + 1) * tx) * ty);
}

fur::Image filled(int width, int height, int channels, float value)
{
    fur::Image image(width, height, channels);
    std::fill(image.pixels.begin(), image.pixels.end(), value);
    image.highDynamicRange = true; // painting writes any value in [0, 1]
    return image;
}

} // namespace

const fur::TextureSlot& paintedSlot(const fur::Preset& preset, PaintableMap which)
{
    return which == PaintableMap::Length ? preset.textures.length : preset.textures.direction;
}

fur::TextureSlot& paintedSlot(fur::Preset& preset, PaintableMap which)
{
    return which == PaintableMap::Length ? preset.textures.length : preset.textures.direction;
}

const char* paintedSlotName(PaintableMap which)
{
    return which == PaintableMap::Length ? "length" : "direction";
}

std::shared_ptr<PaintedMap> findPaintedMap(const std::vector<std::shared_ptr<PaintedMap>>& maps,
                                           const fur::Preset& preset, PaintableMap which)
{
    const fur::TextureSlot& slot = paintedSlot(preset, which);
    if (slot.kind != fur::TextureSlot::Kind::File)
        return nullptr;
    for (auto it = maps.rbegin(); it != maps.rend(); ++it)
        if ((*it)->which == which && (*it)->file == slot.file)
            return *it;
    return nullptr;
}

std::string paintedFileName(const QString& presetPath, const fur::Preset& preset, PaintableMap which)
{
    const std::string stem = presetPath.isEmpty() ? fur::fileSafeName(preset.name)
                                                  : QFileInfo(presetPath).completeBaseName().toStdString();
    return (stem.empty() ? std::string("preset") : stem) + "-" + paintedSlotName(which) + ".png";
}

fur::Preset withPaintedMap(const fur::Preset& preset, PaintableMap which, const std::string& file)
{
    fur::Preset p = preset;
    paintedSlot(p, which) = fur::TextureSlot::fromFile(file);
    if (which == PaintableMap::Length) {
        p.length.source = fur::LengthSource::Texture;
        p.length.mapSpace = fur::LengthMapSpace::Mesh;
    } else if (!(p.groom.strength > 0.0)) {
        p.groom.strength = 1.0; // a map that combs nothing would hide the strokes
    }
    return p;
}

fur::Image startingMap(const fur::Preset& preset, PaintableMap which, const fur::Image& shown, int maxSize)
{
    const int fresh = std::min(kPaintedMapSize, std::max(maxSize, 1));
    if (which == PaintableMap::Direction) {
        if (shown.empty())
            return filled(fresh, fresh, 2, 0.5f);
        fur::Image map = fur::keepChannels(shown, 2);
        map.highDynamicRange = true;
        return map;
    }
    const bool used = preset.length.source == fur::LengthSource::Texture && !shown.empty();
    if (!used)
        return filled(fresh, fresh, 1, 1.0f);
    if (preset.length.mapSpace == fur::LengthMapSpace::Mesh) {
        fur::Image map = fur::keepChannels(shown, 1);
        map.highDynamicRange = true;
        return map;
    }
    // Tiled by real size each UV island repeats the map at its own rate, which
    // only the mesh knows: the painted map starts at full length instead (the
    // controller says so).
    if (preset.textures.tilesBySize())
        return filled(fresh, fresh, 1, 1.0f);
    // Tiled: each texel of the mesh's UV space takes the value the tiling
    // puts there, at the finer of the two resolutions.
    const glm::dvec2 scale = preset.textures.uvScale, offset = preset.textures.uvOffset;
    const int size = std::clamp(
        int(std::ceil(std::max(shown.width * std::abs(scale.x), shown.height * std::abs(scale.y)))), fresh,
        std::max(std::min(4096, maxSize), fresh));
    fur::Image map = filled(size, size, 1, 1.0f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            map.at(x, y) = sampleRepeat(shown, (x + 0.5) / size * scale.x + offset.x,
                                        (y + 0.5) / size * scale.y + offset.y);
    return map;
}

} // namespace furstudio
