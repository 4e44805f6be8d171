// appear subspace build | inspect: shape and colour subspaces of an image class (thesis ch. 6).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/output_guard.h>
#include <appear/files/subspace_file.h>
#include <appear/oiio/image_io.h>
#include <appear/subspace/baselines.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/subspace.h>
#include <appear/subspace/subspace_render.h>
#include <appear/subspace/suggest.h>
#include <appear/subspace/transfer.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

#include "alignment_sheet.h"
#include "batch.h"
#include "contact_sheet.h"
#include "input_list.h"
#include "progress_bar.h"
#include "text_output.h"
#include "verbs.h"

namespace appear::cli {
namespace {

struct BuildOptions {
    std::vector<std::string> inputs;
    std::string out, sheet;
    int size = 256, threads = 0;
    SubspaceParams subspace;
    CollectionParams alignment;
    bool json = false;
};

int runBuild(const BuildOptions& o) {
    if (std::filesystem::path(o.out).extension() != ".subspace") throw InputError(o.out + ": the output must end in .subspace");
    if (!o.sheet.empty() && !oiio::canWriteFormat(o.sheet)) throw InputError(o.sheet + ": no image writer for this extension");
    const std::vector<std::string> inputs = expandInputs(o.inputs);
    files::requireNotAnInput(o.out, inputs, false);
    if (!o.sheet.empty()) files::requireNotAnInput(o.sheet, inputs, false);
    o.subspace.validate(), o.alignment.validate();
    CanvasParams canvas;
    canvas.size = o.size;
    std::vector<Image> canvases, labs;
    for (const std::string& path : inputs) {
        canvases.push_back(toCanvas(oiio::readImage(path).image.view(), canvas, o.threads));
        labs.push_back(canvasLab(canvases.back().view(), canvas, o.threads));
        if (!o.json) fmt::print(stderr, "read {} ({} of {})\n", path, canvases.size(), inputs.size());
    }
    Timer timer;
    const CollectionAlignment al = alignCollection(labs, o.alignment, o.threads, o.json ? ProgressCallback{} : terminalProgress());
    const Subspace s = buildSubspace(canvases, al, o.subspace, canvas.background, o.threads);
    const double seconds = timer.seconds();
    files::SubspaceFile file;
    file.subspace = s;
    file.record.images = inputs, file.record.kept = al.kept, file.record.ssim = al.ssim;
    file.record.reference = al.graph.reference, file.record.alignment = o.alignment.toString();
    if (!o.sheet.empty()) oiio::writeImage(o.sheet, alignmentSheet(canvases, al, 1, o.threads).view());
    files::writeSubspaceFile(o.out, file);
    const VarianceExplained v10 = varianceExplained(s, 10), v20 = varianceExplained(s, 20), v30 = varianceExplained(s, 30);
    size_t kept = 0;
    for (bool k : al.kept) kept += k;
    if (o.json) {
        nlohmann::json images = nlohmann::json::array();
        for (size_t i = 0; i < inputs.size(); ++i)
            images.push_back({{"path", inputs[i]}, {"ssim", al.ssim[i]}, {"kept", bool(al.kept[i])}, {"reference", int(i) == al.graph.reference}});
        auto ve = [](const VarianceExplained& v) { return nlohmann::json{{"total", v.total}, {"colour", v.colour}, {"deformation", v.deformation}}; };
        fmt::print("{}\n", nlohmann::json({{"output", o.out}, {"images", images}, {"kept", kept}, {"basis_vectors", s.size()},
                                           {"variance_explained", {{"m10", ve(v10)}, {"m20", ve(v20)}, {"m30", ve(v30)}}},
                                           {"seconds", seconds}})
                               .dump(2));
    } else {
        for (size_t i = 0; i < inputs.size(); ++i)
            if (!al.kept[i]) fmt::print("left out (SSIM {:.2f} < {:.2f}): {}\n", al.ssim[i], o.alignment.minSsim, inputs[i]);
        fmt::print("{}: {} of {} images, reference {}, {} basis vectors, {:.1f} s\n", o.out, kept, inputs.size(),
                   inputs[size_t(al.graph.reference)], s.size(), seconds);
        fmt::print("variance explained (colour / deformation): m=10 {:.0f}% / {:.0f}%, m=20 {:.0f}% / {:.0f}%, m=30 {:.0f}% / {:.0f}%\n",
                   100 * v10.colour, 100 * v10.deformation, 100 * v20.colour, 100 * v20.deformation, 100 * v30.colour, 100 * v30.deformation);
    }
    return 0;
}

struct InspectOptions {
    std::string file, outDir;
    int directions = 6;
    bool json = false;
};

int runInspect(const InspectOptions& o) {
    const files::SubspaceFile f = files::readSubspaceFile(o.file);
    const Subspace& s = f.subspace;
    std::vector<std::string> written;
    if (!o.outDir.empty()) {
        makeOutputFolder(o.outDir);
        const std::string mean = (std::filesystem::path(o.outDir) / "mean.png").string();
        oiio::writeImage(mean, renderVector(s, s.mean).view());
        written.push_back(mean);
        // One row per direction: -2σ, the mean, +2σ.
        std::vector<Image> pictures;
        const int rows = std::min(o.directions, s.size());
        for (int j = 0; j < rows; ++j)
            for (double k : {-2.0, 0.0, 2.0}) pictures.push_back(renderVector(s, k == 0 ? s.mean : alongBasis(s, j, k)));
        if (rows > 0) {
            std::vector<SheetTile> tiles;
            for (const Image& p : pictures) tiles.push_back({p.view(), std::nullopt});
            const std::string basis = (std::filesystem::path(o.outDir) / "basis.png").string();
            oiio::writeImage(basis, contactSheet(tiles, 3).view());
            written.push_back(basis);
        }
    }
    std::vector<int> ms;
    for (int m : {1, 2, 5, 10, 20, 30})
        if (m <= s.size() || m == 1) ms.push_back(m);
    if (o.json) {
        nlohmann::json table = nlohmann::json::array();
        for (int m : ms) {
            const VarianceExplained v = varianceExplained(s, m);
            table.push_back({{"m", m}, {"total", v.total}, {"colour", v.colour}, {"deformation", v.deformation}});
        }
        fmt::print("{}\n", nlohmann::json({{"file", o.file}, {"resolution", s.resolution}, {"colour_weight", s.colourWeight},
                                           {"basis_vectors", s.size()}, {"eigenvalues", s.eigenvalues}, {"variance_explained", table},
                                           {"images", f.record.images}, {"kept", f.record.kept}, {"ssim", f.record.ssim},
                                           {"reference", f.record.reference}, {"alignment", f.record.alignment}, {"written", written}})
                               .dump(2));
        return 0;
    }
    fmt::print("{}: {}x{} resolution, colour weight {}, {} basis vectors from {} images (reference {})\n", o.file, s.resolution,
               s.resolution, s.colourWeight, s.size(), s.coordinates.size(),
               f.record.images.empty() ? std::string("?") : f.record.images[size_t(f.record.reference)]);
    fmt::print("{:>4} {:>8} {:>8} {:>12}\n", "m", "total", "colour", "deformation");
    for (int m : ms) {
        const VarianceExplained v = varianceExplained(s, m);
        fmt::print("{:>4} {:>7.1f}% {:>7.1f}% {:>11.1f}%\n", m, 100 * v.total, 100 * v.colour, 100 * v.deformation);
    }
    for (const std::string& w : written) fmt::print("wrote {}\n", w);
    return 0;
}

TransferParams transferFor(const std::string& what) {
    TransferParams tp;
    if (what == "colour") tp.applyShape = false;
    else if (what == "shape") tp.applyColour = false;
    else if (what != "both") throw InputError("--what '" + what + "': expected colour, shape or both");
    return tp;
}

struct SuggestOptions {
    BatchOptions batch;
    std::string subspace, what = "both";
    SuggestionParams params;
};

int runSuggest(const SuggestOptions& o) {
    const TransferParams tp = transferFor(o.what);
    o.params.validate();
    const files::SubspaceFile file = files::readSubspaceFile(o.subspace);
    const Subspace& s = file.subspace;
    const int threads = o.batch.threadsPerJob();
    return runBatch("subspace suggest", o.batch, ".png", [&](const std::string& in, const std::string& out) {
        const oiio::LoadedImage img = oiio::readImage(in);
        const Image canvas = toCanvas(img.image.view(), s.canvasParams(), threads);
        const Flow toQuery = alignQuery(s, canvas, PairwiseParams{}, threads);
        // The query's own coordinates: its projection, no strokes, no moves.
        const std::vector<float> x = solveEdit(s, editTarget(s, canvas, toQuery, Image(), {}, EditParams{}, threads), EditParams{});
        const std::vector<Suggestion> suggestions = suggest(s, x, o.params);
        std::vector<Image> pictures;
        for (const Suggestion& sg : suggestions) pictures.push_back(transferToImage(s, img.image.view(), toQuery, reconstruct(s, sg.coordinates), tp, threads));
        std::vector<SheetTile> tiles = {{img.image.view(), std::nullopt}};
        for (const Image& p : pictures) tiles.push_back({p.view(), std::nullopt});
        oiio::writeImage(out, contactSheet(tiles, int(std::min<size_t>(tiles.size(), 5))).view());
        BatchResult r;
        r.row["suggestions"] = suggestions.size();
        r.row["directions"] = suggestionDirections(s, o.params.varianceShare);
        nlohmann::json steps = nlohmann::json::array();
        for (const Suggestion& sg : suggestions) steps.push_back({{"direction", sg.direction}, {"step_sigma", sg.step}});
        r.row["steps"] = steps;
        r.summary = fmt::format("{} suggestions along {} directions ({})", suggestions.size(), r.row["directions"].get<int>(), o.what);
        return r;
    });
}

struct EditOptions {
    std::string query, subspace, strokes, out, guidance, baseline;
    std::vector<std::string> moves;  // "FX,FY:TX,TY" in query pixels
    EditParams edit;
    bool shapeOnly = false, colourOnly = false, json = false;
    int threads = 0;
};

PointMove parseMove(const std::string& text) {
    PointMove m;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf:%lf,%lf%c", &m.fromX, &m.fromY, &m.toX, &m.toY, &tail) != 4)
        throw InputError("--move '" + text + "': expected FX,FY:TX,TY in the query's pixels, e.g. 120,80:130,60");
    return m;
}

int runEdit(const EditOptions& o) {
    if (!oiio::canWriteFormat(o.out)) throw InputError(o.out + ": no image writer for this extension");
    std::vector<std::string> inputs = {o.query, o.subspace};
    if (!o.strokes.empty()) inputs.push_back(o.strokes);
    files::requireNotAnInput(o.out, inputs, false);
    if (!o.guidance.empty()) files::requireNotAnInput(o.guidance, inputs, false);
    if (!o.baseline.empty()) files::requireNotAnInput(o.baseline, inputs, false);
    if (o.shapeOnly && o.colourOnly) throw InputError("--shape-only and --colour-only exclude each other");
    std::vector<PointMove> moves;
    for (const std::string& m : o.moves) moves.push_back(parseMove(m));
    const files::SubspaceFile file = files::readSubspaceFile(o.subspace);
    const Subspace& s = file.subspace;
    const oiio::LoadedImage q = oiio::readImage(o.query);
    const int w = q.image.width(), h = q.image.height();
    Image strokes;
    if (!o.strokes.empty()) {
        const oiio::LoadedImage st = oiio::readImage(o.strokes);
        if (st.image.width() != w || st.image.height() != h)
            throw InputError(o.strokes + ": the strokes are " + std::to_string(st.image.width()) + "x" + std::to_string(st.image.height()) +
                             " but the query is " + std::to_string(w) + "x" + std::to_string(h));
        if (!st.hasAlpha) throw InputError(o.strokes + ": the strokes need an alpha channel (transparent where there is no stroke)");
        strokes = st.image;
    }
    const Image queryCanvas = toCanvas(q.image.view(), s.canvasParams(), o.threads);
    Timer timer;
    const Flow toQuery = alignQuery(s, queryCanvas, PairwiseParams{}, o.threads);
    const double alignSeconds = timer.seconds();
    Timer solveTimer;
    const EditTarget target = editTarget(s, queryCanvas, toQuery, strokes.empty() ? Image() : toCanvas(strokes.view(), s.canvasParams(), o.threads),
                                         movesOnCanvas(moves, w, h, s.canvasSize), o.edit, o.threads);
    const std::vector<float> x = solveEdit(s, target, o.edit);
    const std::vector<float> guidance = reconstruct(s, x);
    const double solveSeconds = solveTimer.seconds();
    Timer transferTimer;
    TransferParams tp;
    tp.applyShape = !o.colourOnly, tp.applyColour = !o.shapeOnly;
    const Image cropped = transferToImage(s, q.image.view(), toQuery, guidance, tp, o.threads);
    const double transferSeconds = transferTimer.seconds();
    if (!o.baseline.empty()) {
        // The common approach on the same input: strokes spread edge-aware (domain transform),
        // then the moves as a rigid MLS deformation, at the query's resolution.
        Image common = asRgba(q.image.view());
        if (!strokes.empty()) common = propagateStrokes(common.view(), strokes.view(), StrokePropagationParams{}, o.threads);
        if (!moves.empty()) common = warpByFlow(common.view(), rigidMlsFlow(w, h, moves, o.threads), o.threads);
        oiio::writeImage(o.baseline, common.view());
    }
    if (!o.guidance.empty()) oiio::writeImage(o.guidance, renderVector(s, guidance, o.threads).view());
    oiio::writeImage(o.out, cropped.view());  // RGBA: the query's alpha, moved with its shape
    if (o.json) {
        fmt::print("{}\n", nlohmann::json({{"output", o.out}, {"coordinates", x}, {"moves", moves.size()}, {"strokes", !o.strokes.empty()},
                                           {"seconds", {{"align", alignSeconds}, {"solve", solveSeconds}, {"transfer", transferSeconds}}}})
                               .dump(2));
    } else {
        fmt::print("{}: edited within {} ({} basis vectors; align {:.2f} s, solve {:.1f} ms, transfer {:.2f} s)\n", o.out, o.subspace,
                   s.size(), alignSeconds, 1000 * solveSeconds, transferSeconds);
    }
    return 0;
}

}  // namespace

void addSubspaceVerb(CLI::App& app, ExitCode& exit) {
    auto* verb = app.add_subcommand("subspace", "Shape and colour subspaces of an image class (build, inspect)");
    verb->require_subcommand(1);
    {
        auto o = std::make_shared<BuildOptions>();
        auto* cmd = verb->add_subcommand("build", "Align a class's images automatically and learn its subspace of colour and shape");
        cmd->add_option("inputs", o->inputs, "Images of one class (files, folders, @lists), centred on a plain or transparent background")
            ->required();
        cmd->add_option("-o,--output", o->out, "Subspace to write (.subspace)")->required();
        cmd->add_option("--sheet", o->sheet, "Also write the alignments as a contact sheet (input, reference in its shape, input in the reference's shape over an SSIM strip)");
        cmd->add_option("--size", o->size, "Working canvas, pixels per side")->capture_default_str()->check(CLI::Range(32, 1024));
        cmd->add_option("--resolution", o->subspace.resolution, "Subspace resolution per side")->capture_default_str();
        cmd->add_option("--colour-weight", o->subspace.colourWeight, "α: 1 colour only, 0 shape only")->capture_default_str();
        cmd->add_option("--basis", o->subspace.basisVectors, "Basis vectors kept (m)")->capture_default_str();
        cmd->add_option("--min-ssim", o->alignment.minSsim, "Leave out images whose alignment SSIM is below this")->capture_default_str();
        cmd->add_option("--levels", o->alignment.pair.levels, "Coarse-to-fine levels of the pairwise search (1: exhaustive)")->capture_default_str();
        cmd->add_option("--search-radius", o->alignment.pair.searchRadius, "Search window half-size, fraction of the canvas")->capture_default_str();
        cmd->add_option("--threads", o->threads, "Threads (0: all cores)")->capture_default_str();
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        cmd->footer("Examples:\n"
                    "  appear subspace build fish/ -o fish.subspace --sheet fish-alignment.png\n"
                    "  appear subspace build @pears.txt -o pears-colour.subspace --colour-weight 1 --json");
        cmd->callback([o, &exit] { exit.value = runBuild(*o); });
    }
    {
        auto o = std::make_shared<EditOptions>();
        auto* cmd = verb->add_subcommand("edit", "Edit a new image of the class by colour strokes and point moves, kept plausible by the subspace");
        cmd->add_option("query", o->query, "Image to edit (an instance of the class; alpha is used when present)")->required();
        cmd->add_option("--subspace", o->subspace, "The class's subspace (.subspace)")->required();
        cmd->add_option("--strokes", o->strokes, "Colour strokes: an RGBA image of the query's size, opaque where painted");
        cmd->add_option("--move", o->moves, "FX,FY:TX,TY: the point (FX, FY) of the query should go to (TX, TY), in its pixels (repeat)");
        cmd->add_option("--mu", o->edit.prior, "Weight of the prior μ (0: data only)")->capture_default_str();
        cmd->add_option("--stroke-weight", o->edit.strokeWeight, "Weight of stroke pixels against the rest")->capture_default_str();
        cmd->add_flag("--colourise", o->edit.colourise, "Only the strokes constrain colour (colourising a grey image)");
        cmd->add_flag("--shape-only", o->shapeOnly, "Apply only the edit's shape (keep the query's colours)");
        cmd->add_flag("--colour-only", o->colourOnly, "Apply only the edit's colour (keep the query's shape)");
        cmd->add_option("--guidance", o->guidance, "Also write the subspace's guidance (the plausible instance it found)");
        cmd->add_option("--baseline", o->baseline, "Also write the common approach for comparison: strokes spread edge-aware (domain transform), moves as a rigid MLS deformation");
        cmd->add_option("-o,--output", o->out, "Edited image")->required();
        cmd->add_option("--threads", o->threads, "Threads (0: all cores)")->capture_default_str();
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        cmd->footer("Examples:\n"
                    "  appear subspace edit pear.png --subspace pears.subspace --strokes red-spot.png -o pear-red.png\n"
                    "  appear subspace edit fish.png --subspace fish.subspace --move 200,90:210,60 --shape-only -o fish-bent.png");
        cmd->callback([o, &exit] { exit.value = runEdit(*o); });
    }
    {
        auto o = std::make_shared<SuggestOptions>();
        auto* cmd = verb->add_subcommand("suggest", "Suggest plausible alternatives of images of the class along its main directions (a gallery per image)");
        addBatchOptions(cmd, o->batch);
        cmd->add_option("--subspace", o->subspace, "The class's subspace (.subspace)")->required();
        cmd->add_option("--what", o->what, "What the suggestions change: colour, shape or both")->capture_default_str();
        cmd->add_option("--share", o->params.varianceShare, "Directions: the fewest covering this share of the variance")->capture_default_str();
        cmd->add_option("--radius-scale", o->params.radiusScale, "Sphere radius, relative to the most extreme training image")->capture_default_str();
        cmd->footer("Examples:\n"
                    "  appear subspace suggest fish.png --subspace fish.subspace -o fish-ideas.png\n"
                    "  appear subspace suggest photos/ --subspace pears.subspace --what colour --out-dir ideas --jobs 2");
        cmd->callback([o, &exit] { exit.value = runSuggest(*o); });
    }
    {
        auto o = std::make_shared<InspectOptions>();
        auto* cmd = verb->add_subcommand("inspect", "Show a subspace: variance explained, and its mean and principal directions as pictures");
        cmd->add_option("file", o->file, "Subspace (.subspace)")->required();
        cmd->add_option("--out-dir", o->outDir, "Write mean.png and basis.png (rows: directions at -2σ, mean, +2σ) here");
        cmd->add_option("--directions", o->directions, "Directions in basis.png")->capture_default_str()->check(CLI::Range(1, 50));
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        cmd->footer("Example:\n  appear subspace inspect fish.subspace --out-dir fish-inspect");
        cmd->callback([o, &exit] { exit.value = runInspect(*o); });
    }
}

}  // namespace appear::cli
