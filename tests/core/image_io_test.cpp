// Image files through OpenImageIO: every format, channel count and bit depth
// the texture slots accept, written here with OIIO itself and loaded back.

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>

#include <OpenImageIO/imageio.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Each test gets its own folder, so parallel runs (ctest -j) never collide.
class ImageIoTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string(info->test_suite_name()) + "_" + info->name();
        for (char& c : name)
            if (c == '/')
                c = '_';
        m_dir = fs::temp_directory_path() / ("fur_image_io_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    std::string path(const std::string& file) const { return (m_dir / file).string(); }

    fs::path m_dir;
};

// Writes with OIIO directly (straight alpha, as a painting program would).
void writeWithOiio(const std::string& file, int width, int height, int channels, OIIO::TypeDesc type,
                   const std::vector<float>& values)
{
    OIIO::ImageSpec spec(width, height, channels, type);
    if (channels == 2 || channels == 4)
        spec.alpha_channel = channels - 1;
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("CompressionQuality", 100);
    auto out = OIIO::ImageOutput::create(file);
    ASSERT_TRUE(out) << OIIO::geterror();
    ASSERT_TRUE(out->open(file, spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data())) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

bool isEightBitLevel(float v)
{
    return v == float(int(v * 255.0f + 0.5f)) / 255.0f;
}

// Writes float RGBA with OIIO in a layout given by `shape` (tiles, a data
// window away from the origin), the layouts the banded reader must handle.
void writeShaped(const std::string& file, OIIO::ImageSpec shape, const std::vector<float>& values)
{
    auto out = OIIO::ImageOutput::create(file);
    ASSERT_TRUE(out) << OIIO::geterror();
    ASSERT_TRUE(out->open(file, shape)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data())) << out->geterror();
    ASSERT_TRUE(out->close()) << out->geterror();
}

// A pattern whose every value is representable in the type, so lossless
// formats must give it back exactly (or within the type's rounding).
std::vector<float> pattern(int width, int height, int channels, OIIO::TypeDesc type)
{
    std::vector<float> values(std::size_t(width) * height * channels);
    for (std::size_t i = 0; i < values.size(); ++i) {
        const int k = int((i * 37 + 11) % 256);
        if (type == OIIO::TypeDesc::UINT8)
            values[i] = float(k) / 255.0f;
        else if (type == OIIO::TypeDesc::UINT16)
            values[i] = float(k * 257 + 3) / 65535.0f; // not an 8-bit level: 16 bits must survive
        else
            values[i] = 0.001f + float(k) / 97.0f; // values above 1 too: float formats keep them
    }
    return values;
}

struct FormatCase {
    std::string extension;
    OIIO::TypeDesc type;
    int channels;
    float tolerance;       // absolute, or relative for half/float (see check)
    bool highDynamicRange; // what loadImage must report
};

std::string caseName(const ::testing::TestParamInfo<FormatCase>& info)
{
    return info.param.extension + "_" + info.param.type.c_str() + "_" + std::to_string(info.param.channels);
}

std::vector<FormatCase> formatCases()
{
    using T = OIIO::TypeDesc;
    std::vector<FormatCase> cases;
    for (int c = 1; c <= 4; ++c) {
        cases.push_back({"png", T::UINT8, c, 0.0f, false});
        cases.push_back({"png", T::UINT16, c, 0.5f / 65535.0f, true});
        cases.push_back({"tif", T::UINT8, c, 0.0f, false});
        cases.push_back({"tif", T::UINT16, c, 0.5f / 65535.0f, true});
        cases.push_back({"tif", T::HALF, c, 1e-3f, true});
        cases.push_back({"tif", T::FLOAT, c, 0.0f, true});
        cases.push_back({"exr", T::HALF, c, 1e-3f, true}); // half: 11 significant bits
        cases.push_back({"exr", T::FLOAT, c, 0.0f, true});
        cases.push_back({"tga", T::UINT8, c, 0.0f, false});
    }
    for (int c : {1, 3, 4}) // BMP has no grey+alpha
        cases.push_back({"bmp", T::UINT8, c, 0.0f, false});
    // RGBE: an 8-bit mantissa per channel under the pixel's largest exponent.
    cases.push_back({"hdr", T::FLOAT, 3, 1.0f / 32.0f, true});
    return cases;
}

