// appear subspace build | inspect | edit | suggest: shape and colour subspaces of an image class
// (thesis ch. 6).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/output_guard.h>
#include <appear/files/strokes_json.h>
#include <appear/files/subspace_file.h>
#include <appear/image/draw.h>
#include <appear/image/mask.h>
#include <appear/oiio/image_io.h>
#include <appear/subspace/baselines.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/collection_alignment.h>
#include <appear/subspace/edit.h>
#include <appear/subspace/image_edit.h>
#include <appear/subspace/instance.h>
#include <appear/subspace/subspace.h>
#include <appear/subspace/subspace_render.h>
#include <appear/subspace/suggest.h>
#include <appear/subspace/transfer.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

#include "alignment_sheet.h"
#include "all_or_nothing.h"
#include "batch.h"
#include "contact_sheet.h"
#include "graph_picture.h"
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
    bool json = false, withoutImages = false;
};

int runBuild(const BuildOptions& o) {
    if (std::filesystem::path(o.out).extension() != ".subspace")
        throw InputError(o.out + ": the output must end in .subspace");
    if (!o.sheet.empty() && !oiio::canWriteFormat(o.sheet))
        throw InputError(o.sheet + ": no image writer for this extension");
    const std::vector<std::string> inputs = expandInputs(o.inputs);
    if (inputs.size() < 2)
        throw InputError("subspace build: a subspace needs at least 2 images of the class, got " +
                         std::to_string(inputs.size()));
    files::requireNotAnInput(o.out, inputs, false);
    if (!o.sheet.empty()) files::requireNotAnInput(o.sheet, inputs, false);
    o.subspace.validate(), o.alignment.validate();
    CanvasParams canvas;
    canvas.size = o.size;
    std::vector<Image> canvases, labs;
    for (const std::string& path : inputs) {
        canvases.push_back(toCanvas(oiio::readImage(path).image.view(), canvas, o.threads));
        labs.push_back(canvasLab(canvases.back().view(), canvas, o.threads));
        if (!o.json)
            fmt::print(stderr, "read {} ({} of {})\n", path, canvases.size(), inputs.size());
    }
    Timer timer;
    const CollectionAlignment al = alignCollection(
        labs, o.alignment, o.threads, o.json ? ProgressCallback{} : terminalProgress());
    const Subspace s = buildSubspace(canvases, al, o.subspace, canvas.background, o.threads);
    const double seconds = timer.seconds();
    files::SubspaceFile file;
    file.subspace = s;
    file.record.images = inputs, file.record.kept = al.kept, file.record.ssim = al.ssim;
    file.record.reference = al.graph.reference, file.record.alignment = o.alignment.toString();
    if (!o.withoutImages) file.training = TrainingSet{canvases, al};
    AllOrNothing written;
    if (!o.sheet.empty())
        written.write(o.sheet, [&](const std::string& p) {
            oiio::writeImage(p, alignmentSheet(canvases, al, 1, o.threads).view());
        });
    written.write(o.out, [&](const std::string& p) { files::writeSubspaceFile(p, file); });
    written.commit();
    const VarianceExplained v10 = varianceExplained(s, 10), v20 = varianceExplained(s, 20),
                            v30 = varianceExplained(s, 30);
    size_t kept = 0;
    for (bool k : al.kept) kept += k;
    if (o.json) {
        nlohmann::json images = nlohmann::json::array();
        for (size_t i = 0; i < inputs.size(); ++i)
            images.push_back({{"path", inputs[i]},
                              {"ssim", al.ssim[i]},
                              {"kept", bool(al.kept[i])},
                              {"reference", int(i) == al.graph.reference}});
        auto ve = [](const VarianceExplained& v) {
            return nlohmann::json{
                {"total", v.total}, {"colour", v.colour}, {"deformation", v.deformation}};
        };
        fmt::print("{}\n", nlohmann::json({{"output", o.out},
                                           {"images", images},
                                           {"kept", kept},
                                           {"basis_vectors", s.size()},
                                           {"variance_explained",
                                            {{"m10", ve(v10)}, {"m20", ve(v20)}, {"m30", ve(v30)}}},
                                           {"seconds", seconds}})
                               .dump(2));
    } else {
        for (size_t i = 0; i < inputs.size(); ++i)
            if (!al.kept[i])
                fmt::print("left out (SSIM {:.2f} < {:.2f}): {}\n", al.ssim[i], o.alignment.minSsim,
                           inputs[i]);
        fmt::print("{}: {} of {} images, reference {}, {} basis vectors, {:.1f} s\n", o.out, kept,
                   inputs.size(), inputs[size_t(al.graph.reference)], s.size(), seconds);
        fmt::print(
            "variance explained (colour / deformation): m=10 {:.0f}% / {:.0f}%, m=20 {:.0f}% / "
            "{:.0f}%, m=30 {:.0f}% / {:.0f}%\n",
            100 * v10.colour, 100 * v10.deformation, 100 * v20.colour, 100 * v20.deformation,
            100 * v30.colour, 100 * v30.deformation);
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
        // The reference canvas: where --correspond's reference points are read.
        const std::string reference = (std::filesystem::path(o.outDir) / "reference.png").string();
        oiio::writeImage(reference, s.reference.view());
        written.push_back(reference);
        // One row per direction: -2σ, the mean, +2σ.
        std::vector<Image> pictures;
        const int rows = std::min(o.directions, s.size());
        for (int j = 0; j < rows; ++j)
            for (double k : {-2.0, 0.0, 2.0})
                pictures.push_back(renderVector(s, k == 0 ? s.mean : alongBasis(s, j, k)));
        if (rows > 0) {
            std::vector<SheetTile> tiles;
            for (const Image& p : pictures) tiles.push_back({p.view(), std::nullopt});
            const std::string basis = (std::filesystem::path(o.outDir) / "basis.png").string();
            oiio::writeImage(basis, contactSheet(tiles, 3).view());
            written.push_back(basis);
        }
        if (!f.training.empty()) {
            const std::string graph = (std::filesystem::path(o.outDir) / "graph.png").string();
            oiio::writeImage(
                graph, alignmentGraphPicture(f.training.canvases, f.training.alignment).view());
            written.push_back(graph);
            const std::string sheet = (std::filesystem::path(o.outDir) / "alignment.png").string();
            oiio::writeImage(sheet,
                             alignmentSheet(f.training.canvases, f.training.alignment, 1).view());
            written.push_back(sheet);
        }
    }
    std::vector<int> ms;
    for (int m : {1, 2, 5, 10, 20, 30})
        if (m <= s.size() || m == 1) ms.push_back(m);
    // The alignment graph's shortest-path tree: which image each was aligned to, and the edge.
    nlohmann::json tree = nlohmann::json::array();
    if (!f.training.empty()) {
        const AlignmentGraph& g = f.training.alignment.graph;
        for (int i = 0; i < g.size(); ++i)
            tree.push_back(
                {{"image", f.record.images[size_t(i)]},
                 {"aligned_to", i == g.reference
                                    ? nlohmann::json()
                                    : nlohmann::json(f.record.images[size_t(g.parent[size_t(i)])])},
                 {"edge", i == g.reference ? 0.0 : g.edge[size_t(i)][size_t(g.parent[size_t(i)])]},
                 {"path_length", g.pathLength[size_t(i)]}});
    }
    if (o.json) {
        nlohmann::json table = nlohmann::json::array();
        for (int m : ms) {
            const VarianceExplained v = varianceExplained(s, m);
            table.push_back({{"m", m},
                             {"total", v.total},
                             {"colour", v.colour},
                             {"deformation", v.deformation}});
        }
        fmt::print("{}\n", nlohmann::json({{"file", o.file},
                                           {"resolution", s.resolution},
                                           {"colour_weight", s.colourWeight},
                                           {"basis_vectors", s.size()},
                                           {"eigenvalues", s.eigenvalues},
                                           {"variance_explained", table},
                                           {"images", f.record.images},
                                           {"kept", f.record.kept},
                                           {"ssim", f.record.ssim},
                                           {"reference", f.record.reference},
                                           {"alignment", f.record.alignment},
                                           {"training_set", !f.training.empty()},
                                           {"alignment_tree", tree},
                                           {"written", written}})
                               .dump(2));
        return 0;
    }
    fmt::print(
        "{}: {}x{} resolution, colour weight {}, {} basis vectors from {} images (reference {})\n",
        o.file, s.resolution, s.resolution, s.colourWeight, s.size(), s.coordinates.size(),
        f.record.images.empty() ? std::string("?") : f.record.images[size_t(f.record.reference)]);
    fmt::print("{:>4} {:>8} {:>8} {:>12}\n", "m", "total", "colour", "deformation");
    for (int m : ms) {
        const VarianceExplained v = varianceExplained(s, m);
        fmt::print("{:>4} {:>7.1f}% {:>7.1f}% {:>11.1f}%\n", m, 100 * v.total, 100 * v.colour,
                   100 * v.deformation);
    }
    if (!f.training.empty()) {
        const AlignmentGraph& g = f.training.alignment.graph;
        fmt::print("alignment tree (image <- aligned to, edge distance + ε in ΔE):\n");
        for (int i = 0; i < g.size(); ++i)
            if (i != g.reference)
                fmt::print("  {} <- {} ({:.2f}){}\n",
                           std::filesystem::path(f.record.images[size_t(i)]).filename().string(),
                           std::filesystem::path(f.record.images[size_t(g.parent[size_t(i)])])
                               .filename()
                               .string(),
                           g.edge[size_t(i)][size_t(g.parent[size_t(i)])],
                           f.record.kept[size_t(i)] ? "" : ", left out");
    } else {
        fmt::print(
            "no training set kept (built with --without-images): no alignment graph to show\n");
    }
    for (const std::string& w : written) fmt::print("wrote {}\n", w);
    return 0;
}

