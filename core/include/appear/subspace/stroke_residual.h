#pragma once

#include <appear/image/domain_transform.h>
#include <appear/image/image.h>

namespace appear {

// The last step of a subspace edit (EditParams::honourConstraints): what the edit left between
// the strokes and the image under them, its CIELAB residual r = stroke − image (lightness too:
// a stroke may ask for a darker or lighter colour), spread from the strokes edge-aware by
// normalised convolution with the domain transform (Gastal & Oliveira 2011) guided by the image,
// and added: image + NC(m r) / (NC(m) + λ). On the strokes the image becomes their colour; away
// from them the correction fades as NC(m) falls below λ. Pixels where the image's alpha is 0
// are returned unchanged; the alpha is kept.
struct StrokeResidualParams {
    DomainTransformParams filter;
    double fade = 0.05;  // λ
    void validate() const;
};
// image: RGBA (linear); strokes: RGBA of the same size, alpha marks the strokes. Returns RGBA.
// Throws InputError for missing alpha or sizes that differ.
Image spreadStrokeResidual(ConstImageView image, ConstImageView strokes,
                           const StrokeResidualParams& params = {}, int nthreads = 0);

}  // namespace appear
