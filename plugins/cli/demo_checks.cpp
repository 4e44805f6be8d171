// Demo sections: the colour-science checks, a CIEDE2000 difference map, the benchmark plots.

#include <filesystem>

#include <fmt/core.h>

#include <appear/color/adaptation.h>
#include <appear/color/delta_e.h>
#include <appear/color/delta_e_image.h>
#include <appear/color/reference_data.h>
#include <appear/color/self_check.h>
#include <appear/image/colormap.h>
#include <appear/oiio/image_io.h>
#include <appear/util/timer.h>

#include "demo_sections.h"
#include "html_report.h"
#include "text_output.h"

namespace appear::cli {

namespace fs = std::filesystem;

namespace {
std::string verdict(bool ok) {
    return ok ? "<span class=pass>pass</span>" : "<span class=fail>FAIL</span>";
}
}  // namespace

std::string colorChecksSection(DemoContext& ctx) {
    Timer timer;
    const ColorSelfCheck c = runColorSelfCheck();
    const double seconds = timer.seconds();
    std::string html =
        "<h2>Colour-science checks</h2>\n<table><tr><th class=l>check</th><th>measured</th>"
        "<th>required</th><th class=l>result</th></tr>\n";
    html += fmt::format(
        "<tr><td class=l>CIEDE2000 vs Sharma, Wu &amp; Dalal (2005), {} pairs: max |error|</td>"
        "<td>{:.2e}</td><td>&le; 1e-4</td><td class=l>{}</td></tr>\n",
        c.sharmaPairs, c.sharmaMaxError, verdict(c.sharmaMaxError <= 1e-4));
    html += fmt::format(
        "<tr><td class=l>RGB &rarr; XYZ &rarr; Lab &rarr; RGB, {} colours in [-0.5, 16]&sup3;: max "
        "relative error</td>"
        "<td>{:.2e}</td><td>&le; 1e-6</td><td class=l>{}</td></tr>\n",
        c.roundTripSamples, c.roundTripMaxError, verdict(c.roundTripMaxError <= 1e-6));
    html += fmt::format(
        "<tr><td class=l>sRGB encode &rarr; decode, same grid: max relative error</td>"
        "<td>{:.2e}</td><td>&le; 1e-6</td><td class=l>{}</td></tr>\n",
        c.srgbRoundTripMaxError, verdict(c.srgbRoundTripMaxError <= 1e-6));
    html +=
        "</table>\n<details><summary>The 34 Sharma et al. pairs</summary><table><tr><th>#</th>"
        "<th>Lab 1</th><th>Lab 2</th><th>published</th><th>appear</th></tr>\n";
    int i = 1;
    for (const Ciede2000TestPair& p : sharma2005TestPairs()) {
        html += fmt::format(
            "<tr><td>{}</td><td>{:.4f} {:.4f} {:.4f}</td><td>{:.4f} {:.4f} {:.4f}</td>"
            "<td>{:.4f}</td><td>{:.6f}</td></tr>\n",
            i++, p.a.L, p.a.a, p.a.b, p.b.L, p.b.a, p.b.b, p.deltaE, deltaE2000(p.a, p.b));
    }
    html += fmt::format(
        "</table></details>\n<p>Computed live by the shipped code in {:.2f} s.</p>\n", seconds);
    ctx.report["color_checks"] = {{"sharma_pairs", c.sharmaPairs},
                                  {"sharma_max_error", c.sharmaMaxError},
                                  {"round_trip_samples", c.roundTripSamples},
                                  {"round_trip_max_rel_error", c.roundTripMaxError},
                                  {"srgb_round_trip_max_rel_error", c.srgbRoundTripMaxError}};
    return html;
}

std::string deltaEExampleSection(DemoContext& ctx) {
    const SampleFile* photo = nullptr;
    if (ctx.samples)
        for (const SampleFile& f : ctx.samples->files)
            if (fs::path(f.relative).filename() == "fruits.jpg") photo = &f;
    if (!photo) return "";
    // A warm cast (tungsten-like von Kries gains) against the original, as `appear diff` shows it.
    const oiio::LoadedImage img = oiio::readImage(photo->path);
    Image warm(img.image.width(), img.image.height(), img.image.channels());
    vonKriesRgbImage(img.image, warm, {1.0, 1.0, 1.0}, {1.0, 0.85, 0.6}, ctx.threads);
    const Image map = deltaE2000Map(img.image, warm, ctx.threads);
    const DeltaEStats s = summarizeDeltaE(map);
    makeOutputFolder(ctx.outDir + "/diff");
    oiio::writeImage(ctx.outDir + "/diff/original.png", img.image);
    oiio::writeImage(ctx.outDir + "/diff/warm.png", warm);
    oiio::writeImage(ctx.outDir + "/diff/delta_e00.png", falseColor(map, 0.0, 20.0, ctx.threads));
    oiio::writeImage(ctx.outDir + "/diff/delta_e00.exr", map,
                     {oiio::ColorEncoding::Linear, "float"});
    ctx.report["delta_e_example"] = {
        {"image", photo->relative}, {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}};
    return fmt::format(
        "<h2>CIEDE2000 difference map</h2>\n<p><code>appear diff</code> on {} and a copy with a "
        "warm "
        "cast (von Kries gains 1, 0.85, 0.6): mean &Delta;E00 {:.2f}, 95th percentile {:.2f}, max "
        "{:.2f}. "
        "The map runs from black (0) to pale yellow (&ge; 20); raw values in <a "
        "href=\"diff/delta_e00.exr\">delta_e00.exr</a>.</p>\n"
        "<div class=thumbs><figure class=big><img "
        "src=\"diff/original.png\"><figcaption>original</figcaption></figure>"
        "<figure class=big><img src=\"diff/warm.png\"><figcaption>warm cast</figcaption></figure>"
        "<figure class=big><img src=\"diff/delta_e00.png\"><figcaption>&Delta;E00 "
        "map</figcaption></figure></div>\n",
        htmlEscape(fs::path(photo->relative).filename().string()), s.mean, s.p95, s.max);
}

std::string benchSection(DemoContext& ctx) {
    std::string html = "<h2>Accuracy vs time</h2>\n";
    std::error_code ec;
    if (ctx.benchDir.empty() || !fs::is_directory(ctx.benchDir, ec)) {
        html +=
            "<p>No sweep results yet: run <code>scripts/bench</code>, then <code>appear demo "
            "--bench "
            "build/bench-report</code> (scripts/demo does both).</p>\n";
        return html;
    }
    makeOutputFolder(ctx.outDir + "/bench");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(ctx.benchDir, ec))
        if (e.path().extension() == ".png" || e.path().extension() == ".csv" ||
            e.path().extension() == ".json")
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    nlohmann::json listed = nlohmann::json::array();
    for (const fs::path& f : files) {
        fs::copy_file(f, ctx.outDir + "/bench/" + f.filename().string(),
                      fs::copy_options::overwrite_existing);
        const std::string rel = "bench/" + f.filename().string();
        listed.push_back(rel);
        if (f.extension() == ".png")
            html += "<figure class=big><img src=\"" + htmlEscape(rel) +
                    "\" style=\"max-width:100%\"><figcaption>" + htmlEscape(f.stem().string()) +
                    " (<a href=\"bench/" + htmlEscape(f.stem().string()) +
                    ".csv\">CSV</a>)</figcaption></figure>\n";
    }
    ctx.report["bench"] = listed;
    return html;
}

}  // namespace appear::cli
