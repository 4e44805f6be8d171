// appear manifold inspect | palette: look at a manifold file.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/color/srgb.h>
#include <appear/files/atomic_file.h>
#include <appear/files/cmf_format.h>
#include <appear/files/histogram_file.h>
#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/image/compose.h>
#include <appear/manifold/cube_view.h>
#include <appear/manifold/palette.h>
#include <appear/manifold/projection.h>
#include <appear/manifold/quality.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

#include "manifold_verbs.h"
#include "option_spelling.h"
#include "usage_error.h"
#include "validators.h"

namespace appear::cli {

namespace {

// A manifold parameter (stored as text in the .cmf) as JSON: a number where the whole text is
// one, so scripts read `nodes` as 64, not "64".
nlohmann::json parameterValue(const std::string& text) {
    if (text.empty()) return text;
    size_t used = 0;
    try {
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) {
            if (v == std::floor(v) && std::fabs(v) < 9.0e15) return int64_t(v);
            return v;
        }
    } catch (const std::exception&) {
    }
    return text;
}

// 8-bit sRGB for palettes: out-of-gamut manifold colours are clamped to [0, 255] (a palette
// file holds displayable colours only).
std::array<int, 3> srgb8(const Rgb& linear) {
    const Rgb e = srgbEncode(linear);
    auto q = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    return {q(e.r), q(e.g), q(e.b)};
}

struct InspectOptions {
    std::vector<std::string> paths;
    std::string path, histogram, strip, cube;
    double keep = 0.15;
    int lut = 0;  // > 0: report the accuracy of a lut^3 projection table
    bool json = false;
    int threads = 0;
};

nlohmann::json inspectOne(const InspectOptions& o);

// Several manifolds: one row each, side by side (e.g. PCA, MDS and SOM of one class).
int runInspectMany(const InspectOptions& o) {
    if (!o.strip.empty() || !o.cube.empty())
        throw UsageError("--strip and --cube take one manifold at a time");
    nlohmann::json rows = nlohmann::json::array();
    for (const std::string& path : o.paths) {
        InspectOptions one = o;
        one.path = path;
        rows.push_back(inspectOne(one));
    }
    if (o.json) {
        fmt::print("{}\n", rows.dump(2));
        return 0;
    }
    const bool quality = !o.histogram.empty();
    fmt::print("{:<28} {:<10} {:<4} {:>3} {:>9}", "file", "class", "how", "dim", "bytes");
    if (quality)
        fmt::print(" {:>9} {:>9} {:>8} {:>8}", "cov mean", "cov p95", "turn deg", "density");
    fmt::print("\n");
    for (const auto& r : rows) {
        fmt::print("{:<28} {:<10} {:<4} {:>3} {:>9}",
                   std::filesystem::path(r["file"].get<std::string>()).filename().string(),
                   r["class"].get<std::string>(), r["method"].get<std::string>(),
                   r["dim"].get<int>(), r["bytes"].get<size_t>());
        if (quality) {
            const auto& q = r["quality"];
            fmt::print(" {:>9.3f} {:>9.3f} {:>8.2f} {:>8.3f}",
                       q["coverage_mean_de00"].get<double>(), q["coverage_p95_de00"].get<double>(),
                       q["turning_angle_deg"].get<double>(),
                       q["density_correlation"].get<double>());
        }
        fmt::print("\n");
    }
    return 0;
}

int runInspect(const InspectOptions& o) {
    if (o.paths.size() > 1) return runInspectMany(o);
    InspectOptions one = o;
    one.path = o.paths.at(0);
    const nlohmann::json j = inspectOne(one);
    if (o.json) {
        fmt::print("{}\n", j.dump(2));
        return 0;
    }
    fmt::print("{}: '{}' {} {}D manifold in {}, {}x{} nodes, {} bytes\n", one.path,
               j["class"].get<std::string>(), j["method"].get<std::string>(), j["dim"].get<int>(),
               j["space"].get<std::string>(), j["grid"][0].get<int>(), j["grid"][1].get<int>(),
               j["bytes"].get<size_t>());
    if (j.contains("parameters"))
        for (const auto& [k, v] : j["parameters"].items())
            fmt::print("  {} = {}\n", k, v.is_string() ? v.get<std::string>() : v.dump());
    for (const auto& p : j["provenance"]) fmt::print("  from: {}\n", p.get<std::string>());
    if (j.contains("quality")) {
        const auto& q = j["quality"];
        fmt::print("  coverage     mean {:.3f}  p95 {:.3f} CIEDE2000 over {} colours\n",
                   q["coverage_mean_de00"].get<double>(), q["coverage_p95_de00"].get<double>(),
                   q["colours"].get<int>());
        fmt::print("  smoothness   turning angle {:.2f} deg, second difference {:.3f}\n",
                   q["turning_angle_deg"].get<double>(), q["second_difference"].get<double>());
        fmt::print("  density      Spearman {:.3f} (density vs slider length)\n",
                   q["density_correlation"].get<double>());
    }
    if (j.contains("lut"))
        for (const auto& [k, v] : j["lut"].items())
            if (v.is_object())
                fmt::print(
                    "  {}^3 table {:<11} vs exact projection: mean {:.3f}  p95 {:.3f}  max {:.3f} "
                    "CIEDE2000\n",
                    j["lut"]["size"].get<int>(), k, v["mean"].get<double>(), v["p95"].get<double>(),
                    v["max"].get<double>());
    return 0;
}

nlohmann::json inspectOne(const InspectOptions& o) {
    const Manifold m = files::readCmf(o.path);
    for (const std::string& pic : {o.strip, o.cube}) {
        if (pic.empty()) continue;
        files::requireNotAnInput(pic, {o.path, o.histogram}, false);
        if (!oiio::canWriteFormat(pic))
            throw InputError(pic + ": no image writer for this file extension");
        files::prepareOutputFile(pic, pic == o.strip ? "--strip" : "--cube");
    }
    CompactColors colours;
    nlohmann::json j = {{"file", o.path},
                        {"bytes", std::filesystem::file_size(o.path)},
                        {"class", m.info().className},
                        {"method", toString(m.info().method)},
                        {"space", toString(m.space())},
                        {"dim", m.dim()},
                        {"grid", {m.width(), m.height()}},
                        {"provenance", m.info().provenance}};
    for (const auto& [k, v] : m.info().parameters) j["parameters"][k] = parameterValue(v);
    if (!o.histogram.empty()) {
        const files::HistogramFile h = files::readHistogram(o.histogram);
        if (h.histogram.space() != m.space())
            throw InputError(o.histogram + ": histogram is in " + toString(h.histogram.space()) +
                             ", the manifold in " + toString(m.space()));
        DensityParams dp;
        dp.keepFraction = o.keep;
        colours = compactColors(h.histogram, dp);
        const ManifoldQuality q = measureQuality(m, colours, {}, o.threads);
        j["quality"] = {{"coverage_mean_de00", q.coverageMean},
                        {"coverage_p95_de00", q.coverageP95},
                        {"turning_angle_deg", q.turningAngleDeg},
                        {"second_difference", q.secondDifference},
                        {"density_correlation", q.densityCorrelation},
                        {"colours", q.colours}};
    }
    if (!o.strip.empty()) {
        const Image pic = m.dim() == 1 ? renderManifold(m, 512, 64) : renderManifold(m, 256, 256);
        oiio::writeImage(o.strip, pic);
        j["picture"] = o.strip;
    }
    if (!o.cube.empty()) {
        oiio::writeImage(o.cube, renderCubeView(colours.points.empty() ? nullptr : &colours, &m));
        j["cube"] = o.cube;
    }
    if (o.lut > 0) {
        const ManifoldProjector projector(m);
        const Lut3D table = projectionLut(projector, o.lut, o.threads);
        nlohmann::json lut = {{"size", o.lut}, {"domain", "sRGB-encoded [0,1]^3"}};
        for (auto [name, interp] : {std::pair{"trilinear", LutInterpolation::Trilinear},
                                    std::pair{"tetrahedral", LutInterpolation::Tetrahedral}}) {
            const LutAccuracy a =
                projectionLutAccuracy(table, projector, interp, 20000, 1, o.threads);
            lut[name] = {{"mean", a.mean}, {"p95", a.p95}, {"max", a.max}, {"samples", a.samples}};
        }
        j["lut"] = lut;
    }
    return j;
}

}  // namespace

