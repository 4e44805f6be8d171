#include "manifold_acquire.h"

#include <algorithm>
#include <filesystem>
#include <regex>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <appear/color/lab.h>
#include <appear/color/spectral.h>
#include <appear/color/srgb.h>
#include <appear/files/colour_csv.h>
#include <appear/files/spectra_mat.h>
#include <appear/image/mask.h>
#include <appear/manifold/family.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

#include "progress_bar.h"

namespace appear::cli {

namespace {

bool hasExtension(const std::string& path, const char* ext) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return e == ext;
}

// A colour list file as one input: its colours in linear RGB.
ImageSamples sampleColourList(Histogram3& h, const std::string& path, int64_t share) {
    const files::ColourList list = files::readColourCsv(path);
    std::vector<Rgb> linear;
    for (const Rgb& c : list.values)
        linear.push_back(list.space == files::ColourList::Space::Lab
                             ? labToLinearRgb({c.r, c.g, c.b})
                             : srgbDecode(c));
    return addColourSamples(h, linear, list.weights, share);
}

// Measured reflectances as one input, rendered under the chosen illuminant and observer.
ImageSamples sampleSpectra(Histogram3& h, const std::string& path, const AcquireOptions& o,
                           int64_t share) {
    const SpectralSet set = files::readSpectralMat(path);
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::string illum = o.illuminant.empty() ? (folder / "spd_D65.mat").string() : o.illuminant;
    size_t column = 0;
    if (const size_t colon = illum.rfind(':'); colon != std::string::npos && colon > 1) {
        column = size_t(std::stoul(illum.substr(colon + 1)));
        illum = illum.substr(0, colon);
    }
    const std::string observer =
        o.observer.empty() ? (folder / "T_xyz1931.mat").string() : o.observer;
    const SpectralSet light = files::readSpectralMat(illum);
    const SpectralSet sens = files::readSpectralMat(observer);
    if (column >= light.spectra.size())
        throw InputError(illum + ": has " + std::to_string(light.spectra.size()) +
                         " spectra, column " + std::to_string(column) + " asked");
    const bool cie = std::filesystem::path(observer).filename().string().rfind("T_xyz", 0) == 0;
    std::vector<Rgb> linear;
    std::regex want;
    try {
        want = std::regex(o.label.empty() ? std::string(".") : o.label,
                          std::regex::icase | std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
        throw InputError("--label '" + o.label + "': not a regular expression (" + e.what() + ")");
    }
    for (size_t i = 0; i < set.spectra.size(); ++i) {
        const std::string label = i < set.labels.size() ? set.labels[i] : "";
        if (!o.label.empty() && !std::regex_search(label, want)) continue;
        linear.push_back(cie ? reflectanceToLinearRgb(set, i, light, column, sens)
                             : renderReflectance(set, i, light, column, sens));
    }
    if (linear.empty()) throw InputError(path + ": no spectrum's label matches '" + o.label + "'");
    return addColourSamples(h, linear, std::vector<double>(linear.size(), 1.0), share);
}

}  // namespace

void addAcquireOptions(CLI::App* cmd, AcquireOptions& o) {
    cmd->add_option("--space", o.space, "Source space the lattice covers")
        ->check(CLI::IsMember({"lab", "srgb", "linear"}))
        ->capture_default_str();
    cmd->add_option("--bins", o.bins, "Lattice bins per axis (8..64)")
        ->check(CLI::Range(8, 64))
        ->capture_default_str();
    cmd->add_option("--samples", o.samples, "Colour samples k over the whole collection")
        ->check(CLI::Range(int64_t(1), int64_t(1) << 40))
        ->capture_default_str();
    cmd->add_option("--seed", o.seed, "Seed of the sampling")->capture_default_str();
    cmd->add_option(
           "--mask", o.mask,
           "Which pixels count: auto (alpha if the image has one, else background removal), "
           "alpha, background (always remove the background), none")
        ->check(CLI::IsMember({"auto", "alpha", "background", "none"}))
        ->capture_default_str();
    cmd->add_flag_function(
        "--auto-mask", [&o](int64_t) { o.mask = "background"; }, "Same as --mask background");
    cmd->add_option("--masks-out", o.maskDir, "Write each image's mask here as NAME.mask.png");
    cmd->add_option("--bg-threshold", o.background.threshold,
                    "Background removal: CIEDE2000 linking neighbours")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--bg-size", o.background.workingSize,
                    "Background removal: working size (long side, px)")
        ->check(CLI::Range(16, 8192))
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
    cmd->add_option("--threads", o.threads, "Threads (0 = all cores)")
        ->check(CLI::NonNegativeNumber);
}

