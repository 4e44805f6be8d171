// Accuracy vs time of baked 3D LUTs: a colour grade (CIELAB chroma x1.3, hue +20 degrees) applied
// exactly per pixel vs through tables of 9-129 nodes per axis with trilinear or tetrahedral
// interpolation, on sRGB-encoded photo values. Error: mean CIEDE2000 against the exact grade.

#include <cstdio>

#include <appear/color/convert_image.h>
#include <appear/color/delta_e_image.h>
#include <appear/color/lab.h>
#include <appear/color/lut3d.h>
#include <appear/util/parallel.h>

#include "bench_images.h"
#include "sweep.h"

using namespace appear;

namespace {

Rgb grade(const Rgb& encoded) {
    LCh c = labToLch(srgbToLab(encoded));
    c.C *= 1.3;
    c.h += 20.0;
    return labToSrgb(lchToLab(c));
}

void applyExact(const Image& src, Image& dst) {
    parallelFor(
        0, src.height(),
        [&](int64_t y) {
            for (int x = 0; x < src.width(); ++x) {
                const float* p = src.pixel(x, int(y));
                const Rgb o = grade({p[0], p[1], p[2]});
                float* d = dst.pixel(x, int(y));
                d[0] = float(o.r);
                d[1] = float(o.g);
                d[2] = float(o.b);
            }
        },
        2);
}

}  // namespace

int main(int argc, char** argv) {
    const bench::SweepOptions opt =
        bench::parseSweepOptions(argc, argv, "3D LUT size and interpolation: accuracy vs time");
    const int size = opt.smoke ? 64 : 1024;
    std::string source;
    const Image linear = bench::benchPhoto(size, &source);
    Image encoded(size, size, 3);
    srgbEncodeImage(linear, encoded);
    std::printf("LUT sweep on %dx%d (%s), 2 threads\n", size, size, source.c_str());
    Image exact(size, size, 3);
    applyExact(encoded, exact);
    Image exactLinear(size, size, 3);
    srgbDecodeImage(exact, exactLinear);

    bench::Sweep sweep("lut3d",
                       "3D LUT grade (chroma x1.3, hue +20), " + std::to_string(size) + "^2 photo",
                       "mean CIEDE2000 vs exact", opt);
    Image out(size, size, 3), outLinear(size, size, 3);
    // The baseline every table is compared with, timed in the same run.
    const double exactSeconds = bench::timeMedian([&] { applyExact(encoded, out); }, opt);
    std::printf("  exact per-pixel grade: median %.4f s\n", exactSeconds);
    for (auto interp : {LutInterpolation::Trilinear, LutInterpolation::Tetrahedral}) {
        const char* family = interp == LutInterpolation::Trilinear ? "trilinear" : "tetrahedral";
        for (int n : opt.smoke ? std::vector<int>{9, 17} : std::vector<int>{9, 17, 33, 65, 129}) {
            const Lut3D lut = Lut3D::fromFunction(n, grade);
            double maxDe = 0;
            sweep.measure(
                family, std::to_string(n),
                [&] {
                    out = encoded;
                    lut.apply(out, interp, 2);
                },
                [&] {
                    srgbDecodeImage(out, outLinear);
                    const DeltaEStats s = summarizeDeltaE(deltaE2000Map(exactLinear, outLinear));
                    maxDe = s.max;
                    return s.mean;
                },
                {{"nodes", n},
                 {"max_de", 0},
                 {"table_bytes", double(lut.table().size() * 4)},
                 {"exact_seconds", exactSeconds}});
            sweep.rowsMutable().back().extra[1].second = maxDe;
        }
    }
    sweep.write();
    return 0;
}
