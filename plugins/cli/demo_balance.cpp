// The demo's section for the manifold image filters (issue 5, thesis §7.4.2): white balance by
// the on-manifold assumption against the classic methods, on spectral ground truth and on real
// photographs with known casts, with a before/after picture; compression in manifold
// coordinates; recolouring suggestions and stylization.

#include <filesystem>

#include <fmt/core.h>

#include <appear/balance/baselines.h>
#include <appear/balance/evaluation.h>
#include <appear/color/adaptation.h>
#include <appear/color/angular_error.h>
#include <appear/color/delta_e_image.h>
#include <appear/files/spectra_mat.h>
#include <appear/manifold/acquire.h>
#include <appear/manifold/compression.h>
#include <appear/manifold/recolour.h>
#include <appear/manifold/reduce.h>
#include <appear/oiio/image_io.h>
#include <appear/util/timer.h>

#include "contact_sheet.h"
#include "demo_sections.h"
#include "html_report.h"
#include "text_output.h"

namespace appear::cli {
namespace {

namespace fs = std::filesystem;

std::string statsTable(const Evaluation& ev, nlohmann::json& rows) {
    std::string html =
        "<table><tr><th class=l>method</th><th>mean</th><th>median</th><th>tri-mean</th><th>best "
        "25%</th>"
        "<th>worst 25%</th><th>max</th></tr>\n";
    for (const MethodErrors& m : ev.methods) {
        const AngularErrorStats& s = m.stats;
        html += fmt::format(
            "<tr><td "
            "class=l>{}</td><td>{:.2f}</td><td>{:.2f}</td><td>{:.2f}</td><td>{:.2f}</"
            "td><td>{:.2f}</td>"
            "<td>{:.2f}</td></tr>\n",
            htmlEscape(m.method), s.mean, s.median, s.trimean, s.best25, s.worst25, s.max);
        rows.push_back({{"method", m.method},
                        {"mean", s.mean},
                        {"median", s.median},
                        {"trimean", s.trimean},
                        {"best25", s.best25},
                        {"worst25", s.worst25},
                        {"max", s.max}});
    }
    std::vector<std::pair<std::string, double>> bars;
    for (const MethodErrors& m : ev.methods) bars.push_back({m.method, m.stats.median});
    return html + "</table>\n<p>Median angular error (degrees):</p>" +
           svgBarChart(bars, "°", {"on-manifold", "grey-world (mask)"}) + "\n";
}

double medianOf(const Evaluation& ev, const std::string& method) {
    for (const MethodErrors& m : ev.methods)
        if (m.method == method) return m.stats.median;
    return 0;
}

struct ClassPhotos {
    std::vector<std::string> names;
    std::vector<Image> rgb;  // linear, 3 channels
    std::vector<Image> rgba;
    std::vector<std::vector<uint8_t>> masks;
    std::vector<Histogram3> histograms;
};

ClassPhotos readClassPhotos(const std::string& folder) {
    ClassPhotos c;
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder, ec))
        if (e.path().extension() == ".png") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
        const oiio::LoadedImage img = oiio::readImage(f.string());
        if (!img.hasAlpha) continue;
        c.names.push_back(f.filename().string());
        c.rgba.push_back(img.image);
        c.masks.push_back(alphaMask(img.image));
        Image rgb(img.image.width(), img.image.height(), 3);
        for (int64_t i = 0; i < rgb.pixelCount(); ++i)
            for (int k = 0; k < 3; ++k) rgb.data()[3 * i + k] = img.image.data()[4 * i + k];
        c.rgb.push_back(rgb);
        Histogram3 h(SourceSpace::Lab, 16);
        addImageSamples(h, img.image, c.masks.back(), 200000, 1, c.names.size());
        c.histograms.push_back(h);
    }
    return c;
}

// The image under a cast: von Kries from white to it (alpha copied).
Image scaled(const Image& img, const Rgb& cast) {
    Image out(img.width(), img.height(), img.channels());
    vonKriesRgbImage(img, out, {1, 1, 1}, cast);
    return out;
}

}  // namespace

