// Compression in manifold coordinates (issue 5 budget, 2 cores): encoding >= 20 MPixel/s, on a
// 12 MPixel photograph with the fruit SOM 1D coder, 6 + 4 bits; side by side in the same run, the
// class coder with trained codebooks, the uniform CIELAB baseline at 5 + 5 bits (a conversion and
// two roundings: the floor of what any CIELAB-based coder costs), the decode, and building the
// coder (its nearest-point table).

#include <cstdlib>

#include <malloc.h>

#include <benchmark/benchmark.h>

#include <appear/manifold/compression.h>

#include "bench_fruit.h"
#include "bench_images.h"

using namespace appear;

namespace {

// 4000 x 3000: the 1 MPixel photograph tiled.
const Image& photo12() {
    static const double gains[3] = {1.0, 1.0, 1.0};
    static const Image img = bench::benchPhoto12(gains);
    return img;
}

const Manifold& manifold() {
    static const Manifold m = bench::fruitData(false, 0).manifold;
    return m;
}

ChromaBits bits64() {
    ChromaBits b;
    b.t[0] = 6, b.residual[0] = 4;
    return b;
}

void BM_CompressionEncode(benchmark::State& state) {
    const Image& img = photo12();
    const ChromaCoordinates coords(manifold());
    for (auto _ : state)
        benchmark::DoNotOptimize(encodeChroma(img, coords, bits64(), {}, int(state.range(0))));
    state.SetItemsProcessed(state.iterations() * img.pixelCount());
}
BENCHMARK(BM_CompressionEncode)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The class coder: Lloyd–Max codebooks (trained here on the photograph itself; what they were
// trained on does not change the cost), three binary searches per pixel instead of three roundings.
void BM_CompressionEncodeTrained(benchmark::State& state) {
    const Image& img = photo12();
    const ChromaCoordinates coords(manifold());
    const ConditionalCodebooks books =
        fitChromaCodebooks({img.view()}, {std::span<const uint8_t>{}}, coords, bits64(), 2);
    for (auto _ : state)
        benchmark::DoNotOptimize(
            encodeChromaTrained(img, coords, bits64(), books, int(state.range(0))));
    state.SetItemsProcessed(state.iterations() * img.pixelCount());
}
BENCHMARK(BM_CompressionEncodeTrained)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CompressionDecode(benchmark::State& state) {
    const Image& img = photo12();
    const ChromaCoordinates coords(manifold());
    const ChromaCodes codes = encodeChroma(img, coords, bits64(), {}, 2);
    for (auto _ : state) benchmark::DoNotOptimize(decodeChroma(codes, coords, 2));
    state.SetItemsProcessed(state.iterations() * img.pixelCount());
}
BENCHMARK(BM_CompressionDecode)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CielabQuantize(benchmark::State& state) {
    const Image& img = photo12();
    for (auto _ : state) benchmark::DoNotOptimize(quantizeLabChroma(img, 0, 5, 5, {}, 2));
    state.SetItemsProcessed(state.iterations() * img.pixelCount());
}
BENCHMARK(BM_CielabQuantize)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CompressionCoder(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(ChromaCoordinates(manifold()));
}
BENCHMARK(BM_CompressionCoder)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SmokeCompression(benchmark::State& state) {
    Image img(64, 48, 3, 0.4f);
    for (auto _ : state) benchmark::DoNotOptimize(quantizeLabChroma(img, 0, 4, 4));
}
BENCHMARK(BM_SmokeCompression);

}  // namespace

int main(int argc, char** argv) {
    // glibc returns every large buffer to the kernel on free and faults it in again on the next
    // call; a batch tool reuses them. Keep freed memory in the heap so that the runs measure the
    // coder, not the virtual machine's page faults (docs/benchmarks.md has both figures).
    if (!std::getenv("APPEAR_BENCH_SYSTEM_MALLOC")) {
        mallopt(M_MMAP_THRESHOLD, 1 << 30);
        mallopt(M_TRIM_THRESHOLD, 1 << 30);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
