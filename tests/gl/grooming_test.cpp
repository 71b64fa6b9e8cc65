// Grooming on the GPU (shaders/modules/groom.glsl's FUR_GROOM: the direction map, gravity,
// the strand integrated so it keeps its length) against the CPU reference's
// own strand geometry, with each part on its own and with the wind, the
// hair shading, grouped shells and a skinned, animated mesh; and what a
// preset without grooming pays: nothing.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_meshes.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_metrics.hpp>
#include <fur/mesh/gltf_import.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/posed_frame.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdlib>
#include <iostream>
#include <map>

using furtest::GlTest;

namespace {

fur::TextureSlot directionGenerator(const std::string& name, std::map<std::string, double> numbers = {})
{
    return fur::TextureSlot::fromGenerator({name, 5, 128, std::move(numbers), {}});
}

class Grooming : public GlTest {
protected:
    // What a fresh renderer given `textures` whole draws (the box, 200 x 150).
    static fur::Image drawnWhole(const fur::Preset& preset, const fur::MaterialTextures& textures,
                                 const fur::FrameParams& f)
    {
        fur::Renderer fresh;
        fresh.setPreset(preset);
        fresh.setMesh(fur::makeRoundedBox());
        fresh.setTextures(textures);
        fur::OffscreenFramebuffer target(200, 150);
        fresh.render(f, {target.framebuffer(), 0, 0, 200, 150});
        return target.read();
    }
    // The preset loaded on the mesh, then the GPU against the reference.
    double compare(const fur::Preset& preset, const fur::Mesh& mesh, const fur::FrameParams& f,
                   const std::string& name, fur::FrameStats* stats = nullptr)
    {
        load(preset, mesh);
        return compareWithReference(preset, mesh, f, "groom-" + name, stats);
    }
    furtest::TempDir m_dir;
};

} // namespace

TEST_F(Grooming, ACombedLeopardMatchesTheReferenceAndDiffersFromAnUncombedOne)
{
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.textures.direction = directionGenerator("combed", {{"angle", 30.0}});
    preset.groom.strength = 0.9;
    const fur::Mesh box = fur::makeRoundedBox();
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::FrameStats stats;
    EXPECT_GE(compare(preset, box, f, "combed", &stats), fur::kReferenceMatchDb);
    EXPECT_NE(stats.variant.find("+groom"), std::string::npos);
    // The reference without the comb: the bend must show.
    fur::Preset straight = preset;
    straight.groom.strength = 0.0;
    const fur::Image gpu = render(f, 256, 256);
    const double uncombed =
        fur::compareImages(gpu, fur::renderReference(straight, box,
                                                     fur::loadMaterialTextures(straight.textures, ""), f, 256,
                                                     256))
            .psnr;
    std::cout << "[ psnr     ] against the uncombed reference: " << uncombed << " dB\n";
    EXPECT_LT(uncombed, 35.0);
    // Profile 3 (the bend late, near the tips) and grouped shells.
    preset.groom.profile = 3.0;
    EXPECT_GE(compare(preset, box, f, "combed-profile-3"), fur::kReferenceMatchDb);
    fur::FrameParams grouped = f;
    grouped.shellCount = 6;
    EXPECT_GE(compare(preset, box, grouped, "combed-grouped"), fur::kReferenceMatchDb);
}

TEST_F(Grooming, ASwirlUnderTheHairModelLightsTheBentStrandsAsTheReferenceDoes)
{
    fur::Preset preset = *fur::findBuiltinPreset("silky-fur");
    preset.textures.direction = directionGenerator("swirl", {{"scale", 4.0}});
    preset.groom.strength = 1.0;
    preset.groom.profile = 0.5;
    const fur::Mesh sphere = fur::makeUvSphere();
    for (const fur::ReferenceView& view : fur::kReferenceViews) {
        SCOPED_TRACE(view.name);
        EXPECT_GE(compare(preset, sphere, fur::referenceViewFrame(view), std::string("swirl-") + view.name),
                  fur::kReferenceMatchDb);
    }
}

