#include <appear/balance/white_balance.h>

#include <appear/util/error.h>

namespace appear {

WhiteBalanceResult estimateWhiteBalance(ConstImageView linear,
                                        const std::vector<ClassPixels>& classes,
                                        const WhiteBalanceParams& params, int nthreads) {
    if (params.onManifold && classes.empty())
        throw InputError("white balance: the on-manifold method needs at least one class manifold");
    WhiteBalanceResult r;
    if (params.onManifold) {
        const OnManifoldEstimate e = estimateOnManifold(linear, classes, nthreads, params.prior);
        r.classPixels = e.usedPixels;
        if (!e.fallback) {
            r.illuminant = normaliseIlluminant(e.illuminant);
            r.method = "on-manifold";
            r.confidence = e.confidence, r.cost = e.cost;
            return r;
        }
        r.fallbackReason = e.reason;
    }
    const IlluminantEstimate e = estimateBaseline(linear, {}, params.baseline, {}, nthreads);
    r.illuminant = normaliseIlluminant(e.illuminant);
    r.method = toString(params.baseline);
    if (e.fallback) r.fallbackReason = "no usable pixel: left as is";
    return r;
}

WhiteBalanceResult whiteBalance(ImageView linear, const std::vector<ClassPixels>& classes,
                                const WhiteBalanceParams& params, int nthreads) {
    const WhiteBalanceResult r = estimateWhiteBalance(linear, classes, params, nthreads);
    correctIlluminant(linear, r.illuminant, nthreads);
    return r;
}

}  // namespace appear
