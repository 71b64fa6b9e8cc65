// Fur only where it belongs: parts without fur draw in their glTF
// material's base colour under the stage, on the GPU as in the reference;
// the choice arranges the index buffer once, and all-fur is the old image.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/render/shell_plan.hpp>

#include <cstdlib>
#include <iostream>

using furtest::GlTest;

namespace {

fur::FrameParams view(const fur::Preset& preset, const fur::Mesh& mesh)
{
    return furtest::orbitFramed(preset, mesh.bounds(), glm::dvec3(mesh.up), fur::FurScale{}.resolve(mesh),
                                0.6, 0.5);
}

class FurParts : public GlTest {
protected:
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(FurParts, ABarePartDrawsItsMaterialUnderTheStageAsTheReferenceDoes)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeTowerOnGround(m_dir.file("scene.gltf")));
    for (const char* id : {"leopard", "silky-fur"}) {
        SCOPED_TRACE(id);
        const fur::Preset preset = *fur::findBuiltinPreset(id);
        load(preset, im.mesh);
        fur::FrameParams f = view(preset, im.mesh);
        const fur::Image allFur = render(f, 200, 200);
        f.bareParts = fur::bareParts(im.mesh, {}, {"Floor"});
        fur::FrameStats stats;
        const fur::Image bare = render(f, 200, 200, &stats);
        EXPECT_NE(furtest::maxAbsDifference(allFur, bare), 0.0);
        const fur::Image cpu = fur::renderReference(
            preset, im.mesh, fur::loadMaterialTextures(preset.textures, ""), f, 200, 200);
        const double psnr = fur::compareImages(bare, cpu).psnr;
        std::cout << "[ psnr     ] " << id << " with a bare floor: " << psnr << " dB\n";
        if (psnr < fur::kReferenceMatchDb || std::getenv("FUR_SAVE_TEST_IMAGES")) {
            save(bare, std::string("parts-") + id + "-gpu");
            save(cpu, std::string("parts-") + id + "-cpu");
        }
        EXPECT_GE(psnr, fur::kReferenceMatchDb);
        // The floor's corner pixel is its material: green over red and blue,
        // no leopard in it.
        const glm::dvec3 corner(bare.at(100, 155, 0), bare.at(100, 155, 1), bare.at(100, 155, 2));
        EXPECT_GT(corner.g, corner.r + 0.1) << corner.r << " " << corner.g << " " << corner.b;
        EXPECT_GT(corner.g, corner.b + 0.05);
        // The stage lights the bare floor even for an unlit preset.
        fur::FrameParams dark = f;
        dark.stage.lights.clear();
        dark.stage.ambient.kind = fur::AmbientKind::None;
        const fur::Image unlitFloor = render(dark, 200, 200);
        EXPECT_LT(unlitFloor.at(100, 155, 1), corner.g * 0.5);
        // Fur everywhere again: the image of a mesh without the choice, exactly.
        f.bareParts.clear();
        EXPECT_EQ(furtest::maxAbsDifference(render(f, 200, 200), allFur), 0.0);
    }
}

TEST_F(FurParts, TheChoiceArrangesTheIndicesOnceAndNoPartMeansNoShells)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeTowerOnGround(m_dir.file("scene.gltf")));
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset, im.mesh);
    fur::FrameParams f = view(preset, im.mesh);
    f.bareParts = {1};
    for (int i = 0; i < 4; ++i) {
        f.timeSeconds = 0.1 * i;
        render(f, 64, 64);
    }
    EXPECT_EQ(m_renderer->uploadCounts().partArrangements, 1);
    EXPECT_EQ(m_renderer->uploadCounts().meshes, 1);
    // Everything bare: the base mesh in its materials, no shell drawn.
    f.bareParts = {0, 1};
    fur::FrameStats stats;
    render(f, 64, 64, &stats);
    EXPECT_EQ(stats.triangles, 14u); // 12 + 2, no shells
    // A part that does not exist is refused.
    f.bareParts = {2};
    EXPECT_THROW(render(f, 64, 64), fur::Error);
}
