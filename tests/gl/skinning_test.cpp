// Skinned, morphed and animated glTF meshes on the GPU (shaders/modules/deformation.glsl's FUR_SKIN
// and FUR_MORPH) against the CPU reference's own skinning in double, and
// what a pose must not cost: no mesh upload, no skinning code for a static
// mesh.

#include <furtest/gl_fixture.hpp>
#include <furtest/gltf_writer.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/image/image_metrics.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/posed_frame.hpp>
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
    return furtest::posedOrbitFramed(preset, im.mesh, pose, time, yaw, pitch);
}

class Skinning : public GlTest {
protected:
    double compare(const fur::Preset& preset, const fur::Mesh& mesh, const fur::FrameParams& f,
                   const std::string& name, fur::FrameStats* stats = nullptr)
    {
        return compareWithReference(preset, mesh, f, name, stats);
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
    EXPECT_EQ(fur::uploadCounts(*m_renderer).meshes, 1);
    // The same mesh handed again (as the editor does each frame) uploads nothing.
    m_renderer->setMesh(im.mesh);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).meshes, 1);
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

namespace {

// A 1 x 1 quad in x, y facing +Z, moved at 1 m/s along +X by a LINEAR clip
// ("Slide", 0 to 2 m over 2 s): a surface with a velocity known by hand.
fur::ImportedMesh slidingQuad(const furtest::TempDir& dir)
{
    furtest::Gltf g;
    std::vector<float> positions, normals, uvs;
    std::vector<std::uint16_t> indices;
    const int n = 9;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            positions.insert(positions.end(), {float(i) / (n - 1) - 0.5f, float(j) / (n - 1) - 0.5f, 0.0f});
            normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
            uvs.insert(uvs.end(), {float(i) / (n - 1), float(j) / (n - 1)});
        }
    for (int j = 0; j + 1 < n; ++j)
        for (int i = 0; i + 1 < n; ++i) {
            const auto at = [&](int ii, int jj) { return std::uint16_t(jj * n + ii); };
            indices.insert(indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                           at(i + 1, j + 1), at(i, j + 1)});
        }
    g.meshNode({{"attributes",
                 {{"POSITION", g.floats(positions, "VEC3", 3)},
                  {"NORMAL", g.floats(normals, "VEC3", 3)},
                  {"TEXCOORD_0", g.floats(uvs, "VEC2", 2)}}},
                {"indices", g.indices(indices, furtest::kUShort)}},
               {{"name", "Sled"}});
    const int times = g.floats({0, 2}, "SCALAR", 1);
    const int values = g.floats({0, 0, 0, 2, 0, 0}, "VEC3", 3);
    g.push("animations",
           {{"name", "Slide"},
            {"samplers", {{{"input", times}, {"output", values}}}},
            {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}});
    return fur::importGltf(g.write(dir.file("sled.gltf")));
}

// The mean x of the pixels that differ from the background.
double centroidX(const fur::Image& image, const glm::dvec4& background)
{
    double sum = 0.0, count = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (std::abs(image.at(x, y, 0) - background.r) + std::abs(image.at(x, y, 1) - background.g) >
                0.02) {
                sum += x;
                count += 1.0;
            }
    return count > 0.0 ? sum / count : 0.0;
}

} // namespace

TEST_F(Skinning, StrandsLagBehindTheSurfacesMotion)
{
    const fur::ImportedMesh im = slidingQuad(m_dir);
    // Long, stiffness 1 fur so the lag shows; no wind.
    fur::Preset preset = scaledPreset("timber-wolf", 1.0);
    preset.wind.waveScale = 0.0;
    preset.wind.stiffness = 1.0;
    const double t = 1.0; // the quad at x = 1, moving +X at 1 m/s
    fur::FrameParams f;
    f.camera.eye = {1.0, 0.0, 4.0};
    f.camera.target = {1.0, 0.0, 0.0};
    f.camera.up = {0.0, 1.0, 0.0};
    fur::fitClipPlanes(f.camera, fur::Bounds{{-1.0, -2.0, -2.0}, {3.0, 2.0, 2.0}});
    f.timeSeconds = t;
    load(preset, im.mesh);
    fur::poseFrame(f, im.rig, 0, t, preset);
    EXPECT_TRUE(f.pastPose.empty()); // the preset's motion is off
    const fur::Image still = render(f, 200, 200);

    // Lag 0.15 s: at 1 unit a second (the fur scale is 1) a bend of 0.15
    // against the motion, towards -X, within the 10-unit limit.
    preset.motion.strength = 0.15;
    load(preset, im.mesh);
    fur::poseFrame(f, im.rig, 0, t, preset);
    ASSERT_FALSE(f.pastPose.empty());
    fur::FrameStats stats;
    const fur::Image lagging = render(f, 200, 200, &stats);
    EXPECT_NE(stats.variant.find("+motion"), std::string::npos) << stats.variant;
    const double shift = centroidX(lagging, f.background) - centroidX(still, f.background);
    std::cout << "[ motion   ] the fur's centroid moved " << shift << " px\n";
    EXPECT_LT(shift, -1.0);
    // The same frame twice is the same image: no state carried over.
    EXPECT_EQ(furtest::maxAbsDifference(lagging, render(f, 200, 200)), 0.0);
    // And it is the reference's, lit and unlit.
    EXPECT_GE(compare(preset, im.mesh, f, "motion-sled"), fur::kReferenceMatchDb);
}

TEST_F(Skinning, MotionBendOnTheBendingCylinderMatchesTheReference)
{
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    for (const char* id : {"leopard", "silky-fur"}) {
        fur::Preset preset = scaledPreset(id, 2.0);
        preset.motion.strength = 0.02;
        preset.motion.maxBend = 4.0; // the tip moves fast: the limit decides there
        load(preset, im.mesh);
        for (const double t : {0.5, 1.4}) {
            SCOPED_TRACE(std::string(id) + " t = " + std::to_string(t));
            fur::FrameParams f = framed(preset, im, im.rig.pose(0, t), t, 0.6);
            fur::poseFrame(f, im.rig, 0, t, preset);
            fur::FrameStats stats;
            EXPECT_GE(
                compare(preset, im.mesh, f, std::string("motion-") + id + "-" + std::to_string(t), &stats),
                fur::kReferenceMatchDb);
            EXPECT_NE(stats.variant.find("+motion"), std::string::npos);
        }
    }
}
