// Shape and colour subspaces (issue 6, thesis ch. 6): pairwise alignment of a 256 x 256 pair of
// the samples' fruit photographs on the white working canvas, thesis parameters (r = 80 px,
// l = 8), coarse-to-fine at 3 and 2 levels, and the stages on their own; an edit at 32 x 32
// subspace resolution with m = 20; the transfer of an edit to a 1-MPixel query.

#include <algorithm>

#include <benchmark/benchmark.h>

#include <appear/color/convert_image.h>

#include <appear/subspace/canvas.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/instance.h>
#include <appear/subspace/pairwise_alignment.h>
#include <appear/subspace/transfer.h>
#include "fixtures/alignment_ground_truth.h"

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
            photos = {Image::copyOf(big.view().region(0, 0, 400, 400)),
                      Image::copyOf(big.view().region(100, 60, 400, 400))};
        }
        return Pair{canvasLab(toCanvas(photos[0].view()).view()),
                    canvasLab(toCanvas(photos[1].view()).view())};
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

// A subspace with m = 20 at 32 x 32: 24 deformed and recoloured versions of a fish photograph
// with their known deformations as the alignment (the edit's cost does not depend on how the
// class was aligned).
struct Class {
    std::vector<Image> canvases;
    SyntheticCollection family;
    Subspace subspace;
};
const Class& class24() {
    static const Class c = [] {
        Class k;
        std::vector<Image> photos = bench::benchSampleImages("stamps/animals/fish", 1);
        if (photos.empty()) photos = {bench::benchPhoto(256)};
        const Image base = toCanvas(photos[0].view());
        SyntheticCollectionParams sp;
        sp.images = 24;
        k.family = makeSyntheticCollection(base.view(), sp, 2);
        CollectionAlignment al;
        al.graph =
            buildAlignmentGraph(std::vector<std::vector<double>>(24, std::vector<double>(24, 0.0)));
        for (int i = 0; i < 24; ++i) {
            Image canvas = base;  // the family's colours on the base's alpha, pulled through D_i
            Image rgb(256, 256, 3);
            labToLinearRgbImage(k.family.labs[size_t(i)].view(), rgb.view(), 2);
            Image alpha = warpByFlow(base.view(), k.family.deformation[size_t(i)], 2);
            for (int64_t p = 0; p < canvas.pixelCount(); ++p) {
                for (int ch = 0; ch < 3; ++ch)
                    canvas.data()[4 * p + ch] = std::clamp(rgb.data()[3 * p + ch], 0.0f, 1.0f);
                canvas.data()[4 * p + 3] = alpha.data()[4 * p + 3];
            }
            k.canvases.push_back(std::move(canvas));
            al.backward.push_back(
                trueFlow(k.family.deformation[0], k.family.deformation[size_t(i)], 2));
            al.forward.push_back(Flow(256, 256));
        }
        al.kept.assign(24, true), al.ssim.assign(24, 1.0);
        const float white[3] = {1, 1, 1};
        k.subspace = buildSubspace(k.canvases, al, SubspaceParams{}, white, 2);
        return k;
    }();
    return c;
}

void BM_EditSolve32(benchmark::State& state) {
    const Class& c = class24();
    Image strokes(256, 256, 4, 0.0f);
    for (int y = 100; y < 140; ++y)
        for (int x = 90; x < 150; ++x) strokes.at(x, y, 0) = 0.9f, strokes.at(x, y, 3) = 1.0f;
    const std::vector<PointMove> moves = {{200, 120, 210, 100}};
    const Flow toQuery = trueFlow(c.family.deformation[0], c.family.deformation[5], 2);
    // Once per query; then every change of the strokes or moves is an edit.
    const PreparedQuery query = prepareQuery(c.subspace, c.canvases[5], toQuery, 2);
    for (auto _ : state) {
        const EditTarget t = editTarget(c.subspace, query, strokes, moves, EditParams{}, 2);
        benchmark::DoNotOptimize(reconstruct(c.subspace, solveEdit(c.subspace, t, EditParams{})));
    }
    state.counters["m"] = c.subspace.size();
}
BENCHMARK(BM_EditSolve32)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Transfer1M(benchmark::State& state) {
    const Class& c = class24();
    const std::vector<float> guidance = reconstruct(c.subspace, c.subspace.coordinates[9]);
    const Flow toQuery = trueFlow(c.family.deformation[0], c.family.deformation[5], 2);
    CanvasParams full;
    full.size = 1024;
    const Image query = toCanvas(c.canvases[5].view(), full, 2);
    TransferParams tp;
    tp.colour.step = int(state.range(0));
    for (auto _ : state)
        benchmark::DoNotOptimize(transferEdit(c.subspace, query, toQuery, guidance, tp, 2));
    state.SetItemsProcessed(state.iterations() * query.pixelCount());
}
BENCHMARK(BM_Transfer1M)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Pasting an edited 1-MPixel instance back into a 12-MPixel photograph (thesis §6.3.3): in place
// (the old instance's pixels filled by push-pull around it first) against a clone (compositing
// only). The edit and its transfer are measured above.
void BM_PasteInstance12M(benchmark::State& state) {
    const Class& c = class24();
    CanvasParams full;
    full.size = 1024;
    const Image instance = toCanvas(c.canvases[5].view(), full, 2);
    constexpr int W = 4000, H = 3000, X = 1500, Y = 900;
    Image photo(W, H, 3, 0.3f);
    std::vector<float> mask(size_t(W) * H, 0.0f);
    for (int y = 0; y < 1024; ++y)
        for (int x = 0; x < 1024; ++x) {
            const float* p = instance.pixel(x, y);
            for (int k = 0; k < 3; ++k) photo.at(X + x, Y + y, k) = p[3] * p[k] + (1 - p[3]) * 0.3f;
            mask[size_t(Y + y) * W + size_t(X + x)] = p[3];
        }
    const PixelBox box = instanceBox(mask, W, H);
    const Image edited = cutInstance(photo.view(), mask, box);
    const PasteMode mode = state.range(0) == 0 ? PasteMode::InPlace : PasteMode::Clone;
    for (auto _ : state)
        benchmark::DoNotOptimize(pasteInstance(photo.view(), mask, box, edited, mode, 0, 0, 2));
    state.SetItemsProcessed(state.iterations() * int64_t(W) * H);
}
BENCHMARK(BM_PasteInstance12M)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SmokeAlignPair(benchmark::State& state) {
    PairwiseParams params;
    params.searchRadius = 0.2;
    const Image a = canvasLab(toCanvas(bench::benchPhoto(64).view(), CanvasParams{32}).view());
    for (auto _ : state) benchmark::DoNotOptimize(alignPair(a.view(), a.view(), params, 1));
}
BENCHMARK(BM_SmokeAlignPair);

}  // namespace

BENCHMARK_MAIN();