namespace {

struct PaletteOptions {
    std::string path, out;
    int n = 8;
    bool json = false;
};

int runPalette(const PaletteOptions& o) {
    const Manifold m = files::readCmf(o.path);
    const std::string ext = std::filesystem::path(o.out).extension().string();
    if (ext != ".gpl" && !oiio::canWriteFormat(o.out))
        throw InputError(o.out + ": write a GIMP palette (.gpl) or an image (.png, .tif, ...)");
    files::requireNotAnInput(o.out, {o.path}, false);
    files::prepareOutputFile(o.out, "-o");
    const std::vector<PaletteEntry> pal = equalArcLengthPalette(m, o.n);
    const int cols = o.n, rows = int(pal.size()) / o.n;
    if (ext == ".gpl") {
        std::string text =
            fmt::format("GIMP Palette\nName: {} ({} {}D)\nColumns: {}\n#\n", m.info().className,
                        toString(m.info().method), m.dim(), cols);
        for (size_t i = 0; i < pal.size(); ++i) {
            const auto c = srgb8(pal[i].linear);
            text += fmt::format("{:3d} {:3d} {:3d}\t{} t={:.3f}{}\n", c[0], c[1], c[2],
                                m.info().className, pal[i].t[0],
                                m.dim() == 2 ? fmt::format(",{:.3f}", pal[i].t[1]) : "");
        }
        files::writeFileAtomic(o.out, text);
    } else {
        constexpr int kSwatch = 48;
        Image img(cols * kSwatch, rows * kSwatch, 3);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                const Rgb& v = pal[size_t((rows - 1 - r) * cols + c)].linear;  // t2 upward
                const float colour[3] = {float(v.r), float(v.g), float(v.b)};
                fillRect(img, c * kSwatch, r * kSwatch, kSwatch, kSwatch, colour);
            }
        oiio::writeImage(o.out, img);
    }
    if (o.json) {
        nlohmann::json a = nlohmann::json::array();
        for (const auto& e : pal) {
            const auto c = srgb8(e.linear);
            a.push_back(
                {{"t", {e.t[0], e.t[1]}}, {"srgb8", c}, {"lab", {e.lab.L, e.lab.a, e.lab.b}}});
        }
        fmt::print("{}\n", nlohmann::json({{"output", o.out}, {"colours", a}}).dump(2));
    } else {
        for (const auto& e : pal) {
            const auto c = srgb8(e.linear);
            fmt::print("#{:02x}{:02x}{:02x} ", c[0], c[1], c[2]);
        }
        fmt::print("\n{}: {} colours\n", o.out, pal.size());
    }
    return 0;
}

}  // namespace