TransferParams transferFor(const std::string& what) {
    TransferParams tp;
    if (what == "colour")
        tp.applyShape = false;
    else if (what == "shape")
        tp.applyColour = false;
    else if (what != "both")
        throw InputError("--what '" + what + "': expected colour, shape or both");
    return tp;
}

// Where the edit goes: the whole image (no mask) or an instance marked in a larger photograph.
struct PlacementOptions {
    std::string mask, clone;
    double margin = 0.1;
    std::vector<std::string> correspond;  // "QX,QY:RX,RY"
};

struct Placement {
    std::vector<float> mask;  // empty: the image is the instance
    PasteMode mode = PasteMode::InPlace;
    int dx = 0, dy = 0;
    double margin = 0.1;
};

void addPlacementOptions(CLI::App* cmd, PlacementOptions& o) {
    cmd->add_option("--mask", o.mask,
                    "The instance in a larger photograph: a grey image of its size, white on the "
                    "instance (soft edges allowed)");
    cmd->add_option("--clone", o.clone,
                    "DX,DY: paste the edited instance as an additional one, displaced by (DX, DY) "
                    "pixels, instead of in place");
    cmd->add_option("--margin", o.margin,
                    "Room around a masked instance for shape edits, of its size")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 2.0));
    cmd->add_option("--correspond", o.correspond,
                    "QX,QY:RX,RY: align by hand instead of automatically: the image's point (QX, "
                    "QY), in its pixels, "
                    "is (RX, RY) on the reference canvas (reference.png of 'subspace inspect "
                    "--out-dir'); repeat, "
                    "2 or more for rotation");
}

