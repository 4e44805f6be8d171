// Pairwise alignment (issue 6, thesis §6.2.1): a 256 x 256 pair of the samples' fruit
// photographs on the white working canvas, thesis parameters (r = 80 px, l = 8), the default
// coarse-to-fine search against the exhaustive one, and the stages on their own.

#include <benchmark/benchmark.h>

#include <appear/subspace/canvas.h>
#include <appear/subspace/pairwise_alignment.h>

#include "bench_images.h"

using namespace appear;

namespace {

// Two canvases in CIELAB: two fruit photographs when the samples are fetched, else two
// different crops of the synthetic bench photograph.
struct Pair {
    Image a, b;
};
const Pair& pair256() {
    static const Pair p = [] {
        std::vector<Image> photos = bench::benchSampleImages("stamps/food/fruit", 2);
        if (photos.size() < 2) {
            const Image big = bench::benchPhoto(600);
            photos = {Image::copyOf(big.view().region(0, 0, 400, 400)), Image::copyOf(big.view().region(100, 60, 400, 400))};
        }
        return Pair{canvasLab(toCanvas(photos[0].view()).view()), canvasLab(toCanvas(photos[1].view()).view())};
    }();
    return p;
}

void BM_AlignPair256(benchmark::State& state) {
    PairwiseParams params;
    params.levels = int(state.range(0));
    const Pair& p = pair256();
    for (auto _ : state) benchmark::DoNotOptimize(alignPair(p.a.view(), p.b.view(), params, 2));
}
BENCHMARK(BM_AlignPair256)->Arg(3)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MatchPatches256(benchmark::State& state) {
    PairwiseParams params;
    params.levels = int(state.range(0));
    const Pair& p = pair256();
    for (auto _ : state) benchmark::DoNotOptimize(matchPatches(p.b.view(), p.a.view(), params, 2));
}
BENCHMARK(BM_MatchPatches256)->Arg(3)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RegularizeStages256(benchmark::State& state) {
    const PairwiseParams params;
    const Pair& p = pair256();
    const PairAlignment al = alignPair(p.a.view(), p.b.view(), params, 2);
    for (auto _ : state) {
        const Flow g = confidenceBlur(al.matchBa.flow, al.confidenceBa, params, 2);
        benchmark::DoNotOptimize(rigidRegularize(g, params.rigidSize, 2));
    }
}
BENCHMARK(BM_RegularizeStages256)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SmokeAlignPair(benchmark::State& state) {
    PairwiseParams params;
    params.searchRadius = 0.2;
    const Image a = canvasLab(toCanvas(bench::benchPhoto(64).view(), CanvasParams{32}).view());
    for (auto _ : state) benchmark::DoNotOptimize(alignPair(a.view(), a.view(), params, 1));
}
BENCHMARK(BM_SmokeAlignPair);

}  // namespace

BENCHMARK_MAIN();
