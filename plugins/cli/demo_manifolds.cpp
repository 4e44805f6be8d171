// The demo's colour-manifold section (thesis ch. 7): manifolds of real classes from the samples
// (photographs with alpha, sky from HDR environment maps, skin and leaves from measured
// reflectances), PCA / MDS / SOM side by side as strips, patches, palettes and RGB-cube views,
// with the quality table.

#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/core.h>

#include <appear/files/cmf_format.h>
#include <appear/manifold/cube_view.h>
#include <appear/manifold/family.h>
#include <appear/manifold/palette.h>
#include <appear/manifold/projection.h>
#include <appear/manifold/quality.h>
#include <appear/manifold/reduce.h>
#include <appear/manifold/synthetic.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>
#include <appear/util/statistics.h>

#include "demo_sections.h"
#include "html_report.h"
#include "manifold_acquire.h"
#include "manifold_verbs.h"
#include "text_output.h"

namespace appear::cli {

namespace fs = std::filesystem;

namespace {

struct DemoClass {
    std::string name, what;
    AcquireOptions acquire;
};

std::string sampleFolder(const DemoContext& ctx, const std::string& needle) {
    return ctx.samples->folderOf(needle);
}
std::string samplePath(const DemoContext& ctx, const std::string& name) {
    return ctx.samples->pathOf(name);
}

std::vector<DemoClass> demoClasses(const DemoContext& ctx) {
    std::vector<DemoClass> out;
    auto photos = [&](const std::string& name, const std::string& folderNeedle,
                      const std::string& what) {
        const std::string folder = sampleFolder(ctx, folderNeedle);
        if (folder.empty()) return;
        DemoClass c{name, what, {}};
        c.acquire.inputs = {folder};
        c.acquire.mask = "alpha";
        out.push_back(c);
    };
    photos("fruit", "stamps/food/fruit/",
           "tuxpaint fruit stamps, alpha as mask (strongly supervised)");
    photos("vegetables", "stamps/food/vegetables/", "tuxpaint vegetable stamps, alpha as mask");
    photos("flowers", "stamps/plants/flowers/", "tuxpaint flower stamps, alpha as mask");
    std::vector<std::string> skies;
    for (const char* n : {"night.exr", "sunrise.exr", "courtyard.exr", "sunset.exr"})
        if (const std::string p = samplePath(ctx, n); !p.empty()) skies.push_back(p);
    if (!skies.empty()) {
        DemoClass c{
            "sky", "upper half of Blender's HDR world maps, exposed to their 99th percentile", {}};
        c.acquire.inputs = skies;
        c.acquire.mask = "none";
        c.acquire.region = "top";
        out.push_back(c);
    }
    if (const std::string v = samplePath(ctx, "sur_vrhel.mat"); !v.empty()) {
        DemoClass c{
            "skin",
            "Vrhel et al. measured reflectances labelled skin, under D65, CIE 1931 observer",
            {}};
        c.acquire.inputs = {v};
        c.acquire.label = "^skin";
        out.push_back(c);
    }
    if (const std::string k = samplePath(ctx, "sur_krinov.mat"); !k.empty()) {
        DemoClass c{
            "leaves", "Krinov's measured reflectances of leaves, under D65, CIE 1931 observer", {}};
        c.acquire.inputs = {k};
        c.acquire.label = "leaf";
        out.push_back(c);
    }
    return out;
}

// Thesis Fig. 7.9 / 7.11: colours on known curves, where the answer is known.
std::string analyticSection(const std::string& dir, DemoContext& ctx) {
    std::string html =
        "<h3>Analytical checks</h3><p>Colours on a helix (the first half four times denser) and on "
        "a closed loop "
        "in linear RGB, every bin kept. Spearman &rho; between the true curve parameter and the "
        "manifold "
        "coordinate of each colour's projection (|&rho;| = 1: the curve is recovered in order); "
        "coverage as "
        "above. MDS cannot embed the loop's geodesic distances on an interval and folds it; the "
        "SOM follows "
        "it.</p>\n<table><tr><th>shape</th><th>method</th><th>|&rho;|</th><th>coverage mean "
        "&Delta;E00</th></tr>\n";
    std::string pics = "<div class=thumbs>";
    nlohmann::json rows = nlohmann::json::array();
    for (auto [shape, varying] :
         {std::pair{SyntheticShape::Helix, true}, std::pair{SyntheticShape::Circle, false}}) {
        const auto samples = syntheticColours(shape, 20000, varying, 5);
        Histogram3 h(SourceSpace::LinearRgb, 16);
        for (const auto& c : samples) h.add(c.rgb);
        DensityParams dp;
        dp.keepFraction = 1.0;
        const CompactColors colours = compactColors(h, dp);
        for (ReductionMethod method : {ReductionMethod::Mds, ReductionMethod::Som}) {
            ReductionParams p;
            p.method = method;
            const Manifold m = reduce(colours, p, ctx.threads);
            const ManifoldProjector proj(m);
            std::vector<double> t, u;
            for (size_t i = 0; i < samples.size(); i += 20)
                t.push_back(proj.projectLinear(samples[i].rgb).t[0]), u.push_back(samples[i].param);
            const double rho = std::abs(spearman(t, u));
            const ManifoldQuality q = measureQuality(m, colours, {}, ctx.threads);
            const std::string stem =
                std::string("analytic-") + toString(shape) + "-" + toString(method);
            CubeViewParams cv;
            cv.size = 256;
            cv.maxDiscRadius = 5;
            cv.elevation = 65;  // the loop lies nearly in the red-green plane: look from above
            oiio::writeImage(dir + "/" + stem + ".png", renderCubeView(&colours, &m, cv));
            // A loop has no first colour: the order of its parameter says nothing there.
            const bool cyclic = shape == SyntheticShape::Circle;
            html += fmt::format(
                "<tr><td>{}{}</td><td>{}</td><td>{}</td><td>{:.2f}</td></tr>\n", toString(shape),
                varying ? " (varying density)" : "", toString(method),
                cyclic ? std::string("n/a (cyclic)") : fmt::format("{:.4f}", rho), q.coverageMean);
            pics += "<figure><img src=\"manifolds/" + stem + ".png\"><figcaption>" +
                    toString(shape) + ", " + toString(method) + "</figcaption></figure>";
            rows.push_back({{"shape", toString(shape)},
                            {"method", toString(method)},
                            {"spearman_abs", rho},
                            {"coverage_mean", q.coverageMean}});
        }
    }
    ctx.report["manifold_analytic"] = rows;
    return html + "</table>\n" + pics + "</div>\n";
}

}  // namespace

std::string manifoldSection(DemoContext& ctx) {
    if (!ctx.samples) return "";
    const std::vector<DemoClass> classes = demoClasses(ctx);
    if (classes.empty()) return "";
    const std::string dir = ctx.outDir + "/manifolds";
    makeOutputFolder(dir);
    std::string html =
        "<h2>Colour manifolds (thesis ch. 7)</h2>\n<p>Each class is sampled into a 16<sup>3</sup> "
        "CIELAB "
        "histogram (<code>appear manifold histogram</code>), the densest bins are kept (&alpha; = "
        "15%, all "
        "bins for the small reflectance sets), and PCA, geodesic MDS and the SOM reduce them to a "
        "curve "
        "(1D, the slider) and a patch (2D). Coverage is the density-weighted CIEDE2000 from the "
        "kept colours "
        "to the manifold (lower is better), smoothness the mean turning angle of the grid, density "
        "the "
        "Spearman correlation between a colour's density and the slider length given to it "
        "(higher: dense "
        "colours get more of the slider). The quality-vs-time sweep is in the accuracy section "
        "(<a href=\"bench/manifold.png\">manifold.png</a>, <a "
        "href=\"bench/manifold.csv\">CSV</a>).</p>\n"
        "<table><tr><th>class</th><th>source</th><th>kept colours</th><th>method</th><th>coverage "
        "mean / p95 "
        "&Delta;E00</th><th>turning angle</th><th>density &rho;</th><th>build ms</th><th>.cmf "
        "bytes</th></tr>\n";
    std::string pictures;
    nlohmann::json report = nlohmann::json::array();
    for (const DemoClass& c : classes) {
        if (ctx.progress) ctx.progress(0.0, "manifolds: " + c.name);
        AcquireOptions a = c.acquire;
        a.threads = ctx.threads;
        AcquireResult r;
        try {
            r = acquire(a, false);
        } catch (const InputError& e) {
            html += "<tr><td>" + htmlEscape(c.name) +
                    "</td><td colspan=8>skipped: " + htmlEscape(e.what()) + "</td></tr>\n";
            continue;
        }
        const bool small = c.acquire.label.size() > 0;  // reflectance sets: tens of colours
        DensityParams dp;
        dp.keepFraction = small ? 1.0 : 0.15;
        const CompactColors colours = compactColors(r.file.histogram, dp);
        pictures += "<h3>" + htmlEscape(c.name) + "</h3><p>" + htmlEscape(c.what) + "; " +
                    std::to_string(r.file.images) + " inputs, " +
                    std::to_string(colours.points.size()) +
                    " kept colours.</p>\n<div class=thumbs>";
        std::string cubes = "<div class=thumbs>";
        bool first = true;
        for (ReductionMethod method :
             {ReductionMethod::Pca, ReductionMethod::Mds, ReductionMethod::Som}) {
            for (int dim : {1, 2}) {
                ReductionParams p;
                p.method = method;
                p.dim = dim;
                const auto t0 = std::chrono::steady_clock::now();
                Manifold m = reduce(colours, p, ctx.threads);
                const double ms =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                        .count();
                m.info().className = c.name;
                const std::string stem = c.name + "-" + toString(method) + std::to_string(dim);
                files::writeCmf(dir + "/" + stem + ".cmf", m);
                const ManifoldQuality q = measureQuality(m, colours, {}, ctx.threads);
                const auto bytes = fs::file_size(dir + "/" + stem + ".cmf");
                if (dim == 1) {
                    html += fmt::format(
                        "<tr><td>{}</td><td>{}</td><td>{}</td><td>{} 1D</td><td>{:.2f} / "
                        "{:.2f}</td>"
                        "<td>{:.1f}&deg;</td><td>{:.2f}</td><td>{:.1f}</td><td>{}</td></tr>\n",
                        first ? htmlEscape(c.name) : "",
                        first ? htmlEscape(fs::path(c.acquire.inputs[0]).filename().string()) : "",
                        first ? std::to_string(colours.points.size()) : "", toString(method),
                        q.coverageMean, q.coverageP95, q.turningAngleDeg, q.densityCorrelation, ms,
                        bytes);
                    first = false;
                }
                report.push_back({{"class", c.name},
                                  {"method", toString(method)},
                                  {"dim", dim},
                                  {"kept_colours", colours.points.size()},
                                  {"coverage_mean", q.coverageMean},
                                  {"coverage_p95", q.coverageP95},
                                  {"turning_angle_deg", q.turningAngleDeg},
                                  {"density_spearman", q.densityCorrelation},
                                  {"build_ms", ms},
                                  {"bytes", bytes}});
                oiio::writeImage(dir + "/" + stem + ".png", dim == 1 ? renderManifold(m, 256, 40)
                                                                     : renderManifold(m, 128, 128));
                pictures += "<figure><img src=\"manifolds/" + htmlEscape(stem) +
                            ".png\"><figcaption>" + toString(method) + " " + std::to_string(dim) +
                            "D</figcaption></figure>";
                CubeViewParams cv;
                cv.size = 256;
                cv.maxDiscRadius = 6;
                oiio::writeImage(dir + "/" + stem + "-cube.png", renderCubeView(&colours, &m, cv));
                cubes += "<figure><img src=\"manifolds/" + htmlEscape(stem) +
                         "-cube.png\"><figcaption>" + toString(method) + " " + std::to_string(dim) +
                         "D in RGB</figcaption></figure>";
                if (method == ReductionMethod::Som && dim == 1) {
                    const auto pal = equalArcLengthPalette(m, 8);
                    Image sw(8 * 32, 32, 3);
                    for (int i = 0; i < 8; ++i)
                        for (int y = 0; y < 32; ++y)
                            for (int x = 0; x < 32; ++x) {
                                float* px = sw.pixel(i * 32 + x, y);
                                px[0] = float(pal[size_t(i)].linear.r),
                                px[1] = float(pal[size_t(i)].linear.g),
                                px[2] = float(pal[size_t(i)].linear.b);
                            }
                    oiio::writeImage(dir + "/" + c.name + "-palette.png", sw);
                    pictures += "<figure><img src=\"manifolds/" + htmlEscape(c.name) +
                                "-palette.png\"><figcaption>8 colours, equal arc "
                                "length</figcaption></figure>";
                }
            }
        }
        pictures += "</div>\n" + cubes + "</div>\n";
    }
    html += "</table>\n" + pictures;

    // A family: the sky over a day from four environment maps (thesis Fig. 7.28).
    std::vector<std::pair<double, std::string>> members;
    for (const auto& [t, n] : std::vector<std::pair<double, const char*>>{{0.0, "night.exr"},
                                                                          {0.25, "sunrise.exr"},
                                                                          {0.5, "courtyard.exr"},
                                                                          {0.75, "sunset.exr"}})
        if (const std::string p = samplePath(ctx, n); !p.empty()) members.push_back({t, p});
    if (members.size() >= 2) {
        std::vector<double> ts;
        std::vector<Manifold> ms;
        for (const auto& [t, p] : members) {
            AcquireOptions a;
            a.inputs = {p};
            a.mask = "none";
            a.region = "top";
            a.threads = ctx.threads;
            ReduceOptions ro;
            ro.className = "sky";
            ro.method = "mds";
            ts.push_back(t);
            ms.push_back(reduceHistogram(acquire(a, false).file, ro, 1, ctx.threads, false));
        }
        const ManifoldFamily fam(ts, ms);
        oiio::writeImage(dir + "/sky-family.png", renderFamily(fam, 384, 128));
        html +=
            "<h3>A parametrised family: the sky over a day</h3><p>One MDS curve per environment "
            "map (night 0, "
            "sunrise 0.25, courtyard by day 0.5, sunset 0.75), interpolated between them: time "
            "runs left to "
            "right, each column is the manifold at that time (<code>appear manifold "
            "family</code>).</p>"
            "<figure class=big><img src=\"manifolds/sky-family.png\"></figure>\n";
    }
    html += analyticSection(dir, ctx);
    ctx.report["manifolds"] = report;
    return html;
}

}  // namespace appear::cli
