// appear subspace build: align a class's images automatically and learn its subspace of
// colour and shape (thesis ch. 6).

#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/files/subspace_file.h>
#include <appear/oiio/image_io.h>
#include <appear/subspace/alignment_pictures.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/class_subspace.h>
#include <appear/util/error.h>
#include <appear/util/timer.h>

#include "all_or_nothing.h"
#include "counted.h"
#include "input_list.h"
#include "option_spelling.h"
#include "progress_bar.h"
#include "subspace_verbs.h"
#include "validators.h"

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

// The class's images, checked: at least 2, and no output among them.
std::vector<std::string> classInputs(const BuildOptions& o) {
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
    return inputs;
}

std::vector<Image> readCanvases(const std::vector<std::string>& inputs, const CanvasParams& canvas,
                                const BuildOptions& o) {
    std::vector<Image> canvases;
    for (const std::string& path : inputs) {
        canvases.push_back(toCanvas(oiio::readImage(path).image.view(), canvas, o.threads));
        if (!o.json)
            fmt::print(stderr, "read {} ({} of {})\n", path, canvases.size(), inputs.size());
    }
    return canvases;
}

// The .subspace file (and the sheet), all or nothing.
void writeBuild(const BuildOptions& o, const std::vector<std::string>& inputs,
                const std::vector<Image>& canvases, const ClassSubspace& c) {
    files::SubspaceFile file;
    file.subspace = c.subspace;
    file.record.images = inputs, file.record.kept = c.alignment.kept,
    file.record.ssim = c.alignment.ssim;
    file.record.reference = c.alignment.graph.reference,
    file.record.alignment = o.alignment.toString();
    if (!o.withoutImages) file.training = TrainingSet{canvases, c.alignment};
    AllOrNothing written;
    if (!o.sheet.empty())
        written.write(o.sheet, [&](const std::string& p) {
            oiio::writeImage(p, alignmentSheet(canvases, c.alignment, 1, o.threads).view());
        });
    written.write(o.out, [&](const std::string& p) { files::writeSubspaceFile(p, file); });
    written.commit();
}

nlohmann::json variance(const VarianceExplained& v) {
    return {{"total", v.total}, {"colour", v.colour}, {"deformation", v.deformation}};
}

void reportBuild(const BuildOptions& o, const std::vector<std::string>& inputs,
                 const ClassSubspace& c, double seconds) {
    const CollectionAlignment& al = c.alignment;
    // Ranks 10, 20 and 30 where the subspace has more vectors, then all of them: a subspace of
    // 6 vectors reports m=6, not m=20 and m=30 that it does not have.
    const int size = int(c.subspace.size());
    std::vector<int> ranks;
    for (int m : {10, 20, 30})
        if (m < size) ranks.push_back(m);
    ranks.push_back(size);
    nlohmann::json explained = nlohmann::json::object();
    std::string line;
    for (int m : ranks) {
        const VarianceExplained v = varianceExplained(c.subspace, m);
        explained["m" + std::to_string(m)] = variance(v);
        line += fmt::format("{}m={}{} {:.0f}% / {:.0f}%", line.empty() ? "" : ", ", m,
                            m == size ? " (all)" : "", 100 * v.colour, 100 * v.deformation);
    }
    size_t kept = 0;
    for (bool k : al.kept) kept += k;
    if (o.json) {
        nlohmann::json images = nlohmann::json::array();
        for (size_t i = 0; i < inputs.size(); ++i)
            images.push_back({{"path", inputs[i]},
                              {"ssim", al.ssim[i]},
                              {"kept", bool(al.kept[i])},
                              {"reference", int(i) == al.graph.reference}});
        fmt::print("{}\n", nlohmann::json({{"output", o.out},
                                           {"images", images},
                                           {"kept", kept},
                                           {"basis_vectors", c.subspace.size()},
                                           {"variance_explained", explained},
                                           {"seconds", seconds}})
                               .dump(2));
        return;
    }
    for (size_t i = 0; i < inputs.size(); ++i)
        if (!al.kept[i])
            fmt::print("left out (SSIM {:.2f} < {:.2f}): {}\n", al.ssim[i], o.alignment.minSsim,
                       inputs[i]);
    fmt::print("{}: {} of {}, reference {}, {}, {:.1f} s\n", o.out, kept,
               counted(inputs.size(), "image"), inputs[size_t(al.graph.reference)],
               counted(c.subspace.size(), "basis vector"), seconds);
    fmt::print("variance explained (colour / deformation): {}\n", line);
}

int runBuild(const BuildOptions& o) {
    const std::vector<std::string> inputs = classInputs(o);
    // Before the alignment (tens of seconds): the outputs can be written.
    files::prepareOutputFile(o.out, "-o");
    if (!o.sheet.empty()) files::prepareOutputFile(o.sheet, "--sheet");
    CanvasParams canvas;
    canvas.size = o.size;
    const std::vector<Image> canvases = readCanvases(inputs, canvas, o);
    Timer timer;
    const ClassSubspace c = buildClassSubspace(canvases, canvas, o.alignment, o.subspace, o.threads,
                                               o.json ? ProgressCallback{} : terminalProgress());
    const double seconds = timer.seconds();
    writeBuild(o, inputs, canvases, c);
    reportBuild(o, inputs, c, seconds);
    return 0;
}

}  // namespace

void addSubspaceBuild(CLI::App* verb, ExitCode& exit) {
    auto o = std::make_shared<BuildOptions>();
    auto* cmd = verb->add_subcommand(
        "build", "Align a class's images automatically and learn its subspace of colour and shape");
    cmd->add_option("inputs", o->inputs,
                    "Images of one class (files, folders, @lists), centred on a plain or "
                    "transparent background")
        ->required();
    cmd->add_option("-o,--out", o->out, "Subspace to write (.subspace)")->required();
    refuseOption(cmd, "--output", "use -o/--out (one spelling in every verb)");
    cmd->add_option("--sheet", o->sheet,
                    "Also write the alignments as a contact sheet (input, reference in its "
                    "shape, input in the reference's shape over an SSIM strip)");
    cmd->add_option("--size", o->size, "Working canvas, pixels per side")
        ->capture_default_str()
        ->check(inRange(32, 1024));
    cmd->add_option("--resolution", o->subspace.resolution, "Subspace resolution per side")
        ->capture_default_str();
    cmd->add_option("--colour-weight", o->subspace.colourWeight, "α: 1 colour only, 0 shape only")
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

}  // namespace appear::cli
