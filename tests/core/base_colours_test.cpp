// A glTF material's base colour texture: kept undecoded by the importer
// (buffer view, data URI, a file beside), decoded by the texture rules when
// a frame shows it, tinted by the factor (fur/material/base_colours.hpp).

#include <fur/base/error.hpp>
#include <fur/image/image_io.hpp>
#include <fur/material/base_colours.hpp>
#include <fur/material/texture_cache.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>

#include "furtest/gltf_writer.hpp"
#include "furtest/test_meshes.hpp"
#include "furtest/test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

using furtest::json;
using testing::AllOf;
using testing::Contains;
using testing::HasSubstr;

namespace {

std::vector<unsigned char> bytesOf(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The texel (x, y) of an RGBA image as 0-255 values.
std::array<int, 4> texel(const fur::Image& image, int x, int y)
{
    std::array<int, 4> out{};
    for (int c = 0; c < 4; ++c)
        out[std::size_t(c)] = int(std::lround(image.at(x, y, c) * 255.0f));
    return out;
}

class BaseColours : public testing::Test {
protected:
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(BaseColours, TheImporterKeepsEachMaterialsImageUndecodedWhereverTheFileStoresIt)
{
    for (const furtest::Storage storage :
         {furtest::Storage::Glb, furtest::Storage::Embedded, furtest::Storage::External})
        for (const furtest::FloorImage floor :
             {furtest::FloorImage::DataUri, furtest::FloorImage::FileBeside}) {
            SCOPED_TRACE(int(storage) * 10 + int(floor));
            const std::string path = furtest::writeTexturedTowerOnGround(
                m_dir.file(storage == furtest::Storage::Glb ? "scene.glb" : "scene.gltf"), storage, floor);
            const fur::ImportedMesh im = fur::importGltf(path);
            EXPECT_THAT(im.warnings, testing::IsEmpty());
            const fur::Mesh& m = im.mesh;
            ASSERT_EQ(m.materials.size(), 2u);
            ASSERT_EQ(m.images.size(), 2u);
            const fur::MeshImage& coat = m.images[std::size_t(m.materials[0].baseColourImage)];
            const fur::MeshImage& ground = m.images[std::size_t(m.materials[1].baseColourImage)];
            EXPECT_THAT(coat.label, AllOf(HasSubstr(path), HasSubstr("\"coat\"")));
            ASSERT_TRUE(coat.bytes);
            EXPECT_EQ(coat.path, "");
            // The bytes decode to the texture written.
            const fur::Image decoded = fur::loadMeshImage(coat).image;
            ASSERT_EQ(decoded.width, 4);
            EXPECT_EQ(texel(decoded, 0, 0), (std::array<int, 4>{230, 120, 40, 255}));
            EXPECT_EQ(texel(decoded, 1, 0), (std::array<int, 4>{240, 220, 180, 255}));
            if (floor == furtest::FloorImage::FileBeside) {
                // "floor%20tex.png" names the file "floor tex.png" beside the glTF.
                EXPECT_EQ(ground.path, m_dir.file("floor tex.png"));
                EXPECT_FALSE(ground.bytes);
            } else {
                ASSERT_TRUE(ground.bytes);
                EXPECT_EQ(ground.mimeType, "image/png");
            }
            EXPECT_EQ(m.materials[1].baseColour, glm::dvec4(0.5, 1.0, 1.0, 1.0));
        }
}

TEST_F(BaseColours, TexturesThatCannotBeFollowedAreDroppedWithAWarningNamingTheMaterial)
{
    const std::string path =
        furtest::writeTexturedTowerOnGround(m_dir.file("good.gltf"), furtest::Storage::Embedded);
    const json doc = json::parse(furtest::readFile(path));
    const auto importWith = [&](const std::function<void(json&)>& change) {
        json d = doc;
        change(d);
        const std::string file = m_dir.file("changed.gltf");
        furtest::writeFile(file, d.dump());
        return fur::importGltf(file);
    };
    struct Case {
        const char* what;
        std::function<void(json&)> change;
        const char* warning;
    };
    const Case cases[] = {
        {"second UV set",
         [](json& d) { d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1; },
         "only TEXCOORD_0"},
        {"texture out of range",
         [](json& d) { d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 7; },
         "texture 7 is not in the file's texture list"},
        {"image out of range", [](json& d) { d["textures"][0]["source"] = 9; },
         "not in the file's image list"},
        {"KTX2 only",
         [](json& d) {
             d["textures"][0] = {{"extensions", {{"KHR_texture_basisu", {{"source", 0}}}}}};
         },
         "only given by an extension"},
        {"remote",
         [](json& d) {
             d["images"][0] = {{"uri", "https://example.com/coat.png"}};
         },
         "is not a file beside the glTF"},
        {"bad view", [](json& d) { d["images"][0]["bufferView"] = 99; }, "buffer view 99"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        const fur::ImportedMesh im = importWith(c.change);
        EXPECT_THAT(im.warnings, Contains(AllOf(HasSubstr(c.warning))));
        EXPECT_EQ(im.mesh.materials[0].baseColourImage, -1);
        EXPECT_GE(im.mesh.materials[1].baseColourImage, 0); // the other material keeps its own
        fur::validateMesh(im.mesh, "test");
    }
    // A texture transform is read without it, with a warning.
    const fur::ImportedMesh transformed = importWith([](json& d) {
        d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
            {"KHR_texture_transform", {{"scale", {2, 2}}}}};
    });
    EXPECT_THAT(transformed.warnings, Contains(HasSubstr("KHR_texture_transform is not supported")));
    EXPECT_GE(transformed.mesh.materials[0].baseColourImage, 0);
    // Two materials on one texture share its image.
    const fur::ImportedMesh shared = importWith(
        [](json& d) { d["materials"][1]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 0; });
    EXPECT_EQ(shared.mesh.images.size(), 1u);
    EXPECT_EQ(shared.mesh.materials[0].baseColourImage, shared.mesh.materials[1].baseColourImage);
}

TEST_F(BaseColours, TheFactorTintsTheTextureAsWorkedByHand)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("s.glb")));
    const std::vector<fur::Image> colours = fur::loadBaseColours(im.mesh, {1, 1});
    ASSERT_EQ(colours.size(), 2u);
    // The Coat at factor 1: its texels as written, opaque.
    EXPECT_EQ(texel(colours[0], 0, 0), (std::array<int, 4>{230, 120, 40, 255}));
    // The Floor at factor (0.5, 1, 1, 1): texel A (40, 60, 200) -> (20, 60, 200),
    // texel B (250, 250, 250) -> (125, 250, 250).
    EXPECT_EQ(texel(colours[1], 0, 0), (std::array<int, 4>{20, 60, 200, 255}));
    EXPECT_EQ(texel(colours[1], 1, 0), (std::array<int, 4>{125, 250, 250, 255}));
    EXPECT_FALSE(colours[1].highDynamicRange);
    // Not in use: the factor alone as one texel, 0.5 -> 128/255.
    const std::vector<fur::Image> factors = fur::loadBaseColours(im.mesh, {0, 0});
    ASSERT_EQ(factors[1].width, 1);
    EXPECT_EQ(texel(factors[1], 0, 0), (std::array<int, 4>{128, 255, 255, 255}));
    EXPECT_EQ(texel(factors[0], 0, 0), (std::array<int, 4>{255, 255, 255, 255}));
}

