// Skinned, morphed and animated glTF meshes on the GPU (fur.vert's FUR_SKIN
// and FUR_MORPH) against the CPU reference's own skinning in double, and
// what a pose must not cost: no mesh upload, no skinning code for a static
// mesh.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/shell_plan.hpp>

#include <cstdlib>
#include <iostream>

using furtest::GlTest;

namespace {

// A demo preset with its lengths (made for a box 50 units wide) scaled to
// a mesh about `size` units across, so fur stays fur on a small glTF mesh.
fur::Preset scaledPreset(const std::string& id, double size)
{
    fur::Preset p = *fur::findBuiltinPreset(id);
    const double k = size / 50.0;
    p.shells.thickness *= k;
    p.wind.waveScale *= k;
    p.wind.strength *= k;
    return p;
}

// The orbit camera framing the posed mesh and its fur about its up axis.
fur::FrameParams framed(const fur::Preset& preset, const fur::ImportedMesh& im, const fur::Pose& pose,
                        double time, double yaw, double pitch = 0.35)
{
    fur::FrameParams f;
    f.pose = pose;
    f.timeSeconds = time;
    const fur::Bounds bounds = fur::furBounds(preset, fur::DeformationBounds(im.mesh).at(pose), 1.0);
    fur::OrbitCamera orbit;
    orbit.up = glm::dvec3(im.mesh.up);
    orbit.yaw = yaw;
    orbit.pitch = pitch;
    orbit.frame(bounds, 1.0);
    f.camera = orbit.toCamera(bounds);
    return f;
}

class Skinning : public GlTest {
protected:
    // GPU and reference of one frame; returns the PSNR and saves both when
    // it is under the threshold.
    double compare(const fur::Preset& preset, const fur::Mesh& mesh, const fur::FrameParams& f,
                   const std::string& name, fur::FrameStats* stats = nullptr)
    {
        const fur::Image gpu = render(f, 256, 256, stats);
        const fur::Image cpu =
            fur::renderReference(preset, mesh, fur::loadMaterialTextures(preset.textures, ""), f, 256, 256);
        const double psnr = fur::compareImages(gpu, cpu).psnr;
        std::cout << "[ psnr     ] " << name << ": " << psnr << " dB\n";
        if (psnr < fur::kReferenceMatchDb || std::getenv("FUR_SAVE_TEST_IMAGES")) {
            save(gpu, name + "-gpu");
            save(cpu, name + "-cpu");
        }
        return psnr;
    }

    furtest::TempDir m_dir;
};

} // namespace

TEST_F(Skinning, BendingCylinderMatchesTheReferenceAtThreeTimes)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    for (const char* id : {"leopard", "silky-fur"}) {
        const fur::Preset preset = scaledPreset(id, 2.0);
        load(preset, im.mesh);
        const int bend = *im.rig.findClip("Bend");
        for (const double t : {0.3, 1.0, 1.6}) {
            SCOPED_TRACE(std::string(id) + " t = " + std::to_string(t));
            fur::FrameStats stats;
            const fur::FrameParams f = framed(preset, im, im.rig.pose(bend, t), t, 0.6);
            EXPECT_GE(
                compare(preset, im.mesh, f, std::string("skin-") + id + "-" + std::to_string(t), &stats),
                fur::kReferenceMatchDb);
            EXPECT_NE(stats.variant.find("+skin"), std::string::npos) << stats.variant;
            EXPECT_EQ(stats.variant.find("+morph"), std::string::npos) << stats.variant;
        }
    }
}

TEST_F(Skinning, EveryClipAndEncodingMatchesTheReference)
{
    // Cubic-spline and step clips, the second joint set with quantised
    // weights, and a skin of 302 joints (more than a uniform array holds).
    struct Case {
        const char* name;
        furtest::CylinderOptions options;
        const char* clip;
        double time;
    };
    const Case cases[] = {{"sway", {}, "Sway", 0.5},
                          {"hop", {}, "Hop", 0.7},
                          {"set1-u16", {5123, 5123, true, 0}, "Bend", 0.8},
                          {"302-joints", {5123, 5126, false, 300}, "Bend", 1.2}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const fur::ImportedMesh im = fur::importGltf(
            furtest::writeBendingCylinder(m_dir.file(std::string(c.name) + ".gltf"), c.options));
        const fur::Preset preset = scaledPreset("timber-wolf", 2.0);
        load(preset, im.mesh);
        const fur::FrameParams f =
            framed(preset, im, im.rig.pose(*im.rig.findClip(c.clip), c.time), c.time, 2.2);
        EXPECT_GE(compare(preset, im.mesh, f, std::string("skin-") + c.name), fur::kReferenceMatchDb);
    }
}

