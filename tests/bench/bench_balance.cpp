// White balance (issue 5 budgets, 2 cores): the on-manifold estimate on a 12 MPixel image <= 1 s
// (with and without building the class's distance table), the correction >= 50 MPixel/s; grey
// world side by side as the baseline.

#include <benchmark/benchmark.h>

#include <appear/balance/baselines.h>
#include <appear/balance/on_manifold.h>

#include "bench_fruit.h"
#include "bench_images.h"

using namespace appear;

namespace {

// 4000 x 3000: the 1 MPixel photograph tiled, under a warm cast.
const Image& photo12() {
    static const double gains[3] = {1.2, 1.0, 0.7};
    static const Image img = bench::benchPhoto12(gains);
    return img;
}

const Manifold& manifold() {
    static const Manifold m = bench::fruitData(false, 0).manifold;
    return m;
}

void BM_OnManifoldEstimateWithTable(benchmark::State& state) {
    const Image& img = photo12();
    for (auto _ : state) {
        const OnManifoldClass cls(manifold(), OnManifoldParams{}, 2);
        benchmark::DoNotOptimize(estimateOnManifold(img, {{&cls, {}}}, 2));
    }
    state.SetItemsProcessed(state.iterations() * img.pixelCount());
}
BENCHMARK(BM_OnManifoldEstimateWithTable)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OnManifoldEstimate(benchmark::State& state) {
    const Image& img = photo12();
    const OnManifoldClass cls(manifold(), OnManifoldParams{}, 2);
    for (auto _ : state)
        benchmark::DoNotOptimize(estimateOnManifold(img, {{&cls, {}}}, int(state.range(0))));
    state.SetItemsProcessed(state.iterations() * img.pixelCount());
}
BENCHMARK(BM_OnManifoldEstimate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GreyWorldEstimate(benchmark::State& state) {
    const Image& img = photo12();
    for (auto _ : state)
        benchmark::DoNotOptimize(estimateBaseline(img, {}, BaselineMethod::GreyWorld, {}, 2));
    state.SetItemsProcessed(state.iterations() * img.pixelCount());
}
BENCHMARK(BM_GreyWorldEstimate)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Correct(benchmark::State& state) {
    Image img = photo12();
    for (auto _ : state) {
        correctIlluminant(img, {1.01, 1.0, 0.99}, int(state.range(0)));
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * img.pixelCount());
}
BENCHMARK(BM_Correct)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SmokeBalance(benchmark::State& state) {
    Image img(64, 48, 3, 0.4f);
    for (auto _ : state)
        benchmark::DoNotOptimize(estimateBaseline(img, {}, BaselineMethod::ShadesOfGrey));
}
BENCHMARK(BM_SmokeBalance);

}  // namespace

BENCHMARK_MAIN();
