#include <appear/balance/white_balance.h>

#include <iomanip>
#include <sstream>

#include <appear/util/error.h>

namespace appear {

WhiteBalanceResult estimateWhiteBalance(ConstImageView linear,
                                        const std::vector<ClassPixels>& classes,
                                        const WhiteBalanceParams& params, int nthreads) {
    if (params.onManifold && classes.empty())
        throw InputError("white balance: the on-manifold method needs at least one class manifold");
    if (!(params.minConfidence >= 0 && params.minConfidence <= 1))
        throw InputError("white balance: the minimum confidence must be in [0, 1]");
    WhiteBalanceResult r;
    if (params.onManifold) {
        const OnManifoldEstimate e = estimateOnManifold(linear, classes, nthreads, params.prior);
        r.classPixels = e.usedPixels;
        r.confidence = e.confidence, r.cost = e.cost;
        if (!e.fallback && e.confidence >= params.minConfidence) {
            r.illuminant = normaliseIlluminant(e.illuminant);
            r.method = "on-manifold";
            return r;
        }
        std::ostringstream low;
        low << std::fixed << std::setprecision(3) << "low confidence " << e.confidence << " (below "
            << params.minConfidence << "): the class's colours do not pin the illuminant down";
        r.fallbackReason = e.fallback ? e.reason : low.str();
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
