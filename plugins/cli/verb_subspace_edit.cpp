// appear subspace edit: colour strokes and point moves on new images of the class, kept
// plausible by the subspace; optionally the common approach beside it.

#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/output_guard.h>
#include <appear/files/strokes_json.h>
#include <appear/files/subspace_file.h>
#include <appear/image/draw.h>
#include <appear/oiio/image_io.h>
#include <appear/oiio/subspace_filters.h>
#include <appear/subspace/baselines.h>
#include <appear/subspace/image_edit.h>
#include <appear/subspace/subspace_render.h>
#include <appear/util/error.h>

#include "all_or_nothing.h"
#include "batch.h"
#include "input_list.h"
#include "subspace_placement.h"
#include "subspace_verbs.h"
#include "usage_error.h"

namespace appear::cli {
namespace {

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

// What every image of the batch shares: the parsed edit, the class, the strokes and the mask.
struct EditSetup {
    std::vector<PointMove> moves;
    files::SubspaceFile file;
    StrokeInput strokes;
    OIIO::ImageBuf mask;
    std::vector<std::string> inputs;  // nothing written may be one of these
};

EditSetup prepareEdit(const EditOptions& o) {
    if (o.shapeOnly && o.colourOnly)
        throw UsageError("--shape-only and --colour-only exclude each other");
    if (!o.batch.out.empty() && !oiio::canWriteFormat(o.batch.out))
        throw InputError(o.batch.out + ": no image writer for this extension");
    EditSetup e;
    for (const std::string& m : o.moves) e.moves.push_back(parseMove(m));
    o.edit.validate();
    e.file = files::readSubspaceFile(o.subspace);
    e.strokes = readStrokes(o.strokes);
    e.mask = readInstanceMask(o.placement.mask);
    e.inputs = expandInputs(o.batch.inputs);
    e.inputs.push_back(o.subspace);
    if (!o.strokes.empty()) e.inputs.push_back(o.strokes);
    if (!o.placement.mask.empty()) e.inputs.push_back(o.placement.mask);
    return e;
}

// The filters' request; `strokes` (this image's, uninitialised for none) must outlive it.
oiio::SubspaceEditRequest requestFor(const EditOptions& o, const EditSetup& e,
                                     const OIIO::ImageBuf& strokes) {
    oiio::SubspaceEditRequest request;
    request.strokes = strokes.initialized() ? &strokes : nullptr;
    request.moves = e.moves, request.edit = o.edit;
    request.transfer.applyShape = !o.colourOnly, request.transfer.applyColour = !o.shapeOnly;
    return request;
}

BatchResult editReport(const EditOptions& o, const EditSetup& e,
                       const oiio::SubspaceEditReport& report) {
    const ImageEditResult& r = report.edit;
    BatchResult b;
    b.row["coordinates"] = r.coordinates;
    b.row["change_share"] = r.changeShare;
    b.row["colourised"] = r.colourised;
    b.row["moves"] = e.moves.size();
    b.row["strokes"] = !o.strokes.empty();
    b.row["alignment_path"] = pathNames(e.file, r.alignment.path);
    b.row["seconds"] = {
        {"align", r.alignSeconds}, {"solve", r.solveSeconds}, {"transfer", r.transferSeconds}};
    if (e.mask.initialized())
        b.row["instance"] = {{"x", report.instance.x},
                             {"y", report.instance.y},
                             {"width", report.instance.width},
                             {"height", report.instance.height}};
    b.summary = fmt::format(
        "{} basis vectors, aligned through {} image{}; align {:.2f} s, solve {:.1f} ms, "
        "transfer {:.2f} s",
        e.file.subspace.size(), r.alignment.path.size(), r.alignment.path.size() == 1 ? "" : "s",
        r.alignSeconds, 1000 * r.solveSeconds, r.transferSeconds);
    return b;
}

int runEdit(const EditOptions& o) {
    const EditSetup e = prepareEdit(o);
    const int threads = o.batch.threadsPerJob();
    return runBatch(
        "subspace edit", o.batch, "", [&](const std::string& in, const std::string& out) {
            for (const std::string& p : {out, sidecar(out, "guidance"), sidecar(out, "baseline")})
                files::requireNotAnInput(p, e.inputs, false);
            const oiio::LoadedImage img = oiio::readImage(in);
            const int w = img.image.width(), h = img.image.height();
            const OIIO::ImageBuf src = oiio::toImageBuf(img.image, in);
            const Image strokeImage = e.strokes.at(w, h);
            const OIIO::ImageBuf strokes =
                strokeImage.empty() ? OIIO::ImageBuf() : oiio::toImageBuf(strokeImage, o.strokes);
            const oiio::SubspaceEditRequest request = requestFor(o, e, strokes);
            const oiio::InstancePlacement place = placementFor(o.placement, e.mask, w, h);
            OIIO::ImageBuf edited, common;
            oiio::SubspaceEditReport report;
            if (!oiio::subspaceEdit(edited, src, e.file, request, place, &report, {}, threads))
                throw InputError(edited.geterror());
            if (o.baseline && !oiio::baselineEdit(common, src, request, place, {}, threads))
                throw InputError(common.geterror());
            AllOrNothing written;
            if (o.baseline)
                written.write(sidecar(out, "baseline"), [&](const std::string& p) {
                    oiio::writeImage(p, common, oiio::writeLike(img));
                });
            if (o.guidance)
                written.write(sidecar(out, "guidance"), [&](const std::string& p) {
                    oiio::writeImage(
                        p, renderVector(e.file.subspace, report.edit.guidance, threads).view());
                });
            written.write(out, [&](const std::string& p) {
                oiio::writeImage(p, edited, oiio::writeLike(img));
            });
            written.commit();
            return editReport(o, e, report);
        });
}

}  // namespace

void addSubspaceEdit(CLI::App* verb, ExitCode& exit) {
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
    cmd->add_option("--reach", o->edit.editRadius,
                    "How far an edit may take the image in the class, in σ of its subspace from "
                    "the image's own projection (0: no bound)")
        ->capture_default_str();
    cmd->add_flag(
        "--fading-strokes",
        [o](std::int64_t) { o->edit.strokeSpread = EditParams::StrokeSpread::Fading; },
        "Spread the strokes' residual edge-aware and fading away from them, instead of along the "
        "image's lightness affinities over the whole instance");
    cmd->add_flag(
        "--all-change", [o](std::int64_t) { o->edit.validateChange = false; },
        "Apply all of the change the subspace asks for, without checking it against the "
        "strokes (by default each stroke is predicted from the others with all, half and none "
        "of it, and the share that predicts them best is applied)");
    cmd->add_flag(
        "--subspace-only", [o](std::int64_t) { o->edit.honourConstraints = false; },
        "Leave out the last step, which puts what the subspace's change left of the "
        "strokes and moves where the user put them (the strokes' residual interpolated "
        "along the image's lightness, the moves' by rigid MLS)");
    cmd->add_flag(
        "--projection", [o](std::int64_t) { o->edit.keepResidual = false; },
        "Replace the image by the subspace's plausible instance (the thesis's literal "
        "transfer) instead of applying only the change the edit asks for");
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

}  // namespace appear::cli
