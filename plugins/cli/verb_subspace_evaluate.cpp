// appear subspace evaluate: how well the subspace edit does on a class, measured on tasks with
// known answers made from the class's own members (docs/subspace.md, "Edit quality").

#include <cmath>
#include <memory>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/atomic_file.h>
#include <appear/files/output_folder.h>
#include <appear/image/contact_sheet.h>
#include <appear/oiio/image_io.h>
#include <appear/subspace/edit_evaluation.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

#include "all_or_nothing.h"
#include "input_list.h"
#include "progress_bar.h"
#include "subspace_verbs.h"
#include "validators.h"

namespace appear::cli {
namespace {

struct EvaluateOptions {
    std::vector<std::string> inputs;
    std::string outDir;
    int threads = 0;
    bool json = false;
    EditEvaluationParams params;
};

// The members, each with the alpha that marks its instance.
std::vector<Image> readMembers(const std::vector<std::string>& inputs, bool quiet) {
    if (inputs.size() < 3)
        throw InputError("subspace evaluate: needs at least 3 images of the class (got " +
                         std::to_string(inputs.size()) +
                         "): each is held out in turn while the others build the class");
    std::vector<Image> members;
    for (const std::string& path : inputs) {
        oiio::LoadedImage img = oiio::readImage(path);
        if (!img.hasAlpha)
            throw InputError(path +
                             ": no alpha channel; the evaluation needs cut-outs whose alpha marks "
                             "the instance (the known answer is judged over it)");
        members.push_back(std::move(img.image));
        if (!quiet) fmt::print(stderr, "read {} ({} of {})\n", path, members.size(), inputs.size());
    }
    return members;
}

std::string number(double v, int digits) {
    return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "";
}

std::string recordsCsv(const EditEvaluation& ev, const std::vector<std::string>& inputs) {
    std::ostringstream s;
    s << "member,kind,task,method,delta_e,stroke_delta_e,implausible,alpha_iou,outside_changed,"
         "deformation,seconds\n";
    for (const EditRecord& r : ev.records)
        s << '"' << inputs[r.member] << "\"," << toString(r.kind) << ',' << r.task << ','
          << r.method << ',' << number(r.quality.deltaE, 3) << ','
          << number(r.quality.strokeDeltaE, 3) << ',' << number(r.quality.implausible, 4) << ','
          << number(r.quality.alphaIoU, 4) << ',' << r.quality.outsideChanged << ','
          << number(r.deformation, 3) << ',' << number(r.seconds, 3) << '\n';
    return s.str();
}

std::string summaryCsv(const EditEvaluation& ev) {
    std::ostringstream s;
    s << "kind,method,tasks,delta_e_median,delta_e_p90,stroke_delta_e_median,implausible_mean,"
         "alpha_iou_median,outside_changed,deformation_median,wins\n";
    for (const EditSummary& r : ev.summary)
        s << toString(r.kind) << ',' << r.method << ',' << r.tasks << ',' << number(r.deltaE, 2)
          << ',' << number(r.deltaEP90, 2) << ',' << number(r.strokeDeltaE, 2) << ','
          << number(r.implausible, 4) << ',' << number(r.alphaIoU, 3) << ',' << r.outsideChanged
          << ',' << number(r.deformation, 3) << ',' << r.wins << '\n';
    return s.str();
}

void writeOutputs(const EvaluateOptions& o, const EditEvaluation& ev) {
    AllOrNothing written;
    const std::string dir = o.outDir + "/";
    written.write(dir + "edit-quality.csv", [&](const std::string& p) {
        files::writeFileAtomic(p, recordsCsv(ev, o.inputs));
    });
    written.write(dir + "edit-summary.csv",
                  [&](const std::string& p) { files::writeFileAtomic(p, summaryCsv(ev)); });
    for (const EditWorstCase& w : ev.worst) {
        std::vector<SheetTile> tiles;
        for (const auto& [caption, image] : w.pictures) tiles.push_back({image.view(), {}});
        const Image sheet = contactSheet(tiles, int(tiles.size()));
        written.write(dir + "worst-" + toString(w.kind) + ".png",
                      [&](const std::string& p) { oiio::writeImage(p, sheet.view()); });
    }
    written.commit();
}

nlohmann::json summaryJson(const EditEvaluation& ev, const EvaluateOptions& o) {
    nlohmann::json rows = nlohmann::json::array();
    auto value = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
    for (const EditSummary& r : ev.summary)
        rows.push_back({{"kind", toString(r.kind)},
                        {"method", r.method},
                        {"tasks", r.tasks},
                        {"delta_e_median", r.deltaE},
                        {"delta_e_p90", r.deltaEP90},
                        {"stroke_delta_e_median", value(r.strokeDeltaE)},
                        {"implausible_mean", r.implausible},
                        {"alpha_iou_median", r.alphaIoU},
                        {"outside_changed", r.outsideChanged},
                        {"deformation_median", value(r.deformation)},
                        {"wins", r.wins}});
    nlohmann::json worst = nlohmann::json::array();
    for (const EditWorstCase& w : ev.worst) {
        nlohmann::json captions = nlohmann::json::array();
        for (const auto& p : w.pictures) captions.push_back(p.first);
        worst.push_back({{"kind", toString(w.kind)},
                         {"member", o.inputs[w.member]},
                         {"task", w.task},
                         {"picture", o.outDir + "/worst-" + toString(w.kind) + ".png"},
                         {"tiles", captions}});
    }
    return {{"members", ev.members},
            {"target_implausible_mean", ev.targetImplausible},
            {"summary", rows},
            {"worst", worst},
            {"records", o.outDir + "/edit-quality.csv"}};
}

void printTable(const EditEvaluation& ev) {
    fmt::print("{:<6} {:<22} {:>5} {:>9} {:>8} {:>9} {:>11} {:>6} {:>8} {:>6} {:>5}\n", "kind",
               "method", "tasks", "ΔE00 med", "ΔE p90", "stroke ΔE", "implausible", "IoU",
               "outside", "deform", "wins");
    for (const EditSummary& r : ev.summary)
        fmt::print(
            "{:<6} {:<22} {:>5} {:>9.2f} {:>8.2f} {:>9} {:>10.1f}% {:>6.3f} {:>8} {:>6} "
            "{:>5}\n",
            toString(r.kind), r.method, r.tasks, r.deltaE, r.deltaEP90, number(r.strokeDeltaE, 2),
            100 * r.implausible, r.alphaIoU,
            r.outsideChanged < 0 ? std::string("-") : std::to_string(r.outsideChanged),
            number(r.deformation, 2), r.wins);
    fmt::print("held-out members' own implausible share (the floor): {:.1f}%\n",
               100 * ev.targetImplausible);
}

int runEvaluate(const EvaluateOptions& o) {
    o.params.validate();
    const std::vector<std::string> inputs = expandInputs(o.inputs);
    EvaluateOptions resolved = o;
    resolved.inputs = inputs;
    const std::vector<Image> members = readMembers(inputs, o.json);
    // Before the evaluation (minutes): the folder can be written.
    files::prepareOutputFolder(o.outDir, "--out-dir " + o.outDir);
    Timer timer;
    const EditEvaluation ev = evaluateEdits(members, o.params, o.threads,
                                            o.json ? ProgressCallback{} : terminalProgress());
    writeOutputs(resolved, ev);
    if (o.json) {
        nlohmann::json j = summaryJson(ev, resolved);
        j["seconds"] = timer.seconds();
        fmt::print("{}\n", j.dump(2));
    } else {
        printTable(ev);
        fmt::print(
            "{}: edit-quality.csv, edit-summary.csv, worst-colour.png, worst-shape.png, "
            "worst-warp.png ({:.0f} s)\n",
            o.outDir, timer.seconds());
    }
    return 0;
}

}  // namespace

void addSubspaceEvaluate(CLI::App* verb, ExitCode& exit) {
    auto o = std::make_shared<EvaluateOptions>();
    auto* cmd = verb->add_subcommand(
        "evaluate",
        "Measure the subspace edit on a class against known answers: each member held out in "
        "turn, recoloured or warped, and edited back from a few strokes or moves");
    cmd->add_option("inputs", o->inputs,
                    "Cut-outs of one class (files, folders, @lists) whose alpha marks the "
                    "instance; at least 3")
        ->required();
    cmd->add_option("--out-dir", o->outDir,
                    "Folder for edit-quality.csv (every task and method), edit-summary.csv and "
                    "the worst cases as pictures (worst-colour.png, worst-shape.png, "
                    "worst-warp.png)")
        ->required();
    cmd->add_option("--size", o->params.canvas.size, "Working canvas, pixels per side")
        ->capture_default_str()
        ->check(inRange(32, 1024));
    cmd->add_option("--colour-weight", o->params.subspace.colourWeight,
                    "α of the subspace: 1 colour only, 0 shape only")
        ->capture_default_str();
    cmd->add_option("--basis", o->params.subspace.basisVectors, "Basis vectors kept (m)")
        ->capture_default_str();
    cmd->add_option("--mu", o->params.edit.prior, "Weight of the prior μ of the solve")
        ->capture_default_str();
    cmd->add_option("--stroke-weight", o->params.edit.strokeWeight,
                    "Weight of stroke pixels against the rest")
        ->capture_default_str();
    cmd->add_option("--reach", o->params.edit.editRadius,
                    "How far an edit may take the image in the class, in σ of its subspace from "
                    "the image's own projection (0: no bound)")
        ->capture_default_str();
    cmd->add_flag(
        "--fading-strokes",
        [o](std::int64_t) { o->params.edit.strokeSpread = EditParams::StrokeSpread::Fading; },
        "Spread the strokes' residual edge-aware and fading away from them, instead of along the "
        "image's lightness affinities over the whole instance");
    cmd->add_flag(
        "--all-change", [o](std::int64_t) { o->params.edit.validateChange = false; },
        "Apply all of the change the subspace asks for, without checking it against the "
        "strokes (by default each stroke is predicted from the others with all, half and none "
        "of it, and the share that predicts them best is applied)");
    cmd->add_flag(
        "--subspace-only", [o](std::int64_t) { o->params.edit.honourConstraints = false; },
        "Leave out the last step, which puts what the subspace's change left of the "
        "strokes and moves where the user put them (the strokes' residual interpolated "
        "along the image's lightness, the moves' by rigid MLS)");
    cmd->add_flag(
        "--projection", [o](std::int64_t) { o->params.edit.keepResidual = false; },
        "Transfer the subspace's projection of each edit (the thesis's literal "
        "transfer) instead of the change the edit asks for on the image's own colour "
        "and shape");
    cmd->add_flag("--colourise", o->params.edit.colourise,
                  "Colour tasks: only the strokes constrain the solve's colour (the start's own "
                  "colours are not trusted)");
    cmd->add_option("--strokes", o->params.tasks.strokes, "Stroke discs per colour task")
        ->capture_default_str();
    cmd->add_option("--moves", o->params.tasks.moves, "Moves per shape and warp task")
        ->capture_default_str();
    cmd->add_option("--shape-share", o->params.tasks.classShapeShare,
                    "Shape tasks: the share of the member's own deformation from the class's "
                    "reference that the start undoes (1: the start on the reference's outline)")
        ->capture_default_str()
        ->check(inRange(0.01, 1.0));
    cmd->add_option("--keep", o->params.density.keepFraction,
                    "Share of the class's colour histogram (densest bins) its manifold is built "
                    "from, for the plausibility measure")
        ->capture_default_str();
    cmd->add_option("--seed", o->params.tasks.seed, "Seed of the tasks' strokes, moves and warps")
        ->capture_default_str();
    cmd->add_option("--threads", o->threads, "Threads (0: all cores)")->capture_default_str();
    cmd->add_flag("--json", o->json, "Report as JSON on stdout");
    cmd->footer(
        "Each member is held out in turn; the class's subspace and colour manifold are built from\n"
        "the others. Colour tasks: the member with its hue turned (120 and 240 degrees) and with\n"
        "the next member's palette, strokes sampled from the member; against the domain "
        "transform,\n"
        "Levin's colourisation and no edit.\n"
        "Shape tasks: the member with half its own deformation from the class's reference "
        "undone\n"
        "(a real shape the class has not seen); warp tasks: the member under two Gaussian bumps "
        "of\n"
        "displacement (a shape no member shows); moves sampled from the start; against rigid "
        "MLS\n"
        "and no edit.\n"
        "Measured: CIEDE2000 to the member, under the strokes, the share of colours farther than "
        "10\n"
        "from the class's manifold, alpha IoU, changed pixels outside the instance, and the shape\n"
        "change a colour stroke asks of the subspace (over the class's own range).\n\n"
        "Examples:\n"
        "  appear subspace evaluate fish/ --out-dir fish-quality\n"
        "  appear subspace evaluate @apples.txt --out-dir apples-quality --mu 1e-3 --json");
    cmd->callback([o, &exit] { exit.value = runEvaluate(*o); });
}

}  // namespace appear::cli
