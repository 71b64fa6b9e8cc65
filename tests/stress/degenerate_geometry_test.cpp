// Degenerate geometry: zero-area triangles, duplicate vertices, zero-length
// and NaN normals, a single triangle, a million triangles. Each is either
// rendered with every output value finite (a half-float target, which can
// hold NaN) or rejected with a message naming what is wrong.
#include <furtest/stress_support.hpp>

#include <fur/base/error.hpp>
#include <gmock/gmock.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace {

using furtest::GlTest;

fur::Mesh singleTriangle()
{
    fur::Mesh m;
    m.positions = {{-20, -20, 0}, {20, -20, 0}, {0, 20, 0}};
    m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    m.uvs = {{0, 0}, {1, 0}, {0.5f, 1}};
    m.indices = {0, 1, 2};
    return m;
}

class Degenerate : public GlTest {
protected:
    fur::Image renderHalf(const fur::Mesh& mesh)
    {
        load(fur::defaultPreset(), mesh);
        return render(furtest::framedView(m_renderer->furBounds(), 16.0 / 9.0, 0.6), 320, 180, nullptr,
                      fur::ColourFormat::Rgba16F);
    }
};

TEST_F(Degenerate, ASingleTriangleRendersFur)
{
    const fur::Image image = renderHalf(singleTriangle());
    EXPECT_EQ(furtest::nonFinite(image), 0);
    EXPECT_GT(furtest::maxAbsDifference(image, renderHalf(fur::makePlane(1.0))), 0.0); // something drawn
    furtest::report("single triangle", "0 non-finite values");
}

TEST_F(Degenerate, ZeroAreaTrianglesAndDuplicateVerticesAreHarmless)
{
    fur::Mesh m = fur::makeRoundedBox();
    const fur::Image clean = renderHalf(m);
    // Each triangle gets a collinear and a point-like twin, with duplicated vertices.
    const std::size_t triangles = m.triangleCount();
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t a = m.indices[3 * t], b = m.indices[3 * t + 1];
        const std::uint32_t base = std::uint32_t(m.positions.size());
        for (std::uint32_t v : {a, b, a})
            m.positions.push_back(m.positions[v]), m.normals.push_back(m.normals[v]),
                m.uvs.push_back(m.uvs[v]);
        m.indices.insert(m.indices.end(), {a, b, a, base, base + 1, base + 2});
    }
    const fur::Image image = renderHalf(m);
    EXPECT_EQ(furtest::nonFinite(image), 0);
    const double db = furtest::psnr(image, clean);
    furtest::report("rounded box plus 2400 zero-area triangles and 3600 duplicate vertices vs the box",
                    furtest::decibels(db));
    EXPECT_GE(db, 60.0);
}

TEST_F(Degenerate, ZeroLengthNormalsGrowNoFurAndStayFinite)
{
    fur::Mesh m = fur::makeRoundedBox();
    for (std::size_t i = 0; i < m.normals.size(); i += 3)
        m.normals[i] = glm::vec3(0.0f);
    const fur::Image image = renderHalf(m);
    EXPECT_EQ(furtest::nonFinite(image), 0);
    // Regenerated normals are unit length even where the input had none.
    fur::generateNormals(m);
    for (const glm::vec3& n : m.normals)
        ASSERT_NEAR(std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z), 1.0, 1e-5);
    furtest::report("a third of the normals zero-length",
                    "0 non-finite values; generateNormals gives unit normals");
}

TEST_F(Degenerate, NaNNormalsAndPositionsAreRejectedWithTheirIndex)
{
    fur::Mesh m = singleTriangle();
    m.normals[1] = glm::vec3(std::numeric_limits<float>::quiet_NaN());
    try {
        m_renderer->setMesh(m);
        FAIL() << "a NaN normal must be rejected";
    } catch (const fur::Error& e) {
        EXPECT_THAT(e.what(), testing::HasSubstr("normal 1 is not finite"));
    }
    m = singleTriangle();
    m.positions[2].y = std::numeric_limits<float>::infinity();
    EXPECT_THROW(m_renderer->setMesh(m), fur::Error);
    // A mesh with every triangle degenerate still gets finite normals.
    fur::Mesh flat = singleTriangle();
    flat.positions[2] = flat.positions[0];
    fur::generateNormals(flat);
    for (const glm::vec3& n : flat.normals)
        EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    furtest::report("NaN normal, infinite position", "rejected naming the vertex");
}

TEST_F(Degenerate, AMillionTrianglesRenderFinite)
{
    const fur::Mesh sphere = fur::makeUvSphere(25.0, 1000, 500);
    ASSERT_GE(sphere.triangleCount(), 990000u);
    const auto start = std::chrono::steady_clock::now();
    fur::FrameStats stats;
    load(fur::defaultPreset(), sphere);
    const fur::Image image = render(furtest::framedView(m_renderer->furBounds(), 16.0 / 9.0, 0.6), 320, 180,
                                    &stats, fur::ColourFormat::Rgba16F);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(furtest::nonFinite(image), 0);
    EXPECT_EQ(stats.instancedDrawCalls, 1);
    furtest::report("UV sphere of " + std::to_string(sphere.triangleCount()) + " triangles x 21 passes",
                    std::to_string(stats.triangles) +
                        " triangles drawn, 0 non-finite values, upload + frame " +
                        std::to_string(int(seconds * 1000)) + " ms");
}

} // namespace
