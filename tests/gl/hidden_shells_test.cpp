// The shells hidden behind a closed mesh (fur/render/hidden_shells.hpp):
// clipped where the surface turns well away from the eye, at almost no
// change of any frame; never on an open mesh, with the eye inside the fur
// or without the depth test; and the triangles it clips are the ones the
// facing rule names, counted by the clipper's own statistics.

#include <furtest/gl_fixture.hpp>
#include <furtest/test_support.hpp>

#include <fur/image/image_metrics.hpp>
#include <fur/mesh/closed_surface.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/reference/reference_renderer.hpp>
#include <fur/render/camera.hpp>
#include <fur/render/hidden_shells.hpp>

#include <epoxy/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>

using furtest::GlTest;

namespace {

class HiddenShells : public GlTest {
protected:
    // The frame as drawn and with the hidden shells drawn too.
    std::pair<fur::Image, fur::Image> both(const fur::FrameParams& f, int size, fur::FrameStats* clipped,
                                           fur::FrameStats* drawnAll)
    {
        fur::diagnostics(*m_renderer).setShellPassProbe({});
        fur::Image a = render(f, size, size, clipped);
        fur::ShellPassProbe probe;
        probe.drawHiddenShells = true;
        fur::diagnostics(*m_renderer).setShellPassProbe(probe);
        fur::Image b = render(f, size, size, drawnAll);
        fur::diagnostics(*m_renderer).setShellPassProbe({});
        return {std::move(a), std::move(b)};
    }
};

bool clips(const fur::FrameStats& s)
{
    return s.variant.find("+hidden-cull") != std::string::npos;
}

} // namespace

TEST_F(HiddenShells, EveryBuiltInPresetKeepsItsFramesOnTheClosedShapes)
{
    // Every built-in preset on the box in the reference views and far
    // away, on the sphere and the torus from two sides: what the clip takes
    // out lay behind the mesh. Measured here: every frame identical (with
    // one clip facing of 0.5 for every vertex, not allowing for the normals'
    // lean off their faces, at most 1/255 at a few pixels, 90.0 dB the
    // least); a clip of every back face (facing below 0) fails every one of
    // these frames, 32.2 dB the least. The bounds leave room for the
    // clipper's new vertices, which interpolate a little differently.
    const int size = 160;
    double least = 1e9, largest = 0.0; // 1e9: no frame differed
    const fur::Mesh box = fur::makeRoundedBox(), sphere = fur::makeUvSphere(), torus = fur::makeTorus();
    for (const fur::BuiltinPreset& b : fur::builtinPresets()) {
        const fur::Preset preset = *fur::findBuiltinPreset(b.id);
        for (const fur::Mesh* mesh : {&box, &sphere, &torus}) {
            load(preset, *mesh);
            std::vector<fur::FrameParams> frames;
            if (mesh == &box) {
                for (const fur::ReferenceView& v : fur::kReferenceViews)
                    frames.push_back(fur::referenceViewFrame(v));
                fur::FrameParams far = fur::referenceViewFrame(fur::kReferenceViews[1]);
                far.camera.eye *= 6.0; // fur bench's far view
                fur::fitClipPlanes(far.camera, m_renderer->furBounds());
                frames.push_back(far);
            } else {
                for (const auto& [yaw, pitch] : {std::pair{0.6, 0.5}, std::pair{2.5, -0.4}})
                    frames.push_back(
                        furtest::orbitFramed(preset, mesh->bounds(), glm::dvec3(mesh->up), 1.0, yaw, pitch));
            }
            for (std::size_t i = 0; i < frames.size(); ++i) {
                SCOPED_TRACE(b.id +
                             (mesh == &box      ? " box "
                              : mesh == &sphere ? " sphere "
                                                : " torus ") +
                             std::to_string(i));
                fur::FrameStats clipped, drawnAll;
                const auto [cut, all] = both(frames[i], size, &clipped, &drawnAll);
                EXPECT_TRUE(clips(clipped)) << clipped.variant;
                EXPECT_FALSE(clips(drawnAll)) << drawnAll.variant;
                const double psnr = fur::compareImages(cut, all).psnr;
                const double worst = furtest::maxAbsDifference(cut, all);
                EXPECT_GE(psnr, 80.0);
                EXPECT_LE(worst, 2.5 / 255.0);
                least = std::min(least, psnr);
                largest = std::max(largest, worst);
            }
        }
    }
    std::cout << "[ hidden   ] least PSNR "
              << (least >= 1e9 ? std::string("inf (every frame identical)") : std::to_string(least) + " dB")
              << ", largest difference " << largest * 255.0 << "/255\n";
}

