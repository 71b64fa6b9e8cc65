#include "base/little_endian.hpp"
#include "image/area_downscale.hpp"

#include <fur/base/atomic_file.hpp>
#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace fur {

namespace {

// What a file's header may claim, checked before a pixel is read, so that a
// corrupt or hostile header cannot make us (or OpenImageIO's readers, some of
// which decode a whole image or strip at once) allocate more: at most 65536
// pixels on a side, and at most 2 GiB for the whole image as the file stores
// it (a 16384x16384 RGBA image of 8 or 16 bits, or 16384x8192 of floats).
constexpr int kMaxSide = 65536;
constexpr std::uint64_t kMaxDecodedBytes = std::uint64_t(2) << 30;
// Pixels are read a band of rows at a time, about this many bytes (as floats
// or as stored, whichever is more), so that a downscaled load holds the band
// and the texture it makes, never the whole source. A tiled file's band is a
// row of tiles; one larger than kMaxTiledBandBytes is refused.
constexpr std::uint64_t kBandBytes = std::uint64_t(16) << 20;
constexpr std::uint64_t kMaxTiledBandBytes = std::uint64_t(256) << 20;
constexpr int kMaxChannels = 4;

[[noreturn]] void fail(const std::string& path, const std::string& reason)
{
    throw Error::at(path, "", reason);
}

// OIIO's text may span lines (one per library layer) or, when a plugin forgot
// to set it, be empty; an error message must be one line that says something.
std::string orUnknown(const std::string& message)
{
    std::string line;
    std::size_t start = 0;
    while (start <= message.size()) {
        std::size_t end = message.find('\n', start);
        if (end == std::string::npos)
            end = message.size();
        std::string part = message.substr(start, end - start);
        while (!part.empty() && (part.back() == ' ' || part.back() == '\r'))
            part.pop_back();
        if (!part.empty())
            line += (line.empty() ? "" : "; ") + part;
        start = end + 1;
    }
    return line.empty() ? std::string("unknown error") : line;
}

void checkFileExists(const std::string& path)
{
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status))
        fail(path, "file does not exist");
    if (std::filesystem::is_directory(status))
        fail(path, "is a directory, not an image file");
}

bool isEightBit(const OIIO::ImageSpec& spec)
{
    if (spec.format != OIIO::TypeDesc::UINT8)
        return false;
    return std::all_of(spec.channelformats.begin(), spec.channelformats.end(),
                       [](OIIO::TypeDesc t) { return t == OIIO::TypeDesc::UINT8; });
}

// Rounded up, so a size just over a limit never reads as the limit itself.
std::uint64_t mebibytesUp(std::uint64_t bytes)
{
    return (bytes + (std::uint64_t(1) << 20) - 1) >> 20;
}

std::string sizeText(std::int64_t width, std::int64_t height)
{
    return std::to_string(width) + "x" + std::to_string(height);
}

std::string sizeText(const OIIO::ImageSpec& spec)
{
    return sizeText(spec.width, spec.height);
}

void checkSides(const std::string& path, std::int64_t width, std::int64_t height)
{
    if (width > kMaxSide || height > kMaxSide)
        fail(path, "image size " + sizeText(width, height) + " is too large (at most " +
                       std::to_string(kMaxSide) + " pixels on a side can be loaded)");
}

void checkDimensions(const std::string& path, const OIIO::ImageSpec& spec)
{
    if (spec.deep)
        fail(path, "deep images are not supported");
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        fail(path, "invalid image size " + sizeText(spec) + " with " + std::to_string(spec.nchannels) +
                       " channels");
    if (spec.depth > 1)
        fail(path, "volume images (depth " + std::to_string(spec.depth) + ") are not supported");
    checkSides(path, spec.width, spec.height);
    const std::uint64_t bytes = spec.image_bytes(/*native=*/true);
    if (bytes > kMaxDecodedBytes)
        fail(path, "image size " + sizeText(spec) + " is too large: its " + std::to_string(spec.nchannels) +
                       " channels of " + spec.format.c_str() + " decode to " +
                       std::to_string(mebibytesUp(bytes)) + " MiB, more than the " +
                       std::to_string(kMaxDecodedBytes >> 20) + " MiB one image may take");
}

float rec709Luminance(float r, float g, float b)
{
    return 0.2126f * r + 0.7152f * g + 0.0722f * b;
}

