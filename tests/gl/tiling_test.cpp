// Tiling by real size (TextureSettings::tileSize, shaders/modules/tiling.glsl's
// FUR_TILE_BY_SIZE; docs/meshes.md, "Tiling by real size"): islands of
// different texel densities draw alike, and the GPU matches the CPU
// reference, which finds the islands by its own code, on a static mesh,
// under a mesh's own colour and on a skinned, animated one.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/material/base_colours.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/uv_islands.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fur_scale.hpp>

#include <iostream>

using furtest::GlTest;

namespace {

// The two-island square seen from above, as fur render frames it.
fur::FrameParams squareView(const fur::Preset& preset, const fur::Mesh& mesh)
{
    return furtest::orbitFramed(preset, mesh.bounds(), glm::dvec3(mesh.up), 1.0, 0.6, 0.9);
}

class Tiling : public GlTest {
protected:
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(Tiling, IslandsOfOneAndFourTimesTheTexelDensityDrawAsTwoOfOneByRealSize)
{
    // The right island at 4x its texels per unit: per UV its strands are a
    // quarter the size; by real size (12.5 units a repeat: the right
    // island's UV offset of 2 is 8 repeats at 1x and 2 at 4x, whole ones)
    // the two squares are the same picture.
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    const fur::Mesh dense = furtest::twoDensityIslands(4.0);
    const fur::Mesh even = furtest::twoDensityIslands(1.0);
    const fur::FrameParams f = squareView(preset, even);
    load(preset, dense);
    const fur::Image densePerUv = render(f, 256, 256);
    load(preset, even);
    const fur::Image evenPerUv = render(f, 256, 256);
    const double perUv = furtest::maxAbsDifference(densePerUv, evenPerUv);
    std::cout << "[ measure  ] per UV, 4x against 1x: max difference " << perUv * 255.0 << "/255\n";
    EXPECT_GT(perUv, 0.25) << "per UV the dense island's strands are smaller";

    preset.textures.tileSize = 12.5;
    load(preset, dense);
    fur::FrameStats stats;
    const fur::Image denseBySize = render(f, 256, 256, &stats);
    EXPECT_NE(stats.variant.find("+tile-by-size"), std::string::npos) << stats.variant;
    load(preset, even);
    const fur::Image evenBySize = render(f, 256, 256);
    const double bySize = furtest::maxAbsDifference(denseBySize, evenBySize);
    std::cout << "[ measure  ] by real size, 4x against 1x: max difference " << bySize * 255.0 << "/255\n";
    if (bySize > 2.0 / 255.0) {
        save(denseBySize, "tiling-dense");
        save(evenBySize, "tiling-even");
    }
    EXPECT_LE(bySize, 2.0 / 255.0) << "8-bit noise at most";
    EXPECT_GT(furtest::maxAbsDifference(evenBySize, evenPerUv), 0.25) << "12.5 units a repeat is not 50";
}

TEST_F(Tiling, ByRealSizeTheGpuMatchesTheReferenceOnTheSquareAndTheSphere)
{
    fur::Preset preset = *fur::findBuiltinPreset("timber-wolf");
    preset.textures.tileSize = 9.0;
    preset.textures.uvOffset = {0.3, 0.1};
    const fur::Mesh square = furtest::twoDensityIslands(4.0);
    load(preset, square);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    EXPECT_TRUE(furMatchesReference(preset, square, textures, squareView(preset, square), "tiling-square"));
    // Fins and grouped shells take the same tiled UV.
    preset.fins.strength = 1.0;
    const fur::Mesh sphere = fur::makeUvSphere();
    load(preset, sphere);
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::FrameStats stats;
    EXPECT_TRUE(furMatchesReference(preset, sphere, textures, f, "tiling-sphere-fins", &stats));
    EXPECT_NE(stats.variant.find("+tile-by-size"), std::string::npos) << stats.variant;
    preset.fins.strength = 0.0;
    load(preset, sphere);
    f.shellCount = 6;
    EXPECT_TRUE(furMatchesReference(preset, sphere, textures, f, "tiling-sphere-groups"));
}

TEST_F(Tiling, AMeshsOwnColourStaysOnItsUvsWhileTheStrandsTileByRealSize)
{
    // The textured tower: its 1 x 3 sides and 1 x 1 ends each span the
    // unit square of UV, islands of three densities; the Coat's checker
    // must stay on the mesh's UVs, the strands go by size.
    const fur::ImportedMesh im =
        fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("scene.glb")));
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.textures.diffuse = fur::TextureSlot::fromMesh();
    preset.textures.tileSize = 8.0;
    preset.textures.uvOffset = {0.25, 0.5};
    fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    textures.baseColours = fur::loadBaseColours(im.mesh, fur::baseColoursInUse(im.mesh, preset, {}));
    const double furScale = fur::FurScale{}.resolve(im.mesh);
    for (const int shells : {0, 6}) {
        SCOPED_TRACE(shells);
        load(preset, im.mesh);
        m_renderer->setTextures(textures);
        fur::FrameParams f =
            furtest::orbitFramed(preset, im.mesh.bounds(), glm::dvec3(im.mesh.up), furScale, 0.6, 0.5);
        f.shellCount = shells;
        EXPECT_TRUE(furMatchesReference(preset, im.mesh, textures, f,
                                        "tiling-mesh-colour-" + std::to_string(shells), nullptr, 200));
    }
}

TEST_F(Tiling, OnASkinnedAnimatedMeshThePatternIsTheRestPosesAndMatchesTheReference)
{
    // The bending tube: the islands' sizes come from the rest pose, so the
    // factors do not change as it bends; GPU and reference agree posed.
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.textures.tileSize = 0.25; // at fur scale 1: mesh units, about 7 repeats around
    EXPECT_TRUE(bendingTubeMatchesReference(
        preset, fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf"))), "tiling-skinned"));
}

TEST_F(Tiling, TheIslandsAreFoundOnceOnTheFirstFrameTiledByRealSizeAndNeverWithout)
{
    // Per UV no frame finds islands; the first one by real size does, once,
    // and fins made before it are made again with the islands' sizes: the
    // frame is the one a renderer tiling by size from the start draws.
    fur::Preset preset = *fur::findBuiltinPreset("timber-wolf");
    preset.fins.strength = 1.0;
    const fur::Mesh sphere = fur::makeUvSphere();
    load(preset, sphere);
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::FrameStats stats;
    render(f, 128, 128, &stats);
    EXPECT_EQ(stats.finDrawCalls, 1);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).islandSizes, 0);
    preset.textures.tileSize = 9.0;
    m_renderer->setPreset(preset);
    EXPECT_TRUE(furMatchesReference(preset, sphere, fur::loadMaterialTextures(preset.textures, ""), f,
                                    "tiling-fins-after"));
    const fur::Image switched = render(f, 128, 128);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).islandSizes, 1);
    fur::Renderer fresh;
    fresh.setPreset(preset);
    fresh.setMesh(sphere);
    fresh.setTextures(fur::loadMaterialTextures(preset.textures, ""));
    fur::OffscreenFramebuffer target(128, 128);
    fresh.render(f, {target.framebuffer(), 0, 0, 128, 128});
    EXPECT_EQ(furtest::maxAbsDifference(switched, target.read()), 0.0);
}
