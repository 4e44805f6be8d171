// Baked manifold looks (issue 4): what table accuracy costs in time and space. For each 3D LUT
// size (17, 33, 65, 129) and interpolation (tetrahedral, trilinear), the PROJECT look (strength
// 0.7, radius 10) is tabulated, turned into OCIO transforms (as the baked CLF holds them) and
// applied to the fruit photographs' pixels by the real OpenColorIO CPU processor; the error is
// CIEDE2000 against the exact ManifoldTransform. Extra columns: max error, CLF bytes, table
// build seconds, MPixel/s. The in-process TABLE processor and the exact one are rows too.

#include <cstdio>

#include <OpenColorIO/OpenColorIO.h>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/ocio/Bake.h>
#include <appear/ocio/ManifoldTransform.h>
#include <appear/util/parallel.h>
#include <appear/util/timer.h>

#include "bench_fruit.h"
#include "sweep.h"

using namespace appear;
namespace OCIO = OCIO_NAMESPACE;

namespace {

struct Errors {
    double mean = 0, max = 0;
};

Errors compare(const std::vector<float>& got, const std::vector<Rgb>& exact) {
    std::vector<double> e(exact.size());
    parallelFor(
        0, int64_t(exact.size()),
        [&](int64_t i) {
            const size_t k = size_t(i);
            e[k] = deltaE2000(linearRgbToLab({got[3 * k], got[3 * k + 1], got[3 * k + 2]}),
                              linearRgbToLab(exact[k]));
        },
        2, 1024);
    Errors r;
    for (double v : e) r.mean += v, r.max = std::max(r.max, v);
    r.mean /= double(std::max<size_t>(1, e.size()));
    return r;
}

std::vector<float> packed(const std::vector<Rgb>& px) {
    std::vector<float> out(3 * px.size());
    for (size_t i = 0; i < px.size(); ++i)
        out[3 * i] = float(px[i].r), out[3 * i + 1] = float(px[i].g),
                out[3 * i + 2] = float(px[i].b);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    const bench::SweepOptions opt = bench::parseSweepOptions(
        argc, argv, "baked manifold looks: LUT size vs accuracy, time, space");
    const bench::FruitData data = bench::fruitData(opt.smoke, opt.smoke ? 2000 : 100000);
    std::printf("ocio sweep on %s, %zu pixels, 2 threads\n", data.source.c_str(),
                data.pixels.size());
    auto t = ocio::ManifoldTransform::Create();
    t->setManifold(data.manifold);
    t->setStrength(0.7);
    t->setRadius(10);
    const auto exactProc = t->getProcessor(ocio::MANIFOLD_PROCESSOR_EXACT);
    const std::vector<float> input = packed(data.pixels);
    std::vector<Rgb> exact(data.pixels.size());
    parallelFor(
        0, int64_t(exact.size()),
        [&](int64_t i) { exact[size_t(i)] = exactProc->look().apply(data.pixels[size_t(i)]); }, 2,
        256);

    bench::Sweep sweep("ocio",
                       "Baked PROJECT look vs the exact transform (" +
                           data.source.substr(data.source.rfind('/') + 1) + ")",
                       "mean CIEDE2000 to the exact transform", opt);
    const double mpix = double(data.pixels.size()) / 1e6;
    auto addRow = [&](const std::string& family, const std::string& variant,
                      const std::function<void(std::vector<float>&)>& apply, double bytes,
                      double build) {
        std::vector<float> buf;
        sweep.measure(
            family, variant,
            [&] {
                buf = input;
                apply(buf);
            },
            [&] { return compare(buf, exact).mean; },
            {{"max_de", compare(buf.empty() ? input : buf, exact).max},
             {"clf_bytes", bytes},
             {"build_s", build},
             {"mpixel_per_s", 0}});
        auto& row = sweep.rowsMutable().back();
        row.extra[0].second = compare(buf, exact).max;
        row.extra[3].second = mpix / std::max(row.seconds, 1e-12);
    };
    const std::vector<int> sizes =
        opt.smoke ? std::vector<int>{9, 17} : std::vector<int>{17, 33, 65, 129};
    for (int size : sizes) {
        ocio::BakeOptions bo;
        bo.size = size;
        bo.nthreads = 2;
        Timer timer;
        const LookTable table =
            ocio::TabulateTransform(*t, bo);  // the same for both interpolations
        const double build = timer.seconds();
        for (OCIO::Interpolation interp : {OCIO::INTERP_TETRAHEDRAL, OCIO::INTERP_LINEAR}) {
            bo.interpolation = interp;
            auto group = ocio::TableToTransforms(table, bo, "sweep");
            const double bytes = double(ocio::WriteCLF(group).size());
            auto cpu = OCIO::Config::CreateRaw()->getProcessor(group)->getDefaultCPUProcessor();
            const std::string name =
                interp == OCIO::INTERP_TETRAHEDRAL ? "OCIO CLF tetrahedral" : "OCIO CLF trilinear";
            addRow(
                name, "size=" + std::to_string(size),
                [&](std::vector<float>& b) {
                    // OCIO's CPU processor is single-threaded: split the buffer over 2 threads as a
                    // host would.
                    const size_t n = b.size() / 3, half = n / 2;
                    parallelFor(
                        0, 2,
                        [&](int64_t part) {
                            const size_t first = part == 0 ? 0 : half,
                                         count = part == 0 ? half : n - half;
                            OCIO::PackedImageDesc d(b.data() + 3 * first, long(count), 1, 3);
                            cpu->apply(d);
                        },
                        2);
                },
                bytes, build);
        }
    }
    for (int size : opt.smoke ? std::vector<int>{17} : std::vector<int>{33, 65}) {
        // The table fills on demand: its build is the first application's extra time, the
        // nodes these pixels need (the later ones are the timed applications).
        const auto proc = t->getProcessor(ocio::MANIFOLD_PROCESSOR_TABLE, size);
        std::vector<float> first = input;
        OCIO::PackedImageDesc firstDesc(first.data(), long(first.size() / 3), 1, 3);
        Timer timer;
        proc->apply(firstDesc, 2);
        const double build = timer.seconds();
        addRow(
            "appear TABLE processor", "size=" + std::to_string(size),
            [&](std::vector<float>& b) {
                OCIO::PackedImageDesc d(b.data(), long(b.size() / 3), 1, 3);
                proc->apply(d, 2);
            },
            0, build);
    }
    if (!opt.smoke) {
        // The exact processor: its error is 0 by definition; the row is the time baseline.
        addRow(
            "appear EXACT processor", "per pixel",
            [&](std::vector<float>& b) {
                OCIO::PackedImageDesc d(b.data(), long(b.size() / 3), 1, 3);
                exactProc->apply(d, 2);
            },
            0, 0);
    }
    return sweep.write() ? 0 : 1;
}
