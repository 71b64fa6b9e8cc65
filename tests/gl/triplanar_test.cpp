// The triplanar projection (TextureSettings::projection, FUR_TRIPLANAR;
// docs/meshes.md, "Triplanar projection"): on a plane it is the per-UV
// tiling worked out by hand, a mesh's UVs do not matter to it, the pose
// moves the fur but not the pattern, and the GPU matches the CPU reference
// (its own weights, plane coordinates and blend) static, skinned, morphing,
// lit, shaped, with fins, grouped, prefiltered and stacked shells and under a
// mesh's own colour.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/material/base_colours.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fur_scale.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <iostream>
#include <random>

using furtest::GlTest;

namespace {

fur::Preset triplanar(const char* builtin, double tileSize)
{
    fur::Preset preset = *fur::findBuiltinPreset(builtin);
    preset.textures.tileSize = tileSize;
    preset.textures.projection = fur::TextureProjection::Triplanar;
    return preset;
}

bool hasFeature(const fur::FrameStats& stats, const char* feature)
{
    return stats.variant.find(feature) != std::string::npos;
}

class Triplanar : public GlTest {
protected:
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(Triplanar, OnAPlaneItIsThePerUvTilingWorkedOutByHand)
{
    // makePlane(25): x = (2u - 1) 25, normal +Z, centred on the origin, at
    // fur scale 1. Plane 2 (facing z) alone reads (x, y) / tileSize +
    // offset = u 50 / 12.5 + (offset - 2): uvScale 4, uvOffset - 2.
    const fur::Mesh plane = fur::makePlane();
    fur::Preset perUv = *fur::findBuiltinPreset("timber-wolf");
    perUv.textures.uvScale = {4.0, 4.0};
    perUv.textures.uvOffset = {0.3 - 2.0, 0.1 - 2.0};
    fur::Preset projected = triplanar("timber-wolf", 12.5);
    projected.textures.uvOffset = {0.3, 0.1};
    const fur::FrameParams f =
        furtest::orbitFramed(perUv, plane.bounds(), glm::dvec3(0, 0, 1), 1.0, 0.6, 0.9);
    load(perUv, plane);
    const fur::Image expected = render(f, 256, 256);
    load(projected, plane);
    fur::FrameStats stats;
    const fur::Image got = render(f, 256, 256, &stats);
    EXPECT_TRUE(hasFeature(stats, "+triplanar")) << stats.variant;
    const double difference = furtest::maxAbsDifference(expected, got);
    std::cout << "[ measure  ] triplanar on the plane against uvScale 4: max " << difference * 255.0
              << "/255\n";
    if (difference > 4.0 / 255.0) {
        save(expected, "triplanar-plane-per-uv");
        save(got, "triplanar-plane");
    }
    EXPECT_LE(difference, 4.0 / 255.0) << "the filter's 8-bit weights at most";
    projected.textures.tileSize = 10.0;
    load(projected, plane);
    EXPECT_GT(furtest::maxAbsDifference(expected, render(f, 256, 256)), 0.1)
        << "10 units a repeat is not 12.5";
}

TEST_F(Triplanar, AMeshWithScrambledUvsDrawsAsTheSameMeshWithCleanOnes)
{
    // Every vertex's UV replaced by a random one: per UV the strands are
    // smeared beyond recognition; projected, nothing reads the UVs.
    const fur::Mesh clean = fur::makeUvSphere();
    fur::Mesh scrambled = clean;
    std::mt19937 random(7);
    std::uniform_real_distribution<float> anywhere(-3.0f, 3.0f);
    for (glm::vec2& uv : scrambled.uvs)
        uv = {anywhere(random), anywhere(random)};
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    for (const bool projected : {false, true}) {
        SCOPED_TRACE(projected);
        fur::Preset preset = projected ? triplanar("leopard", 8.0) : *fur::findBuiltinPreset("leopard");
        load(preset, clean);
        const fur::Image a = render(f, 256, 256);
        load(preset, scrambled);
        const fur::Image b = render(f, 256, 256);
        const double difference = furtest::maxAbsDifference(a, b);
        std::cout << "[ measure  ] " << (projected ? "triplanar" : "per UV")
                  << ", scrambled against clean UVs: max " << difference * 255.0 << "/255\n";
        if (projected)
            EXPECT_LE(difference, 1.0 / 255.0);
        else
            EXPECT_GT(difference, 0.25) << "per UV, the UVs are the pattern";
    }
}

TEST_F(Triplanar, ThePoseMovesTheFurNotThePattern)
{
    // The skinned tube moved 0.3 along x by its pose (every joint's palette
    // entry the same translation) draws as the tube moved by the model
    // matrix: the pattern is the rest pose's, carried with the surface. A
    // pattern taken from the posed position would slide 1.2 repeats.
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    fur::Preset preset = triplanar("leopard", 0.25); // fur scale 1: mesh units
    preset.shells.thickness *= 0.02;
    preset.wind.strength = 0.0; // the wind's sway goes by the posed place: none
    preset.wind.waveScale = 0.0;
    load(preset, im.mesh);
    const glm::dmat4 moved = glm::translate(glm::dmat4(1.0), glm::dvec3(0.3, 0.0, 0.0));
    fur::Pose pose = im.rig.pose(0, 0.0);
    for (glm::dmat4& joint : pose.palette)
        joint = moved;
    fur::FrameParams posed = furtest::posedOrbitFramed(preset, im.mesh, pose, 0.0, 0.7, 0.3);
    posed.pastPose = {}; // no motion bend
    fur::FrameParams modelled = posed;
    modelled.pose = {};
    modelled.pastPose = {};
    modelled.model = moved;
    fur::FrameStats stats;
    const fur::Image a = render(posed, 256, 256, &stats);
    EXPECT_TRUE(hasFeature(stats, "+skin")) << stats.variant;
    const fur::Image b = render(modelled, 256, 256);
    const double difference = furtest::maxAbsDifference(a, b);
    std::cout << "[ measure  ] moved by the pose against by the model: max " << difference * 255.0
              << "/255\n";
    if (difference > 2.5 / 255.0) {
        save(a, "triplanar-posed");
        save(b, "triplanar-modelled");
    }
    EXPECT_LE(difference, 2.5 / 255.0) << "two 8-bit steps";
}

TEST_F(Triplanar, TheGpuMatchesTheReferenceStaticLitShapedWithFinsGroupsAndLayers)
{
    // The sphere: every normal, so every blend of two and three planes.
    const fur::Mesh sphere = fur::makeUvSphere();
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    struct Case {
        const char* name;
        const char* preset;
        int shells;
        bool prefiltered;
        bool stacked;
        double fins;
        const char* feature;
    };
    for (const Case& c : {Case{"plain", "timber-wolf", 0, false, false, 0.0, "+triplanar"},
                          Case{"fins", "timber-wolf", 0, false, false, 1.0, "+fins"},
                          Case{"groups", "timber-wolf", 6, false, false, 0.0, "+groups"},
                          Case{"prefiltered", "leopard", 6, true, false, 0.0, "+prefiltered"},
                          Case{"stacked", "leopard", 6, true, true, 0.0, "-stack"}}) {
        SCOPED_TRACE(c.name);
        fur::Preset preset = triplanar(c.preset, 9.0);
        preset.textures.uvOffset = {0.3, 0.1};
        preset.textures.triplanarSharpness = 3.0;
        preset.fins.strength = c.fins;
        load(preset, sphere);
        f.shellCount = c.shells;
        f.prefiltered = c.prefiltered;
        f.prefilteredStack = c.stacked;
        fur::FrameStats stats;
        EXPECT_TRUE(furMatchesReference(preset, sphere, fur::loadMaterialTextures(preset.textures, ""), f,
                                        std::string("triplanar-sphere-") + c.name, &stats));
        EXPECT_TRUE(hasFeature(stats, c.feature)) << stats.variant;
    }
    // Lit, with the strand mask's secondary lobe, and shaped strands
    // (clumps and curl) on the torus.
    const fur::Mesh torus = fur::makeTorus();
    const fur::FrameParams t = fur::referenceViewFrame(fur::kReferenceViews[1]);
    for (const char* id : {"lit-moss", "curly-wool"}) {
        SCOPED_TRACE(id);
        const fur::Preset preset = triplanar(id, 6.0);
        load(preset, torus);
        fur::FrameStats stats;
        EXPECT_TRUE(furMatchesReference(preset, torus, fur::loadMaterialTextures(preset.textures, ""), t,
                                        std::string("triplanar-torus-") + id, &stats));
        EXPECT_TRUE(hasFeature(stats, id[0] == 'l' ? "lit" : "+strand-shape")) << stats.variant;
    }
    // A tiled length map, read on the planes per vertex: stripes of short
    // and full-length fur.
    fur::Preset preset = triplanar("timber-wolf", 9.0);
    fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    textures.length = fur::Image(8, 8, 1);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            textures.length.at(x, y, 0) = x < 4 ? 0.3f : 1.0f;
    load(preset, torus);
    m_renderer->setTextures(textures);
    preset.length.source = fur::LengthSource::Texture;
    preset.textures.length = fur::TextureSlot::fromFile("length.png"); // the image is the one above
    m_renderer->setPreset(preset);
    fur::FrameStats stats;
    EXPECT_TRUE(furMatchesReference(preset, torus, textures, t, "triplanar-torus-length", &stats));
    EXPECT_TRUE(hasFeature(stats, "length-map")) << stats.variant;
}

TEST_F(Triplanar, TheGpuMatchesTheReferenceOnASkinnedClipAMorphAndUnderAMeshsOwnColour)
{
    EXPECT_TRUE(bendingTubeMatchesReference(
        triplanar("leopard", 0.25), fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf"))),
        "triplanar-skinned"));
    {
        const fur::ImportedMesh im = fur::importGltf(furtest::writeMorphingPlane(m_dir.file("plane.gltf")));
        fur::Preset preset = triplanar("timber-wolf", 0.2);
        preset.shells.thickness *= 0.02;
        preset.wind.waveScale *= 0.02;
        load(preset, im.mesh);
        const fur::Pose pose = im.rig.pose(0, 0.5);
        const fur::FrameParams f = furtest::posedOrbitFramed(preset, im.mesh, pose, 0.5, 0.6, 0.8);
        fur::FrameStats stats;
        EXPECT_TRUE(furMatchesReference(preset, im.mesh, fur::loadMaterialTextures(preset.textures, ""), f,
                                        "triplanar-morph", &stats));
        EXPECT_TRUE(hasFeature(stats, "+morph")) << stats.variant;
    }
    {
        // The Coat's checker stays on the tower's UVs; the strands go by the planes.
        const fur::ImportedMesh im =
            fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("scene.glb")));
        fur::Preset preset = triplanar("leopard", 8.0);
        preset.textures.diffuse = fur::TextureSlot::fromMesh();
        preset.textures.uvOffset = {0.25, 0.5};
        fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
        textures.baseColours = fur::loadBaseColours(im.mesh, fur::baseColoursInUse(im.mesh, preset, {}));
        const double furScale = fur::FurScale{}.resolve(im.mesh);
        load(preset, im.mesh);
        m_renderer->setTextures(textures);
        const fur::FrameParams f =
            furtest::orbitFramed(preset, im.mesh.bounds(), glm::dvec3(im.mesh.up), furScale, 0.6, 0.5);
        fur::FrameStats stats;
        EXPECT_TRUE(furMatchesReference(preset, im.mesh, textures, f, "triplanar-mesh-colour", &stats, 200));
        EXPECT_TRUE(hasFeature(stats, "+mesh-colour")) << stats.variant;
    }
}
