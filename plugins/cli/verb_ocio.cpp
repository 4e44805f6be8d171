// appear ocio: manifold looks for colour pipelines. bake (CLF / .cube + config.ocio for stock
// OpenColorIO), config (the same looks added to a copy of a studio config), apply (the direct
// ManifoldTransform on images, for comparison and for pipelines without OCIO).

#include <filesystem>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/atomic_file.h>
#include <appear/files/cmf_format.h>
#include <appear/files/look_node_cache.h>
#include <appear/files/output_folder.h>
#include <appear/files/output_guard.h>
#include <appear/ocio/Bake.h>
#include <appear/ocio/BakeLooks.h>
#include <appear/ocio/Config.h>
#include <appear/ocio/ManifoldTransform.h>
#include <appear/oiio/image_io.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/timer.h>

#include "all_or_nothing.h"
#include "batch.h"
#include "counted.h"
#include "option_spelling.h"
#include "progress_bar.h"
#include "usage_error.h"
#include "validators.h"
#include "verbs.h"

namespace appear::cli {
namespace {

namespace fs = std::filesystem;
namespace OCIO = OCIO_NAMESPACE;

struct LookOptions {
    std::string style = "project";
    double strength = 1.0, radius = 10.0, shift = 0.0, shift2 = 0.0, softness = 1.0;
    bool keepLightness = false;
};

void addLookOptions(CLI::App* cmd, LookOptions& o) {
    cmd->add_option("--style", o.style, "project | shift | encode | decode")
        ->check(CLI::IsMember({"project", "shift", "encode", "decode"}))
        ->capture_default_str();
    cmd->add_option("--strength", o.strength, "project: fraction of the way to the manifold, 0..1")
        ->capture_default_str();
    cmd->add_flag("--keep-lightness", o.keepLightness, "project: move chroma and hue only");
    cmd->add_option("--radius", o.radius,
                    "project/shift: only colours within this CIEDE2000 distance change (fading "
                    "from radius/2; 0 = all). "
                    "Larger radii pull colours farther from the manifold, which a baked table "
                    "follows less closely")
        ->capture_default_str();
    cmd->add_option("--softness", o.softness,
                    "project: CIEDE2000 over which nearly equally near parts of the manifold are "
                    "blended, so the look "
                    "is smooth (0 = the exact nearest colour, which jumps at ties)")
        ->capture_default_str();
    cmd->add_option("--shift", o.shift, "shift: delta t along the manifold, -1..1")
        ->capture_default_str();
    cmd->add_option("--shift2", o.shift2, "shift: delta t2 (2D manifolds)")->capture_default_str();
}

// Runs an OCIO call, turning its exceptions into the CLI's bad-input errors.
template <class F>
auto ocioCall(const std::string& what, F&& f) {
    try {
        return f();
    } catch (const OCIO::Exception& e) {
        throw InputError(what + ": " + e.what());
    }
}

ocio::ManifoldTransformRcPtr makeTransform(const std::string& path, const LookOptions& o) {
    auto t = ocio::ManifoldTransform::Create();
    t->setManifold(files::readCmf(path));
    t->setSrc(path.c_str());
    t->setStyle(ocio::ManifoldStyleFromString(o.style.c_str()));
    t->setStrength(o.strength);
    t->setKeepLightness(o.keepLightness);
    t->setRadius(o.radius);
    t->setSoftness(o.softness);
    const double dt[2] = {o.shift, o.shift2};
    t->setShift(dt);
    ocioCall(path, [&] { t->validate(); });
    return t;
}

struct BakeVerbOptions {
    std::vector<std::string> manifolds;
    LookOptions look;
    int size = 65, shaperSize = 4096, stops = 4, threads = 0;
    std::string interp = "tetrahedral", outDir, base, linearSpace;
    std::vector<std::string> formats = {"clf", "cube"};
    bool json = false;
};

int runBake(const BakeVerbOptions& o, bool withBase) {
    if (o.outDir.empty())
        throw UsageError("--out-dir: give the folder to write the LUTs and config.ocio into");
    ocio::LookSetOptions ls;
    ls.bake.size = o.size;
    ls.bake.shaperSize = o.shaperSize;
    ls.bake.shaper = ocio::ShaperForStops(o.stops);
    ls.bake.interpolation =
        o.interp == "trilinear" ? OCIO::INTERP_LINEAR : OCIO::INTERP_TETRAHEDRAL;
    ls.bake.nthreads = o.threads;
    if (!o.json) ls.bake.progress = terminalProgress();
    ls.cube = std::find(o.formats.begin(), o.formats.end(), "cube") != o.formats.end();
    ocioCall("bake", [&] { ls.bake.validate(); });
    if (withBase) {
        ls.base = ocioCall(o.base, [&] { return OCIO::Config::CreateFromFile(o.base.c_str()); });
        ocioCall(o.base, [&] { ls.base->validate(); });
        ls.basePath = o.base, ls.linearSpace = o.linearSpace;
        files::requireNotAnInput((std::filesystem::path(o.outDir) / "config.ocio").string(),
                                 {o.base}, false);
    }
    std::vector<ocio::ConstManifoldTransformRcPtr> transforms;
    for (const std::string& path : o.manifolds) transforms.push_back(makeTransform(path, o.look));
    // The inputs read, before the bake (seconds at 65^3): the folder is made and proven writable.
    files::prepareOutputFolder(o.outDir, "--out-dir " + o.outDir);
    const ocio::BakedLookSet baked =
        ocioCall(withBase ? o.base : "bake", [&] { return ocio::BakeLookSet(transforms, ls); });
    AllOrNothing out;
    for (const ocio::BakedFile& f : baked.files)
        out.write((std::filesystem::path(o.outDir) / f.name).string(),
                  [&](const std::string& p) { files::writeFileAtomic(p, f.bytes); });
    out.commit();
    nlohmann::json report = nlohmann::json::array();
    for (const ocio::BakedLookReport& l : baked.looks) {
        report.push_back({{"manifold", l.src},
                          {"look", l.name},
                          {"style", l.style},
                          {"size", o.size},
                          {"seconds", l.seconds}});
        fmt::print(stderr, "bake: {} -> {} ({}^3, {:.1f} s)\n", l.src, l.name, o.size, l.seconds);
    }
    const std::string cfgPath = (std::filesystem::path(o.outDir) / "config.ocio").string();
    if (o.json) {
        fmt::print("{}\n", nlohmann::json{{"config", cfgPath}, {"looks", report}}.dump(2));
    } else {
        fmt::print("wrote {} ({}) and {} in {}\n", cfgPath, counted(baked.looks.size(), "look"),
                   counted(baked.files.size() - 1, "LUT file"), o.outDir);
    }
    return 0;
}

struct ApplyVerbOptions {
    std::string manifold;
    BatchOptions batch;
    LookOptions look;
    std::string dataType, quality = "exact";
    int tableSize = 65;
    bool noCache = false;
};

int runApply(const ApplyVerbOptions& o) {
    auto t = makeTransform(o.manifold, o.look);
    const auto processor = ocioCall(o.manifold, [&] {
        return t->getProcessor(
            o.quality == "table" ? ocio::MANIFOLD_PROCESSOR_TABLE : ocio::MANIFOLD_PROCESSOR_EXACT,
            o.tableSize);
    });
    // A table's nodes evaluated by earlier runs are kept between processes, checked on reading.
    const Timer timer;
    const files::LookNodeCache cache(o.quality == "table" && !o.noCache);
    if (auto kept = cache.read(processor->getCacheID())) processor->adoptTableNodes(*kept);
    const size_t keptNodes = processor->tableNodesEvaluated();
    const int threadsPerJob = o.batch.threadsPerJob();
    const int rc =
        runBatch("apply", o.batch, "", [&](const std::string& in, const std::string& out) {
            // NaN and Inf are refused, as in every verb (the transform would map them to finite
            // values, silently).
            oiio::LoadedImage img = oiio::readImage(in);
            OCIO::PackedImageDesc desc(img.image.data(), img.image.width(), img.image.height(),
                                       img.image.channels());
            ocioCall(in, [&] { processor->apply(desc, threadsPerJob); });
            oiio::writeImage(out, img.image, oiio::writeLike(img, o.dataType));
            return BatchResult{};
        });
    if (processor->tableNodesEvaluated() > keptNodes)
        cache.write(processor->getCacheID(), processor->tableNodes());
    // The exact look is the reference, ~45x slower than the table: say so when it was slow.
    if (o.quality == "exact" && timer.seconds() > 5 && !quietProgress())
        fmt::print(stderr,
                   "apply: the exact look took {:.0f} s; --quality table applies it within ~0.1 "
                   "CIEDE2000 (mean, 65^3) in a small fraction of that (docs/ocio.md)\n",
                   timer.seconds());
    return rc;
}

// The options bake and config share: the manifolds, the look, the table and the folder.
void addBakeOptions(CLI::App* cmd, BakeVerbOptions& opts) {
    BakeVerbOptions* o = &opts;
    cmd->add_option("manifolds", o->manifolds, ".cmf files")->required();
    addLookOptions(cmd, o->look);
    cmd->add_option("--size", o->size, "3D LUT nodes per axis (3..129)")->capture_default_str();
    cmd->add_option("--interp", o->interp, "tetrahedral | trilinear")
        ->check(CLI::IsMember({"tetrahedral", "trilinear"}))
        ->capture_default_str();
    cmd->add_option("--stops", o->stops,
                    "HDR headroom of the shaper: stops above 1.0 (0 = display range only)")
        ->capture_default_str();
    cmd->add_option("--shaper-size", o->shaperSize, "1D shaper entries")->capture_default_str();
    cmd->add_option("--format", o->formats, "clf and/or cube")
        ->delimiter(',')
        ->check(CLI::IsMember({"clf", "cube"}))
        ->capture_default_str();
    cmd->add_option("--out-dir", o->outDir, "Folder for the LUTs and config.ocio (made if missing)")
        ->required();
    // The verb writes a folder: -o (a file everywhere else) is refused with the spelling.
    refuseOption(cmd, "-o,--out",
                 "ocio bake and ocio config write a folder of LUTs and a config.ocio: give it "
                 "with --out-dir DIR");
    cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")->check(nonNegative());
    cmd->add_flag("--json", o->json, "Print a JSON report");
}

}  // namespace

// ocio bake (withBase false) or ocio config (true).
void addBakeVerb(CLI::App* ocioCmd, bool withBase, ExitCode& exit) {
    auto* cmd = withBase
                    ? ocioCmd->add_subcommand("config",
                                              "Add manifold looks to a copy of an existing config")
                    : ocioCmd->add_subcommand(
                          "bake", "Bake manifold looks into CLF/.cube files and a config.ocio");
    auto o = std::make_shared<BakeVerbOptions>();
    addBakeOptions(cmd, *o);
    if (withBase) {
        cmd->add_option("--base", o->base, "The config to extend (left untouched)")->required();
        cmd->add_option(
            "--linear-space", o->linearSpace,
            "The base's scene-linear Rec.709 colour space (default: its scene_linear role)");
        cmd->footer(
            "Examples:\n  appear ocio config banana.cmf --base studio/config.ocio --out-dir "
            "out/\n"
            "  appear ocio config sky.cmf --style shift --shift 0.2 --base studio.ocio "
            "--linear-space 'lin_rec709' --out-dir out/");
    } else {
        cmd->footer(
            "Examples:\n  appear ocio bake banana.cmf --style project --strength 0.7 --out-dir "
            "looks/\n"
            "  appear ocio bake banana.cmf --style shift --shift 0.2 --radius 15 --size 33 "
            "--out-dir "
            "looks/\n"
            "  ociocheck --iconfig looks/config.ocio\n"
            "  ocioconvert in.exr 'Linear Rec.709' out.exr banana_project");
    }
    cmd->callback([o, withBase, &exit] { exit.value = runBake(*o, withBase); });
}

void addApplyVerb(CLI::App* ocioCmd, ExitCode& exit) {
    auto a = std::make_shared<ApplyVerbOptions>();
    auto* apply = ocioCmd->add_subcommand(
        "apply", "Apply a manifold look directly (exact ManifoldTransform) to images");
    apply->add_option("manifold", a->manifold, ".cmf file")->required();
    addBatchOptions(apply, a->batch);
    addLookOptions(apply, a->look);
    apply
        ->add_option(
            "--type", a->dataType,
            "Output storage: uint8, uint16, half, float (default: the input's where the format "
            "stores it, as oiiotool keeps it; docs/filters.md)")
        ->check(CLI::IsMember({"uint8", "uint16", "half", "float"}));
    apply
        ->add_option("--quality", a->quality,
                     "exact: the look per pixel (reference); table: a 3D table whose nodes are "
                     "evaluated as the images need them, ~45x faster, mean error ~0.1 CIEDE2000 "
                     "at 65 (docs/ocio.md)")
        ->check(CLI::IsMember({"exact", "table"}))
        ->capture_default_str();
    apply
        ->add_option("--table-size", a->tableSize,
                     "Table nodes per axis for --quality table (3..129)")
        ->capture_default_str();
    apply->add_flag("--no-cache", a->noCache,
                    "--quality table: neither read nor keep evaluated table nodes in the cache "
                    "($APPEAR_CACHE_DIR, else $XDG_CACHE_HOME/appear/look-nodes, else "
                    "~/.cache/appear/look-nodes; safe to delete)");
    apply->footer(
        "Examples:\n  appear ocio apply banana.cmf photo.exr --strength 0.7 -o graded.exr\n"
        "  appear ocio apply banana.cmf shots/ --style shift --shift 0.2 --out-dir graded/ --jobs "
        "2\n"
        "  appear ocio apply banana.cmf plate.exr --quality table --type float -o "
        "plate.graded.exr\n"
        "Continues past a bad image and exits 1 if any failed.");
    apply->callback([a, &exit] { exit.value = runApply(*a); });
}

void addOcioVerb(CLI::App& app, ExitCode& exit) {
    auto* ocioCmd =
        app.add_subcommand("ocio", "Manifold looks for OpenColorIO pipelines: bake, config, apply");
    ocioCmd->require_subcommand(1);
    ocioCmd->footer(
        "Examples:\n  appear ocio bake fruit.cmf --strength 0.7 --out-dir looks/\n"
        "  OCIO=looks/config.ocio ocioconvert photo.exr 'Linear Rec.709' graded.exr fruit_project\n"
        "  appear ocio config fruit.cmf --base studio/config.ocio --out-dir studio-looks/\n"
        "  appear ocio apply fruit.cmf photo.exr --strength 0.7 -o graded.exr\n"
        "Run `appear ocio VERB --help` for a verb's options.");
    addBakeVerb(ocioCmd, false, exit);
    addBakeVerb(ocioCmd, true, exit);
    addApplyVerb(ocioCmd, exit);
}

}  // namespace appear::cli