// "AX,AY:BX,BY" as a PointMove (from A to B); `option` names the flag in the message.
PointMove parsePointPair(const std::string& text, const std::string& option,
                         const std::string& example) {
    PointMove m;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%lf,%lf:%lf,%lf%c", &m.fromX, &m.fromY, &m.toX, &m.toY, &tail) !=
            4 ||
        !std::isfinite(m.fromX) || !std::isfinite(m.fromY) || !std::isfinite(m.toX) ||
        !std::isfinite(m.toY))
        throw InputError(option + " '" + text + "': expected " + example);
    return m;
}

std::vector<PointMove> parseCorrespondences(const PlacementOptions& o) {
    std::vector<PointMove> pairs;
    for (const std::string& c : o.correspond)
        pairs.push_back(parsePointPair(c, "--correspond", "QX,QY:RX,RY, e.g. 40,52:61,128"));
    return pairs;
}

// The mask is read as stored values (not sRGB-decoded): 0 outside, 1 on the instance.
Image readMask(const std::string& path) {
    if (path.empty()) return Image();
    oiio::ReadOptions linear;
    linear.encoding = oiio::ColorEncoding::Linear;
    return oiio::readImage(path, linear).image;
}

Placement placementFor(const PlacementOptions& o, const Image& mask, int width, int height) {
    Placement p;
    p.margin = o.margin;
    if (!o.clone.empty()) {
        char tail = 0;
        if (std::sscanf(o.clone.c_str(), "%d,%d%c", &p.dx, &p.dy, &tail) != 2)
            throw InputError("--clone '" + o.clone + "': expected DX,DY in pixels, e.g. 180,0");
        p.mode = PasteMode::Clone;
    }
    if (!mask.empty()) {
        if (mask.width() != width || mask.height() != height)
            throw InputError(o.mask + ": the mask is " + std::to_string(mask.width()) + "x" +
                             std::to_string(mask.height()) + " but the image is " +
                             std::to_string(width) + "x" + std::to_string(height));
        p.mask = channelValues(mask, 0);
    }
    return p;
}

