#include <fur/base/error.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/mesh/shapes.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cmath>
#include <iostream>
#include <limits>

namespace {

// Every triangle's geometric normal agrees with its vertex normals: the
// winding is counter-clockwise seen from outside.
void expectOutwardWinding(const fur::Mesh& m)
{
    int wrong = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                        c = m.positions[m.indices[t + 2]];
        const glm::vec3 face = glm::cross(b - a, c - a);
        const glm::vec3 n =
            m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
        if (glm::dot(face, n) <= 0.0f)
            ++wrong;
    }
    EXPECT_EQ(wrong, 0);
}

void expectUnitNormalsAndUvsInRange(const fur::Mesh& m)
{
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f);
        EXPECT_GE(m.uvs[i].x, 0.0f);
        EXPECT_LE(m.uvs[i].x, 1.0f);
        EXPECT_GE(m.uvs[i].y, 0.0f);
        EXPECT_LE(m.uvs[i].y, 1.0f);
    }
}

} // namespace

TEST(Shapes, RoundedBoxMatchesTheDemosCube)
{
    const fur::Mesh box = fur::makeRoundedBox();
    fur::validateMesh(box, "box");
    const fur::Bounds b = box.bounds();
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(b.min[a], -25.0, 1e-5);
        EXPECT_NEAR(b.max[a], 25.0, 1e-5);
    }
    // Six faces, each its own grid of 10 x 10 quads (UVs 0..1 per face, so
    // no vertex is shared between faces): 6 x 10 x 10 x 2 = 1200 triangles,
    // the original's count, and 6 x 11 x 11 = 726 vertices. The original's
    // 720 cannot be six such grids: a x b quads with 2ab = 200 triangles and
    // (a + 1)(b + 1) = 120 vertices per face needs a + b = 19 and ab = 100,
    // which no real a, b satisfy; its box shares or drops vertices along
    // some seams (docs/architecture.md, "The built-in meshes").
    constexpr int quads = 10;
    EXPECT_EQ(box.triangleCount(), std::size_t(6 * quads * quads * 2));
    EXPECT_EQ(box.vertexCount(), std::size_t(6 * (quads + 1) * (quads + 1)));
    expectUnitNormalsAndUvsInRange(box);
    expectOutwardWinding(box);
    // Per-face UVs 0..1: every face has its corners at (0,0) and (1,1).
    int corners00 = 0, corners11 = 0;
    for (const glm::vec2& uv : box.uvs) {
        corners00 += uv == glm::vec2(0.0f, 0.0f);
        corners11 += uv == glm::vec2(1.0f, 1.0f);
    }
    EXPECT_EQ(corners00, 6);
    EXPECT_EQ(corners11, 6);
    // Rounded: the corners are cut, no vertex is at the cube's corner.
    for (const glm::vec3& p : box.positions)
        EXPECT_LT(glm::length(p), std::sqrt(3.0f) * 25.0f - 1.0f);
    // The flat middle of each face has the face's normal exactly.
    int flat = 0;
    for (std::size_t i = 0; i < box.vertexCount(); ++i)
        if (std::abs(box.positions[i].x - 25.0f) < 1e-5f && std::abs(box.positions[i].y) < 19.0f &&
            std::abs(box.positions[i].z) < 19.0f) {
            EXPECT_EQ(box.normals[i], glm::vec3(1, 0, 0));
            ++flat;
        }
    EXPECT_GT(flat, 0);
}

TEST(Shapes, SphereTorusPlaneAreValid)
{
    for (const std::string& name : fur::builtinShapeNames()) {
        SCOPED_TRACE(name);
        const auto m = fur::makeBuiltinShape(name);
        ASSERT_TRUE(m.has_value());
        fur::validateMesh(*m, name);
        expectUnitNormalsAndUvsInRange(*m);
        expectOutwardWinding(*m);
    }
    EXPECT_FALSE(fur::makeBuiltinShape("teapot").has_value());
    const fur::Mesh sphere = fur::makeUvSphere(10.0);
    for (const glm::vec3& p : sphere.positions)
        EXPECT_NEAR(glm::length(p), 10.0f, 1e-4f);
}

TEST(Normals, GeneratedNormalsAreSmoothAcrossSplitVertices)
{
    fur::Mesh sphere = fur::makeUvSphere(5.0, 24, 12);
    const std::vector<glm::vec3> analytic = sphere.normals;
    for (auto weighting : {fur::NormalWeighting::Angle, fur::NormalWeighting::Area}) {
        fur::generateNormals(sphere, weighting);
        for (std::size_t i = 0; i < analytic.size(); ++i)
            EXPECT_GT(glm::dot(sphere.normals[i], analytic[i]), 0.99f) << i;
    }
    // The seam duplicates (same position, other UV) get one identical normal.
    for (std::size_t i = 0; i < sphere.vertexCount(); ++i)
        for (std::size_t j = i + 1; j < std::min(sphere.vertexCount(), i + 30); ++j)
            if (sphere.positions[i] == sphere.positions[j]) {
                EXPECT_EQ(sphere.normals[i], sphere.normals[j]);
            }
}

TEST(Normals, DegenerateTrianglesGiveNoNaN)
{
    fur::Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
    m.indices = {0, 1, 2, 3, 4, 5, 6, 6, 6};
    fur::generateNormals(m);
    for (const glm::vec3& n : m.normals) {
        EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    }
    EXPECT_EQ(m.normals[5], glm::vec3(0, 0, 1));
}

