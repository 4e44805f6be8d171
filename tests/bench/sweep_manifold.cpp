// Manifold quality vs time (issue 3): coverage of the class's pixel colours (density-weighted
// mean CIEDE2000 to the manifold) against the time to build it, over the lattice size, the
// kept fraction alpha, SOM steps t, batch s, neighbourhood floor r0 and BMU candidates, and MDS
// smoothness s_m. Data: the fruit photographs of the samples with their alpha (strongly
// supervised), or a synthetic helix if the samples are not fetched. SOM rows also report the
// mean node distance to a long reference run (t = 32000), as the thesis's Fig. 7.16 does.

#include <cstdio>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/manifold/acquire.h>
#include <appear/manifold/projection.h>
#include <appear/manifold/quality.h>
#include <appear/manifold/reduce.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

#include "bench_images.h"
#include "sweep.h"

using namespace appear;

namespace {

struct Data {
    std::vector<Image> images;
    std::vector<Lab> pixels;  // reference: a uniform subsample of the kept pixels
};

Data load(bool smoke, std::string& source) {
    Data d;
    d.images = bench::benchSampleImages("stamps/food/fruit", smoke ? 4 : 64, &source);
    if (d.images.empty()) {
        source = "synthetic helix (samples not fetched)";
        Image img(256, 256, 4, 1.0f);
        const auto c = syntheticColours(SyntheticShape::Helix, 256 * 256, true, 3);
        for (size_t i = 0; i < c.size(); ++i)
            img.values()[4 * i] = float(c[i].rgb.r), img.values()[4 * i + 1] = float(c[i].rgb.g),
                             img.values()[4 * i + 2] = float(c[i].rgb.b);
        d.images.push_back(img);
    }
    Rng rng(5);
    const int want = smoke ? 500 : 6000;
    std::vector<Lab> all;
    for (const Image& img : d.images)
        for (int64_t i = 0; i < img.pixelCount(); ++i) {
            const float* p = img.data() + 4 * i;
            if (p[3] >= 0.5f) all.push_back(linearRgbToLab({p[0], p[1], p[2]}));
        }
    for (int i = 0; i < want && !all.empty(); ++i)
        d.pixels.push_back(all[rng.uniformInt(uint32_t(all.size()))]);
    return d;
}

CompactColors colours(const Data& d, int bins, double keep) {
    Histogram3 h(SourceSpace::Lab, bins);
    const int64_t share = 4000000 / int64_t(d.images.size());
    for (size_t i = 0; i < d.images.size(); ++i)
        addImageSamples(h, d.images[i], alphaMask(d.images[i]), share, 1, i);
    DensityParams dp;
    dp.keepFraction = keep;
    return compactColors(h, dp);
}

double coverage(const Manifold& m, const std::vector<Lab>& pixels) {
    const ManifoldProjector proj(m);
    std::vector<double> e(pixels.size());
    parallelFor(
        0, int64_t(pixels.size()),
        [&](int64_t i) { e[size_t(i)] = proj.project(pixels[size_t(i)]).deltaE; }, 2, 64);
    double s = 0;
    for (double v : e) s += v;
    return s / double(e.size());
}

double nodeDistance(const Manifold& a, const Manifold& b) {
    double s = 0;
    for (int i = 0; i < 64; ++i) s += deltaE2000(a.evaluateLab(i / 63.0), b.evaluateLab(i / 63.0));
    return s / 64;
}

}  // namespace

int main(int argc, char** argv) {
    const bench::SweepOptions opt = bench::parseSweepOptions(
        argc, argv, "manifold reductions: coverage of the class's colours vs time");
    std::string source;
    const Data data = load(opt.smoke, source);
    std::printf("manifold sweep on %s, %zu reference pixels, 2 threads\n", source.c_str(),
                data.pixels.size());
    bench::Sweep sweep(
        "manifold",
        "Manifold coverage vs build time (" + source.substr(source.rfind('/') + 1) + ")",
        "mean CIEDE2000, class pixels to manifold", opt);
    const CompactColors base = colours(data, 16, 0.15);
    auto add = [&](const std::string& family, const std::string& variant, const CompactColors& c,
                   ReductionParams p, const Manifold* reference = nullptr) {
        Manifold m;
        sweep.measure(
            family, variant, [&] { m = reduce(c, p, 2); }, [&] { return coverage(m, data.pixels); },
            {{"colours", double(c.points.size())}, {"turning_deg", 0}, {"vs_reference_de", 0}});
        auto& extra = sweep.rowsMutable().back().extra;
        extra[1].second = measureQuality(m, c).turningAngleDeg;
        extra[2].second = reference ? nodeDistance(m, *reference) : 0.0;
    };
    ReductionParams som;
    const std::vector<int> small = {1, 2};
    // Lattice size and kept fraction change the input itself (histogram time is not included).
    for (int bins : opt.smoke ? std::vector<int>{8, 16} : std::vector<int>{8, 12, 16, 24, 32})
        add("som-1d lattice", "bins=" + std::to_string(bins), colours(data, bins, 0.15), som);
    for (double keep : opt.smoke ? std::vector<double>{0.15, 1.0}
                                 : std::vector<double>{0.05, 0.1, 0.15, 0.25, 0.5, 1.0})
        add("som-1d keep", "alpha=" + std::to_string(keep).substr(0, 4), colours(data, 16, keep),
            som);
    ReductionParams ref = som;
    ref.som.steps1D = opt.smoke ? 500 : 32000;
    const Manifold reference = reduce(base, ref, 2);
    for (int t : opt.smoke ? std::vector<int>{100, 400}
                           : std::vector<int>{250, 500, 1000, 2000, 4000, 8000}) {
        ReductionParams p = som;
        p.som.steps1D = t;
        add("som-1d steps t", "t=" + std::to_string(t), base, p, &reference);
    }
    for (int s : opt.smoke ? std::vector<int>{16, 64} : std::vector<int>{1, 4, 16, 64, 256}) {
        ReductionParams p = som;
        p.som.batch = s;
        add("som-1d batch s", "s=" + std::to_string(s), base, p, &reference);
    }
    for (int c : opt.smoke ? small : std::vector<int>{1, 2, 4, 0}) {
        ReductionParams p = som;
        p.som.bmuCandidates = c;
        add("som-1d bmu", c == 0 ? "all nodes" : "candidates=" + std::to_string(c), base, p,
            &reference);
    }
    for (double r0 :
         opt.smoke ? std::vector<double>{5, 15} : std::vector<double>{3, 6, 10, 15, 25, 40}) {
        ReductionParams p = som;
        p.som.minRadius1D = r0;
        add("som-1d r0", "r0=" + std::to_string(int(r0)), base, p);
    }
    for (double r0 :
         opt.smoke ? std::vector<double>{5, 10} : std::vector<double>{2, 4, 6, 10, 13, 16}) {
        ReductionParams p = som;
        p.dim = 2;
        p.som.minRadius2D = r0;
        add("som-2d r0", "r0=" + std::to_string(int(r0)), base, p);
    }
    for (double sm :
         opt.smoke ? std::vector<double>{3.5, 7.5} : std::vector<double>{2, 4, 7.5, 12, 20, 40}) {
        ReductionParams p;
        p.method = ReductionMethod::Mds;
        p.mds.smoothness1D = sm;
        add("mds-1d s_m", "s_m=" + std::to_string(sm).substr(0, 4), base, p);
    }
    for (int dim : {1, 2}) {
        ReductionParams p;
        p.method = ReductionMethod::Pca;
        p.dim = dim;
        add("pca", std::to_string(dim) + "d", base, p);
    }
    return sweep.write() ? 0 : 1;
}
