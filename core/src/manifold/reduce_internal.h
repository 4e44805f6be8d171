#pragma once

// Pieces shared by the three reductions (private to core/manifold).

#include <vector>

#include <Eigen/Core>

#include <appear/color/types.h>
#include <appear/manifold/manifold.h>
#include <appear/manifold/reduce.h>

namespace appear::detail {

std::vector<Lab> coloursAsLab(const CompactColors& colours);
Lab sourceToLab(SourceSpace space, const Rgb& coords);
Rgb labToSource(SourceSpace space, const Lab& lab);

// Builds the manifold from source-space nodes; each node's density is the total density of
// the kept colours nearest to it (CIELAB), the manifold's share of the class's colours.
Manifold finishManifold(const CompactColors& colours, const ReductionParams& params, int width,
                        int height, std::vector<Rgb> nodes, std::vector<std::string> notes = {});

// Reverses a curve or patch so that luminance grows along t1 (and for a patch, so that t2 runs
// toward higher chroma), making the orientation of every method comparable.
void orientGrid(SourceSpace space, int width, int height, std::vector<Rgb>& nodes);

Manifold reducePca(const CompactColors& colours, const ReductionParams& params);
Manifold reduceMds(const CompactColors& colours, const ReductionParams& params, int nthreads,
                   const ProgressCallback& progress);
Manifold reduceSom(const CompactColors& colours, const ReductionParams& params, int nthreads,
                   const ProgressCallback& progress);

// The k algebraically largest eigenpairs of a symmetric matrix by block subspace iteration with
// Rayleigh-Ritz (k << n; a dense solver is O(n^3) and too slow for n ~ 600). Columns of
// `vectors` are unit eigenvectors with their largest component positive (deterministic signs).
struct TopEigen {
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors;
    int iterations = 0;
    double residual = 0;  // max |A v - lambda v| / |A|
};
TopEigen topEigenpairs(const Eigen::MatrixXd& symmetric, int k, int nthreads);

}  // namespace appear::detail