TEST(Normals, AngleWeightingIgnoresTessellation)
{
    // A cube corner: one face split into many triangles must not pull the
    // angle-weighted normal towards it.
    fur::Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
    // Faces around corner 0: XY plane split in two (0,1,4) (0,4,2), XZ (0,3,1), YZ (0,2,3).
    m.indices = {0, 4, 1, 0, 2, 4, 0, 1, 3, 0, 3, 2};
    fur::generateNormals(m, fur::NormalWeighting::Angle);
    const glm::vec3 expected = glm::normalize(glm::vec3(-1, -1, -1));
    EXPECT_GT(glm::dot(m.normals[0], expected), 0.9999f);
}

TEST(Mesh, ValidationNamesTheProblem)
{
    fur::Mesh m = fur::makePlane(1.0, 1);
    fur::validateMesh(m, "ok");
    auto expectError = [](const fur::Mesh& bad, const char* text) {
        try {
            fur::validateMesh(bad, "thing.glb");
            ADD_FAILURE() << "accepted: " << text;
        } catch (const fur::Error& e) {
            EXPECT_THAT(e.what(), testing::AllOf(testing::HasSubstr("thing.glb"), testing::HasSubstr(text)));
        }
    };
    fur::Mesh bad = m;
    bad.indices[2] = 99;
    expectError(bad, "beyond the vertex count");
    bad = m;
    bad.positions[0].x = std::nanf("");
    expectError(bad, "not finite");
    bad = m;
    bad.indices.clear();
    expectError(bad, "no triangles");
    bad = m;
    bad.normals.pop_back();
    expectError(bad, "normals");
    bad = m;
    bad.lengthFactors = {1, 1, 1, -1};
    expectError(bad, "length factor");
}

TEST(Mesh, BoxUvsCoverTheBounds)
{
    fur::Mesh m = fur::makeRoundedBox(10.0, 2.0, 8);
    fur::generateBoxUvs(m);
    for (const glm::vec2& uv : m.uvs) {
        EXPECT_GE(uv.x, -1e-6f);
        EXPECT_LE(uv.x, 1.0f + 1e-6f);
        EXPECT_GE(uv.y, -1e-6f);
        EXPECT_LE(uv.y, 1.0f + 1e-6f);
    }
}

namespace {

// Over every triangle, the largest and smallest rate at which UVs change
// along the surface (the singular values of d uv / d surface): how many
// texture repeats a unit of surface shows, its fastest and slowest way.
std::pair<double, double> uvRateRange(const fur::Mesh& m)
{
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 p0(m.positions[m.indices[t]]), p1(m.positions[m.indices[t + 1]]),
            p2(m.positions[m.indices[t + 2]]);
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
        if (glm::length(n) < 1e-9)
            continue;
        const glm::dvec3 e1 = glm::normalize(p1 - p0), e2 = glm::normalize(glm::cross(n, e1));
        const glm::dmat2 q(glm::dot(p1 - p0, e1), glm::dot(p1 - p0, e2), glm::dot(p2 - p0, e1),
                           glm::dot(p2 - p0, e2));
        const glm::dvec2 u0(m.uvs[m.indices[t]]);
        const glm::dmat2 u(glm::dvec2(m.uvs[m.indices[t + 1]]) - u0,
                           glm::dvec2(m.uvs[m.indices[t + 2]]) - u0);
        const glm::dmat2 j = u * glm::inverse(q);
        // Singular values of a 2x2 from its Frobenius norm and determinant.
        const double f = j[0][0] * j[0][0] + j[0][1] * j[0][1] + j[1][0] * j[1][0] + j[1][1] * j[1][1];
        const double det = std::abs(glm::determinant(j));
        const double root = std::sqrt(std::max(f * f / 4.0 - det * det, 0.0));
        hi = std::max(hi, std::sqrt(f / 2.0 + root));
        lo = std::min(lo, std::sqrt(std::max(f / 2.0 - root, 0.0)));
    }
    return {lo, hi};
}

} // namespace

TEST(Mesh, BoxUvsKeepATexturesFrequencyWithinSqrt3AcrossASphere)
{
    // Per face: the pattern's rate varies from 1 (a face along an axis
    // plane, seen straight) to 1/sqrt 3 (across a face equally inclined to
    // all three axes), over the bounds' size.
    fur::Mesh sphere = fur::makeUvSphere(25.0, 48, 24);
    const std::size_t vertices = sphere.vertexCount();
    fur::generateBoxUvs(sphere);
    const auto [lo, hi] = uvRateRange(sphere);
    std::cout << "[ uv rate  ] per face: " << lo * 50.0 << " .. " << hi * 50.0 << " repeats per bounds size ("
              << hi / lo << "x)\n";
    EXPECT_LE(hi / lo, std::sqrt(3.0) * (1.0 + 1e-6));
    EXPECT_NEAR(hi * 50.0, 1.0, 1e-4);         // float positions
    EXPECT_GT(sphere.vertexCount(), vertices); // split at the seams
    fur::validateMesh(sphere, "sphere");

    // Projecting each vertex by its own normal instead smears the triangles
    // whose corners chose different axes: a rate near 0 along the streak.
    fur::Mesh smeared = fur::makeUvSphere(25.0, 48, 24);
    for (std::size_t i = 0; i < smeared.vertexCount(); ++i) {
        const glm::dvec3 p = (glm::dvec3(smeared.positions[i]) + 25.0) / 50.0;
        const glm::dvec3 n = glm::abs(glm::dvec3(smeared.normals[i]));
        smeared.uvs[i] = n.x >= n.y && n.x >= n.z ? glm::vec2(p.y, p.z)
                         : n.y >= n.z             ? glm::vec2(p.x, p.z)
                                                  : glm::vec2(p.x, p.y);
    }
    const auto [smearLo, smearHi] = uvRateRange(smeared);
    std::cout << "[ uv rate  ] per vertex: " << smearHi / smearLo << "x\n";
    EXPECT_GT(smearHi / smearLo, 10.0);
}
