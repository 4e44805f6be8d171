// appear subspace suggest: galleries of plausible alternatives along the class's main
// directions.

#include <algorithm>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/subspace_file.h>
#include <appear/image/contact_sheet.h>
#include <appear/oiio/image_io.h>
#include <appear/oiio/subspace_filters.h>
#include <appear/subspace/image_edit.h>
#include <appear/subspace/suggest.h>
#include <appear/util/error.h>

#include "batch.h"
#include "subspace_placement.h"
#include "subspace_verbs.h"
#include "usage_error.h"

namespace appear::cli {
namespace {

TransferParams transferFor(const std::string& what) {
    TransferParams tp;
    if (what == "colour")
        tp.applyShape = false;
    else if (what == "shape")
        tp.applyColour = false;
    else if (what != "both")
        throw UsageError("--what '" + what + "': expected colour, shape or both");
    return tp;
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
    const OIIO::ImageBuf mask = readInstanceMask(o.placement.mask);
    const int threads = o.batch.threadsPerJob();
    return runBatch(
        "subspace suggest", o.batch, ".png", [&](const std::string& in, const std::string& out) {
            const oiio::LoadedImage img = oiio::readImage(in);
            const oiio::InstancePlacement place =
                placementFor(o.placement, mask, img.image.width(), img.image.height());
            std::vector<OIIO::ImageBuf> ideas;
            std::string error;
            ImageSuggestions sg;
            if (!oiio::subspaceSuggestions(ideas, error, oiio::toImageBuf(img.image, in), file,
                                           o.params, tp, place, &sg, {}, threads))
                throw InputError(error);
            std::vector<Image> pictures = {img.image};
            for (const OIIO::ImageBuf& p : ideas) pictures.push_back(oiio::toImage(p));
            std::vector<SheetTile> tiles;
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

}  // namespace

void addSubspaceSuggest(CLI::App* verb, ExitCode& exit) {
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

}  // namespace appear::cli
