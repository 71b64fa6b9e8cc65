// Fur only where it belongs: parts without fur draw in their glTF
// material's base colour under the stage, on the GPU as in the reference;
// the choice arranges the index buffer once, and all-fur is the old image.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/material/base_colours.hpp>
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
    EXPECT_EQ(fur::uploadCounts(*m_renderer).partArrangements, 1);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).meshes, 1);
    // Everything bare: the base mesh in its materials, no shell drawn.
    f.bareParts = {0, 1};
    fur::FrameStats stats;
    render(f, 64, 64, &stats);
    EXPECT_EQ(stats.triangles, 14u); // 12 + 2, no shells
    // A part that does not exist is refused.
    f.bareParts = {2};
    EXPECT_THROW(render(f, 64, 64), fur::Error);
}

TEST_F(FurParts, AHiddenPartIsNotDrawnAtAllAsInTheReference)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeTowerOnGround(m_dir.file("scene.gltf")));
    const fur::Preset preset = *fur::findBuiltinPreset("silky-fur");
    load(preset, im.mesh);
    fur::FrameParams f = view(preset, im.mesh);
    f.bareParts = {1};
    fur::FrameStats withFloor;
    const fur::Image shown = render(f, 200, 200, &withFloor);
    // The floor hidden: its corner is the background, the tower as the reference draws it.
    f.hiddenParts = {1};
    fur::FrameStats stats;
    const fur::Image tower = render(f, 200, 200, &stats);
    EXPECT_EQ(stats.triangles, withFloor.triangles - 2); // the floor's two, nothing else
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(tower.at(100, 155, c), f.background[c], 1.0 / 255.0) << c;
    const fur::Image cpu =
        fur::renderReference(preset, im.mesh, fur::loadMaterialTextures(preset.textures, ""), f, 200, 200);
    const double psnr = fur::compareImages(tower, cpu).psnr;
    std::cout << "[ psnr     ] the tower with its floor hidden: " << psnr << " dB\n";
    EXPECT_GE(psnr, fur::kReferenceMatchDb);
    // The tower hidden instead: the floor alone, no shells.
    f.hiddenParts = {0};
    render(f, 200, 200, &stats);
    EXPECT_EQ(stats.triangles, 2u);
    // Both: nothing but the background.
    f.hiddenParts = {0, 1};
    const fur::Image none = render(f, 200, 200, &stats);
    EXPECT_EQ(stats.triangles, 0u);
    for (int y = 0; y < none.height; y += 7)
        for (int x = 0; x < none.width; x += 7)
            EXPECT_NEAR(none.at(x, y, 1), f.background.g, 1.0 / 255.0);
    // Shown again: the first image exactly; a part that does not exist is refused.
    f.hiddenParts.clear();
    EXPECT_EQ(furtest::maxAbsDifference(render(f, 200, 200), shown), 0.0);
    f.hiddenParts = {2};
    EXPECT_THROW(render(f, 64, 64), fur::Error);
}

namespace {

// The preset's textures with the mesh's colours the frame shows.
fur::MaterialTextures withBaseColours(const fur::Preset& preset, const fur::Mesh& mesh,
                                      const std::vector<std::uint32_t>& bare)
{
    fur::MaterialTextures t = fur::loadMaterialTextures(preset.textures, "");
    t.baseColours = fur::loadBaseColours(mesh, fur::baseColoursInUse(mesh, preset, bare));
    return t;
}

} // namespace

TEST_F(FurParts, ABarePartShowsItsTextureTintedByItsFactorAsTheReferenceDoes)
{
    const fur::ImportedMesh im =
        fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("scene.glb")));
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset, im.mesh);
    fur::FrameParams f = view(preset, im.mesh);
    f.bareParts = fur::bareParts(im.mesh, {}, {"Floor"});
    const fur::Image factorOnly = render(f, 200, 200); // no colours handed over: the factors alone
    const fur::MaterialTextures textures = withBaseColours(preset, im.mesh, f.bareParts);
    m_renderer->setTextures(textures);
    const fur::Image gpu = render(f, 200, 200);
    const fur::Image cpu = fur::renderReference(preset, im.mesh, textures, f, 200, 200);
    const double psnr = fur::compareImages(gpu, cpu).psnr;
    std::cout << "[ psnr     ] a textured bare floor: " << psnr << " dB\n";
    if (psnr < fur::kReferenceMatchDb || std::getenv("FUR_SAVE_TEST_IMAGES")) {
        save(gpu, "parts-textured-floor-gpu");
        save(cpu, "parts-textured-floor-cpu");
    }
    EXPECT_GE(psnr, fur::kReferenceMatchDb);
    // The checker shows: the floor is no longer one colour, and the
    // reference without the texture (a mistake the test must catch) is far off.
    EXPECT_GT(furtest::maxAbsDifference(gpu, factorOnly), 0.3);
    const fur::Image cpuFactorOnly =
        fur::renderReference(preset, im.mesh, fur::loadMaterialTextures(preset.textures, ""), f, 200, 200);
    const double wrong = fur::compareImages(gpu, cpuFactorOnly).psnr;
    std::cout << "[ psnr     ] against the reference without the texture: " << wrong << " dB\n";
    EXPECT_LT(wrong, 30.0);
}

