#include <fur/mesh/bounds.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

TEST(Bounds, TransformedEnclosesEveryMovedCorner)
{
    const fur::Bounds b{glm::dvec3(-1.0, -2.0, -3.0), glm::dvec3(1.0, 2.0, 3.0)};
    const glm::dmat4 m = glm::translate(glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(0.0, 0.0, 1.0)),
                                        glm::dvec3(1e6, 0.0, 0.0));
    const fur::Bounds t = b.transformed(m);
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 p(m * glm::dvec4(b.corner(i), 1.0));
        for (int a = 0; a < 3; ++a) {
            EXPECT_LE(t.min[a], p[a]);
            EXPECT_GE(t.max[a], p[a]);
        }
    }
    // A quarter turn about Z swaps the x and y extents exactly.
    const fur::Bounds q =
        b.transformed(glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(0, 0, 1)));
    EXPECT_NEAR(q.size().x, 4.0, 1e-12);
    EXPECT_NEAR(q.size().y, 2.0, 1e-12);
    EXPECT_NEAR(q.size().z, 6.0, 1e-12);
    EXPECT_TRUE(fur::Bounds{}.transformed(m).empty());
}
