// appear subspace inspect: a subspace's variance table and alignment tree, and its mean,
// principal directions, alignment graph and alignments as pictures.

#include <algorithm>
#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/output_folder.h>
#include <appear/files/subspace_file.h>
#include <appear/image/contact_sheet.h>
#include <appear/oiio/image_io.h>
#include <appear/subspace/alignment_pictures.h>
#include <appear/subspace/subspace_render.h>

#include "subspace_verbs.h"
#include "validators.h"

namespace appear::cli {
namespace {

struct InspectOptions {
    std::string file, outDir;
    int directions = 6;
    bool json = false;
};

// The pictures asked for with --out-dir; returns their paths.
std::vector<std::string> writePictures(const InspectOptions& o, const files::SubspaceFile& f) {
    const Subspace& s = f.subspace;
    std::vector<std::string> written;
    if (o.outDir.empty()) return written;
    auto inFolder = [&](const char* name) {
        return (std::filesystem::path(o.outDir) / name).string();
    };
    files::prepareOutputFolder(o.outDir, "--out-dir " + o.outDir);
    const std::string mean = inFolder("mean.png");
    oiio::writeImage(mean, renderVector(s, s.mean).view());
    written.push_back(mean);
    // The reference canvas: where --correspond's reference points are read.
    const std::string reference = inFolder("reference.png");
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
        const std::string basis = inFolder("basis.png");
        oiio::writeImage(basis, contactSheet(tiles, 3).view());
        written.push_back(basis);
    }
    if (!f.training.empty()) {
        const std::string graph = inFolder("graph.png");
        oiio::writeImage(graph,
                         alignmentGraphPicture(f.training.canvases, f.training.alignment).view());
        written.push_back(graph);
        const std::string sheet = inFolder("alignment.png");
        oiio::writeImage(sheet,
                         alignmentSheet(f.training.canvases, f.training.alignment, 1).view());
        written.push_back(sheet);
    }
    return written;
}

// The alignment graph's shortest-path tree: which image each was aligned to, and the edge.
nlohmann::json alignmentTree(const files::SubspaceFile& f) {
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
    return tree;
}

void printJson(const InspectOptions& o, const files::SubspaceFile& f, const std::vector<int>& ms,
               const std::vector<std::string>& written) {
    const Subspace& s = f.subspace;
    const nlohmann::json tree = alignmentTree(f);
    nlohmann::json table = nlohmann::json::array();
    for (int m : ms) {
        const VarianceExplained v = varianceExplained(s, m);
        table.push_back(
            {{"m", m}, {"total", v.total}, {"colour", v.colour}, {"deformation", v.deformation}});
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
}

void printText(const InspectOptions& o, const files::SubspaceFile& f, const std::vector<int>& ms,
               const std::vector<std::string>& written) {
    const Subspace& s = f.subspace;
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
}

int runInspect(const InspectOptions& o) {
    const files::SubspaceFile f = files::readSubspaceFile(o.file);
    const std::vector<std::string> written = writePictures(o, f);
    std::vector<int> ms;  // the rows of the variance table
    for (int m : {1, 2, 5, 10, 20, 30})
        if (m <= f.subspace.size() || m == 1) ms.push_back(m);
    if (o.json)
        printJson(o, f, ms, written);
    else
        printText(o, f, ms, written);
    return 0;
}

}  // namespace

void addSubspaceInspect(CLI::App* verb, ExitCode& exit) {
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
        ->check(inRange(1, 50));
    cmd->add_flag("--json", o->json, "Report as JSON on stdout");
    cmd->footer("Example:\n  appear subspace inspect fish.subspace --out-dir fish-inspect");
    cmd->callback([o, &exit] { exit.value = runInspect(*o); });
}

}  // namespace appear::cli
