#pragma once

#include <string>

#include <appear/image/image.h>
#include <appear/subspace/alignment_graph.h>
#include <appear/subspace/flow.h>

namespace appear {

// Pairwise alignment of two images of one class (thesis §6.2.1). Every pixel x of b searches the
// window [x − r, x + r] of a for the lowest E = E_dat + w_mag E_mag:
//   E_dat = Σ_z w_s(z) ‖b(x + z) − a(y + z)‖ / Σ_z w_s(z) over the patch z in [-l, l]^2, CIELAB
//           in units of kLabUnit (alignment_graph.h),
//           w_s(z) = exp(−σ_s ‖z‖² / (2 l²)) (separable: a product of two 1D weights);
//   E_mag = ‖x − y‖ / ‖r‖ (‖r‖ = the norm of the window's half-extent vector (r, r)).
// Confidence c = κ × (1 − ‖Δ_ba(x) + Δ_ab(f(x))‖ / (2‖r‖))^γ, κ the curvature of E_dat at the
// minimum of E (the sum of the two second differences; E_mag's curvature is the same at every
// pixel and says nothing of a match's reliability), divided by its 90th percentile over the
// image and clamped to 1 so that c lies in [0, 1]; c below the threshold is set to 0. The
// confidence-guided blur then fills unreliable areas from reliable ones, and each 32x32
// neighbourhood's flow is replaced by its closest rigid motion.
//
// Positions for the blur are in units of the larger image side (the thesis's [0, 1]^2), so
// σ_d = 100 is a Gaussian of standard deviation 1/sqrt(200) = 7% of the image.
//
// Speed without changing what is computed: at one level, E_dat for a fixed displacement is a
// per-pixel difference image filtered separably (2 x 17 taps instead of 289 per pixel and
// displacement). Coarse-to-fine (levels > 1) is the one approximation: the coarsest level
// (area-averaged by 2 per level) searches the whole scaled window; each finer level searches only
// ±refineRadius pixels around twice the coarser flow. Its error against the exhaustive search
// (levels = 1) is measured, not bounded a priori: the sweep (tests/bench/sweep_alignment) reports
// the end-point error between the two and the time of each.
struct PairwiseParams {
    double searchRadius = 80.0 / 256.0;  // r, fraction of the larger side (80 px at 256)
    int patchRadius = 8;                 // l, pixels
    double patchSigma = 15;              // σ_s
    double magnitudeWeight = 0.1;        // w_mag
    double agreementGamma = 5;           // γ
    double confidenceThreshold = 0.05;   // c below this is 0
    bool useCurvature = true;            // ablations: without the curvature factor (it is 1),
    bool useAgreement = true;            //   without the agreement check (it is 1)
    double blurSigmaD = 100;             // σ_d
    double blurSigmaC = 100;             // σ_c
    int blurLevels = 5;                  // kernel widths between which the blur interpolates
    int rigidSize = 32;    // neighbourhood of the locally rigid regularisation, pixels
    int levels = 3;        // coarse-to-fine levels (1: exhaustive at full size)
    int refineRadius = 2;  // search at finer levels, pixels around the coarser flow

    void validate() const;  // throws InputError naming the parameter
    std::string toString() const;
};

// The initial correspondences of b's pixels in a, with E at the minimum and its curvature κ
// (>= 0; unnormalised, CIELAB units per pixel²).
struct PatchMatch {
    Flow flow;        // on b's grid, into a
    Image cost;       // 1 channel: E at the minimum
    Image curvature;  // 1 channel: κ
};
PatchMatch matchPatches(ConstImageView labB, ConstImageView labA, const PairwiseParams& params,
                        int nthreads = 0);

// The confidence c of b's correspondences (1 channel, [0, 1]) from the match b → a and the
// reverse flow a → b (the agreement check).
Image flowConfidence(const PatchMatch& ba, const Flow& ab, const PairwiseParams& params);

// g(x) = x + Σ w(x, y) Δ(y) / Σ w(x, y), w = exp(−σ_d ‖x − y‖²) exp(−σ_c c(x) ‖x − y‖²) c(y).
// For a fixed x the kernel is a Gaussian of precision σ_d + σ_c c(x) times c(y), so the sums are
// Gaussian blurs of cΔ and c at blurLevels precisions, interpolated linearly in c(x). Where no
// confident pixel is within reach (the denominator below 1e-12 of its largest value), the
// confidence-weighted mean flow of the whole image is used, and with no confidence anywhere the
// identity (zero flow): never a division by zero.
Flow confidenceBlur(const Flow& flow, const Image& confidence, const PairwiseParams& params,
                    int nthreads = 0);

// h: at every pixel, the rigid motion (rotation + translation, 2D orthogonal Procrustes) closest
// in least squares to the flow's correspondences p -> p + Δ(p) over the size x size
// neighbourhood (clipped at the edges), applied to the pixel. Box sums through summed-area
// tables in double.
Flow rigidRegularize(const Flow& flow, int size, int nthreads = 0);

// Both directions at once (the agreement check needs both matches).
struct PairAlignment {
    Flow ba, ab;  // final flows: b's grid into a, a's grid into b
    PatchMatch matchBa, matchAb;
    Image confidenceBa, confidenceAb;
};
// a and b: CIELAB images of the same size (3 channels).
PairAlignment alignPair(ConstImageView labA, ConstImageView labB, const PairwiseParams& params,
                        int nthreads = 0);

}  // namespace appear
