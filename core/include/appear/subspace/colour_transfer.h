#pragma once

#include <string>

#include <appear/image/image.h>

namespace appear {

// Locally rigid colour transfer (thesis §6.3.1): at every pixel i, the rotation R_i and
// translation of colour space that best carry the source colours p of a Gaussian-weighted patch
// around i onto the guidance colours q there, applied to p_i: out_i = R_i (p_i − p̄_i) + q̄_i.
// Weights: a Gaussian of the patch (σ = patch / 6, so the patch is its ±3σ) times the source's
// alpha, normalised. R_i is the orthogonal factor of the polar decomposition of A_pqᵀ + δI,
// A_pq = Σ w (p − p̄)(q − q̄)ᵀ: δ > 0 keeps a flat patch (A = 0) rigid and finite, where R = I
// and the transfer is the translation q̄ − p̄. An orthogonal factor that is a reflection (det < 0:
// the patch's colours are anti-correlated) is replaced by I, again a pure translation: a colour
// transfer must not invert an image's contrast.
//
// Speed: the patch statistics are smooth (a 32-pixel window), so they are summed over
// step x step blocks, blurred on that grid and interpolated bilinearly back (step = 1: exact
// at every pixel; the sweep measures what step 4 costs in accuracy).
struct RigidColourParams {
    int patch = 32;       // thesis
    double delta = 1e-4;  // δ, in (linear RGB)² — about 1% of a textured patch's covariance
    int step = 4;
    void validate() const;
    std::string toString() const;
};

// source: RGBA (linear, straight alpha); guidance: RGB or RGBA of the same size (its first three
// channels are q). Returns RGBA: the transferred colour with the source's alpha. Finite for any
// finite input; pixels with no opaque source pixel in reach keep their colour.
Image rigidColourTransfer(ConstImageView source, ConstImageView guidance,
                          const RigidColourParams& params = {}, int nthreads = 0);

}  // namespace appear
