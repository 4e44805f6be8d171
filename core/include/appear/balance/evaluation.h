#pragma once

#include <cstdint>
#include <string>
#include <vector>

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
};

struct MethodErrors {
    std::string method;  // "grey-world", ..., "on-manifold"; "(mask)" when given the class mask
    std::vector<double> errors;  // degrees, per scene
    AngularErrorStats stats;
};

struct Evaluation {
    std::vector<MethodErrors> methods;
    int trainReflectances = 0, testReflectances = 0, illuminants = 0, scenes = 0;
    Manifold manifold;  // the learnt class manifold
};

// The methods every evaluation runs, in this order (the last only with an active prior), and
// their estimates for one image (mask: the class pixels, for the masked grey world and the
// on-manifold estimates).
std::vector<std::string> evaluatedMethods(bool withPrior = false);
std::vector<Rgb> estimateWithEveryMethod(ConstImageView linear, const std::vector<uint8_t>& mask,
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
