// The demo's OpenColorIO section (issue 4): the fruit manifold's PROJECT look baked into a CLF
// and a config.ocio, applied to sample photographs by the stock `ocioconvert`, next to the direct
// ManifoldTransform and their CIEDE2000 difference map; plus the LUT size / accuracy / time /
// space table from the sweep (tests/bench/sweep_ocio.cpp) when scripts/bench has run.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include <appear/color/delta_e_image.h>
#include <appear/files/atomic_file.h>
#include <appear/files/cmf_format.h>
#include <appear/image/colormap.h>
#include <appear/ocio/Bake.h>
#include <appear/ocio/Config.h>
#include <appear/ocio/ManifoldTransform.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>

#include "demo_sections.h"
#include "html_report.h"
#include "text_output.h"

namespace appear::cli {

namespace fs = std::filesystem;
namespace OCIO = OCIO_NAMESPACE;

namespace {

std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// Runs a stock host tool; false if it is missing or fails (its output goes to `log`).
bool runTool(const std::string& command, const std::string& log) {
    return std::system((command + " >" + shellQuote(log) + " 2>&1").c_str()) == 0;
}

// The sweep's CSV as an HTML table (columns renamed for readers).
std::string sweepTable(const std::string& csv) {
    std::ifstream in(csv);
    if (!in) return "";
    std::string line;
    std::getline(in, line);  // header
    std::string html =
        "<table><tr><th>applied by</th><th>table</th><th>mean &Delta;E00</th><th>max "
        "&Delta;E00</th>"
        "<th>CLF size</th><th>bake s</th><th>MPixel/s (2 cores)</th></tr>\n";
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        if (f.size() < 8) continue;
        const double bytes = std::atof(f[5].c_str());
        html += fmt::format(
            "<tr><td>{}</td><td>{}</td><td>{:.3f}</td><td>{:.2f}</td><td>{}</td><td>{:.2f}</"
            "td><td>{:.2f}</td></tr>\n",
            htmlEscape(f[0]), htmlEscape(f[1]), std::atof(f[3].c_str()), std::atof(f[4].c_str()),
            bytes > 0 ? fmt::format("{:.1f} MB", bytes / 1e6) : "-", std::atof(f[6].c_str()),
            std::atof(f[7].c_str()));
    }
    return html + "</table>\n";
}

}  // namespace

