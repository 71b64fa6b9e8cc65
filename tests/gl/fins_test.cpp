// Fins on the GPU (fins.vert/fur.frag's FUR_FINS, gl/gpu_fins.cpp) against
// the CPU reference's own fins: on the box lit and unlit, groomed, on a
// skinned mesh in a pose, on furred parts only and per material; where
// they show (near the silhouette only); and what a preset without fins
// pays (no pass, no upload, the same variant).

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_metrics.hpp>
#include <fur/material/base_colours.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/render/posed_frame.hpp>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <iostream>

using furtest::GlTest;

namespace {

class Fins : public GlTest {
protected:
    double compare(const fur::Preset& preset, const fur::Mesh& mesh, const fur::FrameParams& f,
                   const std::string& name, fur::FrameStats* stats = nullptr)
    {
        load(preset, mesh);
        return compareWithReference(preset, mesh, f, "fins-" + name, stats);
    }

    furtest::TempDir m_dir;
};

fur::Preset withFins(const char* id, double strength = 0.8, double fade = 4.0)
{
    fur::Preset p = *fur::findBuiltinPreset(id);
    p.fins = {strength, fade};
    return p;
}

} // namespace

TEST_F(Fins, OnTheBoxTheyMatchTheReferenceInOneDraw)
{
    const fur::Mesh box = fur::makeRoundedBox();
    fur::Preset groomed = withFins("silky-fur");
    groomed.groom.gravity = 0.5;
    const std::pair<const char*, fur::Preset> cases[] = {{"leopard", withFins("leopard")},
                                                         {"shaggy", *fur::findBuiltinPreset("shaggy-fur")},
                                                         {"silky-groomed", groomed}};
    for (const auto& [name, preset] : cases)
        for (const int view : {1, 2}) {
            SCOPED_TRACE(std::string(name) + " view " + std::to_string(view));
            fur::FrameStats stats;
            EXPECT_GE(compare(preset, box, fur::referenceViewFrame(fur::kReferenceViews[view]),
                              std::string(name) + "-" + std::to_string(view), &stats),
                      fur::kReferenceMatchDb);
            EXPECT_EQ(stats.finDrawCalls, 1);
            EXPECT_NE(stats.variant.find("+fins"), std::string::npos) << stats.variant;
        }
}

TEST_F(Fins, TheyFollowASkinnedMeshsPoseAsTheReferenceDoes)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    fur::Preset preset = withFins("leopard", 1.0);
    preset.shells.thickness *= 2.0 / 50.0; // a tube 2 tall, not the demo's box 50 wide
    preset.wind.waveScale *= 2.0 / 50.0;
    const fur::Pose pose = im.rig.pose(*im.rig.findClip("Bend"), 0.8);
    const fur::FrameParams f = furtest::posedOrbitFramed(preset, im.mesh, pose, 0.8, 0.6, 0.35);
    fur::FrameStats stats;
    EXPECT_GE(compare(preset, im.mesh, f, "skinned", &stats), fur::kReferenceMatchDb);
    EXPECT_EQ(stats.finDrawCalls, 1);
    // Posed, not as stored: the fins of the rest pose are another image.
    const fur::Image posed = render(f, 256, 256);
    fur::FrameParams rest = f;
    rest.pose = im.rig.pose(-1, 0.0);
    EXPECT_LT(fur::compareImages(posed, render(rest, 256, 256)).psnr, 35.0);
}

TEST_F(Fins, TheyFollowMorphTargetsAndTheMotionBendAsTheReferenceDoes)
{
    // The rippling plane from a low angle (its bumps' outlines), lit by
    // Silky Fur, the strands lagging behind the motion.
    const fur::ImportedMesh im = fur::importGltf(furtest::writeMorphingPlane(m_dir.file("plane.gltf")));
    fur::Preset preset = withFins("silky-fur", 1.0);
    preset.shells.thickness *= 2.0 / 50.0;
    preset.motion = {0.5, 0.2};
    fur::FrameParams f;
    fur::poseFrame(f, im.rig, 0, 0.7, preset);
    ASSERT_FALSE(f.pastPose.empty());
    const fur::FrameParams view = furtest::orbitFramed(preset, fur::DeformationBounds(im.mesh).at(f.pose),
                                                       glm::dvec3(im.mesh.up), 1.0, 0.4, 0.3);
    f.camera = view.camera;
    f.camera.fovYDegrees = 11.0; // the plane fills the frame
    f.timeSeconds = 0.7;
    fur::FrameStats stats;
    EXPECT_GE(compare(preset, im.mesh, f, "morph-motion", &stats), fur::kReferenceMatchDb);
    EXPECT_EQ(stats.finDrawCalls, 1);
    EXPECT_NE(stats.variant.find("+morph"), std::string::npos) << stats.variant;
    EXPECT_NE(stats.variant.find("+motion"), std::string::npos) << stats.variant;
    // The fins are in that image: without them it is another.
    // (Under the stage's light alone, no body shadow: the shadowed bumps'
    // fins, darker, would hide how much of the image they are.)
    for (fur::DirectionalLight& light : f.stage.lights)
        light.shadows = false;
    const fur::Image finned = render(f, 256, 256);
    fur::Preset without = preset;
    without.fins = {};
    m_renderer->setPreset(without);
    const double apart = fur::compareImages(finned, render(f, 256, 256)).psnr;
    std::cout << "[ psnr     ] the morphing plane with fins against without: " << apart << " dB\n";
    EXPECT_LT(apart, 42.0);
}

