// The fur shader's variants (core/src/render/gl/shell_programs.hpp): one
// table gives every feature its key bits, its name and its #define; a
// combination the shaders cannot build is refused naming it, before any
// compile; and every combination the built-in presets draw on the mesh
// kinds and stages the project knows compiles and draws.

#include "render/gl/shell_programs.hpp"

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/base/error.hpp>
#include <fur/lighting/stage.hpp>
#include <fur/mesh/deformation.hpp>
#include <fur/mesh/fur_parts.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/render/posed_frame.hpp>

#include <gmock/gmock.h>

#include <iostream>
#include <set>

using furtest::GlTest;
using testing::HasSubstr;

namespace {

struct NamedFeature {
    std::string member;
    std::string define;
    fur::gl::ShellFeatures alone; // this feature on (a count at 1), nothing else
};

std::vector<NamedFeature> everyFeatureAlone()
{
    std::vector<NamedFeature> all;
#define FUR_TEST_FEATURE(member, type, bits, name, define, show)                                             \
    {                                                                                                        \
        fur::gl::ShellFeatures f;                                                                            \
        f.member = type(1);                                                                                  \
        all.push_back({#member, define, f});                                                                 \
    }
    FUR_SHELL_FEATURES(FUR_TEST_FEATURE)
#undef FUR_TEST_FEATURE
    return all;
}

} // namespace

TEST(ShaderVariants, EveryFeatureHasKeyBitsOfItsOwnAndItsDefine)
{
    const std::vector<NamedFeature> all = everyFeatureAlone();
    ASSERT_GE(all.size(), 27u);
    std::set<std::uint64_t> keys{fur::gl::ShellFeatures{}.key()};
    for (const NamedFeature& f : all) {
        SCOPED_TRACE(f.member);
        EXPECT_TRUE(keys.insert(f.alone.key()).second) << "a key another feature has";
    }
    // The define of each shows with it (lights count with lit, not alone).
    for (const NamedFeature& f : all) {
        if (f.member == "lights")
            continue;
        SCOPED_TRACE(f.member);
        const std::vector<std::string> defines = f.alone.defines();
        EXPECT_TRUE(std::any_of(defines.begin(), defines.end(),
                                [&](const std::string& d) { return d.rfind(f.define, 0) == 0; }));
    }
    fur::gl::ShellFeatures lit;
    lit.shells = lit.lit = true;
    lit.lights = 3;
    EXPECT_EQ(lit.describe(), "shells+lit3");
    EXPECT_EQ(lit.defines(), (std::vector<std::string>{"FUR_SHELLS", "FUR_LIT", "FUR_LIGHTS 3"}));
    lit.lights = 0;
    EXPECT_EQ(lit.describe(), "shells+lit0");
    fur::gl::ShellFeatures stack;
    stack.shells = stack.prefiltered = true;
    stack.stackedLayers = 3;
    EXPECT_EQ(stack.describe(), "shells+prefiltered-stack3");
    stack.lengthTexture = stack.lengthMeshUv = true;
    EXPECT_THAT(stack.describe(), HasSubstr("+length-map(mesh-uv)+"));
}

TEST(ShaderVariants, ACombinationTheShadersCannotBuildIsNamed)
{
    fur::gl::ShellFeatures f;
    f.shells = f.fins = true;
    EXPECT_EQ(f.invalidReason(), "");
    // The one renderer.cpp used to keep out by a single line (the old
    // fur.vert declared uModelLinear twice with it, unlit): a fin stands on
    // an edge, seen from the side, and is never clipped as hidden.
    f.hiddenShellCull = true;
    EXPECT_THAT(f.invalidReason(), HasSubstr("fins with"));
    fur::gl::ShellFeatures lights;
    lights.shells = true;
    lights.lights = 2;
    EXPECT_THAT(lights.invalidReason(), HasSubstr("unlit"));
    lights.lit = true;
    lights.lights = 7;
    EXPECT_THAT(lights.invalidReason(), HasSubstr("more lights"));
    fur::gl::ShellFeatures stacked;
    stacked.shells = true;
    stacked.stackedLayers = 300;
    EXPECT_THAT(stacked.invalidReason(), HasSubstr("does not fit its 8 bits"));
}

class ShaderVariantsGl : public GlTest {};

TEST_F(ShaderVariantsGl, AnInvalidCombinationIsRefusedBeforeItCompiles)
{
    fur::gl::ShellPrograms programs;
    fur::gl::ShellFeatures f;
    f.shells = f.fins = f.hiddenShellCull = true;
    try {
        programs.get(f);
        FAIL() << "an invalid combination compiled";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("[shells+fins+hidden-cull]"));
        EXPECT_THAT(e.what(), HasSubstr("not a combination the shaders build"));
    }
    f.hiddenShellCull = false;
    EXPECT_NE(programs.get(f).program.id(), 0u);
}

// Every built-in preset on each mesh kind (a closed static box, a skinned
// tube with the motion bend projected triplanar, morph targets, a bare textured part with the
// fur coloured by its material and tiled by real size; lit presets self-shadowed on the tube
// and the tower) under stages of 0, the default's and 4
// lights, at the authored count, more (correction), fewer (groups),
// prefiltered and stacked: each frame draws, each variant valid.
TEST_F(ShaderVariantsGl, EveryCombinationTheBuiltInsDrawCompiles)
{
    furtest::TempDir dir;
    struct MeshKind {
        std::string name;
        fur::ImportedMesh im;
        fur::Pose pose, pastPose;
        std::vector<std::string> furOff;
        bool meshColour = false;
        double tileSize = 0.0; // tiling by real size
        fur::TextureProjection projection = fur::TextureProjection::Uv;
    };
    std::vector<MeshKind> kinds(4);
    kinds[0].name = "box";
    kinds[0].im.mesh = fur::makeRoundedBox();
    kinds[1].name = "tube";
    kinds[1].im = fur::importGltf(furtest::writeBendingCylinder(dir.file("tube.gltf")));
    const int bend = *kinds[1].im.rig.findClip("Bend");
    kinds[1].pose = kinds[1].im.rig.pose(bend, 1.0);
    kinds[1].pastPose = kinds[1].im.rig.pose(bend, 1.0 - fur::kMotionSampleSeconds);
    kinds[1].tileSize = 0.25; // mesh units at fur scale 1: the tube's 0.3 radius about 7 repeats around
    kinds[1].projection = fur::TextureProjection::Triplanar;
    kinds[2].name = "plane";
    kinds[2].im = fur::importGltf(furtest::writeMorphingPlane(dir.file("plane.gltf")));
    kinds[2].pose = kinds[2].im.rig.pose(0, 0.4);
    kinds[3].name = "tower";
    kinds[3].im = fur::importGltf(furtest::writeTexturedTowerOnGround(dir.file("scene.glb")));
    kinds[3].furOff = {"Floor"};
    kinds[3].meshColour = true;
    kinds[3].tileSize = 20.0; // the tower's islands of three densities, by real size

    fur::Stage dark = fur::defaultStage();
    dark.lights.clear();
    fur::Stage bright = fur::defaultStage();
    while (int(bright.lights.size()) < fur::kMaxStageLights)
        bright.lights.push_back(bright.lights.front());
    bright.lights[1].shadows = true; // the body's shadow map, with light through the fur where it is on
    bright.shadowMapSize = 256;
    const fur::Stage stages[] = {fur::defaultStage(), dark, bright};

    std::set<std::string> variants;
    int frames = 0;
    for (const fur::BuiltinPreset& builtin : fur::builtinPresets()) {
        fur::Preset preset = fur::parsePreset(builtin.json, builtin.id);
        for (MeshKind& kind : kinds) {
            fur::Preset p = preset;
            p.motion.strength = kind.pose.palette.empty() ? 0.0 : 0.05;
            if (kind.meshColour)
                p.textures.diffuse = fur::TextureSlot::fromMesh();
            p.textures.tileSize = kind.tileSize;
            p.textures.projection = kind.projection;
            // Light through the fur on the skinned triplanar tube and the tower by real size.
            if (&kind == &kinds[1] || &kind == &kinds[3])
                p.shading.selfShadow = 0.7;
            load(p, kind.im.mesh);
            for (const fur::Stage& stage : stages) {
                if (!p.shading.lit() && &stage != &stages[0])
                    continue; // an unlit preset draws alike under every stage
                for (int choice = 0; choice < 5; ++choice) {
                    const int n = p.shells.layers;
                    fur::FrameParams f =
                        furtest::orbitFramed(p, fur::DeformationBounds(kind.im.mesh).at(kind.pose),
                                             glm::dvec3(kind.im.mesh.up), 1.0, 0.6, 0.35);
                    f.pose = kind.pose;
                    f.pastPose = kind.pastPose;
                    f.stage = stage;
                    f.timeSeconds = 0.3;
                    if (!kind.furOff.empty())
                        f.bareParts = fur::bareParts(kind.im.mesh, {}, kind.furOff);
                    f.shellCount = choice == 0 ? 0 : choice == 1 ? std::min(2 * n, 256) : std::max(n / 2, 1);
                    f.prefiltered = choice >= 3;
                    f.prefilteredStack = choice == 4;
                    const std::string what = builtin.id + " on " + kind.name + ", " +
                                             std::to_string(stage.lights.size()) + " lights, choice " +
                                             std::to_string(choice);
                    SCOPED_TRACE(what);
                    fur::FrameStats stats;
                    ASSERT_NO_THROW(render(f, 48, 48, &stats));
                    ++frames;
                    variants.insert(stats.variant);
                }
            }
        }
    }
    std::cout << "[ variants ] " << frames << " frames drew " << variants.size() << " shell variants\n";
    for (const char* feature : {"+skin", "+morph", "+motion", "+mesh-colour", "+lit0", "+lit4", "+groups",
                                "+correction", "+prefiltered", "-stack", "+fins", "+strand-shape",
                                "+hidden-cull", "+tile-by-size", "+triplanar", "+self-shadow", "+shadow-map"})
        EXPECT_TRUE(std::any_of(variants.begin(), variants.end(),
                                [&](const std::string& v) { return v.find(feature) != std::string::npos; }))
            << feature << " never drawn: the sweep misses a kind of frame";
}
