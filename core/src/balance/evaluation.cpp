#include <appear/balance/evaluation.h>

#include <algorithm>
#include <numeric>

#include <appear/balance/baselines.h>
#include <appear/color/angular_error.h>
#include <appear/color/lab.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

namespace appear {

Evaluation evaluateWhiteBalance(const SpectralSet& cls, const SpectralSet& bg, const SpectralSet& illuminants,
                                const SpectralSet& canonical, const SpectralSet& camera, const EvaluationParams& p,
                                int nthreads) {
    if (cls.spectra.size() < 2) throw InputError("white-balance evaluation: need at least two class reflectances");
    if (!(p.trainFraction > 0 && p.trainFraction < 1)) throw InputError("white-balance evaluation: the training fraction must be in (0, 1)");
    if (p.scenes < 1) throw InputError("white-balance evaluation: need at least one scene");
    Evaluation ev;
    // The split.
    std::vector<size_t> order(cls.spectra.size());
    std::iota(order.begin(), order.end(), size_t(0));
    Rng rng(p.seed);
    for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng.uniformInt(uint32_t(i + 1))]);
    const size_t nTrain = std::clamp<size_t>(size_t(p.trainFraction * double(order.size()) + 0.5), 1, order.size() - 1);
    const std::vector<size_t> train(order.begin(), order.begin() + long(nTrain)), test(order.begin() + long(nTrain), order.end());
    ev.trainReflectances = int(train.size()), ev.testReflectances = int(test.size());
    ev.illuminants = int(illuminants.spectra.size());

    // The class manifold: training reflectances, white-balanced under the canonical illuminant,
    // at the shading levels the scenes use.
    const CameraRenderer canon(cls, canonical, camera);
    Histogram3 h(SourceSpace::Lab, p.histogramBins);
    for (size_t r : train)
        for (int s = 0; s <= 16; ++s) {
            const double shade = p.scene.shadingMin + (1 - p.scene.shadingMin) * s / 16.0;
            const Rgb c = canon.balanced(r, 0);
            const Lab lab = linearRgbToLab({shade * c.r, shade * c.g, shade * c.b});
            h.add({lab.L, lab.a, lab.b});
        }
    DensityParams dp;
    dp.keepFraction = 1;  // tens of colours: keep them all
    ev.manifold = reduce(compactColors(h, dp), p.reduction, nthreads);
    const OnManifoldClass om(ev.manifold, p.onManifold, nthreads);

    const CameraRenderer classCam(cls, illuminants, camera), bgCam(bg, illuminants, camera);
    std::vector<size_t> bgIdx(bg.spectra.size());
    std::iota(bgIdx.begin(), bgIdx.end(), size_t(0));
    const std::vector<std::string> names = {"grey-world", "grey-world (mask)", "white-patch", "robust-white-patch",
                                            "shades-of-grey", "grey-edge-1", "grey-edge-2", "on-manifold"};
    ev.methods.resize(names.size());
    for (size_t m = 0; m < names.size(); ++m) ev.methods[m].method = names[m], ev.methods[m].errors.resize(size_t(p.scenes));
    std::vector<size_t> sceneIlluminant(size_t(p.scenes));
    for (size_t& i : sceneIlluminant) i = rng.uniformInt(uint32_t(illuminants.spectra.size()));
    parallelFor(
        0, p.scenes,
        [&](int64_t s) {
            SceneParams sp = p.scene;
            sp.seed = p.seed * 1000003 + uint64_t(s);
            const GroundTruthScene scene = composeScene(classCam, test, bgCam, bgIdx, sceneIlluminant[size_t(s)], sp);
            auto err = [&](const Rgb& e) { return angularErrorDegrees(e, scene.illuminant); };
            const size_t k = size_t(s);
            ev.methods[0].errors[k] = err(estimateBaseline(scene.image, {}, BaselineMethod::GreyWorld).illuminant);
            ev.methods[1].errors[k] = err(estimateBaseline(scene.image, scene.mask, BaselineMethod::GreyWorld).illuminant);
            ev.methods[2].errors[k] = err(estimateBaseline(scene.image, {}, BaselineMethod::WhitePatch).illuminant);
            ev.methods[3].errors[k] = err(estimateBaseline(scene.image, {}, BaselineMethod::RobustWhitePatch).illuminant);
            ev.methods[4].errors[k] = err(estimateBaseline(scene.image, {}, BaselineMethod::ShadesOfGrey).illuminant);
            ev.methods[5].errors[k] = err(estimateBaseline(scene.image, {}, BaselineMethod::GreyEdge1).illuminant);
            ev.methods[6].errors[k] = err(estimateBaseline(scene.image, {}, BaselineMethod::GreyEdge2).illuminant);
            ev.methods[7].errors[k] = err(estimateOnManifold(scene.image, {{&om, scene.mask}}, 1).illuminant);
        },
        nthreads);
    for (MethodErrors& m : ev.methods) m.stats = summarizeAngularErrors(m.errors);
    ev.scenes = p.scenes;
    return ev;
}

}  // namespace appear
