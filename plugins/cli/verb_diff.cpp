// appear diff: how different two images look (CIEDE2000 map and statistics, PSNR, SSIM).

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <appear/color/image_comparison.h>
#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/image/colormap.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

#include "usage_error.h"
#include "validators.h"
#include "verbs.h"

namespace appear::cli {

namespace {

struct DiffOptions {
    std::string a, b, out, encoding = "auto", alpha = "covered";
    std::vector<double> background = {0, 0, 0};
    double scale = 10.0;
    bool json = false;
    int threads = 0;
};

nlohmann::json finiteOrNull(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

bool isFloatFormat(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    return ext == ".exr" || ext == ".hdr" || ext == ".pfm";
}

// What was compared, in words, for the report.
std::string comparedWhat(const ImageComparison& c, const std::vector<double>& bg) {
    const std::string over =
        fmt::format("composited over linear ({}, {}, {})", bg[0], bg[1], bg[2]);
    switch (c.alpha) {
        case AlphaPolicy::Covered:
            return fmt::format("{} of {} pixels (alpha > 0 in either image), {}", c.comparedPixels,
                               c.pixels, over);
        case AlphaPolicy::Composite:
            return fmt::format("all {} pixels, {}", c.pixels, over);
        case AlphaPolicy::Ignore:
            break;
    }
    return fmt::format("all {} pixels, colour channels as stored", c.pixels);
}

int runDiff(const DiffOptions& o) {
    oiio::ReadOptions ro;
    ro.encoding = oiio::parseColorEncoding(o.encoding, "--encoding");
    const oiio::LoadedImage a = oiio::readImage(o.a, ro);
    const oiio::LoadedImage b = oiio::readImage(o.b, ro);
    requireSameSize(a.image, b.image, (o.a + " vs " + o.b).c_str());
    if (!o.out.empty()) {
        files::requireNotAnInput(o.out, {o.a, o.b}, false);
        files::prepareOutputFile(o.out, "-o");
        if (!oiio::canWriteFormat(o.out))
            throw InputError(o.out + ": no image writer for this file extension");
    }
    for (double v : o.background)
        if (!std::isfinite(v))
            throw UsageError("--background: the colour must be three finite numbers, got " +
                             fmt::format("{}", fmt::join(o.background, ",")));
    ComparisonParams params;
    params.alpha = parseAlphaPolicy(o.alpha, "--alpha");
    params.background = {o.background[0], o.background[1], o.background[2]};
    params.nthreads = o.threads;
    const ImageComparison c = compareImages(a.image, b.image, params);

    if (!o.out.empty()) {
        if (isFloatFormat(o.out)) {
            oiio::writeImage(o.out, c.deltaE, {oiio::ColorEncoding::Linear, "float", ""});
        } else {
            oiio::writeImage(o.out, falseColor(c.deltaE, 0.0, o.scale, o.threads));
        }
    }

    const std::string compared = comparedWhat(c, o.background);
    if (o.json) {
        nlohmann::json j = {
            {"a", o.a},
            {"b", o.b},
            {"width", a.image.width()},
            {"height", a.image.height()},
            {"alpha", toString(c.alpha)},
            {"compared_pixels", c.comparedPixels},
            {"pixels", c.pixels},
            {"compared", compared},
            {"delta_e00", {{"mean", c.stats.mean}, {"p95", c.stats.p95}, {"max", c.stats.max}}},
            {"psnr_db", finiteOrNull(c.psnrDb)},
            {"identical", c.psnrDb == INFINITY},
            {"ssim", c.ssim}};
        if (c.alpha != AlphaPolicy::Ignore) j["background"] = o.background;
        if (!o.out.empty()) j["map"] = o.out;
        fmt::print("{}\n", j.dump(2));
    } else {
        fmt::print("{} vs {} ({}x{})\n", o.a, o.b, a.image.width(), a.image.height());
        fmt::print("  compared   {}\n", compared);
        fmt::print("  CIEDE2000  mean {:.4f}  p95 {:.4f}  max {:.4f}\n", c.stats.mean, c.stats.p95,
                   c.stats.max);
        fmt::print("  PSNR       {}\n", std::isfinite(c.psnrDb) ? fmt::format("{:.2f} dB", c.psnrDb)
                                                                : "inf (identical)");
        fmt::print("  SSIM       {:.5f}\n", c.ssim);
        if (!o.out.empty()) fmt::print("  map        {}\n", o.out);
    }
    return 0;
}

}  // namespace

void addDiffVerb(CLI::App& app, ExitCode& exit) {
    auto* cmd =
        app.add_subcommand("diff", "Compare two images: CIEDE2000 statistics and map, PSNR, SSIM");
    auto o = std::make_shared<DiffOptions>();
    cmd->add_option("a", o->a, "First image (any format OpenImageIO reads)")->required();
    cmd->add_option("b", o->b, "Second image, same size")->required();
    cmd->add_option("-o,--out", o->out,
                    "Write the per-pixel CIEDE2000 map: raw values in a float format (.exr, .hdr), "
                    "a false-colour picture otherwise (.png...)");
    cmd->add_option("--scale", o->scale,
                    "Delta E shown as the brightest colour in a false-colour map")
        ->check(positive())
        ->capture_default_str();
    cmd->add_option(
           "--encoding", o->encoding,
           "How both files store colour: auto (8/16-bit = sRGB, float = linear), linear, srgb")
        ->check(CLI::IsMember({"auto", "linear", "srgb"}))
        ->capture_default_str();
    cmd->add_option("--alpha", o->alpha,
                    "With alpha in either image: covered (only pixels where either has alpha > 0), "
                    "composite (every pixel), both over --background; ignore (stored colours, "
                    "alpha unread)")
        ->check(CLI::IsMember({"covered", "composite", "ignore"}))
        ->capture_default_str();
    cmd->add_option("--background", o->background,
                    "Linear R,G,B the images are composited over (default 0,0,0)")
        ->delimiter(',')
        ->expected(3);
    cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")->check(nonNegative());
    cmd->add_flag("--json", o->json, "Print a JSON report");
    cmd->footer(
        "Examples:\n  appear diff before.png after.png\n"
        "  appear diff ref.exr test.exr -o delta.exr --json\n"
        "  appear diff a.png b.png -o delta.png --scale 5\n"
        "  appear diff cutout-a.png cutout-b.png --alpha composite --background 0.18,0.18,0.18");
    cmd->callback([o, &exit] { exit.value = runDiff(*o); });
}

}  // namespace appear::cli
