#include <furtest/test_support.hpp>

#include <gtest/gtest.h>

#include <random>
#include <sstream>

namespace furtest {

TempDir::TempDir()
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device rd;
    m_path = std::filesystem::temp_directory_path() /
             ("fur-test-" + std::string(info ? info->name() : "x") + "-" + std::to_string(rd()));
    std::filesystem::create_directories(m_path);
}

TempDir::~TempDir()
{
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
}

std::string readFile(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFile(const std::string& path, const std::string& content)
{
    std::ofstream(path, std::ios::binary) << content;
}

fur::Image patternedImage(int width, int height, int channels, unsigned seed)
{
    fur::Image image(width, height, channels);
    unsigned h = seed;
    for (float& v : image.pixels) {
        h = h * 1664525u + 1013904223u;
        v = float((h >> 24) % 256u) / 255.0f;
    }
    return image;
}

} // namespace furtest
