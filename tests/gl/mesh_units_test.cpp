// Imported meshes stand upright and wear fur of their own size: the orbit
// camera and turntable turn about the mesh's up axis (+Y for glTF), and the
// fitted fur scale makes a preset look the same on a mesh of any size
// (fur/render/fur_scale.hpp).

#include <furtest/gl_fixture.hpp>
#include <furtest/gltf_writer.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_metrics.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/render/shell_plan.hpp>

#include <algorithm>
#include <iostream>

using furtest::GlTest;

namespace {

// The width and height in pixels of what differs from the background.
std::pair<int, int> extent(const fur::Image& image, const glm::dvec4& background)
{
    int minX = image.width, maxX = -1, minY = image.height, maxY = -1;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            bool differs = false;
            for (int c = 0; c < 3; ++c)
                differs |= std::abs(image.at(x, y, c) - background[c]) > 4.0 / 255.0;
            if (differs) {
                minX = std::min(minX, x), maxX = std::max(maxX, x);
                minY = std::min(minY, y), maxY = std::max(maxY, y);
            }
        }
    return {std::max(0, maxX - minX + 1), std::max(0, maxY - minY + 1)};
}

// The default orbit view (as fur render and the editor frame a mesh) of
// `mesh` about `up`, with the fur at `furScale`.
fur::FrameParams orbitView(const fur::Preset& preset, const fur::Mesh& mesh, const glm::dvec3& up,
                           double furScale, double aspect)
{
    return furtest::orbitFramed(preset, mesh.bounds(), up, furScale, 0.6, 0.5, aspect);
}

// The tall box's glTF written with every position times `scale` (a node
// scale, which the importer bakes in).
fur::ImportedMesh tallBoxScaled(const furtest::TempDir& dir, double scale)
{
    const std::string plain = furtest::writeTallBox(dir.file("tower.gltf"));
    furtest::json doc = furtest::json::parse(furtest::readFile(plain));
    doc["nodes"][0]["scale"] = {scale, scale, scale};
    const std::string path = dir.file("tower-" + std::to_string(scale) + ".gltf");
    furtest::writeFile(path, doc.dump());
    return fur::importGltf(path);
}

class MeshUnits : public GlTest {
protected:
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(MeshUnits, ATallYUpMeshFramedByTheOrbitCameraIsTallerThanWide)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeTallBox(m_dir.file("tower.gltf")));
    ASSERT_EQ(im.mesh.up, glm::vec3(0.0f, 1.0f, 0.0f));
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset, im.mesh);
    const double scale = fur::defaultFurScale(im.mesh).resolve(im.mesh);
    const fur::FrameParams upright = orbitView(preset, im.mesh, glm::dvec3(im.mesh.up), scale, 1.0);
    const auto [w, h] = extent(render(upright, 200, 200), upright.background);
    std::cout << "[ extent   ] about +Y: " << w << " x " << h << " px\n";
    EXPECT_GT(h, 1.5 * w);
    // About the demo's +Z the same mesh lies on its side: the check can fail.
    const fur::FrameParams sideways = orbitView(preset, im.mesh, {0.0, 0.0, 1.0}, scale, 1.0);
    const auto [sw, sh] = extent(render(sideways, 200, 200), sideways.background);
    std::cout << "[ extent   ] about +Z: " << sw << " x " << sh << " px\n";
    EXPECT_LT(sh, sw);
    // The turntable turns about the up axis: a half turn of a box symmetric
    // about it keeps its outline.
    fur::FrameParams turned = upright;
    turned.model = fur::turntable(3.14159265358979323846, glm::dvec3(im.mesh.up));
    const auto [tw, th] = extent(render(turned, 200, 200), turned.background);
    EXPECT_NEAR(tw, w, 2);
    EXPECT_NEAR(th, h, 2);
}

TEST_F(MeshUnits, TheFittedScaleGivesTheSameImageOnA1And100UnitCopy)
{
    const fur::ImportedMesh small = tallBoxScaled(m_dir, 1.0);
    const fur::ImportedMesh large = tallBoxScaled(m_dir, 100.0);
    ASSERT_NEAR(large.mesh.bounds().size().y, 300.0, 1e-3);
    for (const char* id : {"timber-wolf", "silky-fur"}) {
        SCOPED_TRACE(id);
        const fur::Preset preset = *fur::findBuiltinPreset(id);
        const double smallScale = fur::FurScale{}.resolve(small.mesh);
        const double largeScale = fur::FurScale{}.resolve(large.mesh);
        EXPECT_NEAR(largeScale / smallScale, 100.0, 1e-6);
        load(preset, small.mesh);
        fur::FrameParams a = orbitView(preset, small.mesh, {0, 1, 0}, smallScale, 1.0);
        a.timeSeconds = 1.3; // the wind blows: its phase must not depend on the mesh's units
        const fur::Image smallImage = render(a, 200, 200);
        load(preset, large.mesh);
        fur::FrameParams b = orbitView(preset, large.mesh, {0, 1, 0}, largeScale, 1.0);
        b.timeSeconds = 1.3;
        const fur::Image largeImage = render(b, 200, 200);
        const double psnr = fur::compareImages(smallImage, largeImage).psnr;
        std::cout << "[ psnr     ] " << id << " 1 against 100 units: " << psnr << " dB\n";
        EXPECT_GE(psnr, 50.0);
        // At one scale on both, the large copy's fur is 100 times shorter
        // relative to it: a different image.
        b.furScale = smallScale;
        EXPECT_LT(fur::compareImages(smallImage, render(b, 200, 200)).psnr, 30.0);
        // And the GPU's scaled fur is the reference's.
        const fur::Image cpu =
            fur::renderReference(preset, large.mesh, fur::loadMaterialTextures(preset.textures, ""),
                                 orbitView(preset, large.mesh, {0, 1, 0}, largeScale, 1.0), 200, 200);
        load(preset, large.mesh);
        const double reference =
            fur::compareImages(render(orbitView(preset, large.mesh, {0, 1, 0}, largeScale, 1.0), 200, 200),
                               cpu)
                .psnr;
        std::cout << "[ psnr     ] " << id << " 100 units against the reference: " << reference << " dB\n";
        EXPECT_GE(reference, fur::kReferenceMatchDb);
    }
}
