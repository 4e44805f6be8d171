#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <appear/files/histogram_file.h>
#include <appear/manifold/manifold.h>

#include "verbs.h"

namespace appear::cli {

// How a histogram becomes a manifold (build and family share it).
struct ReduceOptions {
    std::string className, method = "som", somInit = "mds";
    int dim = 1;
    double keep = 0.15;
    double smoothness = 0;  // 0: the thesis default for the dimension
    double minRadius = 0;   // 0: the default for the dimension
    int steps = 0;
};
void addReduceOptions(CLI::App* cmd, ReduceOptions& o);
Manifold reduceHistogram(const files::HistogramFile& hist, const ReduceOptions& o, uint64_t seed,
                         int threads, bool showProgress, size_t* keptColours = nullptr);

// family and family-at (verb_manifold_family.cpp).
void addManifoldFamilyVerbs(CLI::App& manifold, ExitCode& exit);

// inspect and palette (verb_manifold_view.cpp), registered under `appear manifold`.
void addManifoldViewVerbs(CLI::App& manifold, ExitCode& exit);

}  // namespace appear::cli