void addManifoldViewVerbs(CLI::App& verb, ExitCode& exit) {
    {
        auto o = std::make_shared<InspectOptions>();
        auto* cmd = verb.add_subcommand("inspect",
                                        "Show a manifold file; with --histogram, its coverage, "
                                        "smoothness and density preservation");
        cmd->add_option("manifolds", o->paths,
                        "Manifold files (.cmf); several give a side-by-side table")
            ->required();
        cmd->add_option("--lut", o->lut,
                        "Also report the error of an N^3 table of the projection (e.g. 33)")
            ->check(inRange(2, 129));
        cmd->add_option("--histogram", o->histogram,
                        "Histogram (.cmh) whose kept colours the quality is measured on");
        cmd->add_option("--keep", o->keep, "Fraction of the densest bins kept for the quality")
            ->check(inRange(0.001, 1.0))
            ->capture_default_str();
        cmd->add_option("--strip", o->strip, "Write the manifold as a picture (strip or patch)");
        cmd->add_option(
            "--cube", o->cube,
            "Write the manifold (and the histogram's kept colours) in the RGB cube as a picture");
        cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")->check(nonNegative());
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        cmd->footer(
            "Examples:\n  appear manifold inspect banana.cmf --lut 33\n"
            "  appear manifold inspect banana-pca.cmf banana-mds.cmf banana-som.cmf --histogram "
            "bananas.cmh\n"
            "  appear manifold inspect banana.cmf --histogram bananas.cmh --strip banana.png "
            "--cube banana-rgb.png --json");
        cmd->callback([o, &exit] { exit.value = runInspect(*o); });
    }
    {
        auto o = std::make_shared<PaletteOptions>();
        auto* cmd = verb.add_subcommand(
            "palette", "Colours equally spaced in perceptual arc length (2D: an n x n grid)");
        cmd->add_option("manifold", o->path, "Manifold file (.cmf)")->required();
        cmd->add_option("-n,--count", o->n, "Colours (per side for a 2D manifold)")
            ->check(inRange(1, 256))
            ->capture_default_str();
        cmd->add_option("-o,--out", o->out, "GIMP palette (.gpl) or swatch image (.png, ...)")
            ->required();
        refuseOption(cmd, "--output", "use -o/--out (one spelling in every verb)");
        cmd->add_flag("--json", o->json, "List the colours as JSON on stdout");
        cmd->footer(
            "Examples:\n  appear manifold palette banana.cmf -n 8 -o banana.gpl\n"
            "  appear manifold palette sky.cmf -n 6 -o sky-swatches.png");
        cmd->callback([o, &exit] { exit.value = runPalette(*o); });
    }
}

}  // namespace appear::cli
