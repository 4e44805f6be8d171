#pragma once

#include <vector>

#include <appear/color/types.h>
#include <appear/manifold/manifold.h>

namespace appear {

// Coordinates of a colour in a manifold's chart: where it lies along the manifold and how far
// off it. A curve: t[0] along it, offset[0..1] in its normal plane (CIELAB units along the two
// axes of a rotation-minimising frame; the first starts as the direction of lightness). A patch:
// t[0..1] across it and offset[0] along its unit normal (signed); offset[1] = 0.
struct ChartCoords {
    double t[2] = {0, 0};
    double offset[2] = {0, 0};
};

// A chart of the CIELAB space around a manifold (the ENCODE / DECODE / SHIFT styles).
//
// encode() finds the nearest point of the manifold in CIELAB (Euclidean, so that the residual is
// orthogonal to the manifold and nothing of it is lost) and expresses the residual in the local
// frame; decode() puts the colour back. Beyond its ends (edges) the manifold is continued along
// its end tangent (tangent plane), with t < 0 or t > 1: every colour has coordinates, and
// decode(encode(c)) = c for any finite c, to within 1e-6 CIELAB units for a curve and 1e-2 for a
// patch (tests/unit/manifold/chart_test.cpp, the whole cube and HDR colours). The nearest point
// is found from the best coarse samples by damped Gauss-Newton, then polished by Newton's method
// on the stationarity condition; a patch's polish can stop short within 1e-4 of an edge, where
// the continuation meets the patch.
//
// One-to-one: encode(decode(x)) = x holds only inside the tube where the nearest point is
// unique, |offset| below the local radius of curvature (and away from the medial axis of a fold).
// Outside it decode still returns a finite colour, but it may be nearer another part of the
// manifold; SHIFT applied there moves colours along the part they are nearest to.
class ManifoldChart {
  public:
    explicit ManifoldChart(const Manifold& manifold);

    ChartCoords encode(const Lab& c) const;
    Lab decode(const ChartCoords& x) const;
    // f extended beyond [0, 1] along its end tangents.
    Lab pointAt(double t1, double t2) const;
    const Manifold& manifold() const { return m_manifold; }

  private:
    struct Frame {
        Eigen::Vector3d tangent, n1, n2;
    };
    Eigen::Vector3d point(double t1, double t2) const;  // extended f, CIELAB
    void derivatives(double t1, double t2, Eigen::Vector3d& d1, Eigen::Vector3d& d2) const;
    Frame curveFrame(double t) const;                         // 1D only
    Eigen::Vector3d patchNormal(double t1, double t2) const;  // 2D only
    void refine(const Eigen::Vector3d& c, double& t1, double& t2) const;
    void polish(const Eigen::Vector3d& c, double& t1, double& t2) const;

    Manifold m_manifold;
    int m_sw = 0, m_sh = 1;                  // dense sample grid
    std::vector<Eigen::Vector3d> m_samples;  // f at the dense samples, t1 fastest
    std::vector<Eigen::Vector3d> m_n1;       // 1D: rotation-minimising frame's first normal
};

}  // namespace appear