TEST_F(Skinning, MorphingPlaneMatchesTheReference)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeMorphingPlane(m_dir.file("plane.gltf")));
    for (const char* id : {"moss", "velvet-plush"}) {
        const fur::Preset preset = scaledPreset(id, 2.0);
        load(preset, im.mesh);
        for (const double t : {-1.0, 0.4, 1.5}) { // -1: the rest pose (the mesh's default weights)
            SCOPED_TRACE(std::string(id) + " t = " + std::to_string(t));
            const fur::Pose pose = t < 0.0 ? im.rig.pose(-1, 0.0) : im.rig.pose(0, t);
            fur::FrameStats stats;
            // From above, where the bumps and their tilted normals show.
            fur::FrameParams f = framed(preset, im, pose, std::max(t, 0.0), 0.4, 0.9);
            f.camera.fovYDegrees = 22.0;
            EXPECT_GE(
                compare(preset, im.mesh, f, std::string("morph-") + id + "-" + std::to_string(t), &stats),
                fur::kReferenceMatchDb);
            EXPECT_NE(stats.variant.find("+morph"), std::string::npos) << stats.variant;
        }
    }
}

TEST_F(Skinning, PosesUploadNoMeshAndMoveTheFur)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    const fur::Preset preset = scaledPreset("leopard", 2.0);
    load(preset, im.mesh);
    const int bend = *im.rig.findClip("Bend");
    const fur::FrameParams rest = framed(preset, im, im.rig.pose(bend, 0.0), 0.0, 0.6);
    const fur::Image first = render(rest);
    for (int i = 1; i <= 5; ++i) {
        fur::FrameParams f = rest;
        f.pose = im.rig.pose(bend, 0.2 * i);
        render(f);
    }
    EXPECT_EQ(m_renderer->uploadCounts().meshes, 1);
    // The same mesh handed again (as the editor does each frame) uploads nothing.
    m_renderer->setMesh(im.mesh);
    EXPECT_EQ(m_renderer->uploadCounts().meshes, 1);
    fur::FrameParams bent = rest;
    bent.pose = im.rig.pose(bend, 1.0);
    const fur::Image bentImage = render(bent);
    EXPECT_GT(furtest::maxAbsDifference(first, bentImage), 0.2);
    // Going back gives back the first image exactly: nothing is carried over.
    EXPECT_EQ(furtest::maxAbsDifference(first, render(rest)), 0.0);
}

TEST_F(Skinning, AStaticMeshOrAnEmptyPoseCompilesNoSkinning)
{
    const fur::ImportedMesh tube = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    const fur::Preset preset = scaledPreset("leopard", 2.0);
    load(preset, tube.mesh);
    fur::FrameStats stats;
    fur::FrameParams f = framed(preset, tube, {}, 0.0, 0.6); // empty pose: drawn as stored
    render(f, 128, 128, &stats);
    EXPECT_EQ(stats.variant.find("+skin"), std::string::npos) << stats.variant;
    // Drawn as stored is the bind pose: the same image as the rest pose's palette.
    const fur::Image stored = render(f, 128, 128);
    f.pose = tube.rig.pose(-1, 0.0);
    EXPECT_LT(furtest::maxAbsDifference(stored, render(f, 128, 128)), 3.0 / 255.0);
    // A pose that does not fit the mesh is refused, naming the counts.
    f.pose.palette.pop_back();
    try {
        render(f, 64, 64);
        ADD_FAILURE() << "no error";
    } catch (const fur::Error& e) {
        EXPECT_NE(std::string(e.what()).find("1 palette transforms"), std::string::npos) << e.what();
    }
}
