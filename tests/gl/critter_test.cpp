// The project's own character (fur/mesh/critter.hpp) walking, its fur on
// the body alone by default and tiled by real size: the GPU against the
// CPU reference on fur pixels.

#include <furtest/gl_fixture.hpp>

#include <fur/mesh/fur_parts.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/fur_scale.hpp>
#include <fur/sources/sources.hpp>

using furtest::GlTest;

TEST_F(GlTest, TheCritterWalksInFurTiledByRealSizeAsTheReferenceDraws)
{
    const fur::ImportedMesh critter = fur::loadMeshByNameOrFile("critter");
    fur::Preset preset = *fur::findBuiltinPreset("timber-wolf");
    preset.textures.tileSize = 6.0;
    load(preset, critter.mesh);
    const fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    const int walk = *critter.rig.findClip("Walk");
    for (const double time : {0.1, 0.6}) {
        SCOPED_TRACE(time);
        const fur::Pose pose = critter.rig.pose(walk, time);
        const std::vector<std::uint32_t> bare = fur::defaultBareParts(critter.mesh);
        const double furScale = fur::defaultFurScale(critter.mesh).resolve(critter.mesh, bare);
        fur::FrameParams f = furtest::orbitFramed(preset, fur::furredBounds(critter.mesh, bare, pose),
                                                  glm::dvec3(critter.mesh.up), furScale, 0.8, 0.35);
        f.pose = pose;
        f.timeSeconds = time;
        f.bareParts = bare;
        fur::FrameStats stats;
        EXPECT_TRUE(furMatchesReference(preset, critter.mesh, textures, f,
                                        "critter-walk-" + std::to_string(int(time * 10)), &stats));
        for (const char* feature : {"+skin", "+tile-by-size"})
            EXPECT_NE(stats.variant.find(feature), std::string::npos) << stats.variant;
    }
}