TEST_F(BaseColours, AFrameUsesTheBarePartsColoursAndWithAMeshSlotTheFurredOnes)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("s.glb")));
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    const std::vector<std::uint32_t> floorBare = fur::bareParts(im.mesh, {}, {"Floor"});
    EXPECT_EQ(fur::baseColoursInUse(im.mesh, preset, {}), (std::vector<char>{0, 0}));
    EXPECT_EQ(fur::baseColoursInUse(im.mesh, preset, floorBare), (std::vector<char>{0, 1}));
    preset.textures.diffuse = fur::TextureSlot::fromMesh();
    EXPECT_EQ(fur::baseColoursInUse(im.mesh, preset, {}), (std::vector<char>{1, 1}));
    // The built-in shapes have no materials: nothing to decode.
    EXPECT_TRUE(fur::baseColoursInUse(fur::makeRoundedBox(), preset, {}).empty());
}

TEST_F(BaseColours, ImagesAreDecodedOnlyWhenShownAndByTheTextureRules)
{
    const std::string path = furtest::writeTexturedTowerOnGround(
        m_dir.file("s.gltf"), furtest::Storage::Embedded, furtest::FloorImage::FileBeside);
    fur::ImportedMesh im = fur::importGltf(path);
    // A broken file beside: nothing fails until the Floor is shown ...
    furtest::writeFile(m_dir.file("floor tex.png"), "not a PNG");
    EXPECT_NO_THROW(fur::loadBaseColours(im.mesh, {1, 0}));
    // ... and then the error names the file.
    try {
        fur::loadBaseColours(im.mesh, {0, 1});
        ADD_FAILURE() << "a corrupt image must not load";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("floor tex.png"));
    }
    std::filesystem::remove(m_dir.file("floor tex.png"));
    EXPECT_THROW(fur::loadBaseColours(im.mesh, {0, 1}), fur::Error);
    // Bytes that are neither PNG nor JPEG name the image.
    fur::MeshImage garbage = im.mesh.images[0];
    garbage.bytes =
        std::make_shared<const std::vector<unsigned char>>(std::vector<unsigned char>{'G', 'I', 'F'});
    try {
        fur::loadMeshImage(garbage);
        ADD_FAILURE() << "bytes that are no image must not load";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), AllOf(HasSubstr("\"coat\""), HasSubstr("neither a PNG nor a JPEG")));
    }
    // A truncated PNG is a corrupt file, not a partial texture.
    fur::MeshImage truncated = im.mesh.images[0];
    truncated.bytes = std::make_shared<const std::vector<unsigned char>>(
        im.mesh.images[0].bytes->begin(), im.mesh.images[0].bytes->begin() + 40);
    EXPECT_THROW(fur::loadMeshImage(truncated), fur::Error);
    // The size rule: larger than the maximum is downscaled, with a warning naming it.
    const fur::LoadedImage small = fur::loadMeshImage(im.mesh.images[0], 2);
    EXPECT_EQ(small.image.width, 2);
    EXPECT_THAT(small.warnings, Contains(AllOf(HasSubstr("\"coat\""), HasSubstr("downscaled"))));
}

