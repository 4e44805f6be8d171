#include <appear/subspace/pairwise_alignment.h>

#include <cmath>
#include <sstream>

#include <appear/util/error.h>

namespace appear {

void PairwiseParams::validate() const {
    auto need = [](bool ok, const std::string& what) {
        if (!ok) throw InputError("alignment parameters: " + what);
    };
    need(std::isfinite(searchRadius) && searchRadius >= 0 && searchRadius <= 1,
         "search radius must be in [0, 1] of the image size");
    need(patchRadius >= 0 && patchRadius <= 32, "patch radius must be in [0, 32] pixels");
    need(std::isfinite(patchSigma) && patchSigma >= 0, "patch sigma must be finite and >= 0");
    need(std::isfinite(magnitudeWeight) && magnitudeWeight >= 0,
         "magnitude weight must be finite and >= 0");
    need(std::isfinite(agreementGamma) && agreementGamma >= 0,
         "agreement gamma must be finite and >= 0");
    need(std::isfinite(confidenceThreshold) && confidenceThreshold >= 0 && confidenceThreshold <= 1,
         "confidence threshold must be in [0, 1]");
    need(std::isfinite(blurSigmaD) && blurSigmaD > 0, "blur sigma_d must be finite and > 0");
    need(std::isfinite(blurSigmaC) && blurSigmaC >= 0, "blur sigma_c must be finite and >= 0");
    need(blurLevels >= 1 && blurLevels <= 64, "blur levels must be in [1, 64]");
    need(rigidSize >= 0, "rigid neighbourhood must be >= 0 (0: no rigid regularisation)");
    need(levels >= 1 && levels <= 8, "coarse-to-fine levels must be in [1, 8]");
    need(refineRadius >= 0 && refineRadius <= 16, "refine radius must be in [0, 16] pixels");
}

std::string PairwiseParams::toString() const {
    std::ostringstream s;
    s << "r=" << searchRadius << " l=" << patchRadius << " sigma_s=" << patchSigma
      << " w_mag=" << magnitudeWeight << " gamma=" << agreementGamma
      << " threshold=" << confidenceThreshold << " curvature=" << useCurvature
      << " agreement=" << useAgreement << " sigma_d=" << blurSigmaD << " sigma_c=" << blurSigmaC
      << " blur_levels=" << blurLevels << " rigid=" << rigidSize << " levels=" << levels
      << " refine=" << refineRadius;
    return s.str();
}

PairAlignment alignPair(ConstImageView labA, ConstImageView labB, const PairwiseParams& params,
                        int nthreads) {
    PairAlignment r;
    r.matchBa = matchPatches(labB, labA, params, nthreads);
    r.matchAb = matchPatches(labA, labB, params, nthreads);
    r.confidenceBa = flowConfidence(r.matchBa, r.matchAb.flow, params);
    r.confidenceAb = flowConfidence(r.matchAb, r.matchBa.flow, params);
    r.ba = confidenceBlur(r.matchBa.flow, r.confidenceBa, params, nthreads);
    r.ab = confidenceBlur(r.matchAb.flow, r.confidenceAb, params, nthreads);
    if (params.rigidSize > 0)
        r.ba = rigidRegularize(r.ba, params.rigidSize, nthreads),
        r.ab = rigidRegularize(r.ab, params.rigidSize, nthreads);
    return r;
}

}  // namespace appear