// NAME.png -> NAME-what.png, next to the output.
std::string sidecar(const std::string& out, const std::string& what) {
    const std::filesystem::path p(out);
    return (p.parent_path() / (p.stem().string() + "-" + what + p.extension().string())).string();
}

std::vector<std::string> pathNames(const files::SubspaceFile& file, const std::vector<int>& path) {
    std::vector<std::string> names;
    for (int i : path)
        names.push_back(size_t(i) < file.record.images.size() ? file.record.images[size_t(i)]
                                                              : std::to_string(i));
    return names;
}

struct SuggestOptions {
    BatchOptions batch;
    std::string subspace, what = "both";
    SuggestionParams params;
    PlacementOptions placement;
};

int runSuggest(const SuggestOptions& o) {
    const TransferParams tp = transferFor(o.what);
    o.params.validate();
    const files::SubspaceFile file = files::readSubspaceFile(o.subspace);
    const CollectionParams alignment = CollectionParams::fromString(file.record.alignment);
    const Image mask = readMask(o.placement.mask);
    ImageEdit byHand;
    byHand.correspondences = parseCorrespondences(o.placement);
    const int threads = o.batch.threadsPerJob();
    return runBatch(
        "subspace suggest", o.batch, ".png", [&](const std::string& in, const std::string& out) {
            const oiio::LoadedImage img = oiio::readImage(in);
            const Placement pl =
                placementFor(o.placement, mask, img.image.width(), img.image.height());
            const InstanceCut cut = cutOut(img.image.view(), pl.mask, byHand, pl.margin);
            const ImageSuggestions sg =
                suggestForImage(file.subspace, &file.training, cut.instance.view(), o.params, tp,
                                alignment, threads, cut.edit.correspondences);
            std::vector<Image> pictures;
            for (const Image& p : sg.pictures)
                pictures.push_back(
                    placeEdited(img.image.view(), pl.mask, cut, p, pl.mode, pl.dx, pl.dy, threads));
            std::vector<SheetTile> tiles = {{img.image.view(), std::nullopt}};
            for (const Image& p : pictures) tiles.push_back({p.view(), std::nullopt});
            oiio::writeImage(out,
                             contactSheet(tiles, int(std::min<size_t>(tiles.size(), 5))).view());
            BatchResult r;
            r.row["suggestions"] = sg.suggestions.size();
            r.row["directions"] = suggestionDirections(file.subspace, o.params.varianceShare);
            r.row["alignment_path"] = pathNames(file, sg.alignment.path);
            nlohmann::json steps = nlohmann::json::array();
            for (const Suggestion& x : sg.suggestions)
                steps.push_back({{"direction", x.direction}, {"step_sigma", x.step}});
            r.row["steps"] = steps;
            r.summary = fmt::format("{} suggestions along {} directions ({})",
                                    sg.suggestions.size(), r.row["directions"].get<int>(), o.what);
            return r;
        });
}

struct EditOptions {
    BatchOptions batch;
    std::string subspace, strokes;
    std::vector<std::string> moves;  // "FX,FY:TX,TY" in image pixels
    EditParams edit;
    PlacementOptions placement;
    bool shapeOnly = false, colourOnly = false, guidance = false, baseline = false;
};

PointMove parseMove(const std::string& text) {
    return parsePointPair(text, "--move", "FX,FY:TX,TY in the image's pixels, e.g. 120,80:130,60");
}

// The strokes as given: an RGBA image (one size for every input) or JSON polylines (painted at
// each input's size).
struct StrokeInput {
    Image image;
    std::vector<Stroke> polylines;
    std::string path;

    Image at(int width, int height) const {
        if (!polylines.empty()) return paintStrokes(width, height, polylines);
        if (image.empty()) return Image();
        if (image.width() != width || image.height() != height)
            throw InputError(path + ": the strokes are " + std::to_string(image.width()) + "x" +
                             std::to_string(image.height()) + " but the image is " +
                             std::to_string(width) + "x" + std::to_string(height));
        return image;
    }
};