std::string ocioSection(DemoContext& ctx) {
    const std::string cmf = ctx.outDir + "/manifolds/fruit-som1.cmf";
    std::error_code ec;
    if (!ctx.samples || !fs::exists(cmf, ec)) return "";
    if (ctx.progress) ctx.progress(0.0, "ocio: baking the fruit look");
    const std::string dir = ctx.outDir + "/ocio";
    makeOutputFolder(dir);
    std::string html =
        "<h2>Manifold looks in OpenColorIO</h2>\n<p>The fruit SOM curve as a PROJECT look "
        "(strength 0.7, radius 10 "
        "&Delta;E00, softness 1): <code>appear ocio bake fruit-som1.cmf --strength 0.7 --out-dir "
        "ocio/</code> writes a CLF "
        "(Range, 1D L* shaper with 4 stops of HDR headroom, 65<sup>3</sup> Lut3D, inverse shaper), "
        "a .cube and "
        "<a href=\"ocio/config.ocio\">config.ocio</a>. Below, the stock <code>ocioconvert</code> "
        "applies the baked "
        "look; the direct ManifoldTransform (exact, per pixel) is next to it, and the &Delta;E00 "
        "map between them "
        "runs from black (0) to pale yellow (&ge; 2).</p>\n";

    auto t = ocio::ManifoldTransform::Create();
    t->setManifold(files::readCmf(cmf));
    t->setStrength(0.7);
    t->setRadius(10);
    ocio::BakeOptions bo;
    bo.nthreads = ctx.threads;
    const LookTable table = ocio::TabulateTransform(*t, bo);
    const auto group =
        ocio::TableToTransforms(table, bo, "fruit SOM 1D: project strength 0.7 radius 10");
    files::writeFileAtomic(dir + "/fruit_project.clf", ocio::WriteCLF(group));
    std::ostringstream cfg;
    ocio::CreateManifoldConfig(
        {{"fruit_project", "fruit_project.clf", "fruit: project 0.7", true, ""}})
        ->serialize(cfg);
    files::writeFileAtomic(dir + "/config.ocio", cfg.str());

    const bool haveTools = runTool("command -v ocioconvert", dir + "/ocioconvert.log");
    fs::remove(dir + "/ocioconvert.log", ec);
    nlohmann::json rows = nlohmann::json::array();
    html +=
        "<table><tr><th>photograph</th><th>original</th><th>stock ocioconvert "
        "(baked)</th><th>direct</th>"
        "<th>&Delta;E00 map</th><th>mean / max &Delta;E00</th></tr>\n";
    const auto processor = t->getProcessor();
    for (const std::string name :
         {"Apricot_whole.png", "Cherry_Stella.png", "Strawberry2.png", "Banana.png"}) {
        const std::string src = ctx.samples->pathOf(name);
        if (src.empty()) continue;
        const std::string stem = fs::path(name).stem().string(), base = dir + "/" + stem;
        // Alpha dropped by the stock oiiotool first (OCIO tools and appear treat it differently).
        if (!runTool("oiiotool " + shellQuote(src) + " --ch R,G,B -d float -o " +
                         shellQuote(base + ".srgb.exr"),
                     base + ".log"))
            continue;
        oiio::ReadOptions ro;
        ro.encoding = oiio::ColorEncoding::Srgb;
        oiio::LoadedImage img = oiio::readImage(base + ".srgb.exr", ro);
        Image direct = img.image;
        OCIO::PackedImageDesc desc(direct.data(), direct.width(), direct.height(),
                                   direct.channels());
        processor->apply(desc, ctx.threads);
        oiio::writeImage(base + ".original.png", img.image);
        oiio::writeImage(base + ".direct.png", direct);
        std::string cell = "<td colspan=3>ocioconvert is not installed</td>";
        if (haveTools && runTool("OCIO=" + shellQuote(dir + "/config.ocio") + " ocioconvert " +
                                     shellQuote(base + ".srgb.exr") + " sRGB " +
                                     shellQuote(base + ".baked.exr") + " fruit_project",
                                 base + ".log")) {
            const oiio::LoadedImage baked = oiio::readImage(base + ".baked.exr");
            oiio::writeImage(base + ".baked.png", baked.image);
            const Image map = deltaE2000Map(baked.image, direct, ctx.threads);
            const DeltaEStats s = summarizeDeltaE(map);
            oiio::writeImage(base + ".delta.png", falseColor(map, 0.0, 2.0, ctx.threads));
            rows.push_back({{"photo", name}, {"mean", s.mean}, {"max", s.max}});
            cell = fmt::format(
                "<td><img src=\"ocio/{0}.baked.png\" width=160></td><td><img "
                "src=\"ocio/{0}.direct.png\" "
                "width=160></td><td><img src=\"ocio/{0}.delta.png\" width=160></td><td>{1:.3f} / "
                "{2:.2f}</td>",
                htmlEscape(stem), s.mean, s.max);
        }
        html += fmt::format(
            "<tr><td>{0}</td><td><img src=\"ocio/{1}.original.png\" width=160></td>{2}</tr>\n",
            htmlEscape(name), htmlEscape(stem), cell);
        std::error_code rm;
        fs::remove(base + ".srgb.exr", rm), fs::remove(base + ".baked.exr", rm),
            fs::remove(base + ".log", rm);
    }
    html += "</table>\n";
    ctx.report["ocio"] = rows;
    const std::string csv = ctx.benchDir.empty() ? "" : ctx.benchDir + "/ocio.csv";
    const std::string sweep = csv.empty() ? "" : sweepTable(csv);
    if (sweep.empty())
        html +=
            "<p>The LUT size table appears here after <code>scripts/bench</code> (scripts/demo "
            "runs it).</p>\n";
    else
        html +=
            "<p>What accuracy costs in time and space (<code>appear_sweep_ocio</code>, 100k pixels "
            "of the 26 fruit "
            "photographs, error against the exact transform):</p>\n" +
            sweep;
    return html;
}

}  // namespace appear::cli
