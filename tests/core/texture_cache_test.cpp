#include <furtest/test_support.hpp>

#include <fur/image/image_io.hpp>
#include <fur/material/texture_cache.hpp>
#include <fur/preset/builtin_presets.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

namespace {

// A strand mask generator slot: 1 channel, quantized to 8 bits.
fur::TextureSlot strands(int size, std::uint64_t seed)
{
    fur::TextureSlot slot = fur::defaultPreset().textures.alpha;
    slot.generator.size = size;
    slot.generator.seed = seed;
    return slot;
}

fur::Image load(fur::TextureCache& cache, const fur::TextureSlot& slot)
{
    return cache.load(slot, fur::TextureUse::Mask, "", "/textures/alpha");
}

// The process's resident set from /proc/self/statm.
std::size_t residentBytes()
{
    std::ifstream statm("/proc/self/statm");
    std::size_t total = 0, resident = 0;
    statm >> total >> resident;
    return resident * std::size_t(sysconf(_SC_PAGESIZE));
}

} // namespace

TEST(TextureCache, GeneratesOnlyWhenParametersChange)
{
    fur::TextureCache cache;
    fur::TextureSettings t = fur::defaultPreset().textures;
    const fur::MaterialTextures a = cache.loadMaterial(t, "");
    EXPECT_EQ(cache.misses(), 4); // diffuse, alpha, length, direction (the last two empty)
    const fur::MaterialTextures b = cache.loadMaterial(t, "");
    EXPECT_EQ(cache.misses(), 4) << "nothing changed, nothing generated";
    EXPECT_EQ(a.diffuse.pixels, b.diffuse.pixels);
    t.alpha.generator.seed += 1;
    cache.loadMaterial(t, "");
    EXPECT_EQ(cache.misses(), 5) << "only the changed slot";
    t.alpha.generator.numbers["density"] = 0.3000001;
    cache.loadMaterial(t, "");
    EXPECT_EQ(cache.misses(), 6) << "a tiny parameter change is still a change";
}

TEST(TextureCache, KeepsEightBitImagesInEightBitsAndGivesBackTheSameValues)
{
    furtest::TempDir dir;
    fur::Image rgb(16, 8, 3);
    for (std::size_t i = 0; i < rgb.pixels.size(); ++i)
        rgb.pixels[i] = float(i % 256) / 255.0f;
    fur::writeImage(rgb, dir.file("eight.png"));
    fur::Image hdr(4, 4, 1);
    hdr.highDynamicRange = true;
    for (std::size_t i = 0; i < hdr.pixels.size(); ++i)
        hdr.pixels[i] = 0.1f + 3.7f * float(i);
    fur::writeImage(hdr, dir.file("float.exr"));

    fur::TextureCache cache;
    const fur::TextureSlot png = fur::TextureSlot::fromFile(dir.file("eight.png"));
    const fur::Image direct = fur::loadSlot(png, fur::TextureUse::Diffuse, "", "/textures/diffuse");
    const fur::Image cached = cache.load(png, fur::TextureUse::Diffuse, "", "/textures/diffuse");
    ASSERT_FALSE(direct.highDynamicRange);
    EXPECT_EQ(cached.pixels, direct.pixels);
    EXPECT_EQ(cache.bytes(), 16u * 8u * 4u) << "RGBA, one byte a value";
    EXPECT_EQ(cache.load(png, fur::TextureUse::Diffuse, "", "/textures/diffuse").pixels, direct.pixels);

    const fur::TextureSlot exr = fur::TextureSlot::fromFile(dir.file("float.exr"));
    const fur::Image floats = cache.load(exr, fur::TextureUse::Mask, "", "/textures/length");
    EXPECT_TRUE(floats.highDynamicRange);
    EXPECT_FLOAT_EQ(floats.pixels[15], 0.1f + 3.7f * 15.0f);
    EXPECT_EQ(cache.bytes(), 16u * 8u * 4u + 4u * 4u * sizeof(float)) << "float values stay float";
}

TEST(TextureCache, DropsTheLeastRecentlyUsedBeyondItsByteLimit)
{
    const std::size_t one = 32 * 32; // a 32² mask in 8 bits
    fur::TextureCache cache(3 * one);
    load(cache, strands(32, 1));
    load(cache, strands(32, 2));
    load(cache, strands(32, 3));
    EXPECT_EQ(cache.bytes(), 3 * one);
    load(cache, strands(32, 1)); // used again: now the most recent
    EXPECT_EQ(cache.misses(), 3);
    load(cache, strands(32, 4)); // over the limit: seed 2 goes
    EXPECT_EQ(cache.size(), 3u);
    EXPECT_EQ(cache.bytes(), 3 * one);
    load(cache, strands(32, 1));
    load(cache, strands(32, 3));
    load(cache, strands(32, 4));
    EXPECT_EQ(cache.misses(), 4) << "seeds 1, 3 and 4 were kept";
    load(cache, strands(32, 2));
    EXPECT_EQ(cache.misses(), 5) << "seed 2 was dropped and is made again";

    // An image larger than the whole limit is still returned, and kept alone.
    fur::TextureCache small(one / 2);
    EXPECT_EQ(load(small, strands(32, 1)).pixels.size(), one);
    EXPECT_EQ(small.size(), 1u);
    load(small, strands(32, 2));
    EXPECT_EQ(small.size(), 1u);
    EXPECT_EQ(small.bytes(), one);
}

TEST(TextureCache, AThousandSeedEditsStayUnderTheBound)
{
    // What an author trying seeds does. Unbounded, 1,000 256² masks kept as
    // floats took 256 MiB; with a 1 MiB limit the cache holds 16 of them.
    const std::size_t limit = std::size_t(1) << 20;
    fur::TextureCache cache(limit);
    for (int seed = 0; seed < 20; ++seed) // warm up the allocator
        load(cache, strands(256, std::uint64_t(seed)));
    const std::size_t before = residentBytes();
    std::size_t most = 0;
    for (int seed = 20; seed < 1020; ++seed) {
        load(cache, strands(256, std::uint64_t(seed)));
        most = std::max(most, cache.bytes());
    }
    const std::size_t grown = residentBytes() > before ? residentBytes() - before : 0;
    EXPECT_EQ(cache.misses(), 1020);
    EXPECT_LE(most, limit);
    EXPECT_EQ(cache.size(), 16u);
#if defined(__SANITIZE_ADDRESS__)
    // ASan holds freed blocks in its quarantine (256 MiB by default), so the
    // resident set says nothing about what the cache keeps; bytes() above does.
    (void)grown;
#else
    EXPECT_LT(grown, std::size_t(32) << 20) << "resident memory grew by " << (grown >> 20) << " MiB";
#endif
}
