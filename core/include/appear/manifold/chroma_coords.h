#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <appear/color/types.h>
#include <appear/manifold/manifold.h>

namespace appear {

// CIELAB chroma relative to lightness, (a, b) / (L + 16). Pure shading of a colour (a scale of
// its linear RGB) scales L + 16, a and b by the same cube root, so this is what a class's
// colours share at every lightness. The divisor is clamped at 1 (L >= -15 always holds for
// non-negative RGB; the clamp only guards negative, out-of-gamut input).
struct RelativeChroma {
    double a = 0, b = 0;
};
constexpr double kRelativeChromaOffset = 16.0;
inline double relativeChromaScale(double L) {
    return L + kRelativeChromaOffset > 1.0 ? L + kRelativeChromaOffset : 1.0;
}
// Inline: the coder calls it once per pixel.
inline RelativeChroma relativeChroma(const Lab& c) {
    const double s = 1.0 / relativeChromaScale(c.L);
    return {c.a * s, c.b * s};
}

// Coordinates of relative chroma in a manifold's terms (the compression of thesis §7.4.2): a
// position t on the manifold and a residual in a local frame there.
//
// A curve: the manifold's relative chroma as a dense polyline (kVerticesPerNode per node),
// continued straight beyond both ends so that colours past them get t < 0 or t > 1 instead of
// piling up at the end. Position = the nearest point of the polyline; residual axes = across the
// curve (the segment's left normal) and along it. A patch: the dense sample grid (t1 fastest);
// position = the nearest sample; residual axes = a and b.
//
// The nearest point is found through a table over relative chroma [-kTableRange, kTableRange]^2
// (kTableSize^2 cells, each holding the sample nearest its centre), then refined exactly among the
// neighbouring segments (curve) or samples (patch). A curve has a fast path: where the exact
// nearest points of a cell's four corners lie within two segments, t is interpolated from them and
// projected exactly onto that segment and its neighbours (tests: the global nearest point for
// >= 98% of random colours). Near the medial axis of a fold the refined
// answer can be a local rather than the global nearest; that costs residual range, never
// correctness, because the residual is always taken against the position actually chosen.
class ChromaCoordinates {
  public:
    static constexpr int kVerticesPerNode = 2;
    static constexpr int kTableSize = 512;
    static constexpr double kTableRange = 2.0;
    static constexpr int kRefineReach = 3;  // neighbours on each side searched after the table

    explicit ChromaCoordinates(const Manifold& manifold);

    int dim() const { return m_dim; }
    // Position of the nearest point (t[1] = 0 for a curve).
    void nearest(const RelativeChroma& q, double t[2]) const;
    // The manifold's relative chroma at t (for a curve, on the continued polyline).
    RelativeChroma at(const double t[2]) const;
    // The residual axes at t: e0 and e1 (unit, orthogonal), as (a, b) pairs.
    void frame(const double t[2], RelativeChroma& e0, RelativeChroma& e1) const;
    // Both at once (one segment lookup): what the coder's inner loops need.
    RelativeChroma atWithFrame(const double t[2], RelativeChroma& e0, RelativeChroma& e1) const;

  private:
    // Curve: the vertex index of the segment holding t, and the fraction along it.
    void segmentOf(double t, int& k, double& f) const;
    double projectOnSegment(int k, const RelativeChroma& q, double& dist2) const;  // returns t
    int tableCell(const RelativeChroma& q) const;
    double nearestOnCurveFrom(int vertex, const RelativeChroma& q) const;  // exact, around a vertex

    int m_dim = 1;
    int m_w = 0, m_h = 1;                  // dense grid (curve: vertices incl. 2 extensions)
    std::vector<RelativeChroma> m_points;  // t1 fastest
    std::vector<double> m_t1, m_t2;        // coordinates of each point
    std::vector<RelativeChroma> m_along;   // curve: unit direction of each segment
    std::vector<int32_t> m_table;          // nearest point index per cell
    std::vector<float> m_cornerT;          // curve: nearest position at each cell corner
    std::vector<int32_t> m_cornerSegment;  // curve: the segment that position lies on
};

// One pixel in a manifold's coordinates, as the compression coder and recolouring read it: its
// CIELAB lightness, its relative chroma q and the position t of q's nearest manifold point. From
// its linear RGB and its CIELAB; a pixel with any non-finite value reads as black.
struct PixelChroma {
    Lab lab;
    RelativeChroma q;
    double t[2] = {0, 0};
};
inline PixelChroma pixelChroma(const float rgb[3], const float lab[3],
                               const ChromaCoordinates& coords) {
    PixelChroma p;
    const bool finite = std::isfinite(rgb[0]) && std::isfinite(rgb[1]) && std::isfinite(rgb[2]) &&
                        std::isfinite(lab[0]) && std::isfinite(lab[1]) && std::isfinite(lab[2]);
    p.lab = finite ? Lab{lab[0], lab[1], lab[2]} : Lab{0, 0, 0};
    p.q = relativeChroma(p.lab);
    coords.nearest(p.q, p.t);
    return p;
}

}  // namespace appear