AcquireResult acquire(const AcquireOptions& o, bool showProgress) {
    const std::vector<std::string> all = expandInputs(o.inputs);
    const Shard shard = o.shard.empty() ? Shard{} : parseShard(o.shard);
    const std::vector<size_t> mine = shardIndices(all.size(), shard);
    if (!o.maskDir.empty() && !std::filesystem::is_directory(o.maskDir))
        throw InputError(o.maskDir + ": the --masks-out folder does not exist");
    const SourceSpace space = parseSourceSpace(o.space);
    o.background.validate();
    // k over the collection: every image, in every shard, gets the same share.
    const int64_t perImage = std::max<int64_t>(1, o.samples / int64_t(all.size()));

    AcquireResult result;
    result.file.histogram = Histogram3(space, o.bins);
    result.file.settings = fmt::format(
        "space={} bins={} samples={} images={} seed={} mask={} region={} exposure={} {}", o.space,
        o.bins, o.samples, all.size(), o.seed, o.mask, o.region, o.exposure,
        o.background.toString());
    const ProgressCallback progress = showProgress ? terminalProgress() : ProgressCallback{};
    // Images are read and sampled in parallel, a few at a time, into per-image histograms that
    // are added in input order: the result does not depend on the thread count, and memory stays
    // at a few lattices whatever the collection's size.
    const size_t chunk = size_t(2 * resolveThreadCount(o.threads));
    std::vector<Histogram3> parts(chunk, Histogram3(space, o.bins));
    std::vector<nlohmann::json> reports(chunk);
    std::vector<std::string> errors(chunk);
    ProgressCounter counter(progress, "sampling images", int64_t(mine.size()));
    for (size_t first = 0; first < mine.size(); first += chunk) {
        const size_t count = std::min(chunk, mine.size() - first);
        for (size_t j = 0; j < count; ++j) parts[j] = Histogram3(space, o.bins), errors[j].clear();
        parallelFor(
            0, int64_t(count),
            [&](int64_t jj) {
                const size_t j = size_t(jj);
                const size_t index = mine[first + j];
                const std::string& path = all[index];
                try {
                    if (hasExtension(path, ".csv") || hasExtension(path, ".mat")) {
                        const bool csv = hasExtension(path, ".csv");
                        const ImageSamples s = csv ? sampleColourList(parts[j], path, perImage)
                                                   : sampleSpectra(parts[j], path, o, perImage);
                        reports[j] = {{"path", path},
                                      {"kind", csv ? "colour list" : "spectra"},
                                      {"colours", s.kept},
                                      {"skipped", s.nonFinite}};
                        counter.add();
                        return;
                    }
                    oiio::LoadedImage img = oiio::readImage(path);
                    const bool floatStorage = img.storedType == "half" ||
                                              img.storedType == "float" ||
                                              img.storedType == "double";
                    double exposure = 1.0;
                    if (o.exposure == "auto" && floatStorage)
                        exposure = exposeToPercentile(img.image, 0.99);
                    std::string used = o.mask;
                    if (used == "auto") used = img.hasAlpha ? "alpha" : "background";
                    if (used == "alpha" && !img.hasAlpha)
                        throw InputError(path + ": --mask alpha, but the image has no alpha");
                    std::vector<uint8_t> mask;
                    if (used == "alpha") mask = alphaMask(img.image);
                    if (used == "background") mask = removeBackground(img.image, o.background, 1);
                    if (o.region == "top")
                        mask = intersectMasks(
                            mask, topRowsMask(img.image.width(), img.image.height(), 0.5));
                    const ImageSamples s =
                        addImageSamples(parts[j], img.image, mask, perImage, o.seed, index);
                    if (!o.maskDir.empty() && !mask.empty()) {
                        const Image m = maskImage(mask, img.image.width(), img.image.height());
                        const std::string name =
                            std::filesystem::path(path).stem().string() + ".mask.png";
                        oiio::writeImage((std::filesystem::path(o.maskDir) / name).string(), m,
                                         {oiio::ColorEncoding::Linear, "uint8"});
                    }
                    reports[j] = {{"path", path},
                                  {"mask", used},
                                  {"pixels", s.pixels},
                                  {"kept", s.kept},
                                  {"removed_fraction", s.removedFraction()},
                                  {"samples", s.drawn},
                                  {"exposure_scale", exposure}};
                } catch (const InputError& e) {
                    errors[j] = e.what();
                }
                counter.add();
            },
            o.threads, 1);
        for (size_t j = 0; j < count; ++j) {
            if (!errors[j].empty()) throw InputError(errors[j]);
            result.file.histogram.merge(parts[j]);
            result.file.inputs.push_back(all[mine[first + j]]);
            result.perImage.push_back(reports[j]);
        }
    }
    counter.finish();
    result.file.images = int64_t(mine.size());
    return result;
}

}  // namespace appear::cli
