#include "manifold_acquire.h"

#include <algorithm>
#include <filesystem>

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <appear/files/file_name.h>
#include <appear/files/output_folder.h>
#include <appear/oiio/acquisition.h>
#if APPEAR_HAVE_OPENMESH
#include <appear/openmesh/model_acquisition.h>
#else
#define APPEAR_HAVE_OPENMESH 0
#endif

#include "counted.h"
#include "progress_bar.h"
#include "validators.h"

namespace appear::cli {

void addAcquireOptions(CLI::App* cmd, AcquireOptions& o) {
    cmd->add_option("--space", o.space, "Source space the lattice covers")
        ->check(CLI::IsMember({"lab", "srgb", "linear"}))
        ->capture_default_str();
    cmd->add_option("--bins", o.bins, "Lattice bins per axis (8..64)")
        ->check(inRange(8, 64))
        ->capture_default_str();
    cmd->add_option("--samples", o.samples, "Colour samples k over the whole collection")
        ->check(inRange(1, 1099511627776.0))  // 2^40
        ->capture_default_str();
    cmd->add_option("--seed", o.seed, "Seed of the sampling")->capture_default_str();
    cmd->add_option(
           "--mask", o.mask,
           "Which pixels count: auto (alpha if the image has one, else background removal), "
           "alpha, background (always remove the background), none; a 3D model's textures "
           "always count where its UVs cover them")
        ->check(CLI::IsMember({"auto", "alpha", "background", "none"}))
        ->capture_default_str();
    cmd->add_flag_function(
        "--auto-mask", [&o](int64_t) { o.mask = "background"; }, "Same as --mask background");
    cmd->add_option("--masks-out", o.maskDir, "Write each image's mask here as NAME.mask.png");
    cmd->add_option("--bg-threshold", o.background.threshold,
                    "Background removal: CIEDE2000 linking neighbours")
        ->check(positive())
        ->capture_default_str();
    cmd->add_option("--bg-size", o.background.workingSize,
                    "Background removal: working size (long side, px)")
        ->check(inRange(16, 8192))
        ->capture_default_str();
    cmd->add_option("--bg-refine", o.background.refineRounds,
                    "Background removal: GrabCut rounds after the flood fill (0 = the thesis's "
                    "flood fill alone)")
        ->check(inRange(0, 100))
        ->capture_default_str();
    cmd->add_option("--bg-start", o.bgStart,
                    "Background removal: where the cut starts: auto (a plain backdrop the flood "
                    "fill found is certain background, else the border frame) or frame")
        ->check(CLI::IsMember({"auto", "frame"}))
        ->capture_default_str();
    cmd->add_option("--bg-smoothness", o.background.grabCut.smoothness,
                    "Background removal: the cut's weight of a label change between equal colours "
                    "(GrabCut's gamma)")
        ->check(inRange(0, 1e4))
        ->capture_default_str();
    cmd->add_option("--label", o.label,
                    "Spectra (.mat inputs): keep those whose label matches this regular expression "
                    "(any case), e.g. '^skin'");
    cmd->add_option(
        "--illuminant", o.illuminant,
        "Spectra: illuminant spd_*.mat[:column] (default spd_D65.mat beside the input)");
    cmd->add_option("--observer", o.observer,
                    "Spectra: T_*.mat sensitivities, CIE matching functions (T_xyz*) or a camera "
                    "(default T_xyz1931.mat beside the input)");
    cmd->add_option(
           "--region", o.region,
           "Pixels considered: all, or top (the upper half: the sky of an environment map)")
        ->check(CLI::IsMember({"all", "top"}))
        ->capture_default_str();
    cmd->add_option("--exposure", o.exposure,
                    "auto: float (HDR) images are scaled so their 99th percentile luminance is 1; "
                    "none: as stored")
        ->check(CLI::IsMember({"auto", "none"}))
        ->capture_default_str();
    cmd->add_option("--shard", o.shard, "Take only shard i of N of the inputs (i/N, 0-based)");
    cmd->add_option("--threads", o.threads, "Threads (0 = all cores)")->check(nonNegative());
}

namespace {

AcquisitionParams acquisitionParams(const AcquireOptions& o) {
    AcquisitionParams p;
    p.space = parseSourceSpace(o.space);
    p.bins = o.bins;
    p.samples = o.samples;
    p.seed = o.seed;
    p.mask = parseMaskChoice(o.mask);
    p.background = o.background;
    p.background.start = o.bgStart == "frame" ? BackgroundStart::Frame : BackgroundStart::Auto;
    p.topHalfOnly = o.region == "top";
    p.autoExposure = o.exposure == "auto";
    p.skipBadInputs = true;  // as a batch goes on past a bad image (the verb exits 1)
    return p;
}

nlohmann::json reportRow(const std::string& path, const InputAcquired& in) {
    if (!in.error.empty()) return {{"path", path}, {"error", in.error}};
    if (in.kind == "model")
        return {{"path", path},
                {"kind", in.kind},
                {"mask", toString(in.mask)},
                {"covered_texels", in.samples.kept},
                {"samples", in.samples.drawn}};
    if (in.kind != "image")
        return {{"path", path},
                {"kind", in.kind},
                {"colours", in.samples.kept},
                {"skipped", in.samples.nonFinite}};
    return {{"path", path},
            {"mask", toString(in.mask)},
            {"pixels", in.samples.pixels},
            {"kept", in.samples.kept},
            {"removed_fraction", in.samples.removedFraction()},
            {"samples", in.samples.drawn},
            {"exposure_scale", in.exposureScale},
            {"mask_warning",
             maskWarning(in).empty() ? nlohmann::json() : nlohmann::json(maskWarning(in))}};
}

}  // namespace

void prepareAcquireOutputs(const std::string& out, const AcquireOptions& o) {
    files::prepareOutputFile(out, "-o");
    if (!o.maskDir.empty()) files::prepareOutputFolder(o.maskDir, "--masks-out " + o.maskDir);
}

namespace {

// Whether a command-line input is a folder holding .obj models.
bool isModelFolder(const std::string& arg) {
    std::error_code ec;
    if (!std::filesystem::is_directory(arg, ec)) return false;
    for (const auto& e : std::filesystem::directory_iterator(arg, ec))
        if (e.is_regular_file() && files::lowerExtension(e.path().string()) == ".obj") return true;
    return false;
}

}  // namespace

std::vector<std::string> acquisitionInputs(const std::vector<std::string>& args) {
    std::vector<std::string> all;
    for (const std::string& arg : args) {
        // A folder of models gives its models only: the images beside them are their textures,
        // which the models sample where their surfaces show them.
        const bool models = APPEAR_HAVE_OPENMESH && isModelFolder(arg);
        const std::vector<std::string> some =
            models ? expandInputs({arg}, {".obj"}) : expandInputs({arg});
        all.insert(all.end(), some.begin(), some.end());
    }
    if (all.empty()) return expandInputs(args);  // no inputs: its message
    return all;
}

AcquireResult acquire(const AcquireOptions& o, bool showProgress) {
    const std::vector<std::string> all = acquisitionInputs(o.inputs);
    const std::vector<size_t> mine =
        shardIndices(all.size(), o.shard.empty() ? Shard{} : parseShard(o.shard));
    const AcquisitionParams params = acquisitionParams(o);
    const oiio::SpectraLighting lighting{o.label, o.illuminant, o.observer};
    const oiio::AcquisitionFileReader read = [lighting](const std::string& path) {
#if APPEAR_HAVE_OPENMESH
        return openmesh::readAcquisitionInput(path, lighting);
#else
        return oiio::readAcquisitionInput(path, lighting);
#endif
    };
    const Acquisition a =
        oiio::acquireFiles(all, mine, params, read, o.maskDir, o.threads,
                           showProgress ? terminalProgress() : ProgressCallback{});
    AcquireResult result;
    result.file.histogram = a.histogram;
    result.file.settings = params.toString(all.size());
    result.file.images = int64_t(mine.size());
    for (size_t j = 0; j < mine.size(); ++j) {
        result.file.inputs.push_back(all[mine[j]]);
        if (!a.inputs[j].error.empty()) fmt::print(stderr, "{} (skipped)\n", a.inputs[j].error);
        const std::string warning = maskWarning(a.inputs[j]);
        if (!warning.empty()) fmt::print(stderr, "{}: warning: {}\n", all[mine[j]], warning);
    }
    result.acquired = a.inputs;
    return result;
}

size_t AcquireResult::skipped() const {
    return size_t(std::count_if(acquired.begin(), acquired.end(),
                                [](const InputAcquired& in) { return !in.error.empty(); }));
}

nlohmann::json AcquireResult::perImageRows() const {
    nlohmann::json rows = nlohmann::json::array();
    for (size_t j = 0; j < acquired.size(); ++j)
        rows.push_back(reportRow(file.inputs[j], acquired[j]));
    return rows;
}

int skippedInputs(const char* verb, size_t skipped, size_t inputs) {
    if (skipped == 0) return 0;
    fmt::print(stderr, "{}: {} of {} skipped (bad input, named above); exit 1\n", verb,
               counted(skipped, "input"), inputs);
    return 1;
}

std::string whyNoSamples(const AcquireResult& r) {
    if (r.file.histogram.totalWeight() > 0) return "";
    std::string named;
    size_t empty = 0;
    bool background = false, transparent = false;
    for (size_t j = 0; j < r.acquired.size(); ++j) {
        const InputAcquired& in = r.acquired[j];
        if (!in.error.empty()) {  // said when it was skipped
            ++empty;
            continue;
        }
        if (in.samples.kept > 0) continue;
        const bool image = in.kind == "image";
        if (++empty <= 3)
            named += fmt::format("{}{}", named.empty() ? "" : ", ", r.file.inputs[j]) +
                     (image ? fmt::format(" (mask {} kept 0 of {})", toString(in.mask),
                                          counted(size_t(in.samples.pixels), "pixel"))
                            : " (no colours)");
        background = background || (image && in.mask == MaskChoice::Background);
        transparent = transparent || (image && in.mask == MaskChoice::Alpha);
    }
    if (empty > 3) named += fmt::format(" and {} more", empty - 3);
    std::string hint;
    if (transparent) hint += "; an image whose alpha is 0 everywhere is empty";
    if (background)
        hint +=
            "; the background mask removed every pixel: for a small or background-free "
            "image, try --mask none";
    if (named.empty()) named = r.skipped() == 0 ? "every input is empty" : "every input was bad";
    return "no colours to learn from: " + named + hint;
}

}  // namespace appear::cli