TEST_F(Grooming, GravityHangsTheWolfsFurInTheWorldAsTheModelTurnsInTheWind)
{
    fur::Preset preset = *fur::findBuiltinPreset("timber-wolf");
    preset.groom.gravity = 0.85;
    const fur::Mesh sphere = fur::makeUvSphere();
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    for (const double yaw : {0.0, 1.3}) {
        SCOPED_TRACE(yaw);
        f.model = fur::turntable(yaw);
        f.timeSeconds = 0.37 + yaw;
        EXPECT_GE(compare(preset, sphere, f, "gravity-" + std::to_string(int(yaw * 10))),
                  fur::kReferenceMatchDb);
    }
    // Tipped onto its side: gravity stays the world's, so the image is not
    // the upright one turned.
    f.model = glm::rotate(glm::dmat4(1.0), 1.2, glm::dvec3(1.0, 0.0, 0.0));
    EXPECT_GE(compare(preset, sphere, f, "gravity-tipped"), fur::kReferenceMatchDb);
    // And a gravity of its own, sideways, with a comb.
    preset.groom.gravityDirection = {1.0, 0.0, 0.0};
    preset.textures.direction = directionGenerator("parting", {{"axis", 1.0}});
    preset.groom.strength = 0.6;
    EXPECT_GE(compare(preset, sphere, f, "gravity-sideways-parting"), fur::kReferenceMatchDb);
}

TEST_F(Grooming, ASkinnedAnimatedMeshCarriesItsCombAndHangsAsItMoves)
{
    // The bending tube: its tangents are skinned with it (deformation.glsl's
    // palette rows), gravity is the world's down (-Y, glTF's up reversed).
    const fur::ImportedMesh im = fur::importGltf(furtest::writeBendingCylinder(m_dir.file("tube.gltf")));
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.shells.thickness *= 0.02; // the demo's fur on a 2 m tube
    preset.wind.waveScale *= 0.02;
    preset.textures.direction = directionGenerator("combed", {{"angle", 90.0}});
    preset.groom.strength = 0.8;
    preset.groom.gravity = 0.5;
    for (const double time : {0.0, 0.6, 1.3}) {
        SCOPED_TRACE(time);
        const fur::Pose pose = im.rig.pose(0, time);
        const fur::FrameParams f = furtest::posedOrbitFramed(preset, im.mesh, pose, time, 0.7, 0.3);
        fur::FrameStats stats;
        EXPECT_GE(compare(preset, im.mesh, f, "skinned-" + std::to_string(int(time * 10)), &stats),
                  fur::kReferenceMatchDb);
        EXPECT_NE(stats.variant.find("+skin"), std::string::npos);
        EXPECT_NE(stats.variant.find("+groom"), std::string::npos);
    }
}

TEST_F(Grooming, APresetThatGroomsNothingDrawsTheUngroomedImageWithoutTheVariant)
{
    // A comb strength without a direction map, and no gravity: nothing bends.
    fur::Preset preset = *fur::findBuiltinPreset("cow");
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    load(preset);
    const fur::Image plain = render(f, 160, 120);
    preset.groom.strength = 1.0;
    load(preset);
    fur::FrameStats stats;
    const fur::Image combedWithoutMap = render(f, 160, 120, &stats);
    EXPECT_EQ(stats.variant.find("+groom"), std::string::npos);
    EXPECT_EQ(furtest::maxAbsDifference(plain, combedWithoutMap), 0.0);
    // A flat map (every texel 0.5, 0.5): the variant, and the same image
    // within the rounding of the integration (the strand's midpoint sum of
    // unit normals is the normal times the length, up to float rounding).
    preset.textures.direction = directionGenerator("combed", {{"magnitude", 0.0}, {"jitter", 0.0}});
    load(preset);
    const fur::Image flat = render(f, 160, 120, &stats);
    EXPECT_NE(stats.variant.find("+groom"), std::string::npos);
    EXPECT_GE(fur::compareImages(flat, plain).psnr, 50.0);
}

