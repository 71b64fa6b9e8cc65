// MikkTSpace tangents (core/src/mesh/mikktspace.cpp) on cases worked by hand.

#include <fur/mesh/mesh.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

void expectNear(const glm::vec4& t, const glm::vec3& direction, float handedness)
{
    EXPECT_NEAR(t.x, direction.x, 1e-6f);
    EXPECT_NEAR(t.y, direction.y, 1e-6f);
    EXPECT_NEAR(t.z, direction.z, 1e-6f);
    EXPECT_EQ(t.w, handedness);
}

// Two triangles at the origin (normal +Z) sharing the edge to (0, 1, 0),
// each with a right angle there. A: u along +X, one unit per u. B: corners
// (0, 0, 0) uv (0, 0), (0, 1, 0) uv (0, 1), (-1, 0, 0) uv (-1, 10): twice its
// UV area is -(-1) = 1 and dp/du = ((0, 1, 0) 10 + (1, 0, 0)) / 1 = (1, 10, 0).
// `shareOrigin`: one vertex at the origin, or one per triangle (the same
// position, normal and UV).
fur::Mesh fanOfTwoScales(bool shareOrigin)
{
    fur::Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
    m.uvs = {{0, 0}, {1, 0}, {0, 1}, {-1, 10}};
    m.indices = {0, 1, 2, 0, 2, 3};
    if (!shareOrigin) {
        m.positions.push_back({0, 0, 0});
        m.uvs.push_back({0, 0});
        m.indices[3] = 4;
    }
    m.normals.assign(m.positions.size(), {0, 0, 1});
    return m;
}

} // namespace

TEST(MikkTSpace, EachTrianglesDirectionCountsByItsAngleNotItsUvScale)
{
    // A's (1, 0, 0) and B's (1, 10, 0) / sqrt 101, made unit and weighted by
    // their right angles alike: (1 + 1/sqrt 101, 10/sqrt 101, 0), made unit
    // (0.7415, 0.6710, 0). Summed as they are, B's would win: (2, 10, 0),
    // (0.196, 0.981, 0).
    fur::Mesh m = fanOfTwoScales(true);
    fur::generateTangents(m);
    ASSERT_EQ(m.positions.size(), 4u); // one group at the origin: no split
    const double s = std::sqrt(101.0);
    const glm::dvec3 sum(1.0 + 1.0 / s, 10.0 / s, 0.0);
    const glm::dvec3 expected = sum / std::sqrt(sum.x * sum.x + sum.y * sum.y);
    expectNear(m.tangents[0], glm::vec3(expected), 1.0f);
    expectNear(m.tangents[1], {1, 0, 0}, 1.0f);                                 // A's own corner
    expectNear(m.tangents[3], glm::vec3(glm::dvec3(1.0, 10.0, 0.0) / s), 1.0f); // B's
}

TEST(MikkTSpace, CornersEqualInPositionNormalAndUvAreOneVertex)
{
    fur::Mesh shared = fanOfTwoScales(true);
    fur::Mesh apart = fanOfTwoScales(false);
    fur::generateTangents(shared);
    fur::generateTangents(apart);
    EXPECT_EQ(apart.positions.size(), 5u);
    EXPECT_EQ(apart.tangents[0], shared.tangents[0]);
    EXPECT_EQ(apart.tangents[4], shared.tangents[0]);
}

TEST(MikkTSpace, TheTangentLiesInTheNormalsPlane)
{
    // One triangle with u along +X and its normal tilted to (0.6, 0, 0.8):
    // (1, 0, 0) less its part along the normal, (0.64, 0, -0.48), made unit.
    fur::Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.uvs = {{0, 0}, {1, 0}, {0, 1}};
    m.normals.assign(3, {0.6f, 0.0f, 0.8f});
    m.indices = {0, 1, 2};
    fur::generateTangents(m);
    for (const glm::vec4& t : m.tangents)
        expectNear(t, {0.8f, 0.0f, -0.6f}, 1.0f);
}

TEST(MikkTSpace, AMirrorSeamsSharedVerticesAreSplitOnePerSide)
{
    // Two quads in z = 0 meeting at x = 0, sharing the two vertices there:
    // u = |x| (mirrored across the seam), v = y. Left: u runs along -X and
    // the UV triangles are turned over (handedness -1); right: +X, +1. The
    // seam's vertices cannot hold both: each is split, every attribute copied.
    fur::Mesh m;
    m.positions = {{-1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {-1, 1, 0}, {1, 0, 0}, {1, 1, 0}};
    m.uvs = {{1, 0}, {0, 0}, {0, 1}, {1, 1}, {1, 0}, {1, 1}};
    m.normals.assign(6, {0, 0, 1});
    m.lengthFactors = {1, 2, 3, 4, 5, 6};
    m.indices = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2};
    fur::generateTangents(m);
    fur::validateMesh(m, "mirrored");
    EXPECT_EQ(m.positions.size(), 8u);
    for (std::size_t c = 0; c < m.indices.size(); ++c) {
        const std::uint32_t v = m.indices[c];
        const bool left = c < 6;
        SCOPED_TRACE(c);
        expectNear(m.tangents[v], {left ? -1.0f : 1.0f, 0, 0}, left ? -1.0f : 1.0f);
        // Either way w cross(N, T) is +v's direction, +Y.
        EXPECT_NEAR((glm::cross(m.normals[v], glm::vec3(m.tangents[v])) * m.tangents[v].w).y, 1.0f, 1e-6f);
    }
    // The copies are the seam's vertices, with their position and length factor.
    for (std::size_t v = 6; v < 8; ++v) {
        EXPECT_EQ(m.positions[v].x, 0.0f);
        EXPECT_EQ(m.lengthFactors[v], m.positions[v].y == 0.0f ? 2.0f : 3.0f);
    }
}

TEST(MikkTSpace, KnownTangentsStayAndATriangleWithoutUvAreaGetsOneInItsPlane)
{
    fur::Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.uvs.assign(3, {0.5f, 0.5f});
    m.normals.assign(3, {0, 0, 1});
    m.indices = {0, 1, 2};
    m.tangents = {{0, 1, 0, -1}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    const std::vector<char> known = {1, 0, 0};
    fur::generateTangents(m, &known);
    expectNear(m.tangents[0], {0, 1, 0}, -1.0f);
    for (std::size_t v = 1; v < 3; ++v) {
        EXPECT_NEAR(glm::length(glm::vec3(m.tangents[v])), 1.0f, 1e-6f);
        EXPECT_NEAR(glm::dot(glm::vec3(m.tangents[v]), m.normals[v]), 0.0f, 1e-6f);
        EXPECT_EQ(m.tangents[v].w, 1.0f);
    }
}