bool hasAlpha(const Image& image)
{
    return image.channels == 2 || image.channels == 4;
}

bool alphaIsConstantOne(const Image& image)
{
    const int alpha = image.channels - 1;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.at(x, y, alpha) != 1.0f)
                return false;
    return true;
}

// Writes `pixels` (laid out as `channels` per pixel, of `dataType`) as `fileType`.
void writeWithOutput(OIIO::ImageOutput& output, const std::string& path, int width, int height, int channels,
                     OIIO::TypeDesc fileType, OIIO::TypeDesc dataType, const void* pixels)
{
    OIIO::ImageSpec spec(width, height, channels, fileType);
    if (channels == 2 || channels == 4) {
        spec.alpha_channel = channels - 1;
        // Our alpha is straight, as in the file formats; without this OIIO's PNG
        // writer would divide colour by alpha on the way out.
        spec.attribute("oiio:UnassociatedAlpha", 1);
    }
    if (!output.open(path, spec))
        fail(path, "cannot write image: " + orUnknown(output.geterror()));
    if (!output.write_image(dataType, pixels)) {
        const std::string reason = orUnknown(output.geterror());
        output.close();
        fail(path, "cannot write image: " + reason);
    }
    if (!output.close())
        fail(path, "cannot write image: " + orUnknown(output.geterror()));
}

void checkWritable(const Image& image, const std::string& path)
{
    if (image.empty())
        fail(path, "cannot write an empty image");
    if (image.channels > kMaxChannels)
        fail(path, "cannot write " + std::to_string(image.channels) + " channels (at most 4)");
    if (image.pixels.size() != std::size_t(image.width) * image.height * image.channels)
        fail(path,
             "image holds " + std::to_string(image.pixels.size()) + " values, not width*height*channels");
}

// Re-lays pixels out for formats that cannot store the channel layout as is.
std::vector<float> remapChannels(const Image& image, int targetChannels)
{
    std::vector<float> out(std::size_t(image.width) * image.height * targetChannels);
    const bool sourceGrey = image.channels <= 2;
    const int sourceAlpha = hasAlpha(image) ? image.channels - 1 : -1;
    std::size_t o = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            for (int c = 0; c < targetChannels; ++c) {
                const bool alphaSlot =
                    (targetChannels == 2 || targetChannels == 4) && c == targetChannels - 1;
                if (alphaSlot)
                    out[o++] = sourceAlpha >= 0 ? image.at(x, y, sourceAlpha) : 1.0f;
                else
                    out[o++] = image.at(x, y, sourceGrey ? 0 : std::min(c, 2));
            }
        }
    }
    return out;
}

// OpenImageIO 2.4's BMP reader decodes a run-length-encoded image whole
// (width x height bytes) while it opens the file, before its size reaches
// us; and OIIO picks a reader by content when the name's reader refuses the
// file. So any file that starts like a BMP has its header checked first, by
// the rule checkDimensions applies to every other image after opening. Its
// run-length decoding also assumes the bit depth its compression names
// (RLE8: 8 bits a pixel, RLE4: 4): an RLE8 image of 32 bits a pixel made it
// write past its rows (the image fuzzer), so a BMP whose compression and bit
// depth disagree is refused, as the BMP format itself has them go together.
void checkBmpHeaderBeforeOpening(const std::string& path)
{
    unsigned char header[34] = {};
    std::ifstream file(path, std::ios::binary);
    if (!file.read(reinterpret_cast<char*>(header), 30) || header[0] != 'B' || header[1] != 'M')
        return; // not a BMP, or too short to be one: OIIO says what is wrong
    const std::uint32_t infoSize = readU32(header + 14);
    if (infoSize >= 40 && file.read(reinterpret_cast<char*>(header + 30), 4)) {
        const std::uint32_t compression = readU32(header + 30);
        const std::uint32_t bits = readU16(header + 28);
        if ((compression == 1 && bits != 8) || (compression == 2 && bits != 4))
            fail(path, "BMP header: run-length compression " +
                           std::string(compression == 1 ? "RLE8" : "RLE4") + " with " + std::to_string(bits) +
                           " bits a pixel (it needs " + (compression == 1 ? "8" : "4") + ")");
    }
    std::int64_t width = 0, height = 0;
    std::uint32_t bitsPerPixel = 0;
    if (infoSize == 12) { // OS/2 1.x: 16-bit sizes
        width = readU16(header + 18);
        height = readU16(header + 20);
        bitsPerPixel = readU16(header + 24);
    } else {
        width = std::int32_t(readU32(header + 18));
        height = std::int32_t(readU32(header + 22));
        bitsPerPixel = readU16(header + 28);
    }
    height = height < 0 ? -height : height; // negative: stored top row first (-2^31 becomes 2^31)
    if (width <= 0 || height <= 0)
        fail(path, "invalid image size " + sizeText(width, height) + " in the BMP header");
    checkSides(path, width, height); // before the sizes become ints below
    // As OIIO describes it: RGBA for 32 bits a pixel, else RGB (or grey for
    // an all-grey palette, which this bound also covers).
    checkDimensions(
        path, OIIO::ImageSpec(int(width), int(height), bitsPerPixel == 32 ? 4 : 3, OIIO::TypeDesc::UINT8));
}

