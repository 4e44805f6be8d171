// Colour conversion throughput, in pixels per second (items_per_second), 1 and 2 threads.

#include <benchmark/benchmark.h>

#include <appear/color/convert_image.h>
#include <appear/color/delta_e.h>
#include <appear/color/lab.h>

#include "bench_images.h"

namespace {

using namespace appear;

const Image& photo1M() {
    static const Image img = bench::benchPhoto(1024);
    return img;
}

// Encoded sRGB input, as an 8-bit photo decodes to.
const Image& encoded1M() {
    static const Image img = [] {
        Image e(1024, 1024, 3);
        srgbEncodeImage(photo1M(), e, 0);
        return e;
    }();
    return img;
}

void BM_SrgbToLab(benchmark::State& state) {
    const Image& src = encoded1M();
    Image dst(src.width(), src.height(), 3);
    for (auto _ : state) {
        srgbToLabImage(src, dst, int(state.range(0)));
        benchmark::DoNotOptimize(dst.data());
    }
    state.SetItemsProcessed(state.iterations() * src.pixelCount());
}
BENCHMARK(BM_SrgbToLab)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LinearToLab(benchmark::State& state) {
    const Image& src = photo1M();
    Image dst(src.width(), src.height(), 3);
    for (auto _ : state) {
        linearRgbToLabImage(src, dst, int(state.range(0)));
        benchmark::DoNotOptimize(dst.data());
    }
    state.SetItemsProcessed(state.iterations() * src.pixelCount());
}
BENCHMARK(BM_LinearToLab)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The double-precision scalar path, for the ratio against the batch kernel.
void BM_SrgbToLabScalarDouble(benchmark::State& state) {
    const Image& src = encoded1M();
    for (auto _ : state) {
        double acc = 0;
        for (std::ptrdiff_t i = 0; i < src.pixelCount(); ++i) {
            const float* p = src.data() + 3 * i;
            acc += srgbToLab({p[0], p[1], p[2]}).L;
        }
        benchmark::DoNotOptimize(acc);
    }
    state.SetItemsProcessed(state.iterations() * src.pixelCount());
}
BENCHMARK(BM_SrgbToLabScalarDouble)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DeltaE2000(benchmark::State& state) {
    double acc = 0;
    const Lab a{50, 2.6772, -79.7751}, b{50, 0, -82.7485};
    for (auto _ : state) {
        acc += deltaE2000(a, b);
        benchmark::DoNotOptimize(acc);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DeltaE2000);

void BM_SmokeSrgbToLab(benchmark::State& state) {
    Image src(64, 64, 3, 0.5f), dst(64, 64, 3);
    for (auto _ : state) srgbToLabImage(src, dst, 1);
}
BENCHMARK(BM_SmokeSrgbToLab);

}  // namespace

BENCHMARK_MAIN();
