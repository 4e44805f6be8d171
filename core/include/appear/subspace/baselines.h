#pragma once

#include <array>
#include <vector>

#include <appear/image/domain_transform.h>
#include <appear/image/image.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/flow.h>

namespace appear {

// The common approaches the thesis compares its subspace edits with (§6.3.1, Fig. 6.13), in the
// same code for side-by-side pictures.

// Shape: rigid moving-least-squares image deformation (Schaefer, McPhail & Warren 2006), weights
// 1 / |p − v|^(2α), α = 1. Images are warped backward, so the MLS map is built from the moves'
// targets to their sources (the usual inverse-mapping practice: exact at the control points,
// approximate between). Returns the flow on a width x height output grid into the source. One
// move is a translation; no move the identity; a pixel on a control point maps exactly.
Flow rigidMlsFlow(int width, int height, const std::vector<PointMove>& moves, int nthreads = 0);
// The same map at one output point (x, y), exactly: where rigidMlsFlow's warp takes its colour.
std::array<double, 2> rigidMlsSource(int width, int height, const std::vector<PointMove>& moves,
                                     double x, double y);

// Colour: edge-aware stroke propagation, a colourisation by normalised convolution with the
// domain transform (Gastal & Oliveira 2011): CIELAB chroma of the strokes, spread by the
// recursive filter guided by the query (sRGB-encoded), divided by the spread stroke mask; the
// query's lightness is kept. Where the spread mask is weak, the query's own chroma shows through:
// chroma = (NC(m ab_stroke) + λ ab_query) / (NC(m) + λ). Pixels where the query's alpha is 0 are
// returned unchanged.
struct StrokePropagationParams {
    DomainTransformParams filter;
    double keep = 0.05;  // λ (0: pure colourisation)
    void validate() const;
};
// query: RGBA (linear); strokes: RGBA of the same size, alpha marks the strokes. Returns RGBA.
Image propagateStrokes(ConstImageView query, ConstImageView strokes,
                       const StrokePropagationParams& params = {}, int nthreads = 0);

// The common approach to an edit, for comparison with the subspace's (`subspace edit
// --baseline`): the strokes (RGBA of the instance's size; empty: none) spread by
// propagateStrokes, then the moves applied as a rigid MLS deformation. RGBA.
Image commonApproachEdit(ConstImageView instance, const Image& strokes,
                         const std::vector<PointMove>& moves, int nthreads = 0);

}  // namespace appear