// Float files can hold what no texture should: NaN becomes 0 and an
// infinity the largest half float, +-65504 (so a texel times a ramp value of
// 0 is 0, not NaN). Values outside [0, 1] otherwise stay: a diffuse map may
// brighten, the output is clamped. The rule is documented in image_io.hpp.
// Applied to each band as read, before a downscale could spread a NaN.
struct NonFiniteCounts {
    std::size_t nan = 0;
    std::size_t infinite = 0;
};

void makeTexelsFinite(float* values, std::size_t count, NonFiniteCounts& counts)
{
    constexpr float kLargest = 65504.0f;
    for (std::size_t i = 0; i < count; ++i) {
        float& v = values[i];
        if (std::isnan(v)) {
            v = 0.0f;
            ++counts.nan;
        } else if (std::isinf(v)) {
            v = v > 0.0f ? kLargest : -kLargest;
            ++counts.infinite;
        }
    }
}

// How many rows one read takes: a row of tiles for a tiled file (the reader
// cannot split a tile), else as many rows as fit kBandBytes, at least one.
int bandRows(const std::string& path, const OIIO::ImageSpec& spec, int channels)
{
    const std::uint64_t pixelBytes =
        std::max<std::uint64_t>(std::uint64_t(channels) * sizeof(float), spec.pixel_bytes(/*native=*/true));
    if (spec.tile_width > 0) {
        // The reader decodes whole tiles, also where the last ones overhang
        // the image: what a row of them takes is what the header claims.
        const std::uint64_t tileWidth = std::uint64_t(spec.tile_width);
        const std::uint64_t tileHeight = std::uint64_t(std::max(spec.tile_height, 1));
        const std::uint64_t across = (std::uint64_t(spec.width) + tileWidth - 1) / tileWidth;
        if (across * tileWidth * tileHeight * pixelBytes > kMaxTiledBandBytes)
            fail(path, "tiles of " + std::to_string(spec.tile_width) + "x" +
                           std::to_string(spec.tile_height) + " in a " + sizeText(spec) +
                           " image are too large to read (at most " +
                           std::to_string(kMaxTiledBandBytes >> 20) + " MiB for a row of tiles)");
        return int(std::min<std::uint64_t>(tileHeight, std::uint64_t(spec.height)));
    }
    const std::uint64_t rowBytes = std::uint64_t(spec.width) * pixelBytes;
    return int(std::clamp<std::uint64_t>(kBandBytes / rowBytes, 1, std::uint64_t(spec.height)));
}

// Reads the first `channels` channels as floats, band by band, handing each
// band's rows, in order, to `take(values, rows)`.
template <class Take>
void readInBands(OIIO::ImageInput& input, const std::string& path, const OIIO::ImageSpec& spec, int channels,
                 Take&& take)
{
    const int band = bandRows(path, spec, channels);
    std::vector<float> values(std::size_t(band) * spec.width * channels);
    for (int row = 0; row < spec.height; row += band) {
        const int rows = std::min(band, spec.height - row);
        const int y = spec.y + row;
        const bool read = spec.tile_width > 0 ? input.read_tiles(0, 0, spec.x, spec.x + spec.width, y,
                                                                 y + rows, spec.z, spec.z + 1, 0, channels,
                                                                 OIIO::TypeDesc::FLOAT, values.data())
                                              : input.read_scanlines(0, 0, y, y + rows, spec.z, 0, channels,
                                                                     OIIO::TypeDesc::FLOAT, values.data());
        // Some readers report damage (libjpeg's "premature end of file") but
        // still return the rows padded with grey; a texture that is partly
        // made up is still a corrupt file.
        if (!read || input.has_error())
            fail(path, "cannot read pixels: " + orUnknown(input.geterror()));
        take(values.data(), rows);
    }
}

