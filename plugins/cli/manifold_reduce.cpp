// The reduction options shared by `appear manifold build` and `family`.

#include <fmt/core.h>

#include <appear/manifold/reduce.h>

#include "manifold_verbs.h"
#include "progress_bar.h"
#include "validators.h"

namespace appear::cli {

void addReduceOptions(CLI::App* cmd, ReduceOptions& o) {
    cmd->add_option("--class", o.className, "Class name stored in the file (banana, skin, sky...)")
        ->required();
    cmd->add_option("--dim", o.dim, "1 (curve, slider) or 2 (patch)")
        ->check(CLI::IsMember({1, 2}))
        ->capture_default_str();
    cmd->add_option("--method", o.method, "Reduction")
        ->check(CLI::IsMember({"som", "mds", "pca"}))
        ->capture_default_str();
    cmd->add_option("--keep", o.keep, "Fraction alpha of the densest bins kept")
        ->check(inRange(0.001, 1.0))
        ->capture_default_str();
    cmd->add_option("--smoothness", o.smoothness, "MDS s_m (default 7.5 for 1D, 3.5 for 2D)")
        ->check(positive());
    cmd->add_option("--min-radius", o.minRadius, "SOM r0 in nodes (default 15 for 1D, 10 for 2D)")
        ->check(positive());
    cmd->add_option("--steps", o.steps, "SOM training steps t (default 4000 for 1D, 2000 for 2D)")
        ->check(positive());
    cmd->add_option("--som-init", o.somInit, "SOM start")
        ->check(CLI::IsMember({"mds", "pca", "random"}))
        ->capture_default_str();
}

Manifold reduceHistogram(const files::HistogramFile& hist, const ReduceOptions& o, uint64_t seed,
                         int threads, bool showProgress, size_t* keptColours) {
    DensityParams dp;
    dp.keepFraction = o.keep;
    const CompactColors colours = compactColors(hist.histogram, dp);
    ReductionParams rp;
    rp.method = parseReductionMethod(o.method);
    rp.dim = o.dim;
    rp.som.init = parseSomInit(o.somInit);
    if (o.smoothness > 0) (o.dim == 1 ? rp.mds.smoothness1D : rp.mds.smoothness2D) = o.smoothness;
    if (o.minRadius > 0) (o.dim == 1 ? rp.som.minRadius1D : rp.som.minRadius2D) = o.minRadius;
    if (o.steps > 0) (o.dim == 1 ? rp.som.steps1D : rp.som.steps2D) = o.steps;
    rp.som.seed = seed;
    Manifold m =
        reduce(colours, rp, threads, showProgress ? terminalProgress() : ProgressCallback{});
    m.info().className = o.className;
    m.info().parameters.insert(m.info().parameters.begin(),
                               {{"bins", std::to_string(hist.histogram.bins())},
                                {"keep", fmt::format("{}", o.keep)},
                                {"colours", std::to_string(colours.points.size())}});
    m.info().provenance.insert(
        m.info().provenance.begin(),
        {fmt::format("appear manifold, {} inputs", hist.images), hist.settings});
    if (keptColours) *keptColours = colours.points.size();
    return m;
}

}  // namespace appear::cli
