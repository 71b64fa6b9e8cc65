// CPU hot paths: glTF import of a large mesh, normal generation, the hidden
// shells' surface checks, preset parsing. (Texture generation is in texture_generator_bench.cpp, which also
// holds main(); these register statically.)

#include <fur/mesh/gltf_import.hpp>
#include <fur/mesh/mesh.hpp>
#include <fur/mesh/shapes.hpp>
#include <fur/preset/builtin_presets.hpp>
#include <fur/preset/preset_io.hpp>
#include <fur/render/hidden_shells.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

constexpr int kGrid = 708; // 708 x 708 quads = 1,002,528 triangles

// A heightfield grid as a .glb with positions and u32 indices only, so the
// import also generates normals and UVs as it would for a bare scan.
const std::string& largeGlb()
{
    static const std::string path = [] {
        const int n = kGrid + 1;
        std::vector<float> positions;
        positions.reserve(std::size_t(n) * n * 3);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                positions.push_back(float(i));
                positions.push_back(float(j));
                positions.push_back(std::sin(i * 0.05f) * std::cos(j * 0.07f) * 10.0f);
            }
        std::vector<std::uint32_t> indices;
        for (int j = 0; j < kGrid; ++j)
            for (int i = 0; i < kGrid; ++i) {
                const std::uint32_t a = std::uint32_t(j * n + i), b = a + 1, c = a + std::uint32_t(n),
                                    d = c + 1;
                indices.insert(indices.end(), {a, b, d, a, d, c});
            }
        const std::size_t posBytes = positions.size() * 4, idxBytes = indices.size() * 4;
        const std::string json =
            R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
            R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
            R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" +
            std::to_string(n * n) + R"(,"type":"VEC3","min":[0,0,-10],"max":[)" + std::to_string(kGrid) +
            "," + std::to_string(kGrid) + R"(,10]},{"bufferView":1,"componentType":5125,"count":)" +
            std::to_string(indices.size()) +
            R"(,"type":"SCALAR"}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" +
            std::to_string(posBytes) + R"(},{"buffer":0,"byteOffset":)" + std::to_string(posBytes) +
            R"(,"byteLength":)" + std::to_string(idxBytes) + R"(}],"buffers":[{"byteLength":)" +
            std::to_string(posBytes + idxBytes) + "}]}";
        std::string paddedJson = json;
        while (paddedJson.size() % 4)
            paddedJson += ' ';
        const auto u32 = [](std::ofstream& out, std::uint32_t v) {
            out.write(reinterpret_cast<const char*>(&v), 4);
        };
        const std::string file = (std::filesystem::temp_directory_path() / "fur-bench-large.glb").string();
        std::ofstream out(file, std::ios::binary);
        const std::uint32_t binBytes = std::uint32_t(posBytes + idxBytes);
        u32(out, 0x46546C67); // "glTF"
        u32(out, 2);
        u32(out, std::uint32_t(12 + 8 + paddedJson.size() + 8 + binBytes));
        u32(out, std::uint32_t(paddedJson.size()));
        u32(out, 0x4E4F534A); // "JSON"
        out.write(paddedJson.data(), std::streamsize(paddedJson.size()));
        u32(out, binBytes);
        u32(out, 0x004E4942); // "BIN"
        out.write(reinterpret_cast<const char*>(positions.data()), std::streamsize(posBytes));
        out.write(reinterpret_cast<const char*>(indices.data()), std::streamsize(idxBytes));
        return file;
    }();
    return path;
}

void importLargeGlb(benchmark::State& state)
{
    const std::string& path = largeGlb();
    std::size_t triangles = 0;
    for (auto _ : state) {
        const fur::ImportedMesh m = fur::importGltf(path);
        triangles = m.mesh.triangleCount();
        benchmark::DoNotOptimize(m.mesh.normals.data());
    }
    state.counters["triangles"] = double(triangles);
    state.SetItemsProcessed(state.iterations() * std::int64_t(triangles));
}
BENCHMARK(importLargeGlb)->Unit(benchmark::kMillisecond);

void generateNormalsLarge(benchmark::State& state)
{
    fur::Mesh mesh = fur::importGltf(largeGlb()).mesh;
    const auto weighting = state.range(0) == 0 ? fur::NormalWeighting::Angle : fur::NormalWeighting::Area;
    for (auto _ : state) {
        fur::generateNormals(mesh, weighting);
        benchmark::DoNotOptimize(mesh.normals.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.triangleCount()));
    state.SetLabel(state.range(0) == 0 ? "angle-weighted" : "area-weighted");
}
BENCHMARK(generateNormalsLarge)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// What a mesh upload asks for the hidden shells' clip (GpuMesh::upload):
// whether the mesh may be clipped and each vertex's clip facing, on a
// closed UV sphere of 998,000 triangles (every check runs to the end).
void hiddenShellSurfaceLarge(benchmark::State& state)
{
    const fur::Mesh mesh = fur::makeUvSphere(25.0, 1000, 500);
    for (auto _ : state) {
        const fur::HiddenShellSurface s = fur::hiddenShellSurface(mesh);
        benchmark::DoNotOptimize(s.clippable);
        benchmark::DoNotOptimize(s.clipFacing.data());
    }
    state.counters["triangles"] = double(mesh.triangleCount());
    state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.triangleCount()));
}
BENCHMARK(hiddenShellSurfaceLarge)->Unit(benchmark::kMillisecond);

void parseBuiltinPreset(benchmark::State& state)
{
    const std::string& json = fur::builtinPresets().front().json;
    for (auto _ : state) {
        fur::Preset p = fur::parsePreset(json, "leopard.json");
        benchmark::DoNotOptimize(p.shells.layers);
    }
}
BENCHMARK(parseBuiltinPreset)->Unit(benchmark::kMicrosecond);

void writePreset(benchmark::State& state)
{
    const fur::Preset p = fur::defaultPreset();
    for (auto _ : state) {
        std::string text = fur::presetToJson(p);
        benchmark::DoNotOptimize(text.data());
    }
}
BENCHMARK(writePreset)->Unit(benchmark::kMicrosecond);

} // namespace