TEST_F(Grooming, APaintedRectangleGoesUpAloneAndDrawsAsTheWholeMapWould)
{
    // A float map (as the brush paints), 64 x 64, combed towards +u.
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.groom.strength = 1.0;
    fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    textures.direction = fur::Image(64, 64, 2);
    for (std::size_t i = 0; i < textures.direction.pixels.size(); i += 2) {
        textures.direction.pixels[i] = 0.8f;
        textures.direction.pixels[i + 1] = 0.5f;
    }
    textures.direction.highDynamicRange = true;
    load(preset);
    m_renderer->setTextures(textures);
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    const fur::Image before = render(f, 200, 150);
    // Paint a rectangle towards +v, as a stroke would.
    fur::Image painted = textures.direction;
    for (int y = 10; y < 40; ++y)
        for (int x = 20; x < 52; ++x) {
            painted.at(x, y, 0) = 0.5f;
            painted.at(x, y, 1) = 0.95f;
        }
    const fur::UploadCounts counts = fur::uploadCounts(*m_renderer);
    ASSERT_TRUE(
        m_renderer->updatePaintedMap(fur::Renderer::PaintableMap::Direction, painted, 20, 10, 32, 30));
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, counts.textures); // no whole upload
    EXPECT_EQ(fur::uploadCounts(*m_renderer).regions, counts.regions + 1);
    const fur::Image afterRegion = render(f, 200, 150);
    EXPECT_GT(furtest::maxAbsDifference(afterRegion, before), 0.1);
    // The same map handed over whole: nothing more goes up, the same image.
    fur::MaterialTextures again = textures;
    again.direction = painted;
    m_renderer->setTextures(again);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, counts.textures);
    // A renderer given the painted map whole draws the same pixels.
    EXPECT_EQ(furtest::maxAbsDifference(drawnWhole(preset, again, f), afterRegion), 0.0);
    // A map of another size is not written in place.
    EXPECT_FALSE(m_renderer->updatePaintedMap(fur::Renderer::PaintableMap::Direction, fur::Image(32, 32, 2),
                                              0, 0, 8, 8));
    EXPECT_FALSE(m_renderer->updatePaintedMap(fur::Renderer::PaintableMap::Direction, painted, 60, 60, 8, 8));
    // Nor one of another precision: the texture holds floats, not bytes.
    fur::Image eightBit = painted;
    eightBit.highDynamicRange = false;
    EXPECT_FALSE(m_renderer->updatePaintedMap(fur::Renderer::PaintableMap::Direction, eightBit, 0, 0, 8, 8));
}

TEST_F(Grooming, APaintedLengthMapIsReadWithTheMeshUvsAndMatchesTheReference)
{
    // A ramp along u, 0.2 at the left edge to 1 at the right: with the
    // preset's tiling of 3 the tiled reading repeats it three times across
    // the box, the mesh reading runs it once.
    fur::Image ramp(64, 8, 1);
    for (int y = 0; y < ramp.height; ++y)
        for (int x = 0; x < ramp.width; ++x)
            ramp.at(x, y, 0) = float(0.2 + 0.8 * (x + 0.5) / ramp.width);
    const std::string file = m_dir.file("painted-length.png");
    fur::writePng16(ramp, file);
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.textures.length = fur::TextureSlot::fromFile(file);
    preset.textures.uvScale = {3.0, 3.0};
    preset.length.source = fur::LengthSource::Texture;
    preset.length.mapSpace = fur::LengthMapSpace::Mesh;
    const fur::Mesh box = fur::makeRoundedBox();
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[1]);
    fur::FrameStats stats;
    EXPECT_GE(compare(preset, box, f, "length-mesh-uv", &stats), fur::kReferenceMatchDb);
    EXPECT_NE(stats.variant.find("length-map(mesh-uv)"), std::string::npos) << stats.variant;
    const fur::Image meshUv = render(f, 256, 256);
    // The tiled reading is another image, and matches its own reference.
    preset.length.mapSpace = fur::LengthMapSpace::Tiled;
    EXPECT_GE(compare(preset, box, f, "length-tiled", &stats), fur::kReferenceMatchDb);
    EXPECT_EQ(stats.variant.find("mesh-uv"), std::string::npos) << stats.variant;
    EXPECT_LT(fur::compareImages(meshUv, render(f, 256, 256)).psnr, 35.0);
}

