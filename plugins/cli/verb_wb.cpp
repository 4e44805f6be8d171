// appear wb: white balance by the on-manifold assumption (thesis §7.4.2) or a classic baseline,
// over many images; writes the corrected images, optionally the correction as CLF for OpenColorIO
// pipelines, and a report. `appear wb evaluate` runs the spectral ground-truth evaluation.

#include <filesystem>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/balance/baselines.h>
#include <appear/balance/evaluation.h>
#include <appear/balance/on_manifold.h>
#include <appear/balance/white_balance.h>
#include <appear/files/atomic_file.h>
#include <appear/files/cmf_format.h>
#include <appear/files/output_folder.h>
#include <appear/files/spectra_mat.h>
#include <appear/manifold/acquire.h>
#include <appear/ocio/Bake.h>
#include <appear/oiio/image_io.h>
#include <appear/oiio/white_balance.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

#include "batch.h"
#include "class_mask.h"
#include "input_list.h"
#include "progress_bar.h"
#include "usage_error.h"
#include "validators.h"
#include "verbs.h"

namespace appear::cli {
namespace {

namespace fs = std::filesystem;

struct ClassSpec {
    std::string cmf, masks;  // as every --mask: auto, alpha, none or a folder (class_mask.h)
};

ClassSpec parseClass(const std::string& text) {
    const size_t eq = text.find('=');
    ClassSpec c{text.substr(0, eq), eq == std::string::npos ? "auto" : text.substr(eq + 1)};
    if (c.cmf.empty() || c.masks.empty())
        throw UsageError("--class '" + text + "': expected M.cmf or M.cmf=MASKS");
    return c;
}

struct WbOptions {
    BatchOptions batch;
    std::vector<std::string> classes;
    std::string method = "on-manifold", fallback = "white-patch", dataType, prior = "none";
    double priorWeight = IlluminantPrior::kDefaultWeight;
    double minConfidence = WhiteBalanceParams::kCalibratedMinConfidence;
    bool clf = false;
};

// Each class's table with its mask over this image (null: every pixel); `masks` keeps the
// buffers the pairs point to.
oiio::ManifoldClasses classMasks(const std::vector<ClassSpec>& specs,
                                 const std::vector<std::unique_ptr<OnManifoldClass>>& tables,
                                 const std::string& in, ConstImageView image,
                                 std::vector<OIIO::ImageBuf>& masks) {
    masks.clear();
    masks.reserve(specs.size());  // the pairs point into it
    oiio::ManifoldClasses classes;
    for (size_t c = 0; c < specs.size(); ++c) {
        masks.push_back(readMask(specs[c].masks, in, image));
        classes.emplace_back(tables[c].get(), masks.back().initialized() ? &masks.back() : nullptr);
    }
    return classes;
}

int runWb(const WbOptions& o) {
    WhiteBalanceParams params;
    params.onManifold = o.method == "on-manifold";
    params.baseline = parseBaselineMethod(params.onManifold ? o.fallback : o.method);
    if (o.prior == "locus") params.prior = lightLocusRec709(o.priorWeight);
    params.minConfidence = o.minConfidence;
    if (params.onManifold && o.classes.empty())
        throw UsageError(
            "--method on-manifold needs at least one --class M.cmf (or --method grey-world)");
    const int threads = o.batch.threadsPerJob();
    std::vector<ClassSpec> specs;
    std::vector<std::unique_ptr<OnManifoldClass>> tables;
    for (const std::string& c : o.classes) {
        specs.push_back(parseClass(c));
        tables.push_back(std::make_unique<OnManifoldClass>(files::readCmf(specs.back().cmf),
                                                           OnManifoldParams{}, o.batch.threads));
    }
    return runBatch("wb", o.batch, "", [&](const std::string& in, const std::string& out) {
        const oiio::LoadedImage img = oiio::readImage(in);
        Timer timer;
        std::vector<OIIO::ImageBuf> masks;
        const oiio::ManifoldClasses classes = params.onManifold
                                                  ? classMasks(specs, tables, in, img.image, masks)
                                                  : oiio::ManifoldClasses{};
        OIIO::ImageBuf balanced;
        WhiteBalanceResult wb;
        if (!oiio::whiteBalance(balanced, oiio::toImageBuf(img.image, in), classes, params, &wb, {},
                                threads))
            throw InputError(balanced.geterror());
        oiio::writeImage(out, balanced, oiio::writeLike(img, o.dataType));
        BatchResult r;
        const Rgb& n = wb.illuminant;
        r.row = {{"method", wb.method}, {"illuminant", {n.r, n.g, n.b}}};
        if (!wb.fallbackReason.empty()) r.row["fallback_reason"] = wb.fallbackReason;
        if (params.onManifold) {
            r.row["prior"] = params.prior.active() ? o.prior : "none";
            r.row["class_pixels"] = wb.classPixels;
            r.row["confidence"] = wb.confidence, r.row["cost"] = wb.cost;
            r.row["min_confidence"] = params.minConfidence;
        }
        if (o.clf) {
            const std::string clf = fs::path(out).replace_extension(".wb.clf").string();
            files::writeFileAtomic(clf,
                                   ocio::WriteCLF(ocio::WhiteBalanceToTransforms(
                                       n, "appear wb of " + fs::path(in).filename().string())));
            r.row["clf"] = clf;
        }
        r.row["seconds"] = timer.seconds();
        r.summary = fmt::format("{}, illuminant {:.3f} {:.3f} {:.3f}", wb.method, n.r, n.g, n.b);
        return r;
    });
}

struct EvalOptions {
    std::string spectra, label = "skin", background = "sur_nickerson.mat",
                         illuminants = "spd_houser.mat", camera = "T_DCS200.mat",
                         canonical = "spd_D65.mat", csv, photos;
    int scenes = 200, dim = 1, threads = 0, castsPerPhoto = 4;
    double priorWeight = IlluminantPrior::kDefaultWeight;
    double minConfidence = WhiteBalanceParams::kCalibratedMinConfidence;
    uint64_t seed = 1;
    bool json = false;
};

// The evaluation's table: CSV (--csv), JSON on stdout (--json, `header` plus the methods) or
// text under `title`.
int reportEvaluation(const Evaluation& ev, const EvalOptions& o, nlohmann::json header,
                     const std::string& title) {
    std::string csv = "method,mean,median,trimean,best25,worst25,max\n";
    nlohmann::json methods = nlohmann::json::array();
    for (const MethodErrors& m : ev.methods) {
        const AngularErrorStats& s = m.stats;
        csv += fmt::format("{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", m.method, s.mean,
                           s.median, s.trimean, s.best25, s.worst25, s.max);
        methods.push_back({{"method", m.method},
                           {"mean", s.mean},
                           {"median", s.median},
                           {"trimean", s.trimean},
                           {"best25", s.best25},
                           {"worst25", s.worst25},
                           {"max", s.max}});
    }
    if (!o.csv.empty()) files::writeFileAtomic(o.csv, csv);
    if (ev.calibrated)
        header["confidence_calibration"] = {
            {"threshold", ev.calibration.threshold},
            {"fallback", ev.fallbackMethod},
            {"good_degrees", ev.calibration.goodDegrees},
            {"separation_j", ev.calibration.separation},
            {"good_estimates", ev.calibration.good},
            {"bad_estimates", ev.calibration.bad},
            {"calibration_scenes",
             {{"mean_on_manifold", ev.calibration.meanOnManifold},
              {"mean_with_fallback", ev.calibration.meanWithFallback},
              {"mean_fallback_method", ev.calibration.meanBaseline},
              {"fallback_share", ev.calibration.fallbackShare}}}};
    if (o.json) {
        header["methods"] = methods;
        fmt::print("{}\n", header.dump(2));
        return 0;
    }
    fmt::print("{}\n", title);
    fmt::print("  {:<36} {:>7} {:>7} {:>7} {:>7} {:>8} {:>7}\n", "method", "mean", "median",
               "trimean", "best25", "worst25", "max");
    for (const MethodErrors& m : ev.methods)
        fmt::print("  {:<36} {:7.2f} {:7.2f} {:7.2f} {:7.2f} {:8.2f} {:7.2f}\n", m.method,
                   m.stats.mean, m.stats.median, m.stats.trimean, m.stats.best25, m.stats.worst25,
                   m.stats.max);
    if (ev.calibrated)
        fmt::print(
            "confidence calibrated on {} scenes of the training reflectances: below {:.3f} the "
            "{} estimate answers ({:.0f}% of them; mean {:.2f} -> {:.2f} degrees there)\n",
            ev.scenes, ev.calibration.threshold, ev.fallbackMethod,
            100 * ev.calibration.fallbackShare, ev.calibration.meanOnManifold,
            ev.calibration.meanWithFallback);
    return 0;
}

SpectralSet readSpectra(const EvalOptions& o, const std::string& name) {
    return files::readSpectralMat((fs::path(o.spectra) / name).string());
}

int runSpectralEvaluation(const EvalOptions& o) {
    const SpectralSet cls = spectraLabelled(readSpectra(o, "sur_vrhel.mat"), o.label);
    if (cls.spectra.size() < 2)
        throw InputError("sur_vrhel.mat: fewer than two spectra labelled '" + o.label + "'");
    EvaluationParams ep;
    ep.scenes = o.scenes;
    ep.seed = o.seed;
    ep.reduction.dim = o.dim;
    ep.priorWeight = o.priorWeight;
    Timer timer;
    const Evaluation ev =
        evaluateWhiteBalance(cls, readSpectra(o, o.background), readSpectra(o, o.illuminants),
                             readSpectra(o, o.canonical), readSpectra(o, o.camera), ep, o.threads,
                             o.json ? ProgressCallback{} : terminalProgress());
    return reportEvaluation(
        ev, o,
        {{"class", o.label},
         {"train", ev.trainReflectances},
         {"test", ev.testReflectances},
         {"illuminants", ev.illuminants},
         {"scenes", ev.scenes},
         {"seconds", timer.seconds()}},
        fmt::format("white balance on spectral ground truth: '{}' ({} train / {} test "
                    "reflectances), {} scenes under {} measured illuminants, angular error in "
                    "degrees ({:.1f} s)",
                    o.label, ev.trainReflectances, ev.testReflectances, ev.scenes, ev.illuminants,
                    timer.seconds()));
}

int runPhotoEvaluation(const EvalOptions& o) {
    const std::vector<std::string> files = expandInputs({o.photos});
    std::vector<Image> photos;
    for (const std::string& f : files) {
        oiio::LoadedImage img = oiio::readImage(f);
        if (!img.hasAlpha)
            throw InputError(f + ": no alpha channel (the class mask of a class photograph)");
        photos.push_back(std::move(img.image));
    }
    ClassPhotoEvaluationParams p;
    p.photos.castsPerPhoto = o.castsPerPhoto;
    // The row `appear wb` would give: on-manifold, white patch below the calibrated confidence.
    p.photos.minConfidence = o.minConfidence;
    p.photos.seed = o.seed;
    p.reduction.dim = o.dim;
    p.priorWeight = o.priorWeight;
    Timer timer;
    const ClassPhotoEvaluation r = evaluateOnClassPhotographs(
        {photos.begin(), photos.end()}, readSpectra(o, o.illuminants), readSpectra(o, o.camera), p,
        o.threads, o.json ? ProgressCallback{} : terminalProgress());
    nlohmann::json train = nlohmann::json::array(), test = nlohmann::json::array(),
                   casts = nlohmann::json::array();
    for (size_t i : r.train) train.push_back(files[i]);
    for (size_t i : r.test) test.push_back(files[i]);
    for (const Rgb& c : r.casts) casts.push_back({c.r, c.g, c.b});
    const Evaluation& ev = r.evaluation;
    // Per scene: the photograph, its cast and every method's error (the report's worst cases).
    nlohmann::json perScene = nlohmann::json::array();
    for (size_t s = 0; s < ev.scenePhoto.size(); ++s) {
        nlohmann::json errors = nlohmann::json::object();
        for (const MethodErrors& m : ev.methods) errors[m.method] = m.errors[s];
        const Rgb& c = ev.sceneCast[s];
        perScene.push_back({{"photo", files[r.test[ev.scenePhoto[s]]]},
                            {"cast", {c.r, c.g, c.b}},
                            {"errors", errors}});
    }
    return reportEvaluation(
        ev, o,
        {{"photos", o.photos},
         {"per_scene", perScene},
         {"train", train},
         {"test", test},
         {"casts_per_photo", o.castsPerPhoto},
         {"casts", casts},
         {"scenes", ev.scenes},
         {"seconds", timer.seconds()}},
        fmt::format("white balance on class photographs with known casts: {} ({} train the "
                    "manifold, {} tested under {} casts each from {} illuminants through {}), "
                    "angular error in degrees ({:.1f} s)",
                    o.photos, r.train.size(), r.test.size(), o.castsPerPhoto, ev.illuminants,
                    o.camera, timer.seconds()));
}

int runEvaluate(const EvalOptions& o) {
    if (!o.csv.empty()) files::prepareOutputFile(o.csv, "--csv");
    return o.photos.empty() ? runSpectralEvaluation(o) : runPhotoEvaluation(o);
}

// wb evaluate: the evaluation on spectral ground truth or on class photographs.
void addWbEvaluate(CLI::App* cmd, ExitCode& exit) {
    auto e = std::make_shared<EvalOptions>();
    auto* ev = cmd->add_subcommand(
        "evaluate",
        "Angular error of every method on spectral ground truth (psychtoolbox data) or on class "
        "photographs with known casts");
    ev->add_option("--spectra", e->spectra,
                   "Folder of the psychtoolbox .mat files (sur_vrhel, spd_houser, T_DCS200...)")
        ->required();
    ev->add_option("--label", e->label,
                   "Class: sur_vrhel spectra whose label contains this (case-insensitive)")
        ->capture_default_str();
    ev->add_option("--background", e->background, "Background reflectances")->capture_default_str();
    ev->add_option("--illuminants", e->illuminants, "Measured illuminants")->capture_default_str();
    ev->add_option("--camera", e->camera, "Camera sensitivities")->capture_default_str();
    ev->add_option("--canonical", e->canonical, "Illuminant the class manifold is learnt under")
        ->capture_default_str();
    ev->add_option("--scenes", e->scenes, "Test scenes")->check(positive())->capture_default_str();
    ev->add_option("--dim", e->dim, "Manifold dimension")
        ->check(inRange(1, 2))
        ->capture_default_str();
    ev->add_option("--seed", e->seed, "Seed of the split, illuminants and scenes")
        ->capture_default_str();
    ev->add_option("--prior-weight", e->priorWeight,
                   "Weight of the blackbody-locus prior (the camera's locus) in the extra row "
                   "'on-manifold + prior'; 0: no such row")
        ->check(nonNegative())
        ->capture_default_str();
    ev->add_option("--photos", e->photos,
                   "Evaluate on class photographs with alpha instead (a folder or @list): the "
                   "even-numbered train the class manifold, the odd-numbered are cast by the "
                   "--illuminants as the --camera sees them and balanced again");
    ev->add_option("--casts", e->castsPerPhoto, "--photos: casts per tested photograph")
        ->check(inRange(1, 1000))
        ->capture_default_str();
    ev->add_option("--min-confidence", e->minConfidence,
                   "--photos: the threshold of the row 'on-manifold, white-patch below T' (the "
                   "spectral evaluation calibrates its own)")
        ->check(inRange(0, 1))
        ->capture_default_str();
    ev->add_option("--csv", e->csv, "Write the table as CSV");
    ev->add_option("--threads", e->threads, "Threads (0 = all cores)")->check(nonNegative());
    ev->add_flag("--json", e->json, "Print a JSON report");
    ev->footer(
        "Examples:\n  appear wb evaluate --spectra SPECTRA --label skin --scenes 200 --json\n"
        "  appear wb evaluate --spectra SPECTRA --photos fruit/ --casts 4 --csv fruit-wb.csv\n"
        "SPECTRA: psychtoolbox's PsychColorimetricMatFiles folder (scripts/fetch-samples puts it "
        "under ~/.cache/appear/samples).");
    ev->callback([e, &exit] { exit.value = runEvaluate(*e); });
}

}  // namespace

void addWbVerb(CLI::App& app, ExitCode& exit) {
    auto* cmd =
        app.add_subcommand("wb", "White balance by the on-manifold assumption or a classic method");
    auto o = std::make_shared<WbOptions>();
    addBatchOptions(cmd, o->batch, false);
    cmd->add_option(
        "--class", o->classes,
        "A class manifold and its pixels: M.cmf (alpha as mask, or the whole image), "
        "M.cmf=MASK with MASK as every --mask: auto, alpha, none (every pixel) or DIR (masks named "
        "like the images); repeat for several classes");
    cmd->add_option("--method", o->method,
                    "on-manifold, grey-world, white-patch, robust-white-patch, shades-of-grey, "
                    "grey-edge-1, grey-edge-2")
        ->check(CLI::IsMember({"on-manifold", "grey-world", "white-patch", "robust-white-patch",
                               "shades-of-grey", "grey-edge-1", "grey-edge-2"}))
        ->capture_default_str();
    cmd->add_option("--fallback", o->fallback,
                    "The method used when an image has no usable class pixel, only grey ones, "
                    "or the on-manifold confidence is below --min-confidence")
        ->check(CLI::IsMember({"grey-world", "white-patch", "robust-white-patch", "shades-of-grey",
                               "grey-edge-1", "grey-edge-2"}))
        ->capture_default_str();
    cmd->add_option("--min-confidence", o->minConfidence,
                    "Below this on-manifold confidence (0..1) the --fallback method answers; "
                    "calibrated on spectral ground truth (docs/balance.md); 0 always trusts "
                    "the class")
        ->check(inRange(0, 1))
        ->capture_default_str();
    cmd->add_option(
           "--prior", o->prior,
           "Prior on the illuminant for on-manifold: locus (common lights in linear Rec.709, the "
           "Planckian locus "
           "below 4000 K and the CIE daylight locus above: casts across it, green or magenta, must "
           "fit the class "
           "clearly better) or none (the thesis's plain search; docs/balance.md has both measured)")
        ->check(CLI::IsMember({"locus", "none"}))
        ->capture_default_str();
    cmd->add_option("--prior-weight", o->priorWeight,
                    "Weight of the prior (cost per squared log-chromaticity unit)")
        ->check(nonNegative())
        ->capture_default_str();
    cmd->add_option(
           "--type", o->dataType,
           "Output storage: uint8, uint16, half, float (default: the input's where the format "
           "stores it, as oiiotool keeps it; docs/filters.md)")
        ->check(CLI::IsMember({"uint8", "uint16", "half", "float"}));
    cmd->add_flag("--clf", o->clf,
                  "Also write the correction as OUT.wb.clf (a CLF matrix for OpenColorIO)");
    cmd->footer(
        "Examples:\n  appear wb portrait.png --class skin.cmf=masks/ -o balanced.png --clf\n"
        "  appear wb shots/ --class skin.cmf --class banana.cmf=banana-masks/ --out-dir balanced/ "
        "--jobs 2\n"
        "  appear wb shots/ --method grey-world --out-dir gw/ --json\n"
        "  appear wb shots/ --class skin.cmf --prior locus --out-dir balanced/   # with a prior on "
        "the light\n"
        "  appear wb evaluate --spectra ~/.cache/appear/samples/.../PsychColorimetricMatFiles "
        "--label skin\n"
        "Where the class pixels are grey, or the on-manifold confidence is below --min-confidence "
        "(0.33,\ncalibrated on spectral ground truth; docs/balance.md), the --fallback method "
        "answers and the report\nsays why, per image. Continues past a bad image and exits 1 if "
        "any failed.");
    cmd->callback([o, cmd, &exit] {
        if (cmd->get_subcommands().empty()) exit.value = runWb(*o);
    });
    addWbEvaluate(cmd, exit);
}

}  // namespace appear::cli
