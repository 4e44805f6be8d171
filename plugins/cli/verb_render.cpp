// appear render: a scene's cameras by one of the reference renderers (issue 17): a linear OpenEXR
// with the AOVs as layers, a display PNG beside it, and a JSON sidecar with the effect plan, the
// timings, the rays cast and the convergence record; batch over scenes like the image verbs.

#include <cstdio>
#include <filesystem>
#include <optional>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <appear/files/atomic_file.h>
#include <appear/files/cache_file.h>
#include <appear/image/tonemap.h>
#include <appear/oiio/exr_layers.h>
#include <appear/oiio/image_io.h>
#include <appear/openmesh/scene_io.h>
#include <appear/radiance/cached_render.h>
#include <appear/radiance/spherical_harmonics.h>
#include <appear/render/ray_tracer.h>
#include <appear/render/render_frame.h>
#include <appear/scene/cameras.h>
#include <appear/util/error.h>

#include "all_or_nothing.h"
#include "batch.h"
#include "progress_bar.h"
#include "usage_error.h"
#include "validators.h"
#include "verbs.h"

namespace appear::cli {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
    BatchOptions batch;
    std::string method = "path", camera = "0", size;
    RenderParams params;
    CachedRenderParams caches;  // prc, ic, rc
    bool cachesOut = false, equalSolidAngles = false;
    double exposure = 0;
    bool cached() const { return method == "prc" || method == "ic" || method == "rc"; }
};

// --camera: an index or "all".
std::optional<int> cameraChoice(const std::string& text) {
    if (text == "all") return std::nullopt;
    try {
        size_t used = 0;
        const int i = std::stoi(text, &used);
        if (used == text.size() && i >= 0) return i;
    } catch (const std::exception&) {
    }
    throw UsageError("--camera " + text + ": give a camera index (0, 1, ...) or all");
}

// --size WxH; 0x0 when not given (the cameras' own).
std::pair<int, int> sizeChoice(const std::string& text) {
    if (text.empty()) return {0, 0};
    int w = 0, h = 0;
    char x = 0, rest = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 1 || h < 1)
        throw UsageError("--size " + text + ": give WIDTHxHEIGHT, e.g. 1280x720");
    return {w, h};
}

std::vector<oiio::ExrLayer> exrLayers(const RenderLayers& l) {
    const std::vector<std::string> rgb = {"R", "G", "B"}, xyz = {"X", "Y", "Z"};
    return {{"", rgb, l.beauty},
            {"emitted", rgb, l.emitted},
            {"direct", rgb, l.direct},
            {"indirect_diffuse", rgb, l.indirectDiffuse},
            {"indirect_glossy", rgb, l.indirectGlossy},
            {"albedo", rgb, l.albedo},
            {"normal", xyz, l.normal},
            {"object", {"id"}, l.objectId, true},
            {"depth", {"Z"}, l.depth, true}};
}

nlohmann::json planJson(const EffectPlan& p) {
    nlohmann::json d = nlohmann::json::array();
    for (const EffectDecision& e : p.decisions)
        d.push_back({{"effect", e.effect}, {"on", e.on}, {"reason", e.reason}});
    return {{"bounces", p.bounces},
            {"requested_bounces", p.requestedBounces},
            {"brightest_albedo", p.brightestAlbedo},
            {"sharpest_exponent", p.sharpestExponent},
            {"map_exponent_limit", p.mapExponentLimit},
            {"decisions", d}};
}

nlohmann::json statsJson(const RenderStats& s) {
    nlohmann::json c = nlohmann::json::array();
    for (const ConvergencePoint& p : s.convergence)
        c.push_back({{"spp", p.samplesPerPixel},
                     {"seconds", p.seconds},
                     {"estimated_relative_error",
                      p.relativeError >= 0 ? nlohmann::json(p.relativeError) : nlohmann::json()}});
    return {{"seconds",
             {{"bvh", s.bvhSeconds}, {"gbuffer", s.gbufferSeconds}, {"render", s.renderSeconds}}},
            {"rays", s.rays},
            {"mrays_per_second", s.mraysPerSecond},
            {"memory_bytes", {{"bvh", s.bvhBytes}, {"buffers", s.bufferBytes}}},
            {"spp", s.samplesPerPixel},
            {"stopped_by_time_budget", s.stoppedByBudget},
            {"convergence", c}};
}

