// The comb brush's picking (fur/mesh/mesh_picker.hpp): building the
// hierarchy and one pick on a mesh of about 100k triangles, the issue's
// target being at most 5 ms a pick; and one comb dab on that mesh.

#include <fur/groom/comb_brush.hpp>
#include <fur/mesh/mesh_picker.hpp>
#include <fur/mesh/shapes.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

// 317 x 158 segments: 100,172 triangles.
const fur::Mesh& sphere100k()
{
    static const fur::Mesh mesh = fur::makeUvSphere(25.0, 317, 158);
    return mesh;
}

std::vector<glm::dvec3> positionsOf(const fur::Mesh& mesh)
{
    return {mesh.positions.begin(), mesh.positions.end()};
}

void buildPicker100k(benchmark::State& state)
{
    const fur::Mesh& mesh = sphere100k();
    for (auto _ : state)
        benchmark::DoNotOptimize(fur::MeshPicker(positionsOf(mesh), mesh.indices));
    state.counters["triangles"] = double(mesh.triangleCount());
}
BENCHMARK(buildPicker100k)->Unit(benchmark::kMillisecond);

// Rays from around the sphere towards random points near its centre: about
// half hit, as a cursor over a model does.
void pick100k(benchmark::State& state)
{
    const fur::Mesh& mesh = sphere100k();
    const fur::MeshPicker picker(positionsOf(mesh), mesh.indices);
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<std::pair<glm::dvec3, glm::dvec3>> rays;
    for (int i = 0; i < 1024; ++i) {
        const glm::dvec3 origin(unit(random) * 90.0, unit(random) * 90.0, 60.0 + unit(random) * 20.0);
        const glm::dvec3 target(unit(random) * 35.0, unit(random) * 35.0, unit(random) * 10.0);
        rays.emplace_back(origin, target - origin);
    }
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        const auto& [origin, direction] = rays[i++ % rays.size()];
        const auto hit = picker.pick(origin, direction);
        hits += hit.has_value();
        benchmark::DoNotOptimize(hit);
    }
    state.counters["hit share"] = double(hits) / double(std::max<std::size_t>(i, 1));
    state.counters["triangles"] = double(mesh.triangleCount());
}
BENCHMARK(pick100k)->Unit(benchmark::kMicrosecond);

// One comb dab of radius 2 (about 90 triangles) into a 1024 x 1024 map.
void combDab100k(benchmark::State& state)
{
    const fur::Mesh& mesh = sphere100k();
    const fur::BrushSurface surface(mesh);
    fur::Image map(1024, 1024, 2);
    std::fill(map.pixels.begin(), map.pixels.end(), 0.5f);
    const fur::BrushSettings brush{fur::BrushMode::Comb, 2.0, 0.3, 0.5};
    for (auto _ : state)
        benchmark::DoNotOptimize(
            fur::CombBrush::dab(map, surface, {25.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.5, 0.2}, brush));
}
BENCHMARK(combDab100k)->Unit(benchmark::kMicrosecond);

} // namespace
