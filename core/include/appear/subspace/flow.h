#pragma once

#include <cstdint>
#include <span>

#include <appear/image/image.h>

namespace appear {

// A dense 2D correspondence field on a grid (thesis §6.2.1): at pixel x of its own grid, the
// displacement Δ(x) in pixels to the corresponding point f(x) = x + Δ(x) of another image. A
// flow from b to a is defined on b's pixels and points into a; warping a by it gives a in b's
// shape (warpByFlow). Stored as a 2-channel Image (dx, dy), pixel centres at (i + 0.5, j + 0.5).
struct Flow {
    Image field;

    Flow() = default;
    Flow(int width, int height) : field(width, height, 2) {}  // zero: the identity
    int width() const { return field.width(); }
    int height() const { return field.height(); }
    bool empty() const { return field.empty(); }
    float dx(int x, int y) const { return field.at(x, y, 0); }
    float dy(int x, int y) const { return field.at(x, y, 1); }
    void set(int x, int y, float dx, float dy) { field.at(x, y, 0) = dx, field.at(x, y, 1) = dy; }
};

// The image `src` pulled into the flow's grid: out(x) = src(x + Δ(x)), bilinear, edges clamped.
// src and the flow must have the same size (the flow's displacements are in src's pixels).
Image warpByFlow(ConstImageView src, const Flow& flow, int nthreads = 0);

// The same for straight-alpha RGBA: colour is warped premultiplied and divided back, so the
// colour hidden under alpha 0 (a cut-out's white) does not bleed into the silhouette's pixels.
// Where the warped alpha is 0 the colour is 0.
Image warpRgbaByFlow(ConstImageView rgba, const Flow& flow, int nthreads = 0);

// Concatenation along an alignment path: `first` from grid P to grid Q, `second` from Q to R;
// the result goes from P to R, Δ(x) = Δ1(x) + Δ2(x + Δ1(x)), Δ2 sampled bilinearly (edges
// clamped). Composing fields, not re-warping images, keeps one resampling per path.
Flow composeFlows(const Flow& first, const Flow& second, int nthreads = 0);

// The inverse of a smooth flow: G with x + G(x) = y exactly where y + Δ(y) = x, found per pixel by
// the fixed-point iteration y <- x − Δ(y) (Δ sampled bilinearly; `iterations` steps). It
// converges while Δ's gradient stays below 1 (a fold-free deformation); elsewhere the result is
// the last iterate, still finite.
Flow invertFlow(const Flow& flow, int iterations = 30, int nthreads = 0);

// The flow on a width x height grid of the same domain: displacements resampled (area-averaged
// when shrinking, bicubic when growing) and scaled by the grid ratio per axis.
Flow resizeFlow(const Flow& flow, int width, int height, int nthreads = 0);

// Mean end-point error ‖Δa − Δb‖ in pixels over the pixels the mask selects (one byte per pixel,
// non-zero = in; empty = all); 0 when it selects none. Accumulated in double.
double meanEndPointError(const Flow& a, const Flow& b, std::span<const uint8_t> mask = {});

}  // namespace appear
