// packDiffuseAndMask (core/src/render/packed_shell_texels.hpp): the packed
// texels hold what GL reads from each texture, and nothing is packed where
// one read would change a value. The frames are compared byte for byte in
// tests/gl/packed_texels_test.cpp.

#include <furtest/test_support.hpp>

#include "render/packed_shell_texels.hpp"

#include <gtest/gtest.h>

TEST(PackDiffuseAndMask, HoldsWhatEachTextureReadsAndRefusesWhatWouldChangeARead)
{
    fur::Image diffuse = furtest::patternedImage(3, 2, 4, 1u);
    for (std::size_t i = 3; i < diffuse.pixels.size(); i += 4)
        diffuse.pixels[i] = 1.0f;
    const fur::Image mask = furtest::patternedImage(3, 2, 1, 2u);
    const std::optional<fur::Image> p = fur::packDiffuseAndMask(diffuse, mask);
    ASSERT_TRUE(p);
    ASSERT_EQ(p->channels, 4);
    ASSERT_EQ(p->width, 3);
    ASSERT_EQ(p->height, 2);
    EXPECT_FALSE(p->highDynamicRange);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(p->at(x, y, c), diffuse.at(x, y, c));
            EXPECT_EQ(p->at(x, y, 3), mask.at(x, y));
        }
    // GL reads a one-channel diffuse as grey, a two-channel one as (r, g, 0);
    // a mask's red is its first channel whatever it has.
    const fur::Image grey = furtest::patternedImage(3, 2, 1, 3u);
    const fur::Image rg = furtest::patternedImage(3, 2, 2, 4u);
    const fur::Image rgbaMask = furtest::patternedImage(3, 2, 4, 5u);
    const std::optional<fur::Image> fromGrey = fur::packDiffuseAndMask(grey, rgbaMask);
    const std::optional<fur::Image> fromRg = fur::packDiffuseAndMask(rg, mask);
    ASSERT_TRUE(fromGrey && fromRg);
    EXPECT_EQ(fromGrey->at(2, 1, 0), grey.at(2, 1));
    EXPECT_EQ(fromGrey->at(2, 1, 1), grey.at(2, 1));
    EXPECT_EQ(fromGrey->at(2, 1, 2), grey.at(2, 1));
    EXPECT_EQ(fromGrey->at(2, 1, 3), rgbaMask.at(2, 1, 0));
    EXPECT_EQ(fromRg->at(1, 0, 0), rg.at(1, 0, 0));
    EXPECT_EQ(fromRg->at(1, 0, 1), rg.at(1, 0, 1));
    EXPECT_EQ(fromRg->at(1, 0, 2), 0.0f);
    // One texel not quite opaque: the shell's alpha is diffuse alpha x mask,
    // and filtered products are not products of filtered values.
    fur::Image translucent = diffuse;
    translucent.at(2, 1, 3) = 254.0f / 255.0f;
    EXPECT_FALSE(fur::packDiffuseAndMask(translucent, mask));
    EXPECT_FALSE(fur::packDiffuseAndMask(diffuse, furtest::patternedImage(3, 3, 1, 2u))); // another size
    fur::Image hdr = diffuse;
    hdr.highDynamicRange = true;
    EXPECT_FALSE(fur::packDiffuseAndMask(hdr, mask));
    fur::Image hdrMask = mask;
    hdrMask.highDynamicRange = true;
    EXPECT_FALSE(fur::packDiffuseAndMask(diffuse, hdrMask));
    EXPECT_FALSE(fur::packDiffuseAndMask(diffuse, fur::Image()));
    EXPECT_FALSE(fur::packDiffuseAndMask(fur::Image(), mask));
}