StrokeInput readStrokes(const std::string& path) {
    StrokeInput s;
    s.path = path;
    if (path.empty()) return s;
    if (std::filesystem::path(path).extension() == ".json") {
        s.polylines = files::readStrokesJson(path);
        return s;
    }
    const oiio::LoadedImage st = oiio::readImage(path);
    if (!st.hasAlpha)
        throw InputError(
            path + ": the strokes need an alpha channel (transparent where there is no stroke)");
    s.image = st.image;
    return s;
}

int runEdit(const EditOptions& o) {
    if (o.shapeOnly && o.colourOnly)
        throw InputError("--shape-only and --colour-only exclude each other");
    if (!o.batch.out.empty() && !oiio::canWriteFormat(o.batch.out))
        throw InputError(o.batch.out + ": no image writer for this extension");
    std::vector<PointMove> moves;
    for (const std::string& m : o.moves) moves.push_back(parseMove(m));
    const std::vector<PointMove> correspondences = parseCorrespondences(o.placement);
    o.edit.validate();
    const files::SubspaceFile file = files::readSubspaceFile(o.subspace);
    const Subspace& s = file.subspace;
    const CollectionParams alignment = CollectionParams::fromString(file.record.alignment);
    const StrokeInput strokes = readStrokes(o.strokes);
    const Image mask = readMask(o.placement.mask);
    // Nothing this verb writes (the outputs and their sidecars) may be one of its inputs.
    std::vector<std::string> inputs = expandInputs(o.batch.inputs);
    inputs.push_back(o.subspace);
    if (!o.strokes.empty()) inputs.push_back(o.strokes);
    if (!o.placement.mask.empty()) inputs.push_back(o.placement.mask);
    const int threads = o.batch.threadsPerJob();
    return runBatch(
        "subspace edit", o.batch, "", [&](const std::string& in, const std::string& out) {
            for (const std::string& p : {out, sidecar(out, "guidance"), sidecar(out, "baseline")})
                files::requireNotAnInput(p, inputs, false);
            const oiio::LoadedImage img = oiio::readImage(in);
            const int w = img.image.width(), h = img.image.height();
            const Placement pl = placementFor(o.placement, mask, w, h);
            ImageEdit request;
            request.strokes = strokes.at(w, h), request.moves = moves,
            request.correspondences = correspondences, request.edit = o.edit;
            request.transfer.applyShape = !o.colourOnly,
            request.transfer.applyColour = !o.shapeOnly;
            const InstanceCut cut = cutOut(img.image.view(), pl.mask, request, pl.margin);
            const ImageEditResult r =
                editImage(s, &file.training, cut.instance.view(), cut.edit, alignment, threads);
            const Image result = placeEdited(img.image.view(), pl.mask, cut, r.edited, pl.mode,
                                             pl.dx, pl.dy, threads);
            AllOrNothing written;
            if (o.baseline) {
                // The common approach on the same instance and input: strokes spread edge-aware
                // (domain transform), then the moves as a rigid MLS deformation, placed the same
                // way.
                Image common = cut.instance;
                if (!cut.edit.strokes.empty())
                    common = propagateStrokes(common.view(), cut.edit.strokes.view(),
                                              StrokePropagationParams{}, threads);
                if (!cut.edit.moves.empty())
                    common = warpRgbaByFlow(
                        common.view(),
                        rigidMlsFlow(common.width(), common.height(), cut.edit.moves, threads),
                        threads);
                const Image placedCommon = placeEdited(img.image.view(), pl.mask, cut, common,
                                                       pl.mode, pl.dx, pl.dy, threads);
                written.write(sidecar(out, "baseline"), [&](const std::string& p) {
                    oiio::writeImage(p, placedCommon.view());
                });
            }
            if (o.guidance)
                written.write(sidecar(out, "guidance"), [&](const std::string& p) {
                    oiio::writeImage(p, renderVector(s, r.guidance, threads).view());
                });
            written.write(out, [&](const std::string& p) { oiio::writeImage(p, result.view()); });
            written.commit();
            BatchResult b;
            b.row["coordinates"] = r.coordinates;
            b.row["moves"] = moves.size();
            b.row["strokes"] = !o.strokes.empty();
            b.row["alignment_path"] = pathNames(file, r.alignment.path);
            b.row["seconds"] = {{"align", r.alignSeconds},
                                {"solve", r.solveSeconds},
                                {"transfer", r.transferSeconds}};
            if (!pl.mask.empty())
                b.row["instance"] = {{"x", cut.box.x},
                                     {"y", cut.box.y},
                                     {"width", cut.box.width},
                                     {"height", cut.box.height}};
            b.summary = fmt::format(
                "{} basis vectors, aligned through {} image{}; align {:.2f} s, solve {:.1f} ms, "
                "transfer {:.2f} s",
                s.size(), r.alignment.path.size(), r.alignment.path.size() == 1 ? "" : "s",
                r.alignSeconds, 1000 * r.solveSeconds, r.transferSeconds);
            return b;
        });
}

}  // namespace

