#include <appear/subspace/stroke_residual.h>

#include <algorithm>
#include <cmath>

#include <appear/color/convert_image.h>
#include <appear/util/error.h>

namespace appear {

void StrokeResidualParams::validate() const {
    filter.validate();
    if (!(std::isfinite(fade) && fade > 0))
        throw InputError("stroke residual: λ must be finite and > 0");
}

Image spreadStrokeResidual(ConstImageView image, ConstImageView strokes,
                           const StrokeResidualParams& params, int nthreads) {
    params.validate();
    if (image.channels < 4 || strokes.channels < 4)
        throw InputError("stroke residual: the image and the strokes need alpha");
    if (image.width != strokes.width || image.height != strokes.height)
        throw InputError("stroke residual: the strokes differ in size from the image");
    const int w = image.width, h = image.height;
    Image rgb(w, h, 3), srgb(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                rgb.at(x, y, c) = image.pixel(x, y)[c], srgb.at(x, y, c) = strokes.pixel(x, y)[c];
    Image lab(w, h, 3), slab(w, h, 3), guide(w, h, 3);
    linearRgbToLabImage(rgb.view(), lab.view(), nthreads);
    linearRgbToLabImage(srgb.view(), slab.view(), nthreads);
    srgbEncodeImage(rgb.view(), guide.view(), nthreads);
    Image spread(w, h, 4);  // m r (3) and m
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float m = std::clamp(strokes.pixel(x, y)[3], 0.0f, 1.0f);
            for (int c = 0; c < 3; ++c) {
                const float r = slab.at(x, y, c) - lab.at(x, y, c);
                spread.at(x, y, c) = std::isfinite(r) ? m * r : 0.0f;
            }
            spread.at(x, y, 3) = m;
        }
    const Image nc = domainTransformFilter(spread.view(), guide.view(), params.filter, nthreads);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* n = nc.pixel(x, y);
            const double den = double(n[3]) + params.fade;  // > 0: λ > 0
            for (int c = 0; c < 3; ++c) lab.at(x, y, c) = float(lab.at(x, y, c) + n[c] / den);
        }
    labToLinearRgbImage(lab.view(), rgb.view(), nthreads);
    Image out = Image::copyOf(image);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (image.pixel(x, y)[3] == 0) continue;  // outside the instance: untouched
            for (int c = 0; c < 3; ++c) {
                const float v = rgb.at(x, y, c);
                if (std::isfinite(v)) out.at(x, y, c) = std::max(v, 0.0f);
            }
        }
    return out;
}

}  // namespace appear
