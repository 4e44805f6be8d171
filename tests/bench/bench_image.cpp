// Image kernels: the bilateral filter on 1 MPixel (sigma_s = 8 px, sigma_r = 0.1), blur, resize.

#include <benchmark/benchmark.h>

#include <appear/image/bilateral.h>
#include <appear/image/gaussian_blur.h>
#include <appear/image/resize.h>

#include "bench_images.h"

namespace {

using namespace appear;

const Image& photo(int size) {
    static const Image img1024 = bench::benchPhoto(1024);
    static const Image img256 = bench::benchPhoto(256);
    return size == 1024 ? img1024 : img256;
}

void BM_BilateralLattice1M(benchmark::State& state) {
    const Image& src = photo(1024);
    Image dst(src.width(), src.height(), 3);
    BilateralParams p;  // sigma_s = 8, sigma_r = 0.1, lattice
    for (auto _ : state) bilateralFilter(src, src, dst, p, int(state.range(0)));
    state.SetItemsProcessed(state.iterations() * src.pixelCount());
}
BENCHMARK(BM_BilateralLattice1M)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The exact filter on 1/16 of the area: multiply by 16 for the 1 MPixel cost.
void BM_BilateralExact256(benchmark::State& state) {
    const Image& src = photo(256);
    Image dst(src.width(), src.height(), 3);
    BilateralParams p;
    p.method = BilateralMethod::Exact;
    for (auto _ : state) bilateralFilter(src, src, dst, p, 2);
    state.SetItemsProcessed(state.iterations() * src.pixelCount());
}
BENCHMARK(BM_BilateralExact256)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GaussianBlur1M(benchmark::State& state) {
    const Image& src = photo(1024);
    Image dst(src.width(), src.height(), 3);
    for (auto _ : state) gaussianBlur(src, dst, 8.0, 2);
    state.SetItemsProcessed(state.iterations() * src.pixelCount());
}
BENCHMARK(BM_GaussianBlur1M)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ResizeHalf1M(benchmark::State& state) {
    const Image& src = photo(1024);
    for (auto _ : state) benchmark::DoNotOptimize(resize(src, 512, 512, 2));
    state.SetItemsProcessed(state.iterations() * src.pixelCount());
}
BENCHMARK(BM_ResizeHalf1M)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SmokeBilateral(benchmark::State& state) {
    Image src(32, 32, 3, 0.5f), dst(32, 32, 3);
    BilateralParams p;
    for (auto _ : state) bilateralFilter(src, src, dst, p, 1);
}
BENCHMARK(BM_SmokeBilateral);

}  // namespace

BENCHMARK_MAIN();