// OpenEXR decodes on a pool of worker threads that lives until the process
// exits; our reads go band by band and gain little from it, and a process
// that read an EXR and then exited made LeakSanitizer's exit-time scan crash
// in 5 of 6 runs of Cli.StageFlagsLightALitPresetAndBadOnesAreNamed under
// ASan ("Tracer caught signal 11"; none of 7 with no pool). -1: no pool,
// decoding in the calling thread. Set once, before the first image is opened.
void configureImageLibrary()
{
    static const bool configured = [] { return OIIO::attribute("exr_threads", -1); }();
    (void)configured;
}

// The opened image read as loadImage documents; `path` names it in messages.
LoadedImage readOpened(OIIO::ImageInput& opened, const std::string& path, int maxSize)
{
    OIIO::ImageInput* input = &opened;
    const OIIO::ImageSpec spec = input->spec();
    checkDimensions(path, spec);
    const int channels = std::min(spec.nchannels, kMaxChannels);

    LoadedImage loaded;
    if (spec.nchannels > kMaxChannels)
        loaded.warnings.push_back(path + ": " + std::to_string(spec.nchannels) +
                                  " channels, only the first " + std::to_string(kMaxChannels) + " are used");
    const bool highDynamicRange = !isEightBit(spec);
    NonFiniteCounts nonFinite;
    const auto clean = [&](float* values, int rows) {
        if (highDynamicRange)
            makeTexelsFinite(values, std::size_t(rows) * spec.width * channels, nonFinite);
    };

    const bool shrink = std::max(spec.width, spec.height) > maxSize;
    try {
        if (shrink) {
            const double ratio = double(maxSize) / std::max(spec.width, spec.height);
            const int width = std::max(1, int(std::lround(spec.width * ratio)));
            const int height = std::max(1, int(std::lround(spec.height * ratio)));
            AreaDownscale downscale(spec.width, spec.height, channels, width, height);
            readInBands(*input, path, spec, channels, [&](float* values, int rows) {
                clean(values, rows);
                downscale.addRows(values, rows);
            });
            loaded.image = downscale.finish();
        } else {
            // Reserved, not filled: the pages are touched only as bands are
            // read, so a header claiming more than the file holds costs
            // address space, not memory.
            std::vector<float> pixels;
            pixels.reserve(std::size_t(spec.width) * spec.height * channels);
            readInBands(*input, path, spec, channels, [&](float* values, int rows) {
                clean(values, rows);
                pixels.insert(pixels.end(), values, values + std::size_t(rows) * spec.width * channels);
            });
            loaded.image.width = spec.width;
            loaded.image.height = spec.height;
            loaded.image.channels = channels;
            loaded.image.pixels = std::move(pixels);
        }
    } catch (const std::bad_alloc&) {
        fail(path, "not enough memory for a " + sizeText(spec) + " image");
    }
    input->close();
    loaded.image.highDynamicRange = highDynamicRange;
    if (nonFinite.nan + nonFinite.infinite > 0)
        loaded.warnings.push_back(path + ": " + std::to_string(nonFinite.nan) + " NaN values set to 0, " +
                                  std::to_string(nonFinite.infinite) + " infinite values set to +-65504");
    if (shrink)
        loaded.warnings.push_back(
            path + ": downscaled from " + sizeText(spec) + " to " + std::to_string(loaded.image.width) + "x" +
            std::to_string(loaded.image.height) + " to fit the maximum size " + std::to_string(maxSize));
    // Also after a downscale: averaging 8-bit levels gives values between them,
    // and highDynamicRange == false promises exact k/255.
    if (!highDynamicRange)
        quantizeTo8Bit(loaded.image);
    return loaded;
}