nlohmann::json cacheStatsJson(const CacheRenderStats& c, const CachedRenderParams& p) {
    const CacheShadingStats& s = c.shading;
    return {{"count", c.cacheCount},
            {"densified", c.densifiedCount},
            {"width", c.width},
            {"bounces", c.bounces},
            {"placement_radius", c.placementRadius},
            {"alpha", c.alpha},
            {"beta_degrees", p.shading.betaDegrees},
            {"recursion_steps", p.shading.recursionSteps},
            {"sh_order", p.method == CacheMethod::SphericalHarmonics ? nlohmann::json(p.shOrder)
                                                                     : nlohmann::json()},
            {"solid_angle_weights", p.preconvolution.solidAngleWeights},
            {"seconds",
             {{"place", c.placeSeconds},
              {"fill", c.fillSeconds},
              {"convolve", c.convolveSeconds},
              {"shade", c.shadeSeconds},
              {"bounces_after_the_first", c.bounceSeconds}}},
            {"fill_rays", c.fillRays},
            {"memory_bytes", {{"maps", c.cacheBytes}, {"convolved", c.convolvedBytes}}},
            {"bytes_per_cache", c.bytesPerCache()},
            {"mean_caches_per_pixel", s.meanCachesPerSample()},
            {"pixels_widened", s.widenedSamples},
            {"pixels_without_cache", s.uncachedSamples},
            {"negative_values_clamped", s.negativeClamped}};
}

// The plan in a few words for the progress line: what is on.
std::string planSummary(const EffectPlan& p) {
    std::string on;
    for (const EffectDecision& e : p.decisions)
        if (e.on && e.effect != "bounces") on += (on.empty() ? "" : ", ") + e.effect;
    return fmt::format("{} bounce(s){}{}", p.bounces, on.empty() ? "" : "; ", on);
}

// Where camera k's files go: the batch's output for one camera, else NAME-camK.exr beside it.
std::string cameraOutput(const std::string& out, size_t k, size_t cameras) {
    if (cameras == 1) return out;
    const fs::path p(out);
    return (p.parent_path() /
            fmt::format("{}-cam{}{}", p.stem().string(), k, p.extension().string()))
        .string();
}

BatchResult renderOne(const RenderOptions& o, const std::string& in, const std::string& out) {
    const openmesh::LoadedScene loaded = openmesh::readScene(in);
    const auto [width, height] = sizeChoice(o.size);
    const std::vector<Camera> cameras =
        camerasToRender(loaded.scene, cameraChoice(o.camera), width, height);
    std::vector<std::string> warnings = loaded.warnings;
    if (!hasLight(loaded.scene))
        warnings.push_back(
            "the scene has no light (no emissive material, point light or environment map), so "
            "it renders black: a scene file adds lights (docs/scene-file.md)");
    for (const std::string& w : warnings) fmt::print(stderr, "render: {}: warning: {}\n", in, w);
    AllOrNothing files;
    BatchResult result;
    result.row["warnings"] = warnings;
    nlohmann::json frames = nlohmann::json::array();
    std::string summary;
    // The cache methods build the scene's caches once for all its cameras.
    std::optional<RayTracer> tracer;
    std::optional<SceneCaches> caches;
    if (o.cached()) {
        tracer.emplace(loaded.scene.mesh);
        caches.emplace(buildSceneCaches(loaded.scene, *tracer, o.caches, terminalProgress(),
                                        o.batch.threadsPerJob(), cameras));
        if (o.cachesOut) {
            const std::string arc = fs::path(out).replace_extension(".arc").string();
            files.write(
                arc, [&](const std::string& p) { files::writeRadianceCaches(p, caches->filled); });
            result.row["caches_file"] = arc;
        }
    }
    for (size_t k = 0; k < cameras.size(); ++k) {
        RenderResult r;
        std::optional<CacheRenderStats> cacheStats;
        if (o.cached()) {
            CachedRenderResult c =
                renderWithCaches(loaded.scene, *tracer, cameras[k], *caches, o.caches,
                                 terminalProgress(), o.batch.threadsPerJob());
            r = std::move(c.render);
            cacheStats = c.caches;
        } else {
            r = renderFrame(loaded.scene, cameras[k], o.params, terminalProgress(),
                            o.batch.threadsPerJob());
        }
        const std::string exr = cameraOutput(out, k, cameras.size());
        const std::string png = fs::path(exr).replace_extension(".png").string();
        const std::string sidecar = fs::path(exr).replace_extension(".json").string();
        nlohmann::json frame = {{"camera", cameras[k].name},
                                {"width", cameras[k].width},
                                {"height", cameras[k].height},
                                {"method", o.method},
                                {"exr", exr},
                                {"png", png},
                                {"plan", planJson(r.plan)},
                                {"stats", statsJson(r.stats)}};
        if (cacheStats) frame["caches"] = cacheStatsJson(*cacheStats, o.caches);
        const std::vector<oiio::ExrLayer> layers = exrLayers(r.layers);
        files.write(exr, [&](const std::string& p) { oiio::writeExrLayers(p, layers); });
        files.write(png, [&](const std::string& p) {
            oiio::writeImage(p, exposedForDisplay(r.layers.beauty, o.exposure));
        });
        files.write(sidecar,
                    [&](const std::string& p) { files::writeFileAtomic(p, frame.dump(2) + "\n"); });
        frames.push_back(frame);
        summary =
            fmt::format("{} spp in {:.2f} s, {:.1f} Mrays/s; plan: {}", r.stats.samplesPerPixel,
                        r.stats.renderSeconds, r.stats.mraysPerSecond, planSummary(r.plan));
        if (cacheStats)
            summary +=
                fmt::format("; {} caches of {}²: fill {:.2f} s, convolve {:.2f} s, shade {:.2f} s",
                            cacheStats->cacheCount, cacheStats->width, cacheStats->fillSeconds,
                            cacheStats->convolveSeconds, cacheStats->shadeSeconds);
    }
    files.commit();
    result.row["frames"] = frames;
    result.summary = cameras.size() == 1 ? summary : fmt::format("{} cameras", cameras.size());
    return result;
}

}  // namespace

