// Welding (fur/mesh/mesh_edges.hpp, weldedVertices): which vertex each one
// shares its position with, worked by hand on points placed about the
// tolerance, and on a large grid whose seam copies are known.

#include <fur/mesh/mesh_edges.hpp>
#include <fur/mesh/shapes.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

TEST(MeshWelding, PointsWithinTheToleranceShareTheFirstOnesIndex)
{
    // Bounds 1000 wide: the tolerance is 1e-5 x 1000 = 0.01 on every axis.
    const std::vector<glm::vec3> p = {
        {0.0f, 0.0f, 0.0f},       // 0: its own
        {1000.0f, 0.0f, 0.0f},    // 1: its own
        {0.005f, 0.0f, 0.0f},     // 2: 0.005 from 0
        {0.0f, 0.0f, -0.004f},    // 3: 0.004 from 0, in the cell below 0's
        {0.02f, 0.0f, 0.0f},      // 4: 0.02 from 0: its own
        {0.027f, 0.0f, 0.0f},     // 5: 0.007 from 4, 0.027 from 0
        {1000.0f, 0.0f, 0.009f},  // 6: 0.009 from 1
        {500.0f, 500.0f, 500.0f}, // 7: alone
        {0.005f, 0.005f, 0.005f}, // 8: 0.005 from 0 on every axis
        {0.0149f, 0.0f, 0.0f},    // 9: 0.0149 from 0, 0.0051 from 4
    };
    ASSERT_DOUBLE_EQ(fur::weldTolerance(p), 0.01);
    const std::vector<std::uint32_t> expected = {0, 1, 0, 0, 4, 4, 1, 7, 0, 4};
    EXPECT_EQ(fur::weldedVertices(p), expected);
}

TEST(MeshWelding, TheUvSpheresSeamAndPolesWeldToTheirFirstCopies)
{
    // makeUvSphere(r, slices, stacks) makes (stacks + 1) rings of
    // (slices + 1) vertices, the last of each ring a copy of its first (the
    // seam), and the first and last rings each one pole point repeated: the
    // welded count is 2 poles + (stacks - 1) x slices.
    const int slices = 300, stacks = 150;
    const fur::Mesh sphere = fur::makeUvSphere(25.0, slices, stacks);
    ASSERT_EQ(sphere.positions.size(), std::size_t(stacks + 1) * std::size_t(slices + 1));
    const std::vector<std::uint32_t> welded = fur::weldedVertices(sphere.positions);
    std::size_t own = 0;
    for (std::uint32_t v = 0; v < welded.size(); ++v) {
        ASSERT_LE(welded[v], v) << "a vertex is welded to itself or an earlier one";
        own += welded[v] == v;
        ASSERT_EQ(welded[welded[v]], welded[v]) << "welded to a vertex welded to none";
    }
    EXPECT_EQ(own, 2u + std::size_t(stacks - 1) * std::size_t(slices));
    for (int ring = 1; ring < stacks; ++ring) {
        const auto first = std::uint32_t(ring * (slices + 1));
        EXPECT_EQ(welded[first + std::uint32_t(slices)], first) << "ring " << ring << "'s seam";
    }
    for (int k = 0; k <= slices; ++k) {
        EXPECT_EQ(welded[std::size_t(k)], 0u) << "the first pole";
        const auto last = std::uint32_t(stacks * (slices + 1));
        EXPECT_EQ(welded[last + std::uint32_t(k)], last) << "the last pole";
    }
}
