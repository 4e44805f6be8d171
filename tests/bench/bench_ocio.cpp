// PROJECT through the direct processor (issue 4 budget: >= 20 MPixel/s on 2 cores with the
// TABLE processor), side by side with the real OpenColorIO CPU processor applying the same
// baked CLF transforms and with the exact per-pixel processor, on a 1 MPixel photograph.

#include <benchmark/benchmark.h>

#include <OpenColorIO/OpenColorIO.h>

#include <appear/color/convert_image.h>
#include <appear/ocio/Bake.h>
#include <appear/ocio/ManifoldTransform.h>
#include <appear/util/parallel.h>

#include "bench_fruit.h"
#include "bench_images.h"

using namespace appear;
namespace OCIO = OCIO_NAMESPACE;

namespace {

struct Fixture {
    ocio::ManifoldTransformRcPtr transform;
    std::vector<float> photo;  // packed linear RGB
    long width = 0, height = 0;
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture x;
        x.transform = ocio::ManifoldTransform::Create();
        x.transform->setManifold(bench::fruitData(false, 0).manifold);
        x.transform->setStrength(0.7);
        x.transform->setRadius(10);
        const Image img = bench::benchPhoto(1024);
        x.width = img.width(), x.height = img.height();
        x.photo.resize(size_t(3 * x.width * x.height));
        for (int64_t i = 0; i < img.pixelCount(); ++i)
            for (int k = 0; k < 3; ++k)
                x.photo[size_t(3 * i + k)] =
                    img.data()[size_t(img.channels()) * size_t(i) + size_t(k)];
        return x;
    }();
    return f;
}

void BM_ProjectTable(benchmark::State& state) {
    // Steady state: a first application outside the loop evaluates the nodes the photograph
    // needs (BM_ProjectTableFirst times that).
    const Fixture& f = fixture();
    const auto proc = f.transform->getProcessor(ocio::MANIFOLD_PROCESSOR_TABLE, 65);
    std::vector<float> buf = f.photo;
    OCIO::PackedImageDesc warm(buf.data(), f.width, f.height, 3);
    proc->apply(warm, 2);
    for (auto _ : state) {
        buf = f.photo;
        OCIO::PackedImageDesc d(buf.data(), f.width, f.height, 3);
        proc->apply(d, int(state.range(0)));
        benchmark::DoNotOptimize(buf.data());
    }
    state.SetItemsProcessed(state.iterations() * f.width * f.height);
}
BENCHMARK(BM_ProjectTable)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ProjectTableFirst(benchmark::State& state) {
    // A new processor's first application: the table's nodes this photograph needs are
    // evaluated on demand, then applied.
    const Fixture& f = fixture();
    std::vector<float> buf;
    for (auto _ : state) {
        const auto proc = f.transform->getProcessor(ocio::MANIFOLD_PROCESSOR_TABLE, 65);
        buf = f.photo;
        OCIO::PackedImageDesc d(buf.data(), f.width, f.height, 3);
        proc->apply(d, 2);
        benchmark::DoNotOptimize(buf.data());
    }
    state.SetItemsProcessed(state.iterations() * f.width * f.height);
}
BENCHMARK(BM_ProjectTableFirst)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ProjectOcioClf(benchmark::State& state) {
    // The baseline: stock OCIO's CPU processor on the same baked transforms (single-threaded per
    // call; split over `threads` rows as a host would).
    const Fixture& f = fixture();
    ocio::BakeOptions bo;
    bo.size = 65;
    bo.nthreads = 2;
    auto group = ocio::TableToTransforms(ocio::TabulateTransform(*f.transform, bo), bo, "bench");
    auto cpu = OCIO::Config::CreateRaw()->getProcessor(group)->getDefaultCPUProcessor();
    std::vector<float> buf = f.photo;
    const int threads = int(state.range(0));
    for (auto _ : state) {
        buf = f.photo;
        parallelFor(
            0, threads,
            [&](int64_t part) {
                const long rows = f.height / threads, y0 = long(part) * rows,
                           y1 = part == threads - 1 ? f.height : y0 + rows;
                OCIO::PackedImageDesc d(buf.data() + size_t(3 * y0 * f.width), f.width, y1 - y0, 3);
                cpu->apply(d);
            },
            threads);
        benchmark::DoNotOptimize(buf.data());
    }
    state.SetItemsProcessed(state.iterations() * f.width * f.height);
}
BENCHMARK(BM_ProjectOcioClf)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ProjectExact(benchmark::State& state) {
    // The exact per-pixel processor on a 64 x 64 crop (it is three orders of magnitude slower).
    const Fixture& f = fixture();
    const auto proc = f.transform->getProcessor(ocio::MANIFOLD_PROCESSOR_EXACT);
    std::vector<float> crop(size_t(3 * 64 * 64));
    std::copy(f.photo.begin(), f.photo.begin() + long(crop.size()), crop.begin());
    std::vector<float> buf;
    for (auto _ : state) {
        buf = crop;
        OCIO::PackedImageDesc d(buf.data(), 64, 64, 3);
        proc->apply(d, 2);
        benchmark::DoNotOptimize(buf.data());
    }
    state.SetItemsProcessed(state.iterations() * 64 * 64);
}
BENCHMARK(BM_ProjectExact)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SmokeProjectTable(benchmark::State& state) {
    auto t = ocio::ManifoldTransform::Create();
    t->setManifold(bench::fruitData(true, 0).manifold);
    const auto proc = t->getProcessor(ocio::MANIFOLD_PROCESSOR_TABLE, 9);
    std::vector<float> buf(3 * 1024, 0.5f);
    for (auto _ : state) {
        OCIO::PackedImageDesc d(buf.data(), 1024, 1, 3);
        proc->apply(d, 2);
    }
}
BENCHMARK(BM_SmokeProjectTable);

}  // namespace

BENCHMARK_MAIN();
