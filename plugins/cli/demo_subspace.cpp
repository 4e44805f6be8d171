// The demo's section for shape and colour subspaces (issue 6, thesis ch. 6): a class built from
// the samples' fish (one held out as the query), its alignment sheet and variance table, an edit
// by strokes and one by a move next to the common approaches, suggestions, and the ground-truth
// and accuracy-vs-time figures of the alignment sweep.

#include <algorithm>
#include <filesystem>

#include <fmt/core.h>

#include <appear/oiio/image_io.h>
#include <appear/subspace/baselines.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/image_edit.h>
#include <appear/subspace/instance.h>
#include <appear/subspace/query_alignment.h>
#include <appear/subspace/subspace.h>
#include <appear/subspace/subspace_render.h>
#include <appear/subspace/suggest.h>
#include <appear/subspace/transfer.h>
#include <appear/util/timer.h>

#include "alignment_sheet.h"
#include "contact_sheet.h"
#include "demo_sections.h"
#include "graph_picture.h"
#include "html_report.h"
#include "text_output.h"

namespace appear::cli {
namespace {

namespace fs = std::filesystem;

std::string figure(const std::string& src, const std::string& caption) {
    return "<figure class=big><img src=\"" + htmlEscape(src) + "\"><figcaption>" + caption +
           "</figcaption></figure>";
}

struct Shown {
    std::string name;  // file name in the section's folder
    ConstImageView image;
    std::string caption;
};

// Writes each picture into the section's folder and returns them as a row of figures.
std::string shownRow(const std::string& dir, const std::vector<Shown>& pictures) {
    std::string html = "<div class=thumbs>";
    for (const Shown& p : pictures) {
        oiio::writeImage(dir + "/" + p.name, p.image);
        html += figure("subspace/" + p.name, p.caption);
    }
    return html + "</div>\n";
}

}  // namespace

std::string subspaceSection(DemoContext& ctx) {
    if (!ctx.samples) return "";
    const std::string fishDir = ctx.samples->folderOf("stamps/animals/fish/");
    if (fishDir.empty()) return "";
    std::vector<fs::path> files;
    // The folder also holds a lobster, a seahorse and a shrimp: not fish in one pose, which the
    // method assumes (the thesis removed such outliers from its classes by hand too).
    for (const auto& e : fs::directory_iterator(fishDir)) {
        const std::string stem = e.path().stem().string();
        if (e.path().extension() == ".png" && stem != "lobster" && stem != "seahorse" &&
            stem != "shrimp")
            files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.size() < 4) return "";
    const std::string dir = ctx.outDir + "/subspace";
    makeOutputFolder(dir);
    if (ctx.progress) ctx.progress(0.0, "subspace: aligning the fish");
    // The query is held out of the class.
    const auto queryIt = std::find_if(files.begin(), files.end(),
                                      [](const fs::path& p) { return p.stem() == "stripedfish"; });
    const fs::path queryPath = queryIt != files.end() ? *queryIt : files.back();
    std::vector<std::string> names;
    std::vector<Image> canvases, labs;
    for (const fs::path& f : files) {
        if (f == queryPath) continue;
        canvases.push_back(
            toCanvas(oiio::readImage(f.string()).image.view(), CanvasParams{}, ctx.threads));
        labs.push_back(canvasLab(canvases.back().view(), CanvasParams{}, ctx.threads));
        names.push_back(f.stem().string());
    }
    Timer timer;
    const CollectionAlignment al = alignCollection(labs, CollectionParams{}, ctx.threads);
    const float white[3] = {1, 1, 1};
    const Subspace s = buildSubspace(canvases, al, SubspaceParams{}, white, ctx.threads);
    const double buildSeconds = timer.seconds();
    nlohmann::json report;
    report["class"] = names;
    report["reference"] = names[size_t(al.graph.reference)];
    report["build_seconds"] = buildSeconds;
    std::string html = fmt::format(
        "<h2>Shape and colour subspaces (thesis ch. 6)</h2>\n<p>{} photographs of the samples' "
        "<code>animals/fish</code> "
        "(fish only: the lobster, seahorse and shrimp left out; the stripedfish held out as the "
        "query) aligned automatically: min-pooled image distances, the alignment graph, "
        "pairwise alignments along its shortest-path tree (patch search, curvature and agreement "
        "confidence, "
        "confidence-guided blur, locally rigid regularisation), then a PCA of colour and "
        "deformation at 32&times;32 "
        "(<code>appear subspace build</code>). Built in {:.1f} s on this machine; reference: "
        "{}.</p>\n",
        names.size(), buildSeconds, htmlEscape(names[size_t(al.graph.reference)]));
    oiio::writeImage(dir + "/alignment.png", alignmentSheet(canvases, al, 2, ctx.threads).view());
    html +=
        "<p>Alignments (like Fig. 6.12): per image, the input, the reference in its shape "
        "(forward), the input in the "
        "reference's shape (backward) over a strip coloured by SSIM (dark: close to the "
        "reference).</p>\n"
        "<figure class=big><img src=\"subspace/alignment.png\" "
        "style=\"max-width:100%;max-height:none\"></figure>\n";
    oiio::writeImage(dir + "/graph.png",
                     alignmentGraphPicture(canvases, al, 96, ctx.threads).view());
    html +=
        "<p>The alignment graph's shortest-path tree (<code>appear subspace inspect "
        "--out-dir</code>): the reference at the top, "
        "each fish joined to the one it was aligned to, thicker for a closer pair, framed in its "
        "SSIM colour.</p>\n"
        "<figure class=big><img src=\"subspace/graph.png\" "
        "style=\"max-width:100%;max-height:none\"></figure>\n";
    html += "<table><tr><th>m</th><th>colour</th><th>deformation</th></tr>\n";
    for (int m : {1, 2, 5, 10}) {
        const VarianceExplained v = varianceExplained(s, m);
        html += fmt::format("<tr><td>{}</td><td>{:.1f}%</td><td>{:.1f}%</td></tr>\n", m,
                            100 * v.colour, 100 * v.deformation);
        report["variance_explained"].push_back(
            {{"m", m}, {"colour", v.colour}, {"deformation", v.deformation}});
    }
    html += fmt::format(
        "</table>\n<p>Variance explained by the first m of {} basis vectors (a class of {} has at "
        "most {}; "
        "the thesis's 87/97/99% and 72/85/93% are for classes of 29 to 72 photographs).</p>\n",
        s.size(), names.size(), names.size() - 1);

    // Edits of the held-out query, next to the common approaches.
    if (ctx.progress) ctx.progress(0.5, "subspace: edits and suggestions");
    const oiio::LoadedImage q = oiio::readImage(queryPath.string());
    const Image query = asRgba(q.image.view());
    const Image queryCanvas = toCanvas(query.view(), s.canvasParams(), ctx.threads);
    const TrainingSet training{canvases, al};
    const QueryAlignment queryAlignment =
        alignQuery(s, &training, queryCanvas, CollectionParams{}, ctx.threads);
    const Flow& toQuery = queryAlignment.toQuery;
    std::vector<std::string> route;
    for (int i : queryAlignment.path) route.push_back(names[size_t(i)]);
    report["query_alignment_path"] = route;
    const int w = query.width(), h = query.height();
    // A red stroke across the middle of the body; a move lifting the tail a little.
    Image strokes(w, h, 4, 0.0f);
    for (int y = h * 2 / 5; y < h * 3 / 5; ++y)
        for (int x = w * 3 / 10; x < w * 6 / 10; ++x)
            strokes.at(x, y, 0) = 0.9f, strokes.at(x, y, 1) = 0.12f, strokes.at(x, y, 2) = 0.05f,
                             strokes.at(x, y, 3) = 1;
    const PointMove moveInQuery{0.08 * w, 0.45 * h, 0.08 * w, 0.30 * h};
    const PreparedQuery prepared = prepareQuery(s, queryCanvas, toQuery, ctx.threads);
    const EditTarget strokeTarget =
        editTarget(s, prepared, toCanvas(strokes.view(), s.canvasParams(), ctx.threads), {},
                   EditParams{}, ctx.threads);
    const EditTarget moveTarget =
        editTarget(s, prepared, Image(), movesOnCanvas({moveInQuery}, w, h, s.canvasSize),
                   EditParams{}, ctx.threads);
    TransferParams colourOnly, shapeOnly;
    colourOnly.applyShape = false, shapeOnly.applyColour = false;
    const Image byStrokes = transferToImage(
        s, query.view(), toQuery, reconstruct(s, solveEdit(s, strokeTarget, EditParams{})),
        colourOnly, ctx.threads);
    const Image byMove = transferToImage(s, query.view(), toQuery,
                                         reconstruct(s, solveEdit(s, moveTarget, EditParams{})),
                                         shapeOnly, ctx.threads);
    const Image commonColour =
        propagateStrokes(query.view(), strokes.view(), StrokePropagationParams{}, ctx.threads);
    const Image commonShape =
        warpRgbaByFlow(query.view(), rigidMlsFlow(w, h, {moveInQuery}, ctx.threads), ctx.threads);
    html +=
        "<h3>Edits of a new fish</h3>\n<p>Colour: a red stroke; the subspace edit (colour applied, "
        "shape kept) against "
        "the common approach, an edge-aware spread of the stroke by the domain transform (Gastal "
        "&amp; Oliveira 2011). "
        "Shape: one move lifting the tail; the subspace edit (shape applied) against a rigid MLS "
        "deformation (Schaefer "
        "et al. 2006) with the same move (<code>appear subspace edit --baseline</code>).</p>\n" +
        shownRow(dir, {{"query.png", query.view(), "query"},
                       {"strokes.png", strokes.view(), "stroke"},
                       {"edit-strokes.png", byStrokes.view(), "subspace edit"},
                       {"common-strokes.png", commonColour.view(), "domain transform"},
                       {"edit-move.png", byMove.view(), "subspace edit, tail lifted"},
                       {"common-move.png", commonShape.view(), "rigid MLS"}});
    std::string routeText;
    for (const std::string& r : route)
        routeText += (routeText.empty() ? "" : " &rarr; ") + htmlEscape(r);
    html +=
        "<p>The new fish joined the class's graph; its shortest path to the reference: query "
        "&rarr; " +
        routeText +
        ". It was aligned pairwise to the first image on it only, then along that image's stored "
        "flow (the .subspace file "
        "keeps the class's canvases and flows).</p>\n";

    // Suggestions for the query.
    const std::vector<float> x =
        solveEdit(s, editTarget(s, prepared, Image(), {}, EditParams{}, ctx.threads), EditParams{});
    std::vector<Image> ideas;
    for (const Suggestion& sg : suggest(s, x))
        ideas.push_back(transferToImage(s, query.view(), toQuery, reconstruct(s, sg.coordinates),
                                        TransferParams{}, ctx.threads));
    std::vector<SheetTile> tiles = {{query.view(), std::nullopt}};
    for (const Image& i : ideas) tiles.push_back({i.view(), std::nullopt});
    oiio::writeImage(dir + "/suggestions.png", contactSheet(tiles, 5).view());
    report["suggestions"] = ideas.size();
    html += fmt::format(
        "<p>{} suggestions (colour and shape) along the fewest directions covering 70% of the "
        "variance, on "
        "the sphere of the most extreme training fish (<code>appear subspace suggest</code>):</p>\n"
        "<figure class=big><img src=\"subspace/suggestions.png\" "
        "style=\"max-width:100%;max-height:none\"></figure>\n",
        ideas.size());

    // A complex image (thesis §6.3.3): the query and the seahorse on a sea of a gradient; the query
    // marked by its mask, recoloured in place, and cloned beside itself with a suggested new shape.
    {
        const int W = 4 * w, H = 2 * h;
        Image sea(W, H, 3);
        for (int y = 0; y < H; ++y)
            for (int px = 0; px < W; ++px) {
                const float t = float(y) / float(H);
                sea.at(px, y, 0) = 0.08f + 0.1f * (1 - t), sea.at(px, y, 1) = 0.2f + 0.3f * (1 - t),
                              sea.at(px, y, 2) = 0.35f + 0.4f * (1 - t);
            }
        const int qx = w / 4, qy = h / 2;
        std::vector<float> mask(size_t(W) * size_t(H), 0.0f);
        Image photo = pasteInstance(sea.view(), {}, PixelBox{0, 0, w, h}, query, PasteMode::Clone,
                                    qx, qy, ctx.threads);
        const std::string seahorse = fishDir + "/seahorse.png";
        if (fs::exists(seahorse)) {
            const Image horse = asRgba(oiio::readImage(seahorse).image.view());
            const int hx = W - horse.width() - w / 8, hy = std::max(0, H - horse.height() - h / 8);
            if (hx >= 0 && horse.height() <= H)
                photo =
                    pasteInstance(photo.view(), {}, PixelBox{0, 0, horse.width(), horse.height()},
                                  horse, PasteMode::Clone, hx, hy, ctx.threads);
        }
        for (int y = 0; y < h; ++y)
            for (int px = 0; px < w; ++px)
                mask[size_t(qy + y) * size_t(W) + size_t(qx + px)] = query.at(px, y, 3);
        // The stroke moved with the fish into the photograph.
        ImageEdit recolour;
        recolour.strokes = Image(W, H, 4, 0.0f);
        for (int y = 0; y < h; ++y)
            for (int px = 0; px < w; ++px)
                for (int k = 0; k < 4; ++k)
                    recolour.strokes.at(qx + px, qy + y, k) = strokes.at(px, y, k);
        recolour.transfer = colourOnly;
        const InstanceCut cut = cutOut(photo.view(), mask, recolour);
        const ImageEditResult inPlace =
            editImage(s, &training, cut.instance.view(), cut.edit, CollectionParams{}, ctx.threads);
        const Image recoloured = placeEdited(photo.view(), mask, cut, inPlace.edited,
                                             PasteMode::InPlace, 0, 0, ctx.threads);
        const ImageSuggestions shapes =
            suggestForImage(s, &training, cut.instance.view(), SuggestionParams{}, shapeOnly,
                            CollectionParams{}, ctx.threads);
        Image cloned = photo;
        if (!shapes.pictures.empty())
            cloned = placeEdited(photo.view(), mask, cut, shapes.pictures[0], PasteMode::Clone,
                                 w + w / 4, -h / 3, ctx.threads);
        Image maskImage(W, H, 1);
        maskImage.values() = mask;
        html +=
            "<h3>An instance in a larger image (thesis &sect;6.3.3)</h3>\n<p>The new fish marked "
            "by a mask in a larger image "
            "(here composed on a gradient with the seahorse), recoloured in place by the same "
            "stroke, and cloned beside itself "
            "with the first shape suggestion (<code>appear subspace edit PHOTO --mask MASK</code>, "
            "<code>--clone DX,DY</code>). "
            "Pixels away from the instance are untouched.</p>\n" +
            shownRow(dir, {{"photo.png", photo.view(), "photograph"},
                           {"photo-mask.png", maskImage.view(), "mask"},
                           {"photo-recoloured.png", recoloured.view(), "recoloured in place"},
                           {"photo-clone.png", cloned.view(), "clone, new shape"}});
    }

    // The sweep's figures, when scripts/bench has run.
    const std::string gt =
        ctx.benchDir.empty() ? "" : csvTable(ctx.benchDir + "/alignment_ground_truth.csv");
    const std::string qa =
        ctx.benchDir.empty() ? "" : csvTable(ctx.benchDir + "/query_alignment.csv");
    if (gt.empty()) {
        html +=
            "<p>The alignment ground truth and accuracy-vs-time figures appear here after "
            "<code>scripts/bench</code>.</p>\n";
    } else {
        html +=
            "<h3>Alignment against known flows</h3>\n<p>Families of deformed and recoloured "
            "versions of one photograph per "
            "class, so the true flow is known (<code>appear_sweep_alignment</code>): mean "
            "end-point error (pixels) over the "
            "reference's object, success = mean error under 1% of the canvas; hops = mean path "
            "length in the graph; "
            "d(nb), d(end) = image distances of neighbours and of the family's ends "
            "(&Delta;E).</p>\n" +
            gt +
            "<p>Accuracy against time of one pairwise alignment (levels, search window, patch, "
            "refine radius): "
            "<a href=\"bench/alignment_sweep.png\">alignment_sweep.png</a>, <a "
            "href=\"bench/alignment_sweep.csv\">CSV</a>; a "
            "class built end to end: </p>\n" +
            csvTable(ctx.benchDir + "/subspace_build.csv");
        if (!qa.empty())
            html +=
                "<p>A new image aligned to the class: the family's two ends held out as queries, "
                "aligned directly to the "
                "reference, through the graph, and through the graph as the .subspace file keeps "
                "it (8-bit canvases, flows "
                "on 64&sup2;); end-point error against the true flow:</p>\n" +
                qa;
    }
    ctx.report["subspace"] = report;
    if (ctx.progress) ctx.progress(1.0, "subspace: done");
    return html;
}

}  // namespace appear::cli