TEST_F(HiddenShells, NeverOnAnOpenMeshWithTheEyeInsideOrWithoutTheDepthTest)
{
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    fur::FrameStats clipped, drawnAll;
    // The plane is open: from below, its shells are all there is.
    const fur::Mesh plane = fur::makePlane();
    ASSERT_FALSE(fur::closedOutwardSurface(plane));
    load(preset, plane);
    for (const double pitch : {0.6, -0.6}) {
        const auto [cut, all] =
            both(furtest::orbitFramed(preset, plane.bounds(), glm::dvec3(plane.up), 1.0, 0.3, pitch), 96,
                 &clipped, &drawnAll);
        EXPECT_FALSE(clips(clipped)) << clipped.variant;
        EXPECT_EQ(cut.pixels, all.pixels);
    }
    // The eye inside the box: the base culls what faces it, and the shells
    // of the far side show through.
    load(preset);
    fur::FrameParams inside = fur::referenceViewFrame(fur::kReferenceViews[0]);
    inside.camera.eye = {3.0, 2.0, 1.0};
    inside.camera.target = {-10.0, -5.0, 0.0};
    inside.camera.nearPlane = 0.1;
    inside.camera.farPlane = 200.0;
    auto [cut, all] = both(inside, 96, &clipped, &drawnAll);
    EXPECT_FALSE(clips(clipped)) << clipped.variant;
    EXPECT_EQ(cut.pixels, all.pixels);
    EXPECT_GT(clipped.shellsDrawn, 0);
    // Without the depth test (a probe) nothing is hidden.
    fur::ShellPassProbe probe;
    probe.noDepthTest = true;
    fur::diagnostics(*m_renderer).setShellPassProbe(probe);
    render(fur::referenceViewFrame(fur::kReferenceViews[0]), 64, 64, &clipped);
    EXPECT_FALSE(clips(clipped)) << clipped.variant;
    fur::diagnostics(*m_renderer).setShellPassProbe({});
    // Seen from outside, the box is clipped; scaled alike on every axis too,
    // but not stretched along one (normals would turn against their faces).
    fur::FrameParams outside = fur::referenceViewFrame(fur::kReferenceViews[0]);
    render(outside, 64, 64, &clipped);
    EXPECT_TRUE(clips(clipped)) << clipped.variant;
    outside.model = outside.model * glm::scale(glm::dmat4(1.0), glm::dvec3(1.2));
    render(outside, 64, 64, &clipped);
    EXPECT_TRUE(clips(clipped)) << clipped.variant;
    outside.model = outside.model * glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 1.0, 0.7));
    render(outside, 64, 64, &clipped);
    EXPECT_FALSE(clips(clipped)) << clipped.variant;
}

TEST_F(HiddenShells, NormalsLeaningOffTheirFacesKeepTheFurAtTheOutline)
{
    // The rounded box with every normal turned 50 degrees about z (an
    // artist's normals, leaning up to 68.6 degrees off their faces): seen
    // along (-1, -1, 0.2), side faces near the outline still face the eye
    // while their normals point more than 120 degrees away from it, so a
    // clip at n.v < -0.5 would cut their fur there. The clip allows for each
    // vertex normal's lean (n.v < -cos(60 degrees - lean), never from a lean
    // of 60 on), so the frame keeps its fur (one facing of 0.5 for every
    // vertex instead: 51.6 dB, 35/255).
    fur::Mesh box = fur::makeRoundedBox();
    const glm::mat3 turn =
        glm::mat3(glm::rotate(glm::dmat4(1.0), glm::radians(50.0), glm::dvec3(0.0, 0.0, 1.0)));
    for (glm::vec3& n : box.normals)
        n = turn * n;
    ASSERT_TRUE(fur::hiddenShellMesh(box));
    ASSERT_GT(fur::largestNormalDeviation(box), glm::radians(60.0));
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset, box);
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    f.model = glm::dmat4(1.0);
    f.camera.target = glm::dvec3(0.0);
    f.camera.eye = 300.0 * glm::normalize(glm::dvec3(-1.0, -1.0, 0.2));
    fur::fitClipPlanes(f.camera, m_renderer->furBounds());
    fur::FrameStats clipped, drawnAll;
    const auto [cut, all] = both(f, 192, &clipped, &drawnAll);
    EXPECT_TRUE(clips(clipped)) << clipped.variant;
    EXPECT_GE(fur::compareImages(cut, all).psnr, 80.0);
    EXPECT_LE(furtest::maxAbsDifference(cut, all), 2.5 / 255.0);
}

