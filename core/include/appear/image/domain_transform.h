#pragma once

#include <appear/image/image.h>

namespace appear {

// Edge-aware smoothing by the domain transform's recursive filter (Gastal & Oliveira 2011, "RF"):
// the image is filtered along rows and columns in the transformed domain
// ct(x) = ∫ 1 + (σ_s / σ_r) Σ_c |∂guide_c|, so that smoothing does not cross the guide's edges.
// `iterations` alternating horizontal and vertical passes (each forward and backward) with the
// paper's shrinking σ_H,i = σ_s √3 2^(N−i) / √(4^N − 1). guide: any number of channels, values
// of about unit range (e.g. sRGB-encoded); src: any channels, same size. σ_s in pixels.
struct DomainTransformParams {
    double sigmaSpatial = 60;  // σ_s, pixels
    double sigmaRange = 0.4;   // σ_r, in the guide's units
    int iterations = 3;
    void validate() const;
};
Image domainTransformFilter(ConstImageView src, ConstImageView guide,
                            const DomainTransformParams& params = {}, int nthreads = 0);

}  // namespace appear