void addSubspaceVerb(CLI::App& app, ExitCode& exit) {
    auto* verb = app.add_subcommand(
        "subspace", "Shape and colour subspaces of an image class (build, inspect, edit, suggest)");
    verb->require_subcommand(1);
    {
        auto o = std::make_shared<BuildOptions>();
        auto* cmd = verb->add_subcommand(
            "build",
            "Align a class's images automatically and learn its subspace of colour and shape");
        cmd->add_option("inputs", o->inputs,
                        "Images of one class (files, folders, @lists), centred on a plain or "
                        "transparent background")
            ->required();
        cmd->add_option("-o,--output", o->out, "Subspace to write (.subspace)")->required();
        cmd->add_option("--sheet", o->sheet,
                        "Also write the alignments as a contact sheet (input, reference in its "
                        "shape, input in the reference's shape over an SSIM strip)");
        cmd->add_option("--size", o->size, "Working canvas, pixels per side")
            ->capture_default_str()
            ->check(CLI::Range(32, 1024));
        cmd->add_option("--resolution", o->subspace.resolution, "Subspace resolution per side")
            ->capture_default_str();
        cmd->add_option("--colour-weight", o->subspace.colourWeight,
                        "α: 1 colour only, 0 shape only")
            ->capture_default_str();
        cmd->add_option("--basis", o->subspace.basisVectors, "Basis vectors kept (m)")
            ->capture_default_str();
        cmd->add_option("--min-ssim", o->alignment.minSsim,
                        "Leave out images whose alignment SSIM is below this")
            ->capture_default_str();
        cmd->add_option("--levels", o->alignment.pair.levels,
                        "Coarse-to-fine levels of the pairwise search (1: exhaustive)")
            ->capture_default_str();
        cmd->add_option("--search-radius", o->alignment.pair.searchRadius,
                        "Search window half-size, fraction of the canvas")
            ->capture_default_str();
        cmd->add_option("--threads", o->threads, "Threads (0: all cores)")->capture_default_str();
        cmd->add_flag(
            "--without-images", o->withoutImages,
            "Keep only the subspace, not the class's canvases and flows (a smaller file; new "
            "images "
            "are then aligned directly to the reference, and inspect cannot draw the alignment)");
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        cmd->footer(
            "Examples:\n"
            "  appear subspace build fish/ -o fish.subspace --sheet fish-alignment.png\n"
            "  appear subspace build @pears.txt -o pears-colour.subspace --colour-weight 1 --json");
        cmd->callback([o, &exit] { exit.value = runBuild(*o); });
    }
    {
        auto o = std::make_shared<EditOptions>();
        auto* cmd = verb->add_subcommand("edit",
                                         "Edit new images of the class by colour strokes and point "
                                         "moves, kept plausible by the subspace");
        addBatchOptions(cmd, o->batch);
        cmd->add_option("--subspace", o->subspace, "The class's subspace (.subspace)")->required();
        cmd->add_option("--strokes", o->strokes,
                        "Colour strokes: an RGBA image of the image's size, opaque where painted, "
                        "or JSON polylines (.json: "
                        "{\"strokes\": [{\"colour\": \"#c83c28\", \"width\": 12, \"opacity\": 1, "
                        "\"points\": [[x, y], ...]}]})");
        cmd->add_option("--move", o->moves,
                        "FX,FY:TX,TY: the point (FX, FY) of the image should go to (TX, TY), in "
                        "its pixels (repeat)");
        cmd->add_option("--mu", o->edit.prior, "Weight of the prior μ (0: data only)")
            ->capture_default_str();
        cmd->add_option("--stroke-weight", o->edit.strokeWeight,
                        "Weight of stroke pixels against the rest")
            ->capture_default_str();
        cmd->add_flag("--colourise", o->edit.colourise,
                      "Only the strokes constrain colour (colourising a grey image)");
        cmd->add_flag("--shape-only", o->shapeOnly,
                      "Apply only the edit's shape (keep the image's colours)");
        cmd->add_flag("--colour-only", o->colourOnly,
                      "Apply only the edit's colour (keep the image's shape)");
        addPlacementOptions(cmd, o->placement);
        cmd->add_flag("--guidance", o->guidance,
                      "Also write NAME-guidance.png next to the output: the plausible instance the "
                      "subspace found");
        cmd->add_flag("--baseline", o->baseline,
                      "Also write NAME-baseline.png: the common approach for comparison (strokes "
                      "spread edge-aware by the "
                      "domain transform, moves as a rigid MLS deformation)");
        cmd->footer(
            "Examples:\n"
            "  appear subspace edit pear.png --subspace pears.subspace --strokes red-spot.png -o "
            "pear-red.png\n"
            "  appear subspace edit fish.png --subspace fish.subspace --move 200,90:210,60 "
            "--shape-only --baseline -o fish-bent.png\n"
            "  appear subspace edit reef.jpg --mask reef-fish-mask.png --subspace fish.subspace "
            "--strokes spots.json -o reef-edited.jpg\n"
            "  appear subspace edit reef.jpg --mask reef-fish-mask.png --subspace fish.subspace "
            "--clone 300,40 -o reef-two-fish.jpg\n"
            "  appear subspace edit frames/ --subspace match.subspace --move 40,10:60,10 --out-dir "
            "bent --jobs 2\n"
            "  appear subspace edit odd-pear.png --subspace pears.subspace --correspond "
            "60,20:128,30 --correspond 64,200:126,230 -o pear.png");
        cmd->callback([o, &exit] { exit.value = runEdit(*o); });
    }
    {
        auto o = std::make_shared<SuggestOptions>();
        auto* cmd = verb->add_subcommand("suggest",
                                         "Suggest plausible alternatives of images of the class "
                                         "along its main directions (a gallery per image)");
        addBatchOptions(cmd, o->batch);
        cmd->add_option("--subspace", o->subspace, "The class's subspace (.subspace)")->required();
        cmd->add_option("--what", o->what, "What the suggestions change: colour, shape or both")
            ->capture_default_str();
        cmd->add_option("--share", o->params.varianceShare,
                        "Directions: the fewest covering this share of the variance")
            ->capture_default_str();
        cmd->add_option("--radius-scale", o->params.radiusScale,
                        "Sphere radius, relative to the most extreme training image")
            ->capture_default_str();
        addPlacementOptions(cmd, o->placement);
        cmd->footer(
            "Examples:\n"
            "  appear subspace suggest fish.png --subspace fish.subspace -o fish-ideas.png\n"
            "  appear subspace suggest reef.jpg --mask reef-fish-mask.png --subspace fish.subspace "
            "-o reef-ideas.png\n"
            "  appear subspace suggest photos/ --subspace pears.subspace --what colour --out-dir "
            "ideas --jobs 2");
        cmd->callback([o, &exit] { exit.value = runSuggest(*o); });
    }
    {
        auto o = std::make_shared<InspectOptions>();
        auto* cmd =
            verb->add_subcommand("inspect",
                                 "Show a subspace: variance explained, the alignment tree, and its "
                                 "mean, principal directions, graph and alignments as pictures");
        cmd->add_option("file", o->file, "Subspace (.subspace)")->required();
        cmd->add_option(
            "--out-dir", o->outDir,
            "Write reference.png (the reference canvas, for --correspond), mean.png, basis.png "
            "(rows: directions at -2σ, mean, +2σ), and with a training set graph.png (the "
            "alignment tree) and alignment.png (the alignments, coloured by SSIM) here");
        cmd->add_option("--directions", o->directions, "Directions in basis.png")
            ->capture_default_str()
            ->check(CLI::Range(1, 50));
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        cmd->footer("Example:\n  appear subspace inspect fish.subspace --out-dir fish-inspect");
        cmd->callback([o, &exit] { exit.value = runInspect(*o); });
    }
}

}  // namespace appear::cli