// Straight (unassociated) alpha as stored: a mask or diffuse alpha must not
// be multiplied into the colour channels by the reader.
OIIO::ImageSpec readerConfig()
{
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

void checkMaxSize(const std::string& path, int maxSize)
{
    if (maxSize < 1)
        fail(path, "maximum image size " + std::to_string(maxSize) + " must be at least 1");
}

LoadedImage toDiffuse(LoadedImage loaded)
{
    if (loaded.image.channels != 4) {
        Image rgba(loaded.image.width, loaded.image.height, 4);
        rgba.highDynamicRange = loaded.image.highDynamicRange;
        rgba.pixels = remapChannels(loaded.image, 4);
        loaded.image = std::move(rgba);
    }
    return loaded;
}

} // namespace

LoadedImage loadImage(const std::string& path, int maxSize)
{
    configureImageLibrary();
    checkMaxSize(path, maxSize);
    checkFileExists(path);
    checkBmpHeaderBeforeOpening(path);
    const OIIO::ImageSpec config = readerConfig();
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input)
        fail(path, "cannot read image: " + orUnknown(OIIO::geterror()));
    return readOpened(*input, path, maxSize);
}

LoadedImage loadImageFromMemory(std::span<const unsigned char> bytes, const std::string& name, int maxSize)
{
    configureImageLibrary();
    checkMaxSize(name, maxSize);
    // The formats glTF stores (image/png, image/jpeg), told by their first bytes.
    const auto startsWith = [&](std::initializer_list<unsigned char> magic) {
        return bytes.size() >= magic.size() && std::equal(magic.begin(), magic.end(), bytes.begin());
    };
    const char* extension = startsWith({0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'}) ? ".png"
                            : startsWith({0xFF, 0xD8, 0xFF})                          ? ".jpg"
                                                                                      : nullptr;
    if (!extension)
        fail(name, bytes.empty() ? "no image bytes" : "the bytes are neither a PNG nor a JPEG image");
    // OIIO reads through a proxy with the given name, choosing the reader by
    // its extension: the name only has to end right.
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    OIIO::Filesystem::IOProxy* proxyPointer = &proxy;
    OIIO::ImageSpec config = readerConfig();
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxyPointer);
    auto input = OIIO::ImageInput::open(std::string("memory") + extension, &config);
    if (!input)
        fail(name, "cannot read image: " + orUnknown(OIIO::geterror()));
    return readOpened(*input, name, maxSize);
}

LoadedImage loadDiffuseMap(const std::string& path, int maxSize)
{
    return toDiffuse(loadImage(path, maxSize));
}

LoadedImage loadDiffuseMapFromMemory(std::span<const unsigned char> bytes, const std::string& name,
                                     int maxSize)
{
    return toDiffuse(loadImageFromMemory(bytes, name, maxSize));
}

LoadedImage loadMaskMap(const std::string& path, MaskChannel channel, int maxSize)
{
    LoadedImage loaded = loadImage(path, maxSize);
    const Image& source = loaded.image;
    const bool grey = source.channels <= 2;

    if (channel == MaskChannel::Auto)
        channel = hasAlpha(source) && !alphaIsConstantOne(source) ? MaskChannel::Alpha : MaskChannel::Red;
    if (channel == MaskChannel::Strand) {
        // The channels as stored (grey files: one), never below 0.
        loaded.image = source.channels == 1 ? source : keepChannels(source, 3);
        for (float& v : loaded.image.pixels)
            v = std::max(v, 0.0f);
        return loaded;
    }

    Image mask(source.width, source.height, 1);
    mask.highDynamicRange = source.highDynamicRange;
    for (int y = 0; y < source.height; ++y) {
        for (int x = 0; x < source.width; ++x) {
            float value = 1.0f;
            switch (channel) {
            case MaskChannel::Auto:   // resolved above
            case MaskChannel::Strand: // returned above
            case MaskChannel::Red:
                value = source.at(x, y, 0);
                break;
            case MaskChannel::Green:
                value = source.at(x, y, grey ? 0 : 1);
                break;
            case MaskChannel::Blue:
                value = source.at(x, y, grey ? 0 : 2);
                break;
            case MaskChannel::Alpha:
                value = hasAlpha(source) ? source.at(x, y, source.channels - 1) : 1.0f;
                break;
            case MaskChannel::Luminance:
                value = grey ? source.at(x, y, 0)
                             : rec709Luminance(source.at(x, y, 0), source.at(x, y, 1), source.at(x, y, 2));
                break;
            }
            mask.at(x, y) = value;
        }
    }
    // A mask is a coverage or a length factor: never below 0.
    std::size_t negative = 0;
    for (float& v : mask.pixels)
        if (v < 0.0f) {
            v = 0.0f;
            ++negative;
        }
    if (negative > 0)
        loaded.warnings.push_back(path + ": " + std::to_string(negative) + " negative mask values set to 0");
    // A weighted sum of 8-bit levels is no longer a level; round it back so the
    // mask keeps the 8-bit contract (it is what an 8-bit grey file would hold).
    if (!mask.highDynamicRange)
        quantizeTo8Bit(mask);
    loaded.image = std::move(mask);
    return loaded;
}

void writePng(const Image& image, const std::string& path)
{
    checkWritable(image, path);
    // Created by format name, so the file is a PNG whatever its extension says.
    auto output = OIIO::ImageOutput::create("png");
    if (!output)
        fail(path, "cannot write image: " + orUnknown(OIIO::geterror()));
    // Rounded here rather than by OIIO so the bytes are exactly what quantizeTo8Bit
    // promises (including NaN -> 0).
    Image levels = image;
    quantizeTo8Bit(levels);
    std::vector<std::uint8_t> bytes(levels.pixels.size());
    std::transform(levels.pixels.begin(), levels.pixels.end(), bytes.begin(),
                   [](float v) { return std::uint8_t(std::lround(v * 255.0f)); });
    writeWithOutput(*output, path, image.width, image.height, image.channels, OIIO::TypeDesc::UINT8,
                    OIIO::TypeDesc::UINT8, bytes.data());
}

void writePng16(const Image& image, const std::string& path)
{
    const Image rgb = redGreenAsRgb(image);
    checkWritable(rgb, path);
    std::vector<std::uint16_t> levels(rgb.pixels.size());
    std::transform(rgb.pixels.begin(), rgb.pixels.end(), levels.begin(), [](float v) {
        return std::uint16_t(std::lround(std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) * 65535.0f : 0.0f));
    });
    // Encoded in memory, then written as a whole.
    std::vector<unsigned char> encoded;
    {
        OIIO::Filesystem::IOVecOutput proxy(encoded);
        auto output = OIIO::ImageOutput::create("png");
        if (!output)
            fail(path, "cannot write image: " + orUnknown(OIIO::geterror()));
        const OIIO::ImageSpec spec(rgb.width, rgb.height, rgb.channels, OIIO::TypeDesc::UINT16);
        if (!output->supports("ioproxy") || !output->set_ioproxy(&proxy))
            fail(path, "the PNG writer cannot write to memory");
        if (!output->open(path, spec) || !output->write_image(OIIO::TypeDesc::UINT16, levels.data()) ||
            !output->close())
            fail(path, "cannot write image: " + orUnknown(output->geterror()));
    }
    writeFileAtomically(path,
                        std::string_view(reinterpret_cast<const char*>(encoded.data()), encoded.size()));
}