TEST_F(BaseColours, MemoryAndFileDecodingAgreeForPngAndJpeg)
{
    const fur::Image image = furtest::coatTexture();
    for (const char* name : {"t.png", "t.jpg"}) {
        SCOPED_TRACE(name);
        const std::string file = m_dir.file(name);
        fur::writeImage(image, file);
        const std::vector<unsigned char> bytes = bytesOf(file);
        const fur::LoadedImage fromFile = fur::loadDiffuseMap(file);
        const fur::LoadedImage fromMemory = fur::loadDiffuseMapFromMemory(bytes, name);
        EXPECT_EQ(fromMemory.image.pixels, fromFile.image.pixels);
        EXPECT_EQ(fromMemory.image.channels, 4);
    }
}

TEST_F(BaseColours, TheCacheDecodesEachImageOnceWhileItsBytesStay)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("s.glb")));
    fur::TextureCache cache;
    const std::vector<fur::Image> first = cache.loadBaseColours(im.mesh, {1, 1});
    EXPECT_EQ(cache.misses(), 2);
    const std::vector<fur::Image> again = cache.loadBaseColours(im.mesh, {1, 1});
    EXPECT_EQ(cache.misses(), 2);
    ASSERT_EQ(again.size(), first.size());
    for (std::size_t i = 0; i < first.size(); ++i)
        EXPECT_EQ(again[i].pixels, first[i].pixels);
    EXPECT_EQ(fur::loadBaseColours(im.mesh, {1, 1})[1].pixels, first[1].pixels); // as uncached
    // Other bytes under the same label are another image.
    fur::Mesh changed = im.mesh;
    fur::Image other = furtest::coatTexture();
    other.at(0, 0, 0) = 0.0f;
    const std::string file = m_dir.file("other.png");
    fur::writePng(other, file);
    changed.images[0].bytes = std::make_shared<const std::vector<unsigned char>>(bytesOf(file));
    const std::vector<fur::Image> third = cache.loadBaseColours(changed, {1, 0});
    EXPECT_EQ(cache.misses(), 3);
    EXPECT_EQ(texel(third[0], 0, 0)[0], 0);
}
