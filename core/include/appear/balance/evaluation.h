#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <appear/balance/baselines.h>
#include <appear/balance/confidence_calibration.h>
#include <appear/balance/error_stats.h>
#include <appear/balance/ground_truth.h>
#include <appear/balance/on_manifold.h>
#include <appear/color/spectral.h>
#include <appear/manifold/reduce.h>
#include <appear/util/progress.h>

namespace appear {

// The white-balance evaluation on spectral ground truth: the class's reflectances are split
// (seeded) into a training half, rendered white-balanced under the canonical illuminant with the
// scenes' range of shading to learn the class manifold, and a test half, from which scenes are
// composed under random measured illuminants. Every method estimates every scene's illuminant;
// the angular errors are summarised as the literature does.
struct EvaluationParams {
    int scenes = 200;
    double trainFraction = 0.5;
    SceneParams scene;
    ReductionParams reduction;  // the class manifold (default: SOM 1D)
    OnManifoldParams onManifold;
    // The on-manifold search is also run with the camera's blackbody-locus prior at this weight
    // (an extra row, "on-manifold + prior"); 0: not run.
    double priorWeight = IlluminantPrior::kDefaultWeight;
    int histogramBins = 16;
    uint64_t seed = 1;
    // The confidence's calibration: as many scenes again, composed from the *training*
    // reflectances under other random illuminants, choose the threshold below which `fallback`
    // answers instead (calibrateConfidence); the test scenes then get the row "on-manifold,
    // fallback below T". false: no calibration, no row.
    bool calibrate = true;
    BaselineMethod fallback = BaselineMethod::WhitePatch;  // as `appear wb`'s --fallback
};

struct MethodErrors {
    std::string method;  // "grey-world", ..., "on-manifold"; "(mask)" when given the class mask
    std::vector<double> errors;  // degrees, per scene
    // Per scene, for the on-manifold rows: the estimate's confidence (0 when it fell back).
    std::vector<double> confidence;
    AngularErrorStats stats;
};

struct Evaluation {
    std::vector<MethodErrors> methods;
    int trainReflectances = 0, testReflectances = 0, illuminants = 0, scenes = 0;
    Manifold manifold;  // the learnt class manifold
    // When calibrated: the threshold and its effect on the calibration scenes, and the baseline
    // it falls back to.
    bool calibrated = false;
    ConfidenceThreshold calibration;
    std::string fallbackMethod;
    // Photograph evaluations only, per scene: which of the photographs it cast (an index into
    // those given) and the cast itself (normalised as the errors measure it), so that a report
    // can show the worst scenes as pictures.
    std::vector<size_t> scenePhoto;
    std::vector<Rgb> sceneCast;
};

// The methods every evaluation runs, in this order (the last only with an active prior), and
// their estimates for one image (mask: the class pixels, for the masked grey world and the
// on-manifold estimates).
std::vector<std::string> evaluatedMethods(bool withPrior = false);
struct EveryMethodEstimate {
    std::vector<Rgb> illuminants;  // in evaluatedMethods' order
    double confidence = 0;         // the on-manifold estimate's (0 when it fell back)
    double priorConfidence = 0;    // the same with the prior, when run
};
EveryMethodEstimate estimateWithEveryMethod(ConstImageView linear, const std::vector<uint8_t>& mask,
                                            const OnManifoldClass& cls,
                                            const IlluminantPrior& prior = {});

Evaluation evaluateWhiteBalance(const SpectralSet& classReflectances,
                                const SpectralSet& backgroundReflectances,
                                const SpectralSet& illuminants,
                                const SpectralSet& canonicalIlluminant, const SpectralSet& camera,
                                const EvaluationParams& params, int nthreads = 0,
                                const ProgressCallback& progress = {});

// Real photographs with known casts (issue 5): each photograph (linear RGB, taken as white-
// balanced; its class mask, e.g. its alpha) is multiplied channel-wise by `castsPerPhoto` casts
// drawn (seeded) from `casts` (illuminant colours, e.g. measured illuminants through a camera),
// and every method estimates the cast. The class manifold must come from other photographs.
struct PhotoEvaluationParams {
    int castsPerPhoto = 4;
    uint64_t seed = 1;
    OnManifoldParams onManifold;
    IlluminantPrior prior;  // in the casts' RGB; when active, an extra row "on-manifold + prior"
    // > 0: the extra row "on-manifold, <fallback> below <minConfidence>", as `appear wb` runs.
    double minConfidence = 0;
    BaselineMethod fallback = BaselineMethod::WhitePatch;
};
Evaluation evaluateOnPhotographs(const std::vector<ConstImageView>& photos,
                                 const std::vector<std::vector<uint8_t>>& masks,
                                 const Manifold& manifold, const std::vector<Rgb>& casts,
                                 const PhotoEvaluationParams& params, int nthreads = 0,
                                 const ProgressCallback& progress = {});

// Class photographs with known casts, end to end (`appear wb evaluate --photos`): of the
// photographs (linear RGBA, taken as white-balanced, alpha the class mask), the even-numbered
// (0, 2, ...) train the class manifold (a 16^3 CIELAB histogram of their class pixels reduced by
// `reduction`), and the odd-numbered are cast by the illuminants as the camera sees them
// (CameraRenderer's whites) and balanced again by every method; `priorWeight` > 0 adds the
// camera's blackbody locus as the prior of the row "on-manifold + prior".
struct ClassPhotoEvaluationParams {
    PhotoEvaluationParams photos;
    ReductionParams reduction;  // default: SOM 1D
    double priorWeight = IlluminantPrior::kDefaultWeight;
    int64_t samplesPerPhoto = 200000;
};
struct ClassPhotoEvaluation {
    Evaluation evaluation;  // its manifold is the one trained on the even-numbered photographs
    std::vector<size_t> train, test;  // indices into the photographs
    std::vector<Rgb> casts;           // the camera's illuminant whites
};
ClassPhotoEvaluation evaluateOnClassPhotographs(const std::vector<ConstImageView>& rgbaPhotos,
                                                const SpectralSet& illuminants,
                                                const SpectralSet& camera,
                                                const ClassPhotoEvaluationParams& params,
                                                int nthreads = 0,
                                                const ProgressCallback& progress = {});

}  // namespace appear
