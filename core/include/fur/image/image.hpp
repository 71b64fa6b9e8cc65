#pragma once
// A CPU-side image: what loaders and generators produce, what the renderer
// uploads and what a framebuffer read-back returns.

#include <cstddef>
#include <vector>

namespace fur {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;          // 1 (mask), 4 (RGBA); loaders may return 1..4 before conversion
    std::vector<float> pixels; // row-major, top row first, channels interleaved
    // True when the source held values that 8 bits cannot (float/half/16-bit
    // files, values outside [0,1]); the renderer then uploads a float texture.
    // False means every value is an exact k/255, so 8-bit upload is lossless.
    bool highDynamicRange = false;

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0.0f) {}

    bool operator==(const Image&) const = default;
    bool empty() const { return width <= 0 || height <= 0 || channels <= 0; }
    std::size_t index(int x, int y, int c = 0) const { return (std::size_t(y) * width + x) * channels + c; }
    float& at(int x, int y, int c = 0) { return pixels[index(x, y, c)]; }
    float at(int x, int y, int c = 0) const { return pixels[index(x, y, c)]; }
};

// The image with `channels` channels: the first ones copied, any beyond
// the image's own 0.
Image keepChannels(const Image& image, int channels);

// Channel `channel` of the image alone, as a one-channel image (empty in,
// empty out): one channel of a strand mask to look at.
Image channelAsGrey(const Image& image, int channel);

// A two-channel image (a direction map: red, green) as RGB with blue 0: how
// it is written to PNG, which has no two-channel colour (two channels there
// are grey and alpha). Other images are returned as they are.
Image redGreenAsRgb(const Image& image);

// Rounds every value to the nearest k/255 (clamped to [0,1]) and clears
// highDynamicRange: what an 8-bit texture or PNG will hold.
void quantizeTo8Bit(Image& image);

// Quantizes to k/255 with the 8x8 ordered dither of the float blend target's
// resolve (shaders/dither.frag): v becomes floor(255 v + t) / 255 with t the
// Bayer threshold of the pixel, counted from the bottom row as GL counts, so a
// CPU-rendered float image dithers exactly as the GPU's does.
void ditherTo8Bit(Image& image);

} // namespace fur
