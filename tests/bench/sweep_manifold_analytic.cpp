// Manifolds of colours on known curves (thesis Fig. 7.9 / 7.11), where the answer is known: a
// helix whose first half is four times denser, and a closed loop, in linear RGB, every bin kept.
// Per method, the build time against the coverage (mean CIEDE2000 from the kept colours to the
// manifold), and |Spearman rho| between the true curve parameter and the manifold coordinate
// of each colour's projection (1: the curve is recovered in order; meaningless on the loop,
// which has no first colour). MDS cannot embed the loop's geodesic distances on an interval
// and folds it; the SOM follows it.

#include <cmath>
#include <cstdio>

#include <appear/manifold/projection.h>
#include <appear/manifold/quality.h>
#include <appear/manifold/reduce.h>
#include <appear/util/statistics.h>

#include "fixtures/synthetic.h"
#include "sweep.h"

using namespace appear;

int main(int argc, char** argv) {
    const bench::SweepOptions opt = bench::parseSweepOptions(
        argc, argv, "manifolds of colours on a helix and a loop: coverage and order vs time");
    bench::Sweep sweep("manifold_analytic", "Manifolds of analytic curves: coverage vs build time",
                       "mean CIEDE2000, kept colours to manifold", opt);
    const int count = opt.smoke ? 4000 : 20000;
    for (auto [shape, varying] :
         {std::pair{SyntheticShape::Helix, true}, std::pair{SyntheticShape::Circle, false}}) {
        const auto samples = syntheticColours(shape, count, varying, 5);
        Histogram3 h(SourceSpace::LinearRgb, 16);
        for (const auto& c : samples) h.add(c.rgb);
        DensityParams dp;
        dp.keepFraction = 1.0;
        const CompactColors colours = compactColors(h, dp);
        for (ReductionMethod method : {ReductionMethod::Mds, ReductionMethod::Som}) {
            ReductionParams p;
            p.method = method;
            Manifold m;
            sweep.measure(
                toString(method), toString(shape), [&] { m = reduce(colours, p, 2); },
                [&] { return measureQuality(m, colours, {}, 2).coverageMean; },
                {{"spearman_abs", 0}});
            const ManifoldProjector projector(m);
            std::vector<double> t, truth;
            for (size_t i = 0; i < samples.size(); i += 20) {
                t.push_back(projector.projectLinear(samples[i].rgb).t[0]);
                truth.push_back(samples[i].param);
            }
            sweep.rowsMutable().back().extra[0].second = std::abs(spearman(t, truth));
        }
    }
    return sweep.write() ? 0 : 1;
}