TEST_F(HiddenShells, SharpCreasesAreNeverClipped)
{
    // A cube of side 50, flat-shaded (its corners split): every crease 90
    // degrees. Seen 35 degrees off the +x face in the x-y plane, the +y face
    // is turned 125 degrees away, past the clip's 120, while its fur leans
    // out past the outline they share to 0.82 of its length and the front
    // face's only to 0.57: clipping it would lose the fur between (measured
    // with the crease rule off: 58.8 dB, 10/255 here, 52.9 dB with the fur 4
    // times as long). hiddenShellMesh refuses any crease over 30 degrees, as
    // it does the smooth-shaded cube of eight shared corners, whose creases
    // are the same.
    fur::Mesh cube = furtest::splitUnitCube();
    for (glm::vec3& p : cube.positions)
        p = (p - glm::vec3(0.5f)) * 50.0f;
    ASSERT_TRUE(fur::closedOutwardSurface(cube));
    EXPECT_FALSE(fur::hiddenShellMesh(cube));
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset, cube);
    fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
    f.model = glm::dmat4(1.0);
    f.camera.target = glm::dvec3(0.0);
    f.camera.eye = 500.0 * glm::dvec3(std::cos(glm::radians(35.0)), -std::sin(glm::radians(35.0)), 0.0);
    fur::fitClipPlanes(f.camera, m_renderer->furBounds());
    fur::FrameStats clipped, drawnAll;
    const auto [cut, all] = both(f, 256, &clipped, &drawnAll);
    EXPECT_FALSE(clips(clipped)) << clipped.variant;
    EXPECT_GE(fur::compareImages(cut, all).psnr, 80.0);
    EXPECT_LE(furtest::maxAbsDifference(cut, all), 2.5 / 255.0);
}

TEST_F(HiddenShells, FurReachingPastThreeTimesTheTightestBendIsNeverClipped)
{
    // A thin ring (torus of minor radius 1.5), smooth-shaded and
    // flat-shaded (its faces 20 degrees apart, hard edges): Leopard's fur
    // reaches 3.87 units (3 of length, its sway), under 3 times the bend,
    // clipped, and every view keeps its frame; 4 times as long the fur leans
    // out past the outline from surface turned well away (measured with the
    // rule off during development, smooth: 27/255 over eight views, 1/255 at
    // 2 times as long), and nothing is clipped.
    const fur::Mesh smooth = fur::makeTorus(20.0, 1.5, 96, 24);
    const fur::Mesh flat = furtest::flatShaded(fur::makeTorus(20.0, 1.5, 96, 18));
    fur::Preset preset = *fur::findBuiltinPreset("leopard");
    for (const fur::Mesh* ring : {&smooth, &flat}) {
        SCOPED_TRACE(ring == &smooth ? "smooth" : "flat-shaded");
        ASSERT_TRUE(fur::hiddenShellMesh(*ring));
        ASSERT_NEAR(fur::surfaceShape(*ring).smallestBendRadius, 1.5, 0.015);
        for (const double lengthScale : {1.0, 4.0}) {
            SCOPED_TRACE(lengthScale);
            preset.length.scale = lengthScale;
            load(preset, *ring);
            for (int view = 0; view < 4; ++view) {
                fur::FrameParams f = fur::referenceViewFrame(fur::kReferenceViews[0]);
                f.model = glm::dmat4(1.0);
                f.camera.target = glm::dvec3(0.0);
                const double yaw = 0.785 * view, pitch = (view % 2 == 0 ? 0.3 : -0.5);
                f.camera.eye = 90.0 * glm::dvec3(std::cos(yaw) * std::cos(pitch),
                                                 std::sin(yaw) * std::cos(pitch), std::sin(pitch));
                f.camera.up = glm::dvec3(0.0, 0.0, 1.0);
                fur::fitClipPlanes(f.camera, m_renderer->furBounds());
                fur::FrameStats clipped, drawnAll;
                const auto [cut, all] = both(f, 256, &clipped, &drawnAll);
                EXPECT_EQ(clips(clipped), lengthScale == 1.0) << clipped.variant;
                EXPECT_GE(fur::compareImages(cut, all).psnr, 80.0);
                EXPECT_LE(furtest::maxAbsDifference(cut, all), 2.5 / 255.0);
            }
        }
    }
}