class FormatRoundTrip : public ImageIoTest, public ::testing::WithParamInterface<FormatCase> {};

TEST_P(FormatRoundTrip, LoadsDimensionsChannelsAndValues)
{
    const FormatCase& c = GetParam();
    const int width = 7; // odd sizes catch row-stride mistakes
    const int height = 5;
    const std::string file = path("image." + c.extension);
    const std::vector<float> values = pattern(width, height, c.channels, c.type);
    writeWithOiio(file, width, height, c.channels, c.type, values);

    const fur::LoadedImage loaded = fur::loadImage(file);
    const fur::Image& image = loaded.image;
    EXPECT_TRUE(loaded.warnings.empty());
    ASSERT_EQ(image.width, width);
    ASSERT_EQ(image.height, height);
    ASSERT_EQ(image.channels, c.channels);
    EXPECT_EQ(image.highDynamicRange, c.highDynamicRange);
    ASSERT_EQ(image.pixels.size(), values.size());
    const bool relative = c.type == OIIO::TypeDesc::HALF || c.extension == "hdr";
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float allowed = relative ? c.tolerance * std::max(1.0f, std::abs(values[i])) : c.tolerance;
        ASSERT_NEAR(image.pixels[i], values[i], allowed) << "value " << i;
        if (!image.highDynamicRange) {
            ASSERT_TRUE(isEightBitLevel(image.pixels[i])) << "value " << i << " = " << image.pixels[i];
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Formats, FormatRoundTrip, ::testing::ValuesIn(formatCases()), caseName);

// JPEG is lossy: a smooth image comes back close, still 8-bit exact levels.
TEST_F(ImageIoTest, LoadsJpegGreyAndRgb)
{
    for (int channels : {1, 3}) {
        const int size = 16;
        std::vector<float> values(std::size_t(size) * size * channels);
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                for (int c = 0; c < channels; ++c)
                    values[(std::size_t(y) * size + x) * channels + c] =
                        float(x + y + 4 * c) / float(2 * size + 8);
        const std::string file = path("smooth" + std::to_string(channels) + ".jpg");
        writeWithOiio(file, size, size, channels, OIIO::TypeDesc::UINT8, values);
        const fur::Image image = fur::loadImage(file).image;
        ASSERT_EQ(image.channels, channels);
        EXPECT_FALSE(image.highDynamicRange);
        for (std::size_t i = 0; i < values.size(); ++i) {
            ASSERT_NEAR(image.pixels[i], values[i], 0.04f) << "value " << i;
            ASSERT_TRUE(isEightBitLevel(image.pixels[i]));
        }
    }
}

// One pixel per channel count with distinct channel values.
void writePixelFile(const std::string& file, int channels, OIIO::TypeDesc type = OIIO::TypeDesc::UINT8)
{
    const std::vector<float> rgba = {51 / 255.0f, 102 / 255.0f, 153 / 255.0f, 204 / 255.0f};
    std::vector<float> values;
    for (int i = 0; i < 2 * 2; ++i) {
        if (channels <= 2) {
            values.push_back(rgba[0]);
            if (channels == 2)
                values.push_back(rgba[3]);
        } else {
            for (int c = 0; c < channels; ++c)
                values.push_back(rgba[std::size_t(c)]);
        }
    }
    writeWithOiio(file, 2, 2, channels, type, values);
}

TEST_F(ImageIoTest, DiffuseMapsBecomeRgba)
{
    const float r = 51 / 255.0f, g = 102 / 255.0f, b = 153 / 255.0f, a = 204 / 255.0f;
    const std::vector<std::vector<float>> expected = {
        {r, r, r, 1.0f}, // grey
        {r, r, r, a},    // grey + alpha
        {r, g, b, 1.0f}, // RGB
        {r, g, b, a},    // RGBA
    };
    for (int channels = 1; channels <= 4; ++channels) {
        const std::string file = path("diffuse" + std::to_string(channels) + ".png");
        writePixelFile(file, channels);
        const fur::Image image = fur::loadDiffuseMap(file).image;
        ASSERT_EQ(image.channels, 4) << channels << " channels";
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(image.at(1, 1, c), expected[std::size_t(channels - 1)][std::size_t(c)])
                << channels << " channels, channel " << c;
        EXPECT_FALSE(image.highDynamicRange);
    }
}

TEST_F(ImageIoTest, DiffuseMapKeepsHighDynamicRange)
{
    const std::string file = path("diffuse.exr");
    writeWithOiio(file, 1, 1, 3, OIIO::TypeDesc::FLOAT, {2.5f, 0.25f, 0.125f});
    const fur::Image image = fur::loadDiffuseMap(file).image;
    EXPECT_TRUE(image.highDynamicRange);
    EXPECT_EQ(image.at(0, 0, 0), 2.5f);
    EXPECT_EQ(image.at(0, 0, 3), 1.0f);
}

struct MaskCase {
    int channels;
    fur::MaskChannel channel;
    float expected;
};

TEST_F(ImageIoTest, MaskChannelSelection)
{
    using M = fur::MaskChannel;
    const float r = 51 / 255.0f, g = 102 / 255.0f, b = 153 / 255.0f, a = 204 / 255.0f;
    const float lum = float(int((0.2126f * r + 0.7152f * g + 0.0722f * b) * 255.0f + 0.5f)) / 255.0f;
    const std::vector<MaskCase> cases = {
        {1, M::Auto, r},     {1, M::Red, r},         {1, M::Green, r}, {1, M::Blue, r},
        {1, M::Alpha, 1.0f}, {1, M::Luminance, r},   {2, M::Auto, a},  {2, M::Red, r},
        {2, M::Green, r},    {2, M::Blue, r},        {2, M::Alpha, a}, {2, M::Luminance, r},
        {3, M::Auto, r},     {3, M::Red, r},         {3, M::Green, g}, {3, M::Blue, b},
        {3, M::Alpha, 1.0f}, {3, M::Luminance, lum}, {4, M::Auto, a},  {4, M::Red, r},
        {4, M::Green, g},    {4, M::Blue, b},        {4, M::Alpha, a}, {4, M::Luminance, lum},
    };
    for (int channels = 1; channels <= 4; ++channels)
        writePixelFile(path("mask" + std::to_string(channels) + ".png"), channels);
    for (const MaskCase& c : cases) {
        const fur::Image mask =
            fur::loadMaskMap(path("mask" + std::to_string(c.channels) + ".png"), c.channel).image;
        ASSERT_EQ(mask.channels, 1);
        EXPECT_EQ(mask.at(1, 0), c.expected) << c.channels << " channels, MaskChannel " << int(c.channel);
        EXPECT_FALSE(mask.highDynamicRange);
        EXPECT_TRUE(isEightBitLevel(mask.at(1, 0)));
    }
}

TEST_F(ImageIoTest, AutoMaskIgnoresAnOpaqueAlpha)
{
    const std::string file = path("opaque.png");
    writeWithOiio(file, 1, 2, 4, OIIO::TypeDesc::UINT8, {0.2f, 0.4f, 0.6f, 1.0f, 0.8f, 0.4f, 0.6f, 1.0f});
    const fur::Image mask = fur::loadMaskMap(file).image;
    EXPECT_NEAR(mask.at(0, 0), 0.2f, 0.5f / 255.0f);
    EXPECT_NEAR(mask.at(0, 1), 0.8f, 0.5f / 255.0f);
}

TEST_F(ImageIoTest, FloatMaskKeepsValues)
{
    const std::string file = path("mask.exr");
    writeWithOiio(file, 1, 1, 3, OIIO::TypeDesc::FLOAT, {0.3f, 0.123456f, 0.9f});
    const fur::Image mask = fur::loadMaskMap(file, fur::MaskChannel::Green).image;
    EXPECT_TRUE(mask.highDynamicRange);
    EXPECT_EQ(mask.at(0, 0), 0.123456f);
}

TEST_F(ImageIoTest, DownscalesLargeImagesWithAWarning)
{
    const std::string file = path("large.png");
    const int width = 64, height = 32;
    std::vector<float> values(std::size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            values[std::size_t(y) * width + x] = float((x * 7 + y * 3) % 256) / 255.0f;
    writeWithOiio(file, width, height, 1, OIIO::TypeDesc::UINT8, values);

    const fur::LoadedImage loaded = fur::loadImage(file, 16);
    EXPECT_EQ(loaded.image.width, 16); // aspect kept: 64x32 -> 16x8
    EXPECT_EQ(loaded.image.height, 8);
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_THAT(loaded.warnings[0], HasSubstr("downscaled from 64x32 to 16x8"));
    EXPECT_THAT(loaded.warnings[0], HasSubstr(file));
    EXPECT_FALSE(loaded.image.highDynamicRange);
    double sourceMean = 0.0, mean = 0.0;
    for (float v : values)
        sourceMean += v / double(values.size());
    for (float v : loaded.image.pixels) {
        ASSERT_TRUE(isEightBitLevel(v)) << v; // averaged 8-bit levels are re-quantised
        mean += v / double(loaded.image.pixels.size());
    }
    EXPECT_NEAR(mean, sourceMean, 0.01); // a box filter preserves the mean

    EXPECT_TRUE(fur::loadImage(file, 64).warnings.empty());
    EXPECT_EQ(fur::loadDiffuseMap(file, 16).image.width, 16);
    EXPECT_EQ(fur::loadMaskMap(file, fur::MaskChannel::Auto, 32).image.height, 16);
}

TEST_F(ImageIoTest, DownscaleKeepsFloatValues)
{
    writeWithOiio(path("large.exr"), 4, 4, 1, OIIO::TypeDesc::FLOAT, std::vector<float>(16, 3.0f));
    const fur::Image image = fur::loadImage(path("large.exr"), 2).image;
    EXPECT_TRUE(image.highDynamicRange);
    EXPECT_EQ(image.pixels.size(), 4u);
    for (float v : image.pixels)
        EXPECT_NEAR(v, 3.0f, 1e-5f);
}

TEST_F(ImageIoTest, TiledFilesAndOffsetDataWindowsLoadWhole)
{
    // 40x24 in 16x16 tiles: two rows of tiles, the last column and row of
    // tiles partly outside the image; read a row of tiles at a time.
    const int width = 40, height = 24, channels = 4;
    std::vector<float> values(std::size_t(width) * height * channels);
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = float((i * 13) % 97) / 96.0f;
    OIIO::ImageSpec tiled(width, height, channels, OIIO::TypeDesc::FLOAT);
    tiled.tile_width = tiled.tile_height = 16;
    OIIO::ImageSpec offset(width, height, channels, OIIO::TypeDesc::FLOAT);
    offset.x = 5; // the data window starts at (5, 3) of a larger display window
    offset.y = 3;
    offset.full_width = 64;
    offset.full_height = 32;
    OIIO::ImageSpec tiledOffset = offset;
    tiledOffset.tile_width = tiledOffset.tile_height = 16;
    OIIO::ImageSpec plain(width, height, channels, OIIO::TypeDesc::FLOAT);
    writeShaped(path("tiled.tif"), tiled, values);
    writeShaped(path("tiled.exr"), tiled, values);
    writeShaped(path("offset.exr"), offset, values);
    writeShaped(path("tiled-offset.exr"), tiledOffset, values);
    writeShaped(path("plain.exr"), plain, values);

    const fur::Image smaller = fur::loadImage(path("plain.exr"), 20).image;
    for (const char* name : {"tiled.tif", "tiled.exr", "offset.exr", "tiled-offset.exr"}) {
        const fur::LoadedImage loaded = fur::loadImage(path(name));
        EXPECT_TRUE(loaded.warnings.empty()) << name;
        EXPECT_EQ(loaded.image.width, width) << name;
        EXPECT_EQ(loaded.image.height, height) << name;
        EXPECT_EQ(loaded.image.pixels, values) << name;
        // Downscaled while read: the same as from the plain scanline file.
        EXPECT_EQ(fur::loadImage(path(name), 20).image.pixels, smaller.pixels) << name;
    }
}

TEST_F(ImageIoTest, ImagesTallerThanOneBandLoadWhole)
{
    // 16384 grey pixels wide: a band of 16 MiB of floats is 256 rows, so 302
    // rows take two reads.
    const int width = 16384, height = 302;
    std::vector<float> values(std::size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            values[std::size_t(y) * width + x] = float((x / 128 + y) % 256) / 255.0f;
    const std::string file = path("wide.png");
    writeWithOiio(file, width, height, 1, OIIO::TypeDesc::UINT8, values);

    const fur::LoadedImage whole = fur::loadImage(file, width);
    EXPECT_TRUE(whole.warnings.empty());
    EXPECT_EQ(whole.image.pixels, values);

    // Downscaled 128 times: 128x2, each target pixel the mean of a block of
    // 128 columns (one value) and 151 rows; the second block of rows spans
    // the band edge at row 256. An odd count of whole levels never averages
    // to exactly half a level, so the rounding back to 8 bits has no ties.
    const fur::LoadedImage small = fur::loadImage(file, 128);
    ASSERT_EQ(small.image.width, 128);
    ASSERT_EQ(small.image.height, 2);
    for (int r = 0; r < 2; ++r)
        for (int x = 0; x < 128; ++x) {
            int levels = 0;
            for (int y = 151 * r; y < 151 * (r + 1); ++y)
                levels += (x + y) % 256;
            const float expected = float(std::lround(levels / 151.0)) / 255.0f;
            EXPECT_EQ(small.image.at(x, r), expected) << x << "," << r;
        }
}

TEST_F(ImageIoTest, ExtraChannelsAreDroppedWithAWarning)
{
    const std::string file = path("five.exr");
    writeWithOiio(file, 1, 1, 5, OIIO::TypeDesc::FLOAT, {0.1f, 0.2f, 0.3f, 0.4f, 0.5f});
    const fur::LoadedImage loaded = fur::loadImage(file);
    EXPECT_EQ(loaded.image.channels, 4);
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_THAT(loaded.warnings[0], HasSubstr("5 channels"));
}

// --- bad input ---------------------------------------------------------------

std::string loadError(const std::string& file)
{
    try {
        fur::loadImage(file);
    } catch (const fur::Error& error) {
        return error.what();
    }
    return "no error";
}

void writeBytes(const std::string& file, const std::string& bytes)
{
    std::ofstream(file, std::ios::binary) << bytes;
}

std::string readBytes(const std::string& file)
{
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_F(ImageIoTest, MissingFileNamesTheFile)
{
    const std::string file = path("missing.png");
    const std::string message = loadError(file);
    EXPECT_THAT(message, HasSubstr(file));
    EXPECT_THAT(message, HasSubstr("does not exist"));
    EXPECT_THAT(loadError(m_dir.string()), HasSubstr("is a directory"));
}

TEST_F(ImageIoTest, TextFileNamedPngIsRejected)
{
    const std::string file = path("text.png");
    writeBytes(file, "this is not an image\n");
    const std::string message = loadError(file);
    EXPECT_THAT(message, HasSubstr(file));
    EXPECT_THAT(message, HasSubstr("cannot read image: Not a PNG file"));
}

TEST_F(ImageIoTest, TruncatedFilesAreRejected)
{
    for (const std::string extension : {"png", "exr", "jpg", "tif"}) {
        const std::string whole = path("whole." + extension);
        const int size = 64;
        std::vector<float> values(std::size_t(size) * size * 3);
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = float((i * 7919) % 256) / 255.0f; // noise: does not compress away
        writeWithOiio(whole, size, size, 3, extension == "exr" ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8,
                      values);
        const std::string bytes = readBytes(whole);
        const std::string file = path("truncated." + extension);
        writeBytes(file, bytes.substr(0, bytes.size() / 3));
        const std::string message = loadError(file);
        EXPECT_THAT(message, HasSubstr(file)) << extension;
        EXPECT_THAT(message,
                    ::testing::AnyOf(HasSubstr("cannot read image: "), HasSubstr("cannot read pixels: ")))
            << extension;
        EXPECT_THAT(message, ::testing::Not(HasSubstr("unknown error"))) << extension << ": " << message;
    }
}

TEST_F(ImageIoTest, AbsurdDimensionsAreRejectedBeforeReading)
{
    const std::string ppm = path("huge.ppm");
    writeBytes(ppm, "P6\n100000 100000\n255\n");
    EXPECT_THAT(loadError(ppm),
                HasSubstr("image size 100000x100000 is too large (at most 65536 pixels on a side"));

    // Within the side limit, but 2.5 GiB as stored.
    const std::string big = path("big.ppm");
    writeBytes(big, "P6\n30000 30000\n255\n");
    EXPECT_THAT(loadError(big),
                HasSubstr("image size 30000x30000 is too large: its 3 channels of uint8 decode "
                          "to 2575 MiB, more than the 2048 MiB one image may take"));

    // A binary header too: an 18-byte TGA header of a 65535x65535 RGB image.
    const std::string tga = path("huge.tga");
    writeBytes(tga, std::string("\0\0\x02\0\0\0\0\0\0\0\0\0\xff\xff\xff\xff\x18\0", 18));
    const std::string message = loadError(tga);
    EXPECT_THAT(message, HasSubstr(tga));
    EXPECT_THAT(message, HasSubstr("image size 65535x65535 is too large"));

    // What the image fuzzer found: a BMP 16776968 pixels wide and 8 high,
    // once within the old area limit; OIIO's reader then asked for 16 GiB.
    std::string bmp("BM\x36\x01\0\0\0\0\0\0\x36\0\0\0\x28\0\0\0", 18);
    bmp += std::string("\x08\xff\xff\x00\x08\0\0\0\x01\0\x20\0", 12); // width, height, planes, 32 bits
    bmp += std::string(24, '\0');
    writeBytes(path("wide.bmp"), bmp);
    EXPECT_THAT(loadError(path("wide.bmp")), HasSubstr("image size 16776968x8 is too large"));

    // OIIO 2.4 decodes a run-length-encoded BMP whole while opening it (it
    // took 900 MB for this header), so a BMP's header is checked first.
    std::string rle("BM\0\0\0\0\0\0\0\0\x36\x04\0\0\x28\0\0\0", 18);
    rle += std::string("\x30\x75\0\0\x30\x75\0\0\x01\0\x08\0\x01\0\0\0", 16); // 30000x30000, 8 bits, RLE8
    rle += std::string(20, '\0') + std::string(1024, '\0');                   // palette
    writeBytes(path("rle.bmp"), rle);
    EXPECT_THAT(loadError(path("rle.bmp")), HasSubstr("image size 30000x30000 is too large: its 3 channels"));
    std::string negative = rle;
    negative.replace(18, 4, std::string("\xfb\xff\xff\xff", 4)); // width -5
    writeBytes(path("negative.bmp"), negative);
    EXPECT_THAT(loadError(path("negative.bmp")), HasSubstr("invalid image size -5x30000 in the BMP header"));

    // What the image fuzzer found next: an 8x8 BMP of 32 bits a pixel named
    // RLE8, whose decoding in OIIO 2.4 wrote past its rows. RLE8 is for 8
    // bits a pixel, RLE4 for 4: both mismatches are refused by the header.
    std::string mismatched("BM\x36\x01\0\0\0\0\0\0\x36\0\0\0\x28\0\0\0", 18);
    mismatched += std::string("\x08\0\0\0\x08\0\0\0\x01\0\x20\0\x01\0\0\0", 16); // 8x8, 32 bits, RLE8
    mismatched += std::string(20, '\0') + std::string(256, '\x2b');
    writeBytes(path("rle32.bmp"), mismatched);
    EXPECT_THAT(loadError(path("rle32.bmp")), HasSubstr("run-length compression RLE8 with 32 bits a pixel"));
    mismatched.replace(28, 2, std::string("\x08\0", 2));     // 8 bits: RLE8's own
    mismatched.replace(30, 4, std::string("\x02\0\0\0", 4)); // RLE4
    writeBytes(path("rle4.bmp"), mismatched);
    EXPECT_THAT(loadError(path("rle4.bmp")), HasSubstr("run-length compression RLE4 with 8 bits a pixel"));
}

TEST_F(ImageIoTest, TilesLargerThanTheLimitAreRejectedBeforeReading)
{
    // An EXR of 16x16 pixels whose header claims tiles of 8192x8192 float
    // RGBA: 1 GiB that the reader would decode for the first tile (OpenEXR
    // itself refuses 16384x16384).
    const int size = 16;
    OIIO::ImageSpec tiled(size, size, 4, OIIO::TypeDesc::FLOAT);
    tiled.tile_width = tiled.tile_height = 16;
    writeShaped(path("small-tiles.exr"), tiled, std::vector<float>(std::size_t(size) * size * 4, 0.5f));
    std::string bytes = readBytes(path("small-tiles.exr"));
    const std::string attribute("tiles\0tiledesc\0\x09\0\0\0", 19);
    const std::size_t at = bytes.find(attribute);
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at + attribute.size(), 8, std::string("\0\x20\0\0\0\x20\0\0", 8)); // 8192, 8192
    writeBytes(path("huge-tiles.exr"), bytes);
    EXPECT_THAT(loadError(path("huge-tiles.exr")),
                HasSubstr("tiles of 8192x8192 in a 16x16 image are too large"));
}

long peakResidentKiB()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

TEST_F(ImageIoTest, AHeaderClaimingMoreThanTheFileHoldsCostsNoMemory)
{
    // A 16384x16384 RGBA BMP header (1 GiB as stored, within the limits)
    // followed by one row of pixels. Stored bottom row first, so the first
    // read already seeks past the end and fails; the load holds no more than
    // a band of rows on the way, where before it filled a 4 GiB float image. The peak is the process's, so it
    // can only rise; ctest runs each test in its own process. Measured: 67 MiB, and 568 MiB under
    // AddressSanitizer, whose shadow of the 4 GiB reserved for the full-size load is an eighth of it; the old
    // loader grew by 1984 MiB. One limit for both (1024) let a normal build grow 15x unnoticed.
    std::string bmp("BM\x36\0\0\0\0\0\0\0\x36\0\0\0\x28\0\0\0", 18);
    bmp += std::string("\0\x40\0\0\0\x40\0\0\x01\0\x20\0", 12);
    bmp += std::string(24, '\0');
    bmp += std::string(16384 * 4, '\x7f');
    const std::string file = path("claims.bmp");
    writeBytes(file, bmp);

    const long before = peakResidentKiB();
    for (int maxSize : {64, 16384}) {
        try {
            fur::loadImage(file, maxSize);
            ADD_FAILURE() << "a truncated file loaded at maximum size " << maxSize;
        } catch (const fur::Error& error) {
            // Where the system refuses to overcommit, the full-size
            // load's reserve fails instead: no memory used either.
            EXPECT_THAT(error.what(),
                        ::testing::AnyOf(HasSubstr("cannot read pixels"), HasSubstr("not enough memory")))
                << maxSize;
        }
    }
    const long grownMiB = (peakResidentKiB() - before) / 1024;
    // About 4x what each build measured, so a 15x regression fails both.
#if defined(__SANITIZE_ADDRESS__)
    constexpr long kLimitMiB = 1024 + 512; // ASan's shadow of the reserve
#else
    constexpr long kLimitMiB = 256;
#endif
    EXPECT_LT(grownMiB, kLimitMiB) << "peak resident memory grew by " << grownMiB << " MiB";
}

TEST_F(ImageIoTest, RejectsAnInvalidMaximumSize)
{
    const std::string file = path("one.png");
    writePixelFile(file, 1);
    EXPECT_THROW(fur::loadImage(file, 0), fur::Error);
}

// --- writing -------------------------------------------------------------------

fur::Image testImage(int channels)
{
    fur::Image image(5, 3, channels);
    for (std::size_t i = 0; i < image.pixels.size(); ++i)
        image.pixels[i] = float((i * 53) % 256) / 255.0f;
    return image;
}

TEST_F(ImageIoTest, WritePngRoundTripsEveryChannelCount)
{
    for (int channels = 1; channels <= 4; ++channels) {
        const fur::Image image = testImage(channels);
        const std::string file = path("out" + std::to_string(channels) + ".png");
        fur::writePng(image, file);
        const fur::Image back = fur::loadImage(file).image;
        ASSERT_EQ(back.channels, channels);
        EXPECT_EQ(back.pixels, image.pixels) << channels << " channels"; // 8-bit levels: exact
    }
}

TEST_F(ImageIoTest, WritePngClampsAndRounds)
{
    fur::Image image(4, 1, 1);
    image.pixels = {-0.5f, 2.0f, std::nanf(""), 0.5f};
    image.highDynamicRange = true;
    const std::string file = path("clamped.png");
    fur::writePng(image, file);
    const fur::Image back = fur::loadImage(file).image;
    EXPECT_EQ(back.pixels, (std::vector<float>{0.0f, 1.0f, 0.0f, 128 / 255.0f}));
}

TEST_F(ImageIoTest, WriteErrorsNameTheFile)
{
    const std::string file = path("no/such/folder/out.png");
    try {
        fur::writePng(testImage(3), file);
        FAIL() << "no error";
    } catch (const fur::Error& error) {
        EXPECT_THAT(error.what(), HasSubstr(file));
    }
    EXPECT_THROW(fur::writePng(fur::Image(), path("empty.png")), fur::Error);
    EXPECT_THROW(fur::writeImage(testImage(3), path("out.unknownformat")), fur::Error);
    fur::Image broken = testImage(3);
    broken.pixels.pop_back();
    EXPECT_THROW(fur::writeImage(broken, path("broken.png")), fur::Error);
}

TEST_F(ImageIoTest, WriteImageKeepsFloatInFloatFormats)
{
    fur::Image image(2, 1, 4);
    image.pixels = {2.5f, 0.1234567f, 0.0f, 1.0f, 0.5f, 7.0f, 0.25f, 0.5f};
    image.highDynamicRange = true;
    for (const std::string extension : {"exr", "tif"}) {
        const std::string file = path("float." + extension);
        fur::writeImage(image, file);
        const fur::Image back = fur::loadImage(file).image;
        EXPECT_TRUE(back.highDynamicRange) << extension;
        EXPECT_EQ(back.pixels, image.pixels) << extension;
    }
    // Radiance HDR holds RGB only: alpha is dropped, values above 1 survive.
    const std::string hdr = path("float.hdr");
    fur::writeImage(image, hdr);
    const fur::Image back = fur::loadImage(hdr).image;
    ASSERT_EQ(back.channels, 3);
    EXPECT_NEAR(back.at(0, 0, 0), 2.5f, 2.5f / 128.0f);
    EXPECT_NEAR(back.at(1, 0, 1), 7.0f, 7.0f / 128.0f);
}

TEST_F(ImageIoTest, WriteImageAdaptsChannelsToTheFormat)
{
    fur::writeImage(testImage(4), path("rgba.jpg")); // JPEG has no alpha
    EXPECT_EQ(fur::loadImage(path("rgba.jpg")).image.channels, 3);
    fur::writeImage(testImage(2), path("ga.bmp")); // BMP has no grey+alpha
    const fur::Image bmp = fur::loadImage(path("ga.bmp")).image;
    ASSERT_EQ(bmp.channels, 4);
    const fur::Image source = testImage(2);
    EXPECT_EQ(bmp.at(1, 0, 2), source.at(1, 0, 0));
    EXPECT_EQ(bmp.at(1, 0, 3), source.at(1, 0, 1));
    fur::writeImage(testImage(1), path("grey.hdr"));
    EXPECT_EQ(fur::loadImage(path("grey.hdr")).image.channels, 3);
}

TEST_F(ImageIoTest, WriteImageUsesSixteenBitPngForHighDynamicRange)
{
    fur::Image image(1, 1, 1);
    image.pixels = {0.123456f};
    image.highDynamicRange = true;
    fur::writeImage(image, path("deep.png"));
    const fur::Image back = fur::loadImage(path("deep.png")).image;
    EXPECT_TRUE(back.highDynamicRange);
    EXPECT_NEAR(back.pixels[0], 0.123456f, 1.0f / 65535.0f);

    image.highDynamicRange = false;
    image.pixels = {100 / 255.0f};
    fur::writeImage(image, path("plain.png"));
    EXPECT_FALSE(fur::loadImage(path("plain.png")).image.highDynamicRange);
}

} // namespace
