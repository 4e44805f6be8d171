#pragma once

// When to trust the on-manifold estimate (issue 16, point 4): its confidence (OnManifoldEstimate)
// is calibrated on scenes with known illuminants as a classifier of its own estimates. An estimate
// is good when its angular error is at most `goodDegrees` (3: about where a correction starts to
// look wrong, Hordley & Finlayson 2006); the threshold is the one that separates good from bad best
// (Youden's J: the share of bad estimates below it minus the share of good ones below it, at its
// largest). Below it the host hands the image to a baseline. Learnt on one set of scenes (the
// spectral ground truth's training reflectances), reported on another (its test reflectances).
// The criterion is the estimate's own, not a comparison with the baseline: which baseline does
// better depends on the scene's content (white patch wins where a white chip is in view).

#include <span>
#include <vector>

namespace appear {

struct ConfidenceThreshold {
    double threshold = 0;  // fall back when the confidence is below it (0: never)
    double goodDegrees = 3;
    double separation = 0;  // Youden's J at the threshold, in [0, 1]
    int good = 0, bad = 0;  // estimates of each kind among the calibration scenes
    // Mean angular errors (degrees) on the calibration scenes: on-manifold alone, with the
    // fallback at `threshold`, and the baseline alone; and the share of scenes that fell back.
    double meanOnManifold = 0, meanWithFallback = 0, meanBaseline = 0, fallbackShare = 0;
};

// The threshold, among 0 and the observed confidences (as "just above"), with the largest J (the
// lowest such threshold on ties; 0 when every estimate is good or every one bad). One entry per
// scene in each span; throws InputError if they differ in length or are empty, or an entry is
// not finite.
ConfidenceThreshold calibrateConfidence(std::span<const double> confidence,
                                        std::span<const double> onManifoldErrors,
                                        std::span<const double> baselineErrors,
                                        double goodDegrees = 3);

// Per scene: the baseline's error where the confidence is below `threshold`, else on-manifold's.
std::vector<double> errorsWithFallback(std::span<const double> confidence,
                                       std::span<const double> onManifoldErrors,
                                       std::span<const double> baselineErrors, double threshold);

}  // namespace appear
