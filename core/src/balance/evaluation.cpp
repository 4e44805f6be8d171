#include <appear/balance/evaluation.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>

#include <appear/balance/baselines.h>
#include <appear/balance/illuminant_prior.h>
#include <appear/color/angular_error.h>
#include <appear/color/lab.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

namespace appear {

std::vector<std::string> evaluatedMethods(bool withPrior) {
    std::vector<std::string> names = {"grey-world",         "grey-world (mask)", "white-patch",
                                      "robust-white-patch", "shades-of-grey",    "grey-edge-1",
                                      "grey-edge-2",        "on-manifold"};
    if (withPrior) names.push_back("on-manifold + prior");
    return names;
}

EveryMethodEstimate estimateWithEveryMethod(ConstImageView img, const std::vector<uint8_t>& mask,
                                            const OnManifoldClass& om,
                                            const IlluminantPrior& prior) {
    const OnManifoldEstimate plain = estimateOnManifold(img, {{&om, mask}}, 1);
    EveryMethodEstimate e;
    e.illuminants = {estimateBaseline(img, {}, BaselineMethod::GreyWorld, {}, 1).illuminant,
                     estimateBaseline(img, mask, BaselineMethod::GreyWorld, {}, 1).illuminant,
                     estimateBaseline(img, {}, BaselineMethod::WhitePatch, {}, 1).illuminant,
                     estimateBaseline(img, {}, BaselineMethod::RobustWhitePatch, {}, 1).illuminant,
                     estimateBaseline(img, {}, BaselineMethod::ShadesOfGrey, {}, 1).illuminant,
                     estimateBaseline(img, {}, BaselineMethod::GreyEdge1, {}, 1).illuminant,
                     estimateBaseline(img, {}, BaselineMethod::GreyEdge2, {}, 1).illuminant,
                     plain.illuminant};
    e.confidence = plain.fallback ? 0.0 : plain.confidence;
    if (prior.active()) {
        const OnManifoldEstimate withPrior = estimateOnManifold(img, {{&om, mask}}, 1, prior);
        e.illuminants.push_back(withPrior.illuminant);
        e.priorConfidence = withPrior.fallback ? 0.0 : withPrior.confidence;
    }
    return e;
}

namespace {

// The rows' per-scene errors (and the on-manifold rows' confidences) of one scene's estimates.
void record(Evaluation& ev, size_t scene, const EveryMethodEstimate& e, const Rgb& truth) {
    for (size_t m = 0; m < e.illuminants.size(); ++m) {
        MethodErrors& row = ev.methods[m];
        row.errors[scene] = angularErrorDegrees(e.illuminants[m], truth);
        if (row.method == "on-manifold") row.confidence[scene] = e.confidence;
        if (row.method == "on-manifold + prior") row.confidence[scene] = e.priorConfidence;
    }
}

void sizeRows(Evaluation& ev, const std::vector<std::string>& names, size_t scenes) {
    ev.methods.assign(names.size(), {});
    for (size_t m = 0; m < names.size(); ++m) {
        MethodErrors& row = ev.methods[m];
        row.method = names[m], row.errors.resize(scenes);
        if (row.method.rfind("on-manifold", 0) == 0) row.confidence.resize(scenes);
    }
}

const MethodErrors& rowNamed(const Evaluation& ev, const std::string& name) {
    for (const MethodErrors& m : ev.methods)
        if (m.method == name) return m;
    throw InputError("white-balance evaluation: no row '" + name + "'");
}

// The row "on-manifold, fallback below T": on-manifold's errors, the fallback's where the
// confidence is below the threshold.
MethodErrors fallbackRow(const Evaluation& ev, double threshold, const std::string& fallback) {
    const MethodErrors& om = rowNamed(ev, "on-manifold");
    const MethodErrors& base = rowNamed(ev, fallback);
    MethodErrors row;
    std::ostringstream label;
    label << "on-manifold, " << fallback << " below " << std::fixed << std::setprecision(3)
          << threshold;
    row.method = label.str();
    row.errors = errorsWithFallback(om.confidence, om.errors, base.errors, threshold);
    return row;
}

}  // namespace

Evaluation evaluateWhiteBalance(const SpectralSet& cls, const SpectralSet& bg,
                                const SpectralSet& illuminants, const SpectralSet& canonical,
                                const SpectralSet& camera, const EvaluationParams& p, int nthreads,
                                const ProgressCallback& progress) {
    if (cls.spectra.size() < 2)
        throw InputError("white-balance evaluation: need at least two class reflectances");
    if (!(p.trainFraction > 0 && p.trainFraction < 1))
        throw InputError("white-balance evaluation: the training fraction must be in (0, 1)");
    if (p.scenes < 1) throw InputError("white-balance evaluation: need at least one scene");
    Evaluation ev;
    // The split.
    std::vector<size_t> order(cls.spectra.size());
    std::iota(order.begin(), order.end(), size_t(0));
    Rng rng(p.seed);
    for (size_t i = order.size() - 1; i > 0; --i)
        std::swap(order[i], order[rng.uniformInt(uint32_t(i + 1))]);
    const size_t nTrain = std::clamp<size_t>(size_t(p.trainFraction * double(order.size()) + 0.5),
                                             1, order.size() - 1);
    const std::vector<size_t> train(order.begin(), order.begin() + long(nTrain)),
        test(order.begin() + long(nTrain), order.end());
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
    const IlluminantPrior prior =
        p.priorWeight > 0 ? blackbodyLocusForCamera(camera, p.priorWeight) : IlluminantPrior{};
    const std::vector<std::string> names = evaluatedMethods(prior.active());
    // Scenes of the given reflectances, each under a random illuminant, into `into`'s rows.
    // The illuminants come from `pick`, the scenes' seeds from `seed`.
    auto runScenes = [&](Evaluation& into, const std::vector<size_t>& reflectances, Rng& pick,
                         uint64_t seed, const char* what) {
        sizeRows(into, names, size_t(p.scenes));
        std::vector<size_t> sceneIlluminant(size_t(p.scenes));
        for (size_t& i : sceneIlluminant) i = pick.uniformInt(uint32_t(illuminants.spectra.size()));
        ProgressCounter done(progress, what, p.scenes);
        parallelFor(
            0, p.scenes,
            [&](int64_t s) {
                SceneParams sp = p.scene;
                sp.seed = seed * 1000003 + uint64_t(s);
                const GroundTruthScene scene = composeScene(classCam, reflectances, bgCam, bgIdx,
                                                            sceneIlluminant[size_t(s)], sp);
                record(into, size_t(s), estimateWithEveryMethod(scene.image, scene.mask, om, prior),
                       scene.illuminant);
                done.add();
            },
            nthreads);
        done.finish();
    };
    runScenes(ev, test, rng, p.seed, "white balance scenes");
    if (p.calibrate) {
        // Calibration scenes from the training reflectances, other illuminants and shadings.
        Evaluation cal;
        const uint64_t calSeed = p.seed * 7919 + 17;
        Rng calPick(calSeed);
        runScenes(cal, train, calPick, calSeed, "calibration scenes");
        const MethodErrors& calibrated = rowNamed(cal, "on-manifold");
        ev.fallbackMethod = toString(p.fallback);
        ev.calibration = calibrateConfidence(calibrated.confidence, calibrated.errors,
                                             rowNamed(cal, ev.fallbackMethod).errors);
        ev.calibrated = true;
        ev.methods.push_back(fallbackRow(ev, ev.calibration.threshold, ev.fallbackMethod));
    }
    for (MethodErrors& m : ev.methods) m.stats = summarizeAngularErrors(m.errors);
    ev.scenes = p.scenes;
    return ev;
}

Evaluation evaluateOnPhotographs(const std::vector<ConstImageView>& photos,
                                 const std::vector<std::vector<uint8_t>>& masks,
                                 const Manifold& manifold, const std::vector<Rgb>& casts,
                                 const PhotoEvaluationParams& p, int nthreads,
                                 const ProgressCallback& progress) {
    if (photos.empty()) throw InputError("photograph evaluation: no photographs");
    APPEAR_CHECK_EQ(masks.size(), photos.size());  // one mask per photograph
    if (casts.empty()) throw InputError("photograph evaluation: need at least one cast");
    if (p.castsPerPhoto < 1)
        throw InputError("photograph evaluation: need at least one cast per photograph");
    for (const Rgb& c : casts)
        if (!(c.r > 0 && c.g > 0 && c.b > 0 && std::isfinite(c.r + c.g + c.b)))
            throw InputError("photograph evaluation: casts must be positive and finite");
    const OnManifoldClass om(manifold, p.onManifold, nthreads);
    Evaluation ev;
    ev.illuminants = int(casts.size());
    const size_t runs = photos.size() * size_t(p.castsPerPhoto);
    sizeRows(ev, evaluatedMethods(p.prior.active()), runs);
    Rng rng(p.seed);
    std::vector<size_t> castOf(runs);
    for (size_t& c : castOf) c = rng.uniformInt(uint32_t(casts.size()));
    for (size_t r = 0; r < runs; ++r) {
        ev.scenePhoto.push_back(r / size_t(p.castsPerPhoto));
        ev.sceneCast.push_back(normaliseIlluminant(casts[castOf[r]]));
    }
    ProgressCounter done(progress, "white balance casts", int64_t(runs));
    parallelFor(
        0, int64_t(runs),
        [&](int64_t r) {
            const ConstImageView src = photos[size_t(r) / size_t(p.castsPerPhoto)];
            const Rgb cast = ev.sceneCast[size_t(r)];
            Image img(src.width, src.height, 3);
            for (int y = 0; y < src.height; ++y)
                for (int x = 0; x < src.width; ++x) {
                    const float* s = src.pixel(x, y);
                    float* d = img.data() + 3 * (size_t(y) * size_t(src.width) + size_t(x));
                    d[0] = float(s[0] * cast.r), d[1] = float(s[1] * cast.g),
                    d[2] = float(s[2] * cast.b);
                }
            record(ev, size_t(r),
                   estimateWithEveryMethod(img, masks[size_t(r) / size_t(p.castsPerPhoto)], om,
                                           p.prior),
                   cast);
            done.add();
        },
        nthreads);
    done.finish();
    if (p.minConfidence > 0) {  // the product's fallback, at its threshold
        ev.fallbackMethod = toString(p.fallback);
        ev.methods.push_back(fallbackRow(ev, p.minConfidence, ev.fallbackMethod));
    }
    for (MethodErrors& m : ev.methods) m.stats = summarizeAngularErrors(m.errors);
    ev.scenes = int(runs);
    ev.testReflectances = int(photos.size());
    ev.manifold = manifold;
    return ev;
}

}  // namespace appear
