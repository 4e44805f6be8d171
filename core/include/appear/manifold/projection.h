#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <appear/color/lut3d.h>
#include <appear/color/types.h>
#include <appear/manifold/manifold.h>

namespace appear {

// The nearest manifold colour to a query (the thesis's alpha_f).
struct Projection {
    Rgb coords;            // f(t) in the manifold's source space
    Lab lab;               // f(t) in CIELAB
    double t[2] = {0, 0};  // manifold coordinates in [0, 1] (t[1] = 0 for a curve)
    double deltaE = 0;     // CIEDE2000 between the query and f(t)
};

struct ProjectionParams {
    // Samples of f per grid segment for the coarse search (1D: 4, 2D: 1 per cell side).
    int samplesPerSegment1D = 4;
    int samplesPerSegment2D = 1;
    // How many separate basins (local minima of the coarse CIELAB distance) are refined.
    int basins = 3;
    // The refinement stops when the bracket in t is narrower than this.
    double tolerance = 1e-5;

    void validate() const;
    std::string toString() const;
};

// Finds alpha_f(c) on the continuous manifold f, by CIEDE2000.
//
// Method: CIEDE2000 (single precision) to a dense sampling of f finds the basins (local minima,
// so that both branches of a fold are considered), the best `basins` of them are refined on the
// continuous f by CIEDE2000 (golden section along a curve, compass search on a patch) and the
// best refined one wins; ties go to the smaller t. The result is a local minimum of ΔE00 to
// within `tolerance` in t; tests/unit/manifold/projection_test.cpp checks it against a brute
// force over 64 samples per segment: never more than 0.01 ΔE00 worse.
class ManifoldProjector {
  public:
    explicit ManifoldProjector(const Manifold& manifold, const ProjectionParams& params = {});

    Projection project(const Lab& query) const;
    // Every refined basin (up to params.basins local minima, both branches of a fold), nearest
    // first; project() is the first of them.
    std::vector<Projection> projectBasins(const Lab& query) const;
    Projection projectLinear(const Rgb& linear) const;
    // A soft nearest colour: the mean of the dense samples of f weighted by
    // exp(-(dE_k - dE_min) / softness). Unlike the nearest colour it is a smooth function of the
    // query everywhere (no jump where two parts of the manifold are equally near, nor where a new
    // local minimum appears), within about curvature x softness^2 of f. `nearestDeltaE` gets
    // dE_min, the CIEDE2000 to the nearest dense sample (continuous in the query).
    // When dE_min >= `unneededBeyond` the weighted mean is not computed and the query is
    // returned (a look whose radius leaves such colours alone does not use it).
    Lab softNearest(const Lab& query, double softness, double& nearestDeltaE,
                    double unneededBeyond = INFINITY) const;
    const Manifold& manifold() const { return m_manifold; }

  private:
    // CIEDE2000 (single precision) from the query to every dense sample, and the smallest of
    // them; returns the query as used (non-finite queries become black).
    Lab coarseDistances(const Lab& query, std::vector<float>& d, float& smallest) const;
    double distanceAt(const Lab& q, double t1, double t2) const;
    void refine1D(const Lab& q, double& t, double spacing) const;
    void refine2D(const Lab& q, double& t1, double& t2, double spacing) const;

    Manifold m_manifold;
    ProjectionParams m_params;
    int m_sw = 0, m_sh = 1;            // dense sample grid
    std::vector<float> m_L, m_a, m_b;  // dense samples of f in CIELAB, t1 fastest
    std::vector<float> m_chroma;       // their chroma sqrt(a^2 + b^2)
};

// alpha_f tabulated for bulk use: sRGB-encoded input in [0, 1]^3 -> sRGB-encoded nearest
// manifold colour. Built in parallel.
Lut3D projectionLut(const ManifoldProjector& projector, int size, int nthreads = 0);

// How far the table is from the exact projection, in CIEDE2000, over `samples` random colours
// of the cube (seeded).
struct LutAccuracy {
    double mean = 0, p95 = 0, max = 0;
    int samples = 0;
};
LutAccuracy projectionLutAccuracy(const Lut3D& lut, const ManifoldProjector& projector,
                                  LutInterpolation interpolation, int samples = 20000,
                                  uint64_t seed = 1, int nthreads = 0);

}  // namespace appear
