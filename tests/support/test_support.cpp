#include <furtest/test_support.hpp>

#include <glm/geometric.hpp>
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

fur::Mesh splitUnitCube()
{
    fur::Mesh m;
    const glm::vec3 corners[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    for (const auto& face : faces) {
        const auto first = std::uint32_t(m.positions.size());
        const glm::vec3 normal = glm::normalize(
            glm::cross(corners[face[1]] - corners[face[0]], corners[face[2]] - corners[face[0]]));
        for (int k = 0; k < 4; ++k) {
            m.positions.push_back(corners[face[k]]);
            m.normals.push_back(normal);
            m.uvs.emplace_back(0.0f);
        }
        m.indices.insert(m.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
    }
    return m;
}

fur::Mesh flatShaded(const fur::Mesh& mesh)
{
    fur::Mesh flat;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                        c = mesh.positions[mesh.indices[t + 2]];
        const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
        for (std::size_t k = 0; k < 3; ++k) {
            flat.indices.push_back(std::uint32_t(flat.positions.size()));
            flat.positions.push_back(mesh.positions[mesh.indices[t + k]]);
            flat.normals.push_back(normal);
            flat.uvs.push_back(mesh.uvs[mesh.indices[t + k]]);
        }
    }
    flat.up = mesh.up;
    return flat;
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