void writeImage(const Image& image, const std::string& path)
{
    configureImageLibrary();
    checkWritable(image, path);
    auto output = OIIO::ImageOutput::create(path);
    if (!output)
        fail(path, "no image writer for this file extension: " + orUnknown(OIIO::geterror()));
    const std::string format = output->format_name();

    OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
    if (format == "openexr" || format == "hdr" || format == "tiff")
        type = OIIO::TypeDesc::FLOAT;
    else if (format == "png" && image.highDynamicRange)
        type = OIIO::TypeDesc::UINT16; // more than 8 bits survive, the best PNG can do

    int channels = image.channels;
    if (format == "hdr")
        channels = 3; // RGBE holds exactly RGB
    else if (!output->supports("alpha") && hasAlpha(image))
        channels -= 1;
    else if (format == "bmp" && channels == 2)
        channels = 4; // BMP has no grey+alpha layout

    std::vector<float> data = channels == image.channels ? image.pixels : remapChannels(image, channels);
    if (type != OIIO::TypeDesc::FLOAT) {
        // Integer files clamp anyway; doing it here also turns NaN into 0 instead
        // of whatever a float -> integer cast of NaN happens to give.
        for (float& v : data)
            v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    }
    writeWithOutput(*output, path, image.width, image.height, channels, type, OIIO::TypeDesc::FLOAT,
                    data.data());
}

} // namespace fur
