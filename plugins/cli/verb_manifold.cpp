// appear manifold: learn colour manifolds from images (thesis ch. 7) and use them.
//   histogram  sample images into a (shardable) histogram file
//   merge      add histogram shards
//   build      images or histograms -> .cmf manifold
//   inspect    a .cmf's metadata, quality against a histogram, pictures
//   palette    equally spaced colours (PNG swatches or a GIMP .gpl palette)

#include <chrono>
#include <filesystem>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/cmf_format.h>
#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/manifold/reduce.h>
#include <appear/util/error.h>

#include "counted.h"
#include "manifold_acquire.h"
#include "manifold_verbs.h"
#include "option_spelling.h"
#include "progress_bar.h"
#include "verbs.h"

namespace appear::cli {

namespace {

bool isHistogramFile(const std::string& path) {
    return std::filesystem::path(path).extension() == ".cmh";
}

void requireExtension(const std::string& path, const char* ext, const char* what) {
    if (std::filesystem::path(path).extension() != ext)
        throw InputError(path + ": " + what + " must end in " + ext);
}

// Merges histogram files; all must come from the same acquisition settings.
files::HistogramFile mergeHistograms(const std::vector<std::string>& paths) {
    files::HistogramFile total = files::readHistogram(paths.at(0));
    for (size_t i = 1; i < paths.size(); ++i) {
        const files::HistogramFile f = files::readHistogram(paths[i]);
        if (f.settings != total.settings)
            throw InputError(paths[i] + ": made with different settings than " + paths[0] + " ('" +
                             f.settings + "' vs '" + total.settings + "')");
        total.histogram.merge(f.histogram);
        total.inputs.insert(total.inputs.end(), f.inputs.begin(), f.inputs.end());
        total.images += f.images;
    }
    return total;
}

struct HistogramOptions {
    AcquireOptions acquire;
    std::string out;
    bool json = false;
};

int runHistogram(const HistogramOptions& o) {
    requireExtension(o.out, ".cmh", "the histogram output");
    files::requireNotAnInput(o.out, acquisitionInputs(o.acquire.inputs), false);
    prepareAcquireOutputs(o.out, o.acquire);
    const AcquireResult r = acquire(o.acquire, !o.json);
    // A shard may hold nothing (merged with others it still counts), so this is a warning here.
    if (const std::string why = whyNoSamples(r); !why.empty())
        fmt::print(stderr, "manifold histogram: warning: {}\n", why);
    files::writeHistogram(o.out, r.file);
    if (o.json) {
        fmt::print("{}\n",
                   nlohmann::json({{"output", o.out},
                                   {"images", r.file.images},
                                   {"total_weight", r.file.histogram.totalWeight()},
                                   {"out_of_range_weight", r.file.histogram.outOfRangeWeight()},
                                   {"per_image", r.perImageRows()}})
                       .dump(2));
    } else {
        fmt::print("{}: {}, {:.0f} samples\n", o.out, counted(size_t(r.file.images), "input"),
                   r.file.histogram.totalWeight());
    }
    return skippedInputs("manifold histogram", r.skipped(), r.acquired.size());
}

struct MergeOptions {
    std::vector<std::string> shards;
    std::string out;
    bool json = false;
};

int runMerge(const MergeOptions& o) {
    requireExtension(o.out, ".cmh", "the merged output");
    files::requireNotAnInput(o.out, o.shards, false);
    files::prepareOutputFile(o.out, "-o");
    const files::HistogramFile total = mergeHistograms(o.shards);
    files::writeHistogram(o.out, total);
    if (o.json)
        fmt::print("{}\n", nlohmann::json({{"output", o.out},
                                           {"shards", o.shards.size()},
                                           {"inputs", total.images},
                                           {"total_weight", total.histogram.totalWeight()}})
                               .dump(2));
    else
        fmt::print("{}: {} shards, {} inputs, {:.0f} samples\n", o.out, o.shards.size(),
                   total.images, total.histogram.totalWeight());
    return 0;
}

struct BuildOptions {
    AcquireOptions acquire;
    ReduceOptions reduce;
    std::string out;
    bool json = false;
};

int runBuild(const BuildOptions& o) {
    requireExtension(o.out, ".cmf", "the manifold output");
    prepareAcquireOutputs(o.out, o.acquire);
    const auto t0 = std::chrono::steady_clock::now();
    files::HistogramFile hist;
    AcquireResult acquired;  // none for merged histograms
    const bool fromHistograms =
        std::all_of(o.acquire.inputs.begin(), o.acquire.inputs.end(), isHistogramFile);
    if (fromHistograms) {
        files::requireNotAnInput(o.out, o.acquire.inputs, false);
        hist = mergeHistograms(o.acquire.inputs);
    } else {
        files::requireNotAnInput(o.out, acquisitionInputs(o.acquire.inputs), false);
        acquired = acquire(o.acquire, !o.json);
        if (const std::string why = whyNoSamples(acquired); !why.empty()) throw InputError(why);
        hist = acquired.file;
    }
    size_t kept = 0;
    const Manifold m =
        reduceHistogram(hist, o.reduce, o.acquire.seed, o.acquire.threads, !o.json, &kept);
    files::writeCmf(o.out, m);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto bytes = std::filesystem::file_size(o.out);
    if (o.json) {
        fmt::print("{}\n", nlohmann::json({{"output", o.out},
                                           {"class", o.reduce.className},
                                           {"method", o.reduce.method},
                                           {"dim", o.reduce.dim},
                                           {"inputs", hist.images},
                                           {"kept_colours", kept},
                                           {"bytes", bytes},
                                           {"seconds", seconds},
                                           {"per_image", acquired.perImageRows()}})
                               .dump(2));
    } else {
        fmt::print("{}: {} {}D manifold of '{}' from {} ({} kept), {} bytes, {:.2f} s\n", o.out,
                   o.reduce.method, o.reduce.dim, o.reduce.className,
                   counted(size_t(hist.images), "input"), counted(size_t(kept), "colour"), bytes,
                   seconds);
    }
    return skippedInputs("manifold build", acquired.skipped(), acquired.acquired.size());
}

}  // namespace

void addManifoldVerb(CLI::App& app, ExitCode& exit) {
    auto* verb = app.add_subcommand(
        "manifold", "Learn colour manifolds of a class from images (thesis ch. 7) and use them");
    verb->require_subcommand(1);
    verb->footer(
        "Examples:\n"
        "  appear manifold build fruit/*.png --class fruit --dim 1 --method som -o fruit.cmf\n"
        "  appear manifold histogram photos/ --shard 0/4 -o part0.cmh   (one per machine)\n"
        "  appear manifold merge part*.cmh -o all.cmh\n"
        "  appear manifold build all.cmh --class sky --dim 2 -o sky.cmf\n"
        "  appear manifold inspect fruit.cmf --histogram all.cmh --strip fruit.png --json\n"
        "  appear manifold palette fruit.cmf -n 8 -o fruit.gpl");

    {
        auto o = std::make_shared<HistogramOptions>();
        auto* cmd = verb->add_subcommand(
            "histogram",
            "Sample images into a histogram file (.cmh), e.g. one shard of a collection");
        cmd->add_option("inputs", o->acquire.inputs,
                        "Images, textured 3D models (.obj with its .mtl, scene .json), folders or "
                        "list files (@list.txt)")
            ->required();
        cmd->add_option("-o,--out", o->out, "Histogram file to write (.cmh)")->required();
        refuseOption(cmd, "--output", "use -o/--out (one spelling in every verb)");
        addAcquireOptions(cmd, o->acquire);
        cmd->add_flag("--json", o->json, "Report per image as JSON on stdout");
        cmd->footer(
            "Examples:\n  appear manifold histogram photos/ -o all.cmh\n"
            "  appear manifold histogram @list.txt --shard 3/16 -o shard3.cmh --masks-out masks/");
        cmd->callback([o, &exit] { exit.value = runHistogram(*o); });
    }
    {
        auto o = std::make_shared<MergeOptions>();
        auto* cmd =
            verb->add_subcommand("merge", "Add histogram shards made with the same settings");
        cmd->add_option("shards", o->shards, "Histogram files (.cmh)")->required();
        cmd->add_option("-o,--out", o->out, "Merged histogram (.cmh)")->required();
        refuseOption(cmd, "--output", "use -o/--out (one spelling in every verb)");
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        cmd->footer("Example:\n  appear manifold merge shard*.cmh -o all.cmh");
        cmd->callback([o, &exit] { exit.value = runMerge(*o); });
    }
    {
        auto o = std::make_shared<BuildOptions>();
        auto* cmd = verb->add_subcommand(
            "build", "Build a manifold (.cmf) from images, textured models or histogram files");
        cmd->add_option("inputs", o->acquire.inputs,
                        "Images, textured 3D models (.obj with its .mtl, scene .json: the texels "
                        "their UVs cover), folders, list files, or .cmh histograms")
            ->required();
        addReduceOptions(cmd, o->reduce);
        cmd->add_option("-o,--out", o->out, "Manifold file to write (.cmf)")->required();
        refuseOption(cmd, "--output", "use -o/--out (one spelling in every verb)");
        addAcquireOptions(cmd, o->acquire);
        cmd->add_flag("--json", o->json, "Report as JSON on stdout");
        cmd->footer(
            "Examples:\n  appear manifold build bananas/ --class banana -o banana.cmf\n"
            "  appear manifold build skin/*.png --class skin --dim 2 --method mds --space lab -o "
            "skin.cmf\n"
            "  appear manifold build all.cmh --class sky --method pca -o sky-pca.cmf\n"
            "  appear manifold build models/*.obj --class wood --masks-out coverage/ -o "
            "wood.cmf");
        cmd->callback([o, &exit] { exit.value = runBuild(*o); });
    }
    addManifoldViewVerbs(*verb, exit);
    addManifoldFamilyVerbs(*verb, exit);
}

}  // namespace appear::cli
