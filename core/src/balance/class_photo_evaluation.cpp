// White balance evaluated on class photographs with known casts: the split into training and
// test photographs, the class manifold, the camera's casts and prior, then evaluateOnPhotographs.

#include <appear/balance/evaluation.h>

#include <appear/balance/illuminant_prior.h>
#include <appear/manifold/acquire.h>
#include <appear/manifold/histogram.h>
#include <appear/util/error.h>

namespace appear {

ClassPhotoEvaluation evaluateOnClassPhotographs(const std::vector<ConstImageView>& rgbaPhotos,
                                                const SpectralSet& illuminants,
                                                const SpectralSet& camera,
                                                const ClassPhotoEvaluationParams& params,
                                                int nthreads, const ProgressCallback& progress) {
    if (rgbaPhotos.size() < 2)
        throw InputError(
            "photograph evaluation: need at least two photographs (one trains the "
            "class manifold, one is tested), got " +
            std::to_string(rgbaPhotos.size()));
    ClassPhotoEvaluation out;
    Histogram3 train(SourceSpace::Lab, 16);
    std::vector<ConstImageView> test;
    std::vector<std::vector<uint8_t>> testMasks;
    for (size_t i = 0; i < rgbaPhotos.size(); ++i) {
        if (rgbaPhotos[i].channels != 4)
            throw InputError("photograph evaluation: photograph " + std::to_string(i + 1) +
                             " has no alpha (its class mask)");
        std::vector<uint8_t> mask = alphaMask(rgbaPhotos[i]);
        if (i % 2 == 0) {
            out.train.push_back(i);
            addImageSamples(train, rgbaPhotos[i], mask, params.samplesPerPhoto, 1, i + 1);
        } else {
            out.test.push_back(i);
            test.push_back(rgbaPhotos[i]);
            testMasks.push_back(std::move(mask));
        }
    }
    const Manifold manifold =
        reduce(compactColors(train, DensityParams{}), params.reduction, nthreads);
    // The camera's whites need reflectances only for CameraRenderer's table: one white suffices.
    SpectralSet white = illuminants;
    white.labels = {"white"};
    white.spectra = {std::vector<double>(size_t(illuminants.count), 1.0)};
    const CameraRenderer cam(white, illuminants, camera);
    for (size_t i = 0; i < cam.illuminants(); ++i) out.casts.push_back(cam.illuminant(i));
    PhotoEvaluationParams pp = params.photos;
    if (params.priorWeight > 0) pp.prior = blackbodyLocusForCamera(camera, params.priorWeight);
    out.evaluation =
        evaluateOnPhotographs(test, testMasks, manifold, out.casts, pp, nthreads, progress);
    return out;
}

}  // namespace appear
