#pragma once

#include <cstdint>
#include <string>

#include <appear/manifold/histogram.h>
#include <appear/manifold/manifold.h>
#include <appear/util/progress.h>

namespace appear {

// Linear reduction (thesis §7.2.3, PCA): the density-weighted mean and covariance of the kept
// colours in the source space; the leading eigenvector (1D) or two (2D) span a line or plane,
// sampled on a grid over the extent of the kept colours' projections.
struct PcaParams {
    int nodes1D = 128;  // grid nodes along a curve
    int nodes2D = 32;   // per side of a patch
};

// Geodesic classical MDS (thesis §7.2.3, MDS): lattice-neighbour graph of the kept colours
// (26-neighbourhood; disconnected parts are joined by their shortest bridges, a minimum spanning
// tree over the parts, so every kept colour is on the manifold), edge length = mean density of
// its ends x lattice distance (1 for face neighbours, so exactly the thesis's (d_i + d_j)/2 there),
// all-pairs shortest paths, classical MDS, unit interval/square, first axis along the largest
// luminance variation, and the RBF reconstruction f(x) = sum r b / sum r with
// r = exp(-(s_m |x - c|)^2) sampled onto a grid.
struct MdsParams {
    double smoothness1D = 7.5;  // s_m for curves (thesis)
    double smoothness2D = 3.5;  // s_m for patches (thesis)
    int nodes1D = 128;
    int nodes2D = 32;
    int maxColours = 4096;  // the distance matrix is maxColours^2 doubles (128 MiB)
};

enum class SomInit { Random, Pca, Mds };
const char* toString(SomInit i);
SomInit parseSomInit(const std::string& text);

// Mini-batch self-organising map in CIELAB with CIEDE2000 best-matching units (thesis §7.2.3,
// SOM; batch update after Lawrence, Almasi and Rushmeier 1999). Each step draws `batch` colours
// in proportion to density, finds their best-matching nodes and moves every node k toward the
// neighbourhood-weighted mean m_k of the batch: W_k += eta * min(1, H_k) * (m_k - W_k), with
// H_k = sum of neighbourhood weights reaching k. The neighbourhood reaches `radius` nodes
// (Gaussian with sigma = radius / 3, cut at radius) and shrinks linearly from half the grid to
// minRadius, never below; eta decays from 0.9 to 0.05.
struct SomParams {
    int grid1D = 128;    // h for curves (thesis)
    int grid2D = 32;     // h per side for patches (thesis)
    int batch = 64;      // s (thesis)
    int steps1D = 4000;  // t (thesis)
    int steps2D = 2000;
    double minRadius1D = 15;  // r0 (thesis)
    double minRadius2D =
        10;  // r0: the thesis says 10 in §7.2.3 and 20 in Fig. 7.15; 20 > h/2
             // breaks its own bound 1 <= r0 <= h/2, the sweep agrees (docs/manifolds.md)
    SomInit init = SomInit::Mds;
    // Best-matching unit: CIEDE2000 over the `bmuCandidates` nodes nearest in CIELAB (0 = all
    // nodes by CIEDE2000, the slow reference; the sweep shows what each costs).
    int bmuCandidates = 2;
    uint64_t seed = 1;
};

struct ReductionParams {
    ReductionMethod method = ReductionMethod::Som;
    int dim = 1;
    PcaParams pca;
    MdsParams mds;
    SomParams som;

    void validate() const;
    std::string toString() const;
    // The parameters that apply to this method and dimension, for ManifoldInfo.
    std::vector<std::pair<std::string, std::string>> describe() const;
};

// Reduces the compact colours to a manifold. Degenerate inputs give documented results, never
// NaN: one colour (or all colours equal) gives a constant manifold; colours on a line give a 2D
// manifold of zero width; fewer colours than the dimension are fine. Throws InputError for no
// colours or more than mds.maxColours for MDS.
Manifold reduce(const CompactColors& colours, const ReductionParams& params, int nthreads = 0,
                const ProgressCallback& progress = {});

}  // namespace appear