void addRenderVerb(CLI::App& app, ExitCode& exit) {
    auto o = std::make_shared<RenderOptions>();
    o->batch.inputExtensions = {".json", ".obj", ".ply", ".off", ".stl"};
    o->batch.unit = "scene";
    auto* cmd = app.add_subcommand(
        "render", "Render scenes: reference renderers and radiance caching (prc, ic, rc)");
    cmd->footer(
        "Writes OUT.exr (linear; layers: beauty R,G,B, emitted, direct, indirect_diffuse,\n"
        "indirect_glossy, albedo, normal, object.id, depth.Z), OUT.png (the beauty for display:\n"
        "times 2^exposure, clamped, sRGB) and OUT.json (the effect plan, seconds per stage, rays,\n"
        "Mrays/s, memory, and the estimated error after each pass).\n"
        "Methods: direct (emission + direct light), path (path tracing, the reference), gather\n"
        "(the thesis's one-bounce gather from each pixel's centre, what the caches "
        "approximate),\n"
        "and radiance caching (the direct term plus one bounce from caches on the surfaces,\n"
        "docs/radiance.md): prc (pre-convolved, the thesis's), ic (irradiance caching, diffuse\n"
        "only), rc (SH radiance caching of --sh-order n). Their OUT.json adds a \"caches\" block\n"
        "(seconds to place, fill, convolve and shade; memory; caches per pixel; fallbacks).\n\n"
        "Examples:\n"
        "  appear render cornell_box.json -o cornell.exr\n"
        "  appear render cornell_box.json --method direct --light-samples 16 -o direct.exr\n"
        "  appear render scenes/ --method path --spp 256 --time-budget 60 --out-dir renders/\n"
        "  appear render bunny.off --size 1280x720 --shard 0/4 --out-dir renders/\n"
        "  appear render cornell_box.json --method prc --size 1280x720 -o prc.exr\n"
        "  appear render bunny_glossy_floor.json --method rc --sh-order 15 --caches 2048 -o "
        "rc.exr\n"
        "  appear render cornell_box.json --method prc --recursion 2 --caches-out -o prc.exr");
    addBatchOptions(cmd, o->batch);
    cmd->add_option("--method", o->method, "direct, path, gather, prc, ic or rc")
        ->check(CLI::IsMember({"direct", "path", "gather", "prc", "ic", "rc"}))
        ->capture_default_str();
    cmd->add_option("--camera", o->camera, "Camera index in the scene, or all")
        ->capture_default_str();
    cmd->add_option("--size", o->size, "Resolution WIDTHxHEIGHT instead of the cameras' own");
    auto* spp = cmd->add_option("--spp", o->params.samplesPerPixel,
                                "Samples per pixel (at most; default 64, prc/ic/rc 4: their "
                                "direct term's)");
    spp->check(CLI::Range(1, 1 << 20));
    auto* bounces = cmd->add_option(
        "--bounces", o->params.bounces,
        "path: reflections per path (1 = direct light; default 8); gather: indirect "
        "reflections after the direct one (default 1, the thesis's reference); prc/ic/rc: "
        "bounces through the caches (default 1, at most 16)");
    bounces->check(CLI::Range(0, 1024));
    cmd->add_option("--light-samples", o->params.lightSamples,
                    "direct: area-light samples per pixel sample")
        ->check(CLI::Range(1, 4096))
        ->capture_default_str();
    cmd->add_option("--time-budget", o->params.timeBudgetSeconds,
                    "Seconds per frame; stops when no further sample fits (0 = none)")
        ->check(nonNegative());
    cmd->add_option("--seed", o->params.seed, "Random seed")->capture_default_str();
    cmd->add_option("--exposure", o->exposure, "Stops of exposure for the PNG")
        ->capture_default_str();
    CachedRenderParams& c = o->caches;
    cmd->add_option("--caches", c.placement.count, "prc/ic/rc: number of caches")
        ->check(CLI::Range(1, 1000000))
        ->capture_default_str();
    cmd->add_option("--densify", c.densify.extra,
                    "prc/ic/rc: add up to N caches where the cameras' views show creases, tight "
                    "curves and silhouettes")
        ->check(CLI::Range(0, 1000000))
        ->capture_default_str();
    cmd->add_option("--cache-width", c.fill.width,
                    "prc/ic/rc: texels per side of each cache's paraboloid map (a power of two; "
                    "default from the scene: 32, or 64 for Phong lobes sharper than g = 128)")
        ->check(CLI::IsMember({4, 8, 16, 32, 64, 128, 256}));
    cmd->add_option("--alpha", c.alphaRadii,
                    "prc/ic/rc: search radius in cache radii (neighbours lie about 2 apart)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--beta", c.shading.betaDegrees,
                    "prc/ic/rc: widest angle between a pixel's and a cache's normal (degrees)")
        ->check(CLI::Range(1.0, 90.0))
        ->capture_default_str();
    cmd->add_option("--recursion", c.shading.recursionSteps,
                    "prc: recursive distance-impostor lookup steps")
        ->check(CLI::Range(0, 8))
        ->capture_default_str();
    cmd->add_option("--sh-order", c.shOrder, "rc: SH bands n (n² coefficients)")
        ->check(CLI::Range(1, kMaxShOrder))
        ->capture_default_str();
    cmd->add_option("--fill-light-samples", c.fill.lightSamples,
                    "prc/ic/rc: shadow rays per cache texel's hit")
        ->check(CLI::Range(1, 64))
        ->capture_default_str();
    cmd->add_flag("--equal-solid-angles", o->equalSolidAngles,
                  "prc/ic/rc: weigh every texel the same, as the thesis (no Jacobian)");
    cmd->add_flag(
        "--caches-out", o->cachesOut,
        "prc/ic/rc: also write the filled caches as OUT.arc (docs/radiance-cache-file.md)");
    cmd->add_flag("--ignore-plan", o->params.ignorePlan,
                  "Simulate every effect the method has, even those the plan skips");
    cmd->callback([o, &exit, bounces, spp] {
        if (o->cached()) {
            if (bounces->count() > 0 && (o->params.bounces < 1 || o->params.bounces > 16))
                throw UsageError("--bounces " + std::to_string(o->params.bounces) + ": " +
                                 o->method + " takes 1 to 16 bounces through the caches");
            o->caches.bounces = bounces->count() > 0 ? o->params.bounces : 1;
            if (spp->count() == 0) o->params.samplesPerPixel = 4;
            o->caches.method = parseCacheMethod(o->method);
            o->caches.direct = o->params;
            o->caches.placement.seed = o->caches.fill.seed = o->params.seed;
            o->caches.preconvolution.solidAngleWeights = !o->equalSolidAngles;
            o->params.bounces = o->caches.bounces;  // as the settings record it
        } else {
            o->params.method = parseRenderMethod(o->method);
            if (bounces->count() == 0) o->params.bounces = o->method == "gather" ? 1 : 8;
        }
        sizeChoice(o->size), cameraChoice(o->camera);  // usage errors before any scene is read
        nlohmann::json settings = {{"method", o->method},
                                   {"spp", o->params.samplesPerPixel},
                                   {"bounces", o->params.bounces},
                                   {"light_samples", o->params.lightSamples},
                                   {"time_budget_seconds", o->params.timeBudgetSeconds},
                                   {"seed", o->params.seed}};
        if (o->cached()) {
            const CachedRenderParams& cp = o->caches;
            settings["caches"] = {{"count", cp.placement.count},
                                  {"bounces", cp.bounces},
                                  {"densify", cp.densify.extra},
                                  {"width", cp.fill.width},
                                  {"alpha", cp.alphaRadii},
                                  {"beta", cp.shading.betaDegrees},
                                  {"recursion", cp.shading.recursionSteps},
                                  {"sh_order", cp.shOrder},
                                  {"fill_light_samples", cp.fill.lightSamples},
                                  {"solid_angle_weights", cp.preconvolution.solidAngleWeights}};
        }
        exit.value = runBatch(
            "render", o->batch, ".exr",
            [&](const std::string& in, const std::string& out) { return renderOne(*o, in, out); },
            settings);
    });
}

}  // namespace appear::cli