TEST_F(FurParts, ADiffuseSlotOfSourceMeshColoursEachPartsFurWithItsOwnMaterial)
{
    const fur::ImportedMesh im =
        fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("scene.glb")));
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.textures.diffuse = fur::TextureSlot::fromMesh();
    // A tiling of the strand mask that the mesh's colour must not follow.
    preset.textures.uvScale = {3.0, 2.0};
    preset.textures.uvOffset = {0.25, 0.5};
    const fur::MaterialTextures textures = withBaseColours(preset, im.mesh, {});
    for (const int shells : {0, 6}) { // the authored count, and grouped shells
        SCOPED_TRACE(shells);
        load(preset, im.mesh);
        m_renderer->setTextures(textures);
        fur::FrameParams f = view(preset, im.mesh);
        f.shellCount = shells;
        fur::FrameStats stats;
        const fur::Image gpu = render(f, 200, 200, &stats);
        EXPECT_EQ(stats.instancedDrawCalls, 2); // one per material: the Coat's fur, then the Floor's
        const fur::Image cpu = fur::renderReference(preset, im.mesh, textures, f, 200, 200);
        const double psnr = fur::compareImages(gpu, cpu).psnr;
        std::cout << "[ psnr     ] fur coloured by the mesh, " << shells << " shells: " << psnr << " dB\n";
        if (psnr < fur::kReferenceMatchDb || std::getenv("FUR_SAVE_TEST_IMAGES")) {
            save(gpu, "parts-mesh-colour-gpu-" + std::to_string(shells));
            save(cpu, "parts-mesh-colour-cpu-" + std::to_string(shells));
        }
        EXPECT_GE(psnr, fur::kReferenceMatchDb);
        // Read with the preset's tiling (the mistake FUR_MESH_COLOUR undoes)
        // or with one material's colour for both: far off.
        fur::Preset tiled = preset;
        tiled.textures.diffuse = fur::TextureSlot{}; // the image below as the preset's own diffuse
        fur::MaterialTextures coatEverywhere = textures;
        coatEverywhere.diffuse = textures.baseColours[0];
        coatEverywhere.baseColours.clear();
        const double wrongTiling =
            fur::compareImages(gpu, fur::renderReference(tiled, im.mesh, coatEverywhere, f, 200, 200)).psnr;
        std::cout << "[ psnr     ] against the Coat's colour tiled on every part: " << wrongTiling << " dB\n";
        EXPECT_LT(wrongTiling, 32.0);
    }
}

TEST_F(FurParts, OnAMeshWithoutMaterialsTheMeshSourceIsWhiteAsAnEmptySlot)
{
    fur::Preset plain = *fur::findBuiltinPreset("cow");
    plain.textures.diffuse = {};
    fur::Preset meshColour = plain;
    meshColour.textures.diffuse = fur::TextureSlot::fromMesh();
    load(plain);
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    const fur::Image a = render(f, 160, 120);
    load(meshColour);
    fur::FrameStats stats;
    const fur::Image b = render(f, 160, 120, &stats);
    EXPECT_EQ(furtest::maxAbsDifference(a, b), 0.0);
    EXPECT_NE(stats.variant.find("mesh-colour"), std::string::npos);
}

TEST_F(FurParts, TheMeshsColoursUploadOnceAndNotAgainPerFrame)
{
    const fur::ImportedMesh im =
        fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("scene.glb")));
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.textures.diffuse = fur::TextureSlot::fromMesh();
    load(preset, im.mesh);
    const fur::MaterialTextures textures = withBaseColours(preset, im.mesh, {});
    const int before = fur::uploadCounts(*m_renderer).textures;
    m_renderer->setTextures(textures);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, before + 2);
    fur::FrameParams f = view(preset, im.mesh);
    for (int i = 0; i < 3; ++i) {
        f.timeSeconds = 0.2 * i;
        m_renderer->setTextures(textures);
        render(f, 64, 64);
    }
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, before + 2);
}
