#pragma once

#include <appear/image/image.h>

namespace appear {

// The colourisation baseline of the edit evaluation (thesis §6.3.1 compares colour edits with
// colourisation): Levin, Lischinski & Weiss, "Colorization using Optimization" (SIGGRAPH 2004).
// The query's CIELAB lightness is kept; the chroma (a, b) is the solution of the sparse system
//   a(r) − Σ_{s ∈ N(r)} w_rs a(s) = 0 off the strokes,  a(r) = a_stroke(r) on them,
// with N(r) the 8 neighbours and w_rs ∝ exp(−(L(r) − L(s))² / σ_r²) normalised to sum 1, σ_r²
// the variance of L over the 3x3 window (the paper's code: 0.6 x the variance, at least what
// makes the most similar neighbour's weight 0.01, at least 2e-6 in L/100 units). Solved by a
// sparse LU in double. Stroke pixels are those with alpha >= 0.5 inside the instance; without any
// the query is returned. The system spans the instance only (alpha > 0): pixels outside it are
// copied unchanged and are nobody's neighbours, so colours do not travel through the
// background. Each free pixel is also held to its own chroma with weight 1e-8 against its
// neighbours' 1: a detached piece of the instance that no stroke reaches keeps its colour
// instead of leaving the system singular.
// query: RGBA (linear); strokes: RGBA of the same size. Returns RGBA. Throws InputError for
// missing alpha or sizes that differ.
Image colouriseLevin(ConstImageView query, ConstImageView strokes, int nthreads = 0);

// The same system for an edit's residual: r = stroke − image in CIELAB fixed on the strokes and
// interpolated over the instance by the image's lightness affinities, then added. Chroma is
// fixed pixel by pixel; lightness (a stroke may be darker or lighter than the image) as each
// stroke's mean residual, so the texture under a flat stroke keeps its light and shade. Where the
// strokes agree with the image nothing changes; unlike a fading spread, the correction reaches
// every part of the instance that the affinities tie to a stroke.
Image propagateResidualLevin(ConstImageView image, ConstImageView strokes, int nthreads = 0);

}  // namespace appear
