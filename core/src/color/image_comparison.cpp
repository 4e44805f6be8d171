#include <appear/color/image_comparison.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include <appear/color/convert_image.h>
#include <appear/image/metrics.h>
#include <appear/util/error.h>

namespace appear {

const char* toString(AlphaPolicy policy) {
    switch (policy) {
        case AlphaPolicy::Covered:
            return "covered";
        case AlphaPolicy::Composite:
            return "composite";
        case AlphaPolicy::Ignore:
            return "ignore";
    }
    return "?";
}

AlphaPolicy parseAlphaPolicy(const std::string& name, const std::string& what) {
    for (AlphaPolicy p : {AlphaPolicy::Covered, AlphaPolicy::Composite, AlphaPolicy::Ignore})
        if (name == toString(p)) return p;
    throw InputError(what + ": unknown alpha policy '" + name +
                     "' (expected covered, composite or ignore)");
}

namespace {

float alphaOf(ConstImageView img, int x, int y) {
    return img.channels == 4 ? std::clamp(img.at(x, y, 3), 0.f, 1.f) : 1.f;
}

// The colour a viewer sees: over the background, or as stored.
Image seen(ConstImageView img, const Rgb& background, bool composite) {
    Image out = Image::uninitialised(img.width, img.height, 3);
    const float bg[3] = {float(background.r), float(background.g), float(background.b)};
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float a = composite ? alphaOf(img, x, y) : 1.f;
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = a * img.at(x, y, c) + (1.f - a) * bg[c];
        }
    return out;
}

}  // namespace

ImageComparison compareImages(ConstImageView a, ConstImageView b, const ComparisonParams& params) {
    requireSameSize(a, b, "image comparison");
    for (ConstImageView v : {a, b})
        if (v.channels != 3 && v.channels != 4)
            throw InputError("image comparison: images must be RGB or RGBA, got " +
                             std::to_string(v.channels) + " channels");
    ImageComparison r;
    r.pixels = size_t(a.pixelCount());
    r.alpha = a.channels == 4 || b.channels == 4 ? params.alpha : AlphaPolicy::Ignore;
    const bool composite = r.alpha != AlphaPolicy::Ignore;
    const Image sa = seen(a, params.background, composite),
                sb = seen(b, params.background, composite);
    std::vector<uint8_t> mask;
    if (r.alpha == AlphaPolicy::Covered) {
        mask.assign(r.pixels, 0);
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x)
                mask[size_t(y) * size_t(a.width) + size_t(x)] =
                    alphaOf(a, x, y) > 0 || alphaOf(b, x, y) > 0;
        r.comparedPixels = size_t(std::count(mask.begin(), mask.end(), uint8_t(1)));
    } else {
        r.comparedPixels = r.pixels;
    }
    r.deltaE = deltaE2000Map(sa, sb, params.nthreads);
    if (!mask.empty())
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x)
                if (!mask[size_t(y) * size_t(a.width) + size_t(x)]) r.deltaE.at(x, y, 0) = 0;
    r.stats = summarizeDeltaE(r.deltaE, mask);
    // PSNR and SSIM on display-encoded values, as they are conventionally reported.
    Image ea = Image::uninitialised(a.width, a.height, 3),
          eb = Image::uninitialised(a.width, a.height, 3);
    srgbEncodeImage(sa, ea, params.nthreads);
    srgbEncodeImage(sb, eb, params.nthreads);
    r.psnrDb = psnr(ea, eb, 1.0, mask);
    r.ssim = ssim(ea, eb, 1.0, params.nthreads, mask);
    return r;
}

}  // namespace appear
