// Time to generate each built-in procedural texture at 1024², the size a
// user may ask for in the editor: the requirement is well under a second per
// texture, single-threaded. Measured here rather than asserted in a timed
// test, because a loaded CI machine would make such a test flaky.

#include <fur/texture/texture_generator.hpp>

#include <benchmark/benchmark.h>

#include <string>

namespace {

void generate(benchmark::State& state, const std::string& name)
{
    fur::GeneratorSpec spec;
    spec.name = name;
    spec.size = int(state.range(0));
    spec.seed = 1;
    for (auto _ : state) {
        fur::Image image = fur::generateTexture(spec);
        benchmark::DoNotOptimize(image.pixels.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * spec.size * spec.size); // texels
}

} // namespace

int main(int argc, char** argv)
{
    // One benchmark per registered generator, so a new generator is timed
    // without touching this file.
    for (const fur::GeneratorInfo& info : fur::textureGenerators()) {
        benchmark::RegisterBenchmark(("generateTexture/" + info.name).c_str(), generate, info.name)
            ->Arg(256)
            ->Arg(1024)
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