TEST_F(Grooming, APaintedLengthRectangleGoesUpInPlaceAndMovesTheBound)
{
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    preset.length.source = fur::LengthSource::Texture;
    preset.length.mapSpace = fur::LengthMapSpace::Mesh;
    fur::Image half(64, 64, 1);
    std::fill(half.pixels.begin(), half.pixels.end(), 0.5f);
    preset.textures.length = fur::TextureSlot::fromFile(m_dir.file("half-length.png"));
    fur::writePng16(half, preset.textures.length.file);
    load(preset);
    fur::MaterialTextures textures = fur::loadMaterialTextures(preset.textures, "");
    ASSERT_EQ(textures.length.width, 64);
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    const fur::Image before = render(f, 200, 150);
    const double reachBefore = m_renderer->furBounds().size().x;
    fur::Image painted = textures.length;
    for (int y = 0; y < 64; ++y)
        for (int x = 16; x < 48; ++x)
            painted.at(x, y, 0) = 1.0f; // lengthened to full
    const fur::UploadCounts counts = fur::uploadCounts(*m_renderer);
    ASSERT_TRUE(m_renderer->updatePaintedMap(fur::Renderer::PaintableMap::Length, painted, 16, 0, 32, 64));
    EXPECT_EQ(fur::uploadCounts(*m_renderer).textures, counts.textures);
    EXPECT_EQ(fur::uploadCounts(*m_renderer).regions, counts.regions + 1);
    const fur::Image afterRegion = render(f, 200, 150);
    EXPECT_GT(furtest::maxAbsDifference(afterRegion, before), 0.1);
    // The longer fur reaches further: the bound the shell plan culls with follows.
    EXPECT_GT(m_renderer->furBounds().size().x, reachBefore);
    // The same pixels as a renderer handed the painted map whole.
    fur::MaterialTextures again = textures;
    again.length = painted;
    EXPECT_EQ(furtest::maxAbsDifference(drawnWhole(preset, again, f), afterRegion), 0.0);
    EXPECT_FALSE(m_renderer->updatePaintedMap(fur::Renderer::PaintableMap::Length, fur::Image(64, 64, 2), 0,
                                              0, 8, 8)); // a direction-sized map is not a length map
}

TEST_F(Grooming, ANeutralTexelFromAFileIsNoBendEvenStraightAgainstGravity)
{
    // The box's top points straight against the mesh's down: there the
    // least tilt decides where the fur falls. 8-bit 128 and 16-bit 32768
    // are not 0.5; both must draw as 0.5 exactly does.
    fur::Preset preset = *fur::findBuiltinPreset("timber-wolf");
    preset.groom.strength = 1.0;
    preset.groom.gravity = 0.8;
    preset.textures.direction = fur::TextureSlot::fromFile("neutral.png"); // the images are handed over
    fur::TextureSettings undirected = preset.textures;
    undirected.direction = {};
    fur::MaterialTextures textures = fur::loadMaterialTextures(undirected, "");
    const auto filled = [](float v) {
        fur::Image map(64, 64, 2);
        std::fill(map.pixels.begin(), map.pixels.end(), v);
        map.highDynamicRange = true;
        return map;
    };
    fur::Preset withoutMap = preset;
    withoutMap.textures.direction = {};
    load(withoutMap);
    const fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    const fur::Image exact = [&] {
        textures.direction = filled(0.5f);
        m_renderer->setPreset(preset);
        m_renderer->setTextures(textures);
        return render(f, 200, 150);
    }();
    for (const float stored : {128.0f / 255.0f, 127.0f / 255.0f, 32768.0f / 65535.0f, 32767.0f / 65535.0f}) {
        textures.direction = filled(stored);
        m_renderer->setTextures(textures);
        EXPECT_EQ(furtest::maxAbsDifference(render(f, 200, 150), exact), 0.0) << stored;
    }
    // Two 8-bit steps off is a bend, and the reference draws what the GPU does.
    textures.direction = filled(130.0f / 255.0f);
    m_renderer->setTextures(textures);
    const fur::Image bent = render(f, 256, 256);
    EXPECT_GT(furtest::maxAbsDifference(render(f, 200, 150), exact), 0.05);
    const double psnr =
        fur::compareImages(bent, fur::renderReference(preset, fur::makeRoundedBox(), textures, f, 256, 256))
            .psnr;
    std::cout << "[ psnr     ] groom-two-steps-off-neutral: " << psnr << " dB\n";
    EXPECT_GE(psnr, fur::kReferenceMatchDb);
}
