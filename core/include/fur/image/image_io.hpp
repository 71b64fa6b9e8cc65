#pragma once
// Image files through OpenImageIO: any format and channel count it reads,
// converted to what the fur texture slots need.

#include <fur/image/image.hpp>

#include <span>
#include <string>
#include <vector>

namespace fur {

// Which channel of a file becomes the strand mask.
enum class MaskChannel {
    Auto, // 1-3 channels: the first (red, as the original demo reads .r); with an
          // alpha channel (2 or 4 channels) that is not constant 1: the alpha
    Red,
    Green,
    Blue,
    Alpha,     // 1.0 when the file has no alpha
    Luminance, // Rec. 709 weights of RGB (the grey value for 1-2 channel files)
    Strand,    // red, green and blue as stored: a strand mask's channels (docs/strand-shape.md)
};

struct LoadedImage {
    Image image;
    std::vector<std::string> warnings; // e.g. downscaled to fit maxSize
};

// The file as stored: 1..4 channels (extra channels dropped with a warning),
// float values; highDynamicRange when the file is not 8-bit. Images larger
// than maxSize on a side are downscaled (aspect kept, each texel the area
// mean of the source it covers) with a warning, band by band as they are
// read: the loader holds a band (about 16 MiB of rows, or a row of tiles of
// at most 256 MiB) and the result, never the whole source as floats; some of
// OpenImageIO's readers (TGA, interlaced PNG, run-length-encoded BMP) still
// decode the whole image as stored. A header claiming more than 65536 pixels
// on a side, or more than 2 GiB as the file stores the image, is refused
// before a pixel is read (a BMP's before OpenImageIO opens it).
// Float files (EXR, HDR, float TIFF): NaN becomes 0 and +-infinity +-65504,
// with a warning giving the counts; other values, above 1 or negative, stay
// (a diffuse map may brighten; the renderer clamps its output).
// Throws fur::Error naming the file for a missing, unreadable or corrupt file.
LoadedImage loadImage(const std::string& path, int maxSize = 16384);

// The same from encoded bytes in memory (a glTF's embedded image): PNG or
// JPEG, told by their first bytes; `name` names the image in messages.
LoadedImage loadImageFromMemory(std::span<const unsigned char> bytes, const std::string& name,
                                int maxSize = 16384);

// RGBA: grey → (g,g,g,1), grey+alpha → (g,g,g,a), RGB → (r,g,b,1).
LoadedImage loadDiffuseMap(const std::string& path, int maxSize = 16384);
LoadedImage loadDiffuseMapFromMemory(std::span<const unsigned char> bytes, const std::string& name,
                                     int maxSize = 16384);
// One channel chosen by `channel`; negative values become 0 (with a
// warning), values above 1 stay (alpha is clamped in the shader, a length
// factor above 1 means longer fur).
LoadedImage loadMaskMap(const std::string& path, MaskChannel channel = MaskChannel::Auto,
                        int maxSize = 16384);

// Writes 8-bit PNG (values clamped to [0,1], rounded); 1, 3 or 4 channels.
// Throws fur::Error naming the file when it cannot be written.
void writePng(const Image& image, const std::string& path);
// A 16-bit PNG (values clamped to [0,1], rounded to k/65535; 1, 3 or 4
// channels, a two-channel direction map as RGB with blue 0), written
// atomically (fur/base/atomic_file.hpp): a reader sees the old file or the
// whole new one, never half of it. What painted maps are saved as. Throws
// fur::Error naming the file.
void writePng16(const Image& image, const std::string& path);
// Any format OIIO writes, chosen by extension; float formats keep values.
void writeImage(const Image& image, const std::string& path);

} // namespace fur
