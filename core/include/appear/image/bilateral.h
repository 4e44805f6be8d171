#pragma once

#include <string>

#include <appear/image/image.h>

namespace appear {

enum class BilateralMethod {
    // Brute force over a (2r+1)^2 window, r = ceil(truncate * sigmaSpatial): the reference.
    // Cost O(N r^2).
    Exact,
    // Permutohedral lattice (Adams, Baek & Davis 2010): splat onto a (d+1)-dimensional lattice
    // over (x/σs, y/σs, guide/σr), blur, slice. Cost O(N d^2), independent of σs; approximates
    // the Gaussian kernel (tests/bench/sweep_bilateral measures how well).
    Lattice,
};

// Bilateral filter parameters. out(p) = Σ_q w(p,q) src(q) / Σ_q w(p,q),
// w(p,q) = exp(-|p-q|² / 2σs²) · exp(-|g(p)-g(q)|² / 2σr²), g = the guide's colour channels.
struct BilateralParams {
    double sigmaSpatial = 8.0;  // pixels, > 0
    double sigmaRange = 0.1;    // guide value units (linear RGB: 0.1 = a tenth of white), > 0
    BilateralMethod method = BilateralMethod::Lattice;
    double truncate = 3.0;  // Exact only: window radius in units of sigmaSpatial, in [0.5, 6]

    // Throws InputError naming the bad parameter.
    void validate() const;
    std::string toString() const;
};

// Joint (cross) bilateral filter: smooths every channel of src with range weights taken from the
// first min(3, guide.channels) channels of guide (same size as src). dst must not alias src.
void bilateralFilter(ConstImageView src, ConstImageView guide, ImageView dst,
                     const BilateralParams& params, int nthreads = 0);
// The plain bilateral filter: the image guides itself.
Image bilateralFilter(ConstImageView src, const BilateralParams& params, int nthreads = 0);

}  // namespace appear