TEST_F(HiddenShells, TheClipperDropsTheTrianglesTurnedAwayByTheFacingRule)
{
    if (!epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query"))
        GTEST_SKIP() << "no GL_ARB_pipeline_statistics_query: the clipper's output cannot be counted";
    // How a clipper counts split and guard-band triangles is the driver's
    // own: the bounds below are worked for llvmpipe's (CI's and ours).
    if (fur::Renderer::contextDescription().find("llvmpipe") == std::string::npos)
        GTEST_SKIP() << "the clipper's counts are llvmpipe's: " << fur::Renderer::contextDescription();
    // The sphere framed from one side, wholly inside the frustum: each triangle's
    // three corners' facing n.v (world normal, direction to the eye),
    // worked here on the CPU. A triangle with all three below
    // -c (hiddenShellClipFacing of that corner's normal deviation) leaves
    // the clipper as nothing, one with all three above as itself, one
    // across the line as one or two triangles.
    const fur::Mesh sphere = fur::makeUvSphere();
    const fur::Preset preset = *fur::findBuiltinPreset("leopard");
    load(preset, sphere);
    const fur::FrameParams f =
        furtest::orbitFramed(preset, sphere.bounds(), glm::dvec3(sphere.up), 1.0, 0.6, 0.5);
    const glm::dmat3 linear(f.model);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const std::vector<double> deviation = fur::vertexNormalDeviations(sphere);
    long long away = 0, towards = 0, across = 0;
    for (std::size_t t = 0; t < sphere.indices.size(); t += 3) {
        int below = 0;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = sphere.indices[t + std::size_t(k)];
            const glm::dvec3 p = glm::dvec3(f.model * glm::dvec4(glm::dvec3(sphere.positions[v]), 1.0));
            const glm::dvec3 n = glm::normalize(normalMatrix * glm::dvec3(sphere.normals[v]));
            below += glm::dot(n, glm::normalize(f.camera.eye - p)) < -fur::hiddenShellClipFacing(deviation[v])
                         ? 1
                         : 0;
        }
        (below == 3 ? away : below == 0 ? towards : across) += 1;
    }
    // A clip doing nothing would pass none of the bounds below.
    ASSERT_GT(away, 2 * across) << "the rule should name a good part of the far side";
    const long long triangles = (long long)sphere.indices.size() / 3;
    const auto clipperOutput = [&](bool drawHidden, fur::FrameStats& stats) {
        fur::ShellPassProbe probe;
        probe.drawHiddenShells = drawHidden;
        fur::diagnostics(*m_renderer).setShellPassProbe(probe);
        GLuint query = 0;
        glGenQueries(1, &query);
        glBeginQuery(GL_CLIPPING_OUTPUT_PRIMITIVES_ARB, query);
        render(f, 128, 128, &stats);
        glEndQuery(GL_CLIPPING_OUTPUT_PRIMITIVES_ARB);
        GLuint64 count = 0;
        glGetQueryObjectui64v(query, GL_QUERY_RESULT, &count);
        glDeleteQueries(1, &query);
        fur::diagnostics(*m_renderer).setShellPassProbe({});
        return (long long)count;
    };
    fur::FrameStats all, clipped;
    const long long everything = clipperOutput(true, all);
    const long long kept = clipperOutput(false, clipped);
    ASSERT_TRUE(clips(clipped));
    const long long shells = clipped.shellsDrawn;
    ASSERT_GT(shells, 0);
    // The base and every shell, each triangle once, when nothing is clipped.
    EXPECT_EQ(everything, triangles * (1 + shells));
    // Each shell: the triangles turned towards the eye, and one or two of
    // each across the line, or none where a clipped polygon is empty.
    EXPECT_GE(kept, triangles + shells * towards);
    EXPECT_LE(kept, triangles + shells * (towards + 2 * across));
    std::cout << "[ hidden   ] of " << triangles << " triangles a shell, " << away << " turned away, "
              << across << " across the line; the clipper passed " << kept << " of " << everything << "\n";
}
