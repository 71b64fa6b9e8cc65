#pragma once
// Helpers shared by the core tests: a fresh temporary folder per test.

#include <fur/image/image.hpp>
#include <fur/mesh/mesh.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace furtest {

class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return m_path; }
    std::string file(const std::string& name) const { return (m_path / name).string(); }

private:
    std::filesystem::path m_path;
};

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& content);

// A deterministic image of `channels` with values k/255 spread over [0, 1]
// from `seed` (8-bit exact, so an upload keeps them).
fur::Image patternedImage(int width, int height, int channels, unsigned seed);

// A unit cube (0..1 on each axis) as six faces of four vertices each, split
// at every corner as a mesh with per-face normals or UVs is: two triangles a
// face, counter-clockwise seen from outside, each vertex with its face's
// normal and UV (0, 0).
fur::Mesh splitUnitCube();

// `mesh` flat-shaded: every triangle its own three vertices, each with the
// triangle's face normal (UVs kept), as an exporter's hard edges give.
fur::Mesh flatShaded(const fur::Mesh& mesh);

} // namespace furtest
