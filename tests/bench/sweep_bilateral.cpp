// Accuracy vs time of the bilateral filter: the exact filter with its window truncated at
// 0.5-3 sigma_s, and the permutohedral lattice, against the exact filter truncated at 4 sigma_s
// (weights beyond are below exp(-8) = 3e-4 of the centre's). Error: RMS difference, linear RGB.

#include <cmath>
#include <cstdio>

#include <appear/image/bilateral.h>

#include "bench_images.h"
#include "sweep.h"

using namespace appear;

namespace {

double rms(const Image& a, const Image& b) {
    double s = 0;
    for (size_t i = 0; i < a.values().size(); ++i) {
        const double d = double(a.values()[i]) - double(b.values()[i]);
        s += d * d;
    }
    return std::sqrt(s / double(a.values().size()));
}

}  // namespace

int main(int argc, char** argv) {
    const bench::SweepOptions opt = bench::parseSweepOptions(
        argc, argv,
        "Bilateral filter: accuracy vs time (exact window truncation, permutohedral lattice)");
    const int size = opt.smoke ? 48 : 256;
    std::string source;
    const Image src = bench::benchPhoto(size, &source);
    std::printf("bilateral sweep on %dx%d (%s), 2 threads\n", size, size, source.c_str());
    bench::Sweep sweep("bilateral",
                       "Bilateral filter sigma_r = 0.1, " + std::to_string(size) + "^2 photo",
                       "RMS error vs exact (truncate 4)", opt);
    for (double sigmaS : {4.0, 8.0}) {
        BilateralParams ref;
        ref.sigmaSpatial = sigmaS;
        ref.method = BilateralMethod::Exact;
        ref.truncate = 4.0;
        const Image reference = bilateralFilter(src, ref, 2);
        Image out(src.width(), src.height(), src.channels());
        const std::string tag = "s" + std::to_string(int(sigmaS));
        for (double t : {0.5, 1.0, 1.5, 2.0, 3.0}) {
            BilateralParams p = ref;
            p.truncate = t;
            char name[32];
            std::snprintf(name, sizeof name, "trunc=%.1f", t);
            sweep.measure(
                "exact " + tag, name, [&] { bilateralFilter(src, src, out, p, 2); },
                [&] { return rms(out, reference); }, {{"sigma_s", sigmaS}, {"truncate", t}});
        }
        BilateralParams lat = ref;
        lat.method = BilateralMethod::Lattice;
        sweep.measure(
            "lattice " + tag, "lattice", [&] { bilateralFilter(src, src, out, lat, 2); },
            [&] { return rms(out, reference); }, {{"sigma_s", sigmaS}, {"truncate", 0}});
    }
    sweep.write();
    return 0;
}
