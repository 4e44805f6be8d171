#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <appear/balance/error_stats.h>
#include <appear/balance/ground_truth.h>
#include <appear/balance/on_manifold.h>
#include <appear/color/spectral.h>
#include <appear/manifold/reduce.h>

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
    ReductionParams reduction;     // the class manifold (default: SOM 1D)
    OnManifoldParams onManifold;
    int histogramBins = 16;
    uint64_t seed = 1;
};

struct MethodErrors {
    std::string method;            // "grey-world", ..., "on-manifold"; "(mask)" when given the class mask
    std::vector<double> errors;    // degrees, per scene
    AngularErrorStats stats;
};

struct Evaluation {
    std::vector<MethodErrors> methods;
    int trainReflectances = 0, testReflectances = 0, illuminants = 0, scenes = 0;
    Manifold manifold;             // the learnt class manifold
};

Evaluation evaluateWhiteBalance(const SpectralSet& classReflectances, const SpectralSet& backgroundReflectances,
                                const SpectralSet& illuminants, const SpectralSet& canonicalIlluminant,
                                const SpectralSet& camera, const EvaluationParams& params, int nthreads = 0);

}  // namespace appear