std::string balanceSection(DemoContext& ctx) {
    if (!ctx.samples) return "";
    const std::string vrhel = ctx.samples->pathOf("sur_vrhel.mat"),
                      fruitDir = ctx.samples->folderOf("stamps/food/fruit/");
    if (vrhel.empty() || fruitDir.empty()) return "";
    const std::string dir = ctx.outDir + "/balance";
    makeOutputFolder(dir);
    const fs::path spectra = fs::path(vrhel).parent_path();
    auto mat = [&](const char* name) { return files::readSpectralMat((spectra / name).string()); };
    nlohmann::json report;
    std::string html =
        "<h2>Manifold image filters: white balance, compression, recolouring (thesis §7.4.2)</h2>\n"
        "<h3>White balance on spectral ground truth</h3>\n<p>Camera RGB = &Sigma; reflectance "
        "&times; illuminant &times; "
        "sensitivity, from psychtoolbox's measured spectra: Vrhel's reflectances of the class "
        "(half train the class "
        "manifold under D65, half make the test scenes), Nickerson's Munsell chips as backgrounds, "
        "Houser's 401 "
        "measured illuminants, the Kodak DCS200's sensitivities; 40 scenes with shading and noise "
        "(<code>appear wb evaluate</code>). Angular error of the estimated illuminant, in "
        "degrees.</p>\n";
    if (ctx.progress) ctx.progress(0.0, "balance: spectral ground truth");
    Timer timer;
    const SpectralSet all = mat("sur_vrhel.mat"), background = mat("sur_nickerson.mat"),
                      illuminants = mat("spd_houser.mat"), d65 = mat("spd_D65.mat"),
                      camera = mat("T_DCS200.mat");
    for (const char* label : {"skin", "leaf"}) {
        const SpectralSet cls = spectraLabelled(all, label);
        if (cls.spectra.size() < 4) continue;
        EvaluationParams ep;
        ep.scenes = 40;
        const Evaluation ev =
            evaluateWhiteBalance(cls, background, illuminants, d65, camera, ep, ctx.threads);
        nlohmann::json rows = nlohmann::json::array();
        html += fmt::format("<h4>{} ({} train / {} test reflectances)</h4>\n", label,
                            ev.trainReflectances, ev.testReflectances);
        html += statsTable(ev, rows);
        const double om = medianOf(ev, "on-manifold"), gw = medianOf(ev, "grey-world (mask)"),
                     gwAll = medianOf(ev, "grey-world");
        const double omPrior = medianOf(ev, "on-manifold + prior");
        html += fmt::format(
            "<p>On the class pixels, the on-manifold median is {:.2f}&times; grey world's ({:.2f}° "
            "against {:.2f}°); "
            "against grey world on the whole image {:.2f}&times; ({:.2f}°). With the camera's "
            "blackbody-locus prior "
            "(weight {:.0f}, chosen on leaves) the on-manifold median is {:.2f}°.</p>\n",
            om / std::max(gw, 1e-9), om, gw, om / std::max(gwAll, 1e-9), gwAll,
            IlluminantPrior::kDefaultWeight, omPrior);
        report["spectral"][label] = rows;
    }

    // Real photographs with known casts: even-numbered fruit photographs train the class manifold,
    // odd-numbered ones are cast by measured illuminants (through the DCS200) and balanced again.
    if (ctx.progress) ctx.progress(0.4, "balance: photographs with known casts");
    const ClassPhotos photos = readClassPhotos(fruitDir);
    Histogram3 train(SourceSpace::Lab, 16);
    std::vector<ConstImageView> test;
    std::vector<std::vector<uint8_t>> testMasks;
    std::vector<size_t> testIndex;
    for (size_t i = 0; i < photos.names.size(); ++i) {
        if (i % 2 == 0)
            train.merge(photos.histograms[i]);
        else
            test.push_back(photos.rgb[i]), testMasks.push_back(photos.masks[i]),
                testIndex.push_back(i);
    }
    ReductionParams rp;
    rp.method = ReductionMethod::Som;
    const Manifold fruit = reduce(compactColors(train, DensityParams{}), rp, ctx.threads);
    // The casts are Houser's illuminants as the DCS200 sees them (the protocol the figures in
    // docs/balance.md were measured with), and the prior is the same camera's blackbody locus.
    // (Casts as linear Rec.709 whites, with the Rec.709 light locus, were measured too; see there.)
    const CameraRenderer cam(background, illuminants, camera);
    std::vector<Rgb> casts;
    for (size_t i = 0; i < cam.illuminants(); ++i) casts.push_back(cam.illuminant(i));
    const IlluminantPrior locus = blackbodyLocusForCamera(camera, IlluminantPrior::kDefaultWeight);
    if (!test.empty()) {
        PhotoEvaluationParams pp;
        pp.prior = locus;
        const Evaluation ev = evaluateOnPhotographs(test, testMasks, fruit, casts, pp, ctx.threads);
        nlohmann::json rows = nlohmann::json::array();
        html += fmt::format(
            "<h3>White balance on real photographs with known casts</h3>\n<p>{} tuxpaint fruit "
            "photographs "
            "(odd-numbered; the even-numbered {} train the fruit SOM 1D manifold), each under {} "
            "casts drawn "
            "from Houser's illuminants seen by the DCS200, the alpha as class mask: {} estimates "
            "per method. "
            "&ldquo;+ prior&rdquo; adds the DCS200's blackbody locus at weight {:.0f} "
            "(<code>appear wb --prior locus</code> is the same for Rec.709 images).</p>\n",
            test.size(), photos.names.size() - test.size(), pp.castsPerPhoto, ev.scenes,
            IlluminantPrior::kDefaultWeight);
        html += statsTable(ev, rows);
        report["photographs"] = rows;

        // Before / after on one of them.
        const size_t k = testIndex[test.size() / 2];
        const Rgb cast = normaliseIlluminant(casts[casts.size() / 3]);
        const Image castImg = scaled(photos.rgba[k], cast);
        const OnManifoldClass cls(fruit, OnManifoldParams{}, ctx.threads);
        Image castRgb = scaled(photos.rgb[k], cast);
        const OnManifoldEstimate om =
            estimateOnManifold(castRgb, {{&cls, photos.masks[k]}}, ctx.threads, locus);
        const IlluminantEstimate gw =
            estimateBaseline(castRgb, photos.masks[k], BaselineMethod::GreyWorld, {}, ctx.threads);
        Image byOm = castImg, byGw = castImg;
        correctIlluminant(byOm, normaliseIlluminant(om.illuminant), ctx.threads);
        correctIlluminant(byGw, normaliseIlluminant(gw.illuminant), ctx.threads);
        oiio::writeImage(dir + "/original.png", photos.rgba[k]);
        oiio::writeImage(dir + "/cast.png", castImg);
        oiio::writeImage(dir + "/on_manifold.png", byOm);
        oiio::writeImage(dir + "/grey_world.png", byGw);
        const double eOm = angularErrorDegrees(om.illuminant, cast),
                     eGw = angularErrorDegrees(gw.illuminant, cast);
        html += fmt::format(
            "<p>{}: cast ({:.2f}, {:.2f}, {:.2f}); on-manifold estimate (with the prior) error "
            "{:.1f}° (confidence {:.2f}), grey world on the "
            "mask {:.1f}°.</p>\n<div class=thumbs><figure class=big><img "
            "src=\"balance/original.png\"><figcaption>original"
            "</figcaption></figure><figure class=big><img "
            "src=\"balance/cast.png\"><figcaption>with the cast</figcaption>"
            "</figure><figure class=big><img "
            "src=\"balance/on_manifold.png\"><figcaption>on-manifold + prior</figcaption></figure>"
            "<figure class=big><img src=\"balance/grey_world.png\"><figcaption>grey "
            "world</figcaption></figure></div>\n",
            htmlEscape(photos.names[k]), cast.r, cast.g, cast.b, eOm, om.confidence, eGw);
        report["before_after"] = {
            {"image", photos.names[k]}, {"on_manifold_error", eOm}, {"grey_world_error", eGw}};
    }

    // Compression: the RD curves come from the sweep; here one held-out photograph at 4 chroma
    // bits, coded four ways.
    if (ctx.progress) ctx.progress(0.7, "balance: compression and recolouring");
    html +=
        "<h3>Compression in manifold coordinates</h3>\n<p>Lightness kept; chroma as the manifold "
        "position t and a "
        "residual across the curve, each quantised to a few bits (<code>appear compress</code>). A "
        "class coder needs "
        "no side information: its quantisers are Lloyd&ndash;Max codebooks trained on the class's "
        "photographs "
        "(<code>--train</code>), the residual's levels chosen by t. Rate-distortion curves on 51 "
        "class photographs "
        "against uniform CIELAB (three ways of setting its ranges), CIELAB with the same trained "
        "codebooks, and sRGB: "
        "<code>compression_rd</code> in the accuracy-vs-time section, and docs/balance.md. "
        "Measured there: the "
        "manifold's class coder beats uniform CIELAB over its [-128, 127] range at every rate "
        "(1.3&ndash;2.6x lower "
        "mean &Delta;E00) and over the class's ranges up to 10 bits; CIELAB with each image's own "
        "ranges beats every "
        "class coder, and CIELAB with trained codebooks matches the manifold's from 4 bits up: the "
        "gain is the "
        "trained quantisers', and the manifold's coordinates add to it only at 2 bits.</p>\n";
    size_t example = photos.names.size();
    for (size_t k : testIndex)
        if (photos.names[k] == "mandarine.png" || example == photos.names.size()) example = k;
    if (example < photos.names.size()) {
        std::vector<ConstImageView> trainViews;
        std::vector<std::span<const uint8_t>> trainMasks;
        for (size_t i = 0; i < photos.names.size(); i += 2)
            trainViews.push_back(photos.rgb[i]), trainMasks.push_back(photos.masks[i]);
        const Image& img = photos.rgb[example];
        const std::vector<uint8_t>& mask = photos.masks[example];
        const ChromaCoordinates coords(fruit);
        ChromaBits bits;
        bits.t[0] = 4, bits.residual[0] = 0;
        const ConditionalCodebooks books =
            fitChromaCodebooks(trainViews, trainMasks, coords, bits, ctx.threads);
        const LabRanges icc = labEncodingRanges();
        const Image coded[4] = {
            decodeChroma(encodeChromaTrained(img, coords, bits, books, ctx.threads), coords,
                         ctx.threads),
            quantizeLabChroma(img, 0, 2, 2, {}, ctx.threads, &icc),
            decodeChroma(encodeChroma(img, coords, bits, mask, ctx.threads), coords, ctx.threads),
            quantizeLabChroma(img, 0, 2, 2, mask, ctx.threads)};
        const char* names[4] = {"manifold_trained4", "lab_icc4", "manifold_image4", "lab_image4"};
        const char* captions[4] = {
            "manifold, trained codebooks, t 4 bits", "CIELAB [-128, 127], 2 + 2 bits",
            "manifold, image ranges, t 4 bits", "CIELAB, image ranges, 2 + 2 bits"};
        oiio::writeImage(dir + "/compress_original.png", photos.rgba[example]);
        html += fmt::format(
            "<p>{} (held out; the codebooks and the manifold were trained on the even-numbered "
            "photographs), "
            "4 chroma bits per pixel each. The first two need no side information; the last two "
            "send each "
            "image's ranges.</p>\n<div class=thumbs><figure class=big><img "
            "src=\"balance/compress_original.png\">"
            "<figcaption>original</figcaption></figure>",
            htmlEscape(photos.names[example]));
        nlohmann::json example4 = {{"image", photos.names[example]}};
        for (int m = 0; m < 4; ++m) {
            const double e = summarizeDeltaE(deltaE2000Map(img, coded[m], ctx.threads), mask).mean;
            oiio::writeImage(dir + "/" + names[m] + ".png",
                             withColourOf(photos.rgba[example], coded[m]));
            html += fmt::format(
                "<figure class=big><img src=\"balance/{}.png\"><figcaption>{}: &Delta;E00 "
                "{:.2f}</figcaption></figure>",
                names[m], captions[m], e);
            example4[names[m]] = e;
        }
        html += "</div>\n";
        report["compression_example"] = example4;
    }

    const std::string lemonPath = ctx.samples->pathOf("lemon.png");
    // Recolouring suggestions and stylization.
    const std::string applePath = ctx.samples->pathOf("apple_red.png");
    if (!applePath.empty() && !lemonPath.empty()) {
        const ChromaCoordinates coords(fruit);
        const oiio::LoadedImage apple = oiio::readImage(applePath);
        const ChromaLayers l = analyseChroma(apple.image, coords, ctx.threads);
        std::vector<float> weight(size_t(apple.image.pixelCount()));
        for (size_t i = 0; i < weight.size(); ++i) weight[i] = apple.image.data()[4 * i + 3];
        std::vector<Image> tiles;
        std::vector<SheetTile> sheet = {{apple.image, std::nullopt}};
        const std::vector<double> targets = galleryPositions(8);
        for (double t : targets) {
            tiles.push_back(withColourOf(
                apple.image, recolour(l, coords, regionMoves(l, weight, t), ctx.threads)));
        }
        for (size_t k = 0; k < tiles.size(); ++k)
            sheet.push_back({tiles[k], fruit.evaluateLinear(targets[k])});
        oiio::writeImage(dir + "/suggestions.png", contactSheet(sheet, 9));
        const oiio::LoadedImage lemon = oiio::readImage(lemonPath);
        const ChromaLayers ll = analyseChroma(lemon.image, coords, ctx.threads);
        const Segments seg = segmentByPosition(ll, alphaMask(lemon.image), 3);
        std::vector<SheetTile> styled = {{lemon.image, std::nullopt}};
        std::vector<Image> variants;
        for (uint64_t seed = 1; seed <= 3; ++seed) {
            variants.push_back(withColourOf(
                lemon.image,
                recolour(ll, coords, stylizeMoves(ll, seg.labels, seg.count, seed), ctx.threads)));
        }
        for (const Image& v : variants) styled.push_back({v, std::nullopt});
        oiio::writeImage(dir + "/stylized.png", contactSheet(styled, 4));
        html +=
            "<h3>Recolouring suggestions and stylization</h3>\n<p>The apple at 8 equally spaced "
            "positions of the fruit "
            "manifold (<code>appear suggest</code>): one similarity of the chroma plane moves its "
            "typical colour to the "
            "manifold colour shown under each tile; lightness, shading and texture are the "
            "photograph's own. Below, "
            "<code>appear stylize</code> on the lemon with 3 position bins as segments and seeds "
            "1, 2, 3.</p>\n"
            "<figure class=big><img src=\"balance/suggestions.png\" "
            "style=\"max-width:100%;max-height:none\"></figure>\n"
            "<figure class=big><img src=\"balance/stylized.png\" "
            "style=\"max-width:100%;max-height:none\"></figure>\n";
        report["suggestions"] = {{"image", "apple_red.png"},
                                 {"region_position", medianPosition(l, weight)},
                                 {"targets", targets}};
        report["stylization"] = {{"image", "lemon.png"}, {"segments", seg.count}};
    }
    report["seconds"] = timer.seconds();
    ctx.report["balance"] = report;
    if (ctx.progress) ctx.progress(1.0, "balance: done");
    return html;
}

}  // namespace appear::cli
