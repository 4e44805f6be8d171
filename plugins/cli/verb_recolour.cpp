// appear suggest / stylize: recolouring in a class manifold's coordinates (thesis §7.4.2).
// suggest writes, per image, a contact sheet of N recolourings of a region at equally spaced
// manifold positions that keep the region's shading and texture (Fig. 7.32); stylize gives every
// segment a new seeded position on the manifold (a hue permutation that stays plausible,
// Fig. 7.33).

#include <filesystem>

#include <fmt/core.h>

#include <appear/files/cmf_format.h>
#include <appear/image/contact_sheet.h>
#include <appear/manifold/recolour.h>
#include <appear/oiio/image_io.h>
#include <appear/oiio/manifold_filters.h>
#include <appear/util/error.h>

#include "batch.h"
#include "class_mask.h"
#include "counted.h"
#include "validators.h"
#include "verbs.h"

namespace appear::cli {
namespace {

namespace fs = std::filesystem;

std::string numbered(const std::string& out, int k) {
    const fs::path p(out);
    return (p.parent_path() /
            (p.stem().string() + "." + std::to_string(k) + p.extension().string()))
        .string();
}

struct SuggestOptions {
    BatchOptions batch;
    std::string manifold, masks = "auto";
    int count = 8, columns = 0;
    bool each = false;
};

// Tiles of the sheet: the original first, then the filter's results (their pixels copied out).
std::vector<Image> sheetImages(const Image& original, const std::vector<OIIO::ImageBuf>& results) {
    std::vector<Image> images = {original};
    for (const OIIO::ImageBuf& r : results) images.push_back(oiio::toImage(r));
    return images;
}

int runSuggest(const SuggestOptions& o) {
    const Manifold m = files::readCmf(o.manifold);
    const ChromaCoordinates coords(m);
    const std::vector<double> targets = galleryPositions(o.count);
    const int threads = o.batch.threadsPerJob();
    return runBatch("suggest", o.batch, ".png", [&](const std::string& in, const std::string& out) {
        const oiio::LoadedImage img = oiio::readImage(in);
        const OIIO::ImageBuf mask = readMask(o.masks, in, img.image);
        std::vector<OIIO::ImageBuf> recoloured;
        std::string error;
        Suggestions region;
        if (!oiio::recolourSuggestions(recoloured, error, oiio::toImageBuf(img.image, in), coords,
                                       targets, mask.initialized() ? &mask : nullptr, &region, {},
                                       threads))
            throw InputError(error);
        const std::vector<Image> images = sheetImages(img.image, recoloured);
        std::vector<SheetTile> tiles = {{images[0], std::nullopt}};
        for (size_t k = 0; k < targets.size(); ++k) {
            const Rgb aim = m.evaluateLinear(targets[k]);  // the strip: the colour aimed at
            tiles.push_back({images[k + 1], std::array{float(aim.r), float(aim.g), float(aim.b)}});
        }
        oiio::writeImage(
            out, contactSheet(tiles,
                              o.columns > 0 ? o.columns : int(std::min<size_t>(tiles.size(), 5))));
        BatchResult r;
        if (o.each)
            for (size_t k = 0; k < recoloured.size(); ++k) {
                oiio::writeImage(numbered(out, int(k)), recoloured[k], oiio::writeLike(img));
                r.row["each"].push_back(numbered(out, int(k)));
            }
        r.row["region_pixels"] = region.regionPixels;
        r.row["region_position"] = region.regionPosition;
        r.row["targets"] = targets;
        r.summary = fmt::format("{} recolourings of a region at t = {:.2f}", targets.size(),
                                region.regionPosition);
        return r;
    });
}

struct StylizeOptions {
    BatchOptions batch;
    std::string manifold, labels;
    int segments = 1, variants = 1;
    uint64_t seed = 1;
};

int runStylize(const StylizeOptions& o) {
    const Manifold m = files::readCmf(o.manifold);
    const ChromaCoordinates coords(m);
    const int threads = o.batch.threadsPerJob();
    std::vector<uint64_t> seeds;
    for (int k = 0; k < o.variants; ++k) seeds.push_back(o.seed + uint64_t(k));
    return runBatch(
        "stylize", o.batch, o.variants > 1 ? ".png" : "",
        [&](const std::string& in, const std::string& out) {
            const oiio::LoadedImage img = oiio::readImage(in);
            const OIIO::ImageBuf labels =
                o.labels.empty() ? OIIO::ImageBuf() : readMask(o.labels, in, img.image);
            std::vector<OIIO::ImageBuf> variants;
            std::string error;
            int32_t segments = 0;
            if (!oiio::stylizeVariants(variants, error, oiio::toImageBuf(img.image, in), coords,
                                       seeds, labels.initialized() ? &labels : nullptr, o.segments,
                                       &segments, {}, threads))
                throw InputError(error);
            if (o.variants == 1)
                oiio::writeImage(out, variants[0], oiio::writeLike(img));
            else {
                const std::vector<Image> images = sheetImages(img.image, variants);
                std::vector<SheetTile> tiles;
                for (const Image& v : images) tiles.push_back({v, std::nullopt});
                oiio::writeImage(out, contactSheet(tiles, int(tiles.size())));
            }
            BatchResult r;
            r.row["segments"] = segments;
            r.row["seeds"] = seeds;
            r.summary = fmt::format("{}, {}", counted(size_t(segments), "segment"),
                                    counted(size_t(o.variants), "variant"));
            return r;
        });
}

}  // namespace

void addRecolourVerbs(CLI::App& app, ExitCode& exit) {
    auto* s = app.add_subcommand("suggest",
                                 "Recolouring suggestions: a region at equally spaced manifold "
                                 "positions, as a contact sheet");
    auto o = std::make_shared<SuggestOptions>();
    addBatchOptions(s, o->batch);
    s->add_option("--class", o->manifold, "The class manifold (.cmf)")->required();
    s->add_option(
         "--mask", o->masks,
         "The region: auto (alpha if the image has one, else every pixel), alpha, none (every "
         "pixel), or a folder of masks named like the images")
        ->capture_default_str();
    s->add_option("-n,--count", o->count, "Recolourings per image (1..1024)")
        ->check(inRange(1, 1024))
        ->capture_default_str();
    s->add_option("--columns", o->columns, "Tiles per row of the sheet (0: up to 5)")
        ->check(nonNegative());
    s->add_flag("--each", o->each, "Also write each recolouring as OUT.K.png");
    s->footer(
        "Examples:\n  appear suggest apple.png --class apples.cmf -n 8 -o apple-gallery.png\n"
        "  appear suggest shots/ --class skin.cmf --mask masks/ --out-dir galleries/ --each --jobs "
        "2\n"
        "The sheet shows the original first, then each recolouring over a strip of the manifold "
        "colour it aims at.\n"
        "Lightness, shading and texture are the image's own; only the region's position on the "
        "manifold moves.");
    s->callback([o, &exit] { exit.value = runSuggest(*o); });

    auto* y = app.add_subcommand(
        "stylize",
        "Stylization: a new seeded manifold position for every segment (hue permutation)");
    auto so = std::make_shared<StylizeOptions>();
    addBatchOptions(y, so->batch);
    y->add_option("--class", so->manifold, "The class manifold (.cmf)")->required();
    y->add_option(
        "--labels", so->labels,
        "A folder of label images named like the images (one value per segment, 0 = keep)");
    y->add_option("--segments", so->segments,
                  "Without --labels: position bins of the automatic segmentation (1..64; 1: each "
                  "connected opaque object is a segment)")
        ->check(inRange(1, 64))
        ->capture_default_str();
    y->add_option("--seed", so->seed, "Seed of the new positions")->capture_default_str();
    y->add_option("--variants", so->variants,
                  "Stylizations per image (seeds SEED, SEED+1...); > 1 writes a contact sheet")
        ->check(inRange(1, 64))
        ->capture_default_str();
    y->footer(
        "Examples:\n  appear stylize fruit-bowl.png --class apples.cmf --seed 3 -o styled.png\n"
        "  appear stylize shots/ --class apples.cmf --labels segments/ --variants 3 --out-dir "
        "styled/\n"
        "The same seed gives the same result. Transparent pixels and label 0 are left as they "
        "are.");
    y->callback([so, &exit] { exit.value = runStylize(*so); });
}

}  // namespace appear::cli
