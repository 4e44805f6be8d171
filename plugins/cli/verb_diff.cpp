// appear diff: how different two images look (CIEDE2000 map and statistics, PSNR, SSIM).

#include <cmath>
#include <filesystem>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/color/convert_image.h>
#include <appear/color/delta_e_image.h>
#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/image/colormap.h>
#include <appear/image/metrics.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

#include "verbs.h"

namespace appear::cli {

namespace {

struct DiffOptions {
    std::string a, b, out, encoding = "auto";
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

    const Image map = deltaE2000Map(a.image, b.image, o.threads);
    const DeltaEStats stats = summarizeDeltaE(map);
    // PSNR and SSIM on display-encoded values, as they are conventionally reported.
    Image ea(a.image.width(), a.image.height(), 3), eb(b.image.width(), b.image.height(), 3);
    srgbEncodeImage(a.image, ea, o.threads);
    srgbEncodeImage(b.image, eb, o.threads);
    const double psnrDb = psnr(ea, eb);
    const double ssimValue = ssim(ea, eb, 1.0, o.threads);

    if (!o.out.empty()) {
        if (isFloatFormat(o.out)) {
            oiio::writeImage(o.out, map, {oiio::ColorEncoding::Linear, "float"});
        } else {
            oiio::writeImage(o.out, falseColor(map, 0.0, o.scale, o.threads));
        }
    }

    if (o.json) {
        nlohmann::json j = {
            {"a", o.a},
            {"b", o.b},
            {"width", a.image.width()},
            {"height", a.image.height()},
            {"delta_e00", {{"mean", stats.mean}, {"p95", stats.p95}, {"max", stats.max}}},
            {"psnr_db", finiteOrNull(psnrDb)},
            {"identical", psnrDb == INFINITY},
            {"ssim", ssimValue}};
        if (!o.out.empty()) j["map"] = o.out;
        fmt::print("{}\n", j.dump(2));
    } else {
        fmt::print("{} vs {} ({}x{})\n", o.a, o.b, a.image.width(), a.image.height());
        fmt::print("  CIEDE2000  mean {:.4f}  p95 {:.4f}  max {:.4f}\n", stats.mean, stats.p95,
                   stats.max);
        fmt::print("  PSNR       {}\n",
                   std::isfinite(psnrDb) ? fmt::format("{:.2f} dB", psnrDb) : "inf (identical)");
        fmt::print("  SSIM       {:.5f}\n", ssimValue);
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
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option(
           "--encoding", o->encoding,
           "How both files store colour: auto (8/16-bit = sRGB, float = linear), linear, srgb")
        ->check(CLI::IsMember({"auto", "linear", "srgb"}))
        ->capture_default_str();
    cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--json", o->json, "Print a JSON report");
    cmd->footer(
        "Examples:\n  appear diff before.png after.png\n"
        "  appear diff ref.exr test.exr -o delta.exr --json\n"
        "  appear diff a.png b.png -o delta.png --scale 5");
    cmd->callback([o, &exit] { exit.value = runDiff(*o); });
}

}  // namespace appear::cli
