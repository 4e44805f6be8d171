// Manifold reductions from a prepared histogram (issue 3's budget: 1D SOM <= 50 ms, 2D SOM <=
// 200 ms, MDS <= 200 ms median on 2 cores), with the reference variants side by side.

#include <benchmark/benchmark.h>

#include <appear/manifold/acquire.h>
#include <appear/manifold/projection.h>
#include <appear/manifold/reduce.h>

#include "bench_images.h"

namespace {

using namespace appear;

// The photo's colours, sampled as acquisition would (1M samples, CIELAB, 16^3, alpha 15%).
const CompactColors& prepared() {
    static const CompactColors c = [] {
        const Image photo = bench::benchPhoto(1024);
        Histogram3 h(SourceSpace::Lab, 16);
        addImageSamples(h, photo, {}, 1000000, 1, 0);
        return compactColors(h);
    }();
    return c;
}

// A larger input for MDS (O(l^2 log l) distances): every non-empty bin of the photo at 16^3.
const CompactColors& preparedLarge() {
    static const CompactColors c = [] {
        const Image photo = bench::benchPhoto(1024);
        Histogram3 h(SourceSpace::Lab, 16);
        addImageSamples(h, photo, {}, 1000000, 1, 0);
        DensityParams dp;
        dp.keepFraction = 1.0;
        return compactColors(h, dp);
    }();
    return c;
}

void run(benchmark::State& state, ReductionMethod method, int dim, int candidates = 2,
         int steps = 0) {
    ReductionParams p;
    p.method = method;
    p.dim = dim;
    p.som.bmuCandidates = candidates;
    if (steps > 0) p.som.steps1D = p.som.steps2D = steps;
    const int threads = int(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(reduce(prepared(), p, threads).nodes().data());
    state.counters["colours"] = double(prepared().points.size());
}

void BM_Som1D(benchmark::State& s) {
    run(s, ReductionMethod::Som, 1);
}
void BM_Som2D(benchmark::State& s) {
    run(s, ReductionMethod::Som, 2);
}
void BM_Mds1D(benchmark::State& s) {
    run(s, ReductionMethod::Mds, 1);
}
void BM_Mds2D(benchmark::State& s) {
    run(s, ReductionMethod::Mds, 2);
}
void BM_Pca1D(benchmark::State& s) {
    run(s, ReductionMethod::Pca, 1);
}
void BM_Mds2DLarge(benchmark::State& state) {
    ReductionParams p;
    p.method = ReductionMethod::Mds;
    p.dim = 2;
    for (auto _ : state)
        benchmark::DoNotOptimize(reduce(preparedLarge(), p, int(state.range(0))).nodes().data());
    state.counters["colours"] = double(preparedLarge().points.size());
}
// The reference BMU search: CIEDE2000 against every node.
void BM_Som1DExactBmu(benchmark::State& s) {
    run(s, ReductionMethod::Som, 1, 0);
}
// CIELAB distance only (no CIEDE2000 ranking): what the CIEDE2000 step costs.
void BM_Som1DLabBmu(benchmark::State& s) {
    run(s, ReductionMethod::Som, 1, 1);
}
void BM_SmokeSom(benchmark::State& s) {
    run(s, ReductionMethod::Som, 2, 2, 20);
}

BENCHMARK(BM_Som1D)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Som2D)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Mds1D)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Mds2D)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Mds2DLarge)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Pca1D)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Som1DExactBmu)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Som1DLabBmu)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SmokeSom)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Projection alpha_f: exact per colour, and the 33^3 table built from it.
void BM_Projection(benchmark::State& state) {
    ReductionParams p;
    p.dim = int(state.range(0));
    const ManifoldProjector proj(reduce(prepared(), p));
    double t = 0;
    for (auto _ : state) {
        t += 0.618;
        benchmark::DoNotOptimize(
            proj.project({50 + 30 * std::sin(t), 40 * std::cos(t), 30 * std::sin(2 * t)}));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Projection)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