TEST_F(Fins, OnlyFurredPartsHaveThemEachMaterialInItsOwnDraw)
{
    const fur::ImportedMesh im =
        fur::importGltf(furtest::writeTexturedTowerOnGround(m_dir.file("scene.glb")));
    fur::Preset preset = withFins("leopard", 1.0);
    const fur::FrameParams base = furtest::orbitFramed(preset, im.mesh.bounds(), glm::dvec3(im.mesh.up),
                                                       fur::FurScale{}.resolve(im.mesh), 0.6, 0.5);
    // The floor bare: its edges have no fins.
    fur::FrameParams f = base;
    f.bareParts = fur::bareParts(im.mesh, {}, {"Floor"});
    load(preset, im.mesh);
    fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    textures.baseColours = fur::loadBaseColours(im.mesh, fur::baseColoursInUse(im.mesh, preset, f.bareParts));
    m_renderer->setTextures(textures);
    fur::FrameStats stats;
    const fur::Image gpu = render(f, 200, 200, &stats);
    const double bare =
        fur::compareImages(gpu, fur::renderReference(preset, im.mesh, textures, f, 200, 200)).psnr;
    std::cout << "[ psnr     ] fins on the tower, the floor bare: " << bare << " dB\n";
    EXPECT_GE(bare, fur::kReferenceMatchDb);
    EXPECT_EQ(stats.finDrawCalls, 1);
    // The fins are made once for the mesh and arranged once per choice of parts.
    render(f, 64, 64);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).finMeshes, 1);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).finArrangements, 1);
    render(base, 64, 64);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).finArrangements, 2);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).finMeshes, 1);
    // Another mesh: its own fins, made again.
    m_renderer->setMesh(fur::makeRoundedBox());
    render(fur::referenceViewFrame(fur::kReferenceViews[1]), 64, 64);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).finMeshes, 2);
    // The fur coloured by each part's material: a fin draw per material.
    preset.textures.diffuse = fur::TextureSlot::fromMesh();
    textures = fur::loadMaterialTextures(preset.textures, "");
    textures.baseColours = fur::loadBaseColours(im.mesh, fur::baseColoursInUse(im.mesh, preset, {}));
    load(preset, im.mesh);
    m_renderer->setTextures(textures);
    const fur::Image coloured = render(base, 200, 200, &stats);
    EXPECT_EQ(stats.finDrawCalls, 2);
    const double perMaterial =
        fur::compareImages(coloured, fur::renderReference(preset, im.mesh, textures, base, 200, 200)).psnr;
    std::cout << "[ psnr     ] fins coloured by each material: " << perMaterial << " dB\n";
    EXPECT_GE(perMaterial, fur::kReferenceMatchDb);
}

TEST_F(Fins, TheyShowOnlyNearTheSilhouette)
{
    // A sphere straight ahead: fins change the image in a ring at its
    // outline. Inside 0.6 of its radius on screen the surface faces the
    // view within 37 degrees, (1 - |N.V|)^4 < 0.0016: nothing to see.
    const fur::Mesh sphere = fur::makeUvSphere();
    const fur::Preset without = *fur::findBuiltinPreset("leopard");
    const fur::Preset with = withFins("leopard", 1.0);
    fur::FrameParams f = furtest::orbitFramed(without, sphere.bounds(), glm::dvec3(sphere.up), 1.0, 0.0, 0.0);
    const int size = 256;
    load(without, sphere);
    fur::FrameStats stats;
    const fur::Image plain = render(f, size, size, &stats);
    EXPECT_EQ(stats.finDrawCalls, 0);
    load(with, sphere);
    const fur::Image finned = render(f, size, size);
    const double radiusPx = furtest::sphereRadiusPixels(f, 25.0, size);
    const auto [inside, total] = furtest::centredDifference(finned, plain, 0.6 * radiusPx);
    std::cout << "[ fins     ] difference inside 0.6 of the radius (" << radiusPx << " px): " << inside
              << " of " << total << "\n";
    EXPECT_GT(total, 50.0); // the ring is there
    EXPECT_LT(inside, 0.01 * total);
}

TEST_F(Fins, APresetWithoutThemPaysNothing)
{
    // The demo presets: no fin pass, no fin mesh, the variant of before.
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    for (const char* id : {"leopard", "moss"}) {
        load(*fur::findBuiltinPreset(id));
        fur::FrameStats stats;
        render(f, 128, 128, &stats);
        EXPECT_EQ(stats.finDrawCalls, 0) << id;
        EXPECT_EQ(stats.variant.find("fins"), std::string::npos) << stats.variant;
        EXPECT_EQ(fur::uploadCounts(*m_renderer).finMeshes, 0) << id;
    }
    // Strength 0 is no fins: the same pixels as a preset that never had them.
    const fur::Preset leopard = *fur::findBuiltinPreset("leopard");
    load(leopard);
    const fur::Image before = render(f, 128, 128);
    fur::Preset zero = leopard;
    zero.fins.fade = 9.0;
    m_renderer->setPreset(zero);
    EXPECT_EQ(render(f, 128, 128).pixels, before.pixels);
}
