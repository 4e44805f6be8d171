// Radiance caching's accuracy against time (issue 18, thesis §3.3, Figs. 3.4 and 3.6-3.10): on
// the Cornell box with a glossy floor (g = 80) and back wall (g = 200, about the sharpest lobe SH
// of order 15 represents, n² = 225), the bunny on a glossy floor (g = 60) and the diffuse
// Cornell box, every cache method on the same G-buffer against
// the gather reference (one bounce, what the caches approximate).
//
// The error is the caches' alone: each method's indirect light is added to the reference's own
// emission and direct light, and compared with the reference's beauty (relative RMSE over the
// RGB values, and mean CIEDE2000 of the images as displayed). The time is the per-pixel shading
// (the gathering and the lookups, median of the runs); the building stages (filling, the
// pre-convolution or SH projection) are columns of their own.
//
// Families: prc over the map width w = 8 .. 64 (with 2 recursive lookups, and with the thesis's
// equal solid angles: the Jacobian correction off), rc over SH orders 2 .. 15, ic, prc with
// 0 .. 4 recursive lookups,
// and prc over the cache count N, the caches added where the view shows detail, the search
// radius α and the normal angle β. Writes per scene
// radiance_<scene>.csv and .png (the methods' error against shading time), radiance_params_
// <scene>.csv and .png (prc's parameters), radiance_cost_<scene>.png (Fig. 3.4: nanoseconds per
// pixel against the directional detail, texels w² or coefficients n²), the
// images side by side (radiance_<scene>_images.png: the path tracer, the gather, prc, rc, ic),
// and prints the equal-error comparison of prc against rc of order 15.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <appear/color/image_comparison.h>
#include <appear/image/tonemap.h>
#include <appear/oiio/image_io.h>
#include <appear/openmesh/scene_io.h>
#include <appear/radiance/cached_render.h>
#include <appear/render/direct_light.h>
#include <appear/render/gbuffer.h>
#include <appear/render/lights.h>
#include <appear/render/ray_tracer.h>
#include <appear/render/render_frame.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>
#include <appear/util/timer.h>

#include "bench_images.h"
#include "sweep.h"

using namespace appear;

namespace {

struct Frame {
    Scene scene;
    Camera camera;
    std::optional<RayTracer> tracer;
    GBuffer gbuffer;
    Image base;       // the reference's emission + direct light
    Image reference;  // the gather's beauty
    // The reference's own noise in the error's unit, from its two independent halves: the
    // error each method is charged is sqrt(max(0, RMSE² − noise²)), the part the noise does
    // not explain (without it every method below the noise reads the same).
    double noise = 0;
    std::vector<uint8_t> measured;  // pixels compared: not an emitter seen directly
    Image path;                     // the path tracer's beauty (2 reflections), for the columns
};

// base + the indirect light, as an image.
Image withIndirect(const Image& base, const IndirectLight& light) {
    Image out = base;
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) {
            const size_t p = size_t(y) * size_t(out.width()) + size_t(x);
            const Rgb v = light.diffuse[p] + light.glossy[p];
            out.at(x, y, 0) += float(v.r), out.at(x, y, 1) += float(v.g),
                out.at(x, y, 2) += float(v.b);
        }
    return out;
}

// The relative RMSE of a against b over the measured pixels' RGB values: an emitter seen
// directly (the light itself) is left out, where pixel filters differ by its whole radiance.
// The RMSE of a against b, relative to the mean of `scale` (b by default).
double relativeRmse(const Image& a, const Image& b, const std::vector<uint8_t>& measured,
                    const Image* scale = nullptr) {
    double se = 0, sum = 0, n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            if (!measured[size_t(y) * size_t(a.width()) + size_t(x)]) continue;
            for (int c = 0; c < 3; ++c) {
                const double d = double(a.at(x, y, c)) - b.at(x, y, c);
                se += d * d, sum += (scale ? *scale : b).at(x, y, c), n += 1;
            }
        }
    return sum > 0 ? std::sqrt(se / n) / (sum / n) : 0.0;
}

// indirect diffuse + glossy of a render.
Image indirectOf(const RenderLayers& l) {
    Image out = l.indirectDiffuse;
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x)
            for (int c = 0; c < 3; ++c) out.at(x, y, c) += l.indirectGlossy.at(x, y, c);
    return out;
}

// Floored at 1e-4: a method the reference's noise explains entirely reads as 1e-4 (so that the
// log-scale plots keep it), far below every error measured.
double beyondNoise(double error, double noise) {
    return std::max(1e-4, std::sqrt(std::max(0.0, error * error - noise * noise)));
}

struct Config {
    std::string family, variant;
    CachedRenderParams params;
    double detail = 1;  // directional detail: w² texels, n² coefficients, 1 for ic
};

class RadianceSweep {
  public:
    RadianceSweep(Frame& f, const bench::SweepOptions& o, const std::string& name)
        : m_frame(f),
          m_options(o),
          m_name(name),
          m_methods("radiance_" + name,
                    "Radiance caching, " + name + ": the methods, error vs shading time",
                    "relative RMSE vs gather", o),
          m_params("radiance_params_" + name,
                   "Radiance caching, " + name + ": prc, by parameter, error vs shading time",
                   "relative RMSE vs gather", o) {}

    IndirectLight run(const Config& c) {
        const SceneCaches caches =
            buildSceneCaches(m_frame.scene, *m_frame.tracer, c.params, {}, 2, {m_frame.camera});
        CacheShadingParams shading = c.params.shading;
        shading.alpha = caches.stats.alpha;
        const CacheShadingInput input{&caches.filled, &caches.preconvolved, &caches.sh};
        IndirectLight light;
        CacheShadingStats stats;
        // The methods on one plot, prc's parameter sweeps on another (one plot of all is a tangle).
        bench::Sweep& sweep = c.family == "prc" || c.family == "rc" || c.family == "ic" ||
                                      c.family == "prc-equal-solid-angles" ||
                                      c.family == "prc-recursion-2"
                                  ? m_methods
                                  : m_params;
        sweep.measure(
            c.family, c.variant,
            [&] {
                light = shadeFromCaches(m_frame.gbuffer, m_frame.camera.eye, c.params.method, input,
                                        shading, 2, &stats);
            },
            [&] {
                return beyondNoise(relativeRmse(withIndirect(m_frame.base, light),
                                                m_frame.reference, m_frame.measured),
                                   m_frame.noise);
            },
            {});
        const Image image = withIndirect(m_frame.base, light);
        const double pixels = double(m_frame.gbuffer.width) * m_frame.gbuffer.height;
        bench::SweepRow& row = sweep.rowsMutable().back();
        row.extra = {
            {"mean_delta_e00", compareImages(image, m_frame.reference).stats.mean},
            {"relative_rmse_vs_path", relativeRmse(image, m_frame.path, m_frame.measured)},
            {"mean_delta_e00_vs_path", compareImages(image, m_frame.path).stats.mean},
            {"raw_relative_rmse", relativeRmse(image, m_frame.reference, m_frame.measured)},
            {"fill_seconds", caches.stats.fillSeconds},
            {"convolve_seconds", caches.stats.convolveSeconds},
            {"ns_per_pixel", row.seconds / pixels * 1e9},
            {"ns_per_cache_evaluation",
             stats.cacheEvaluations > 0 ? row.seconds / double(stats.cacheEvaluations) * 1e9 : 0},
            {"caches_per_pixel", stats.meanCachesPerSample()},
            {"bytes_per_cache", caches.stats.bytesPerCache()},
            {"directional_detail", c.detail},
            {"negative_clamped", double(stats.negativeClamped)},
            {"pixels_without_cache", double(stats.uncachedSamples)}};
        return light;
    }

    void write() {
        m_methods.write();
        m_params.write();
        writeCostPlot();
        equalErrorSummary();
    }

  private:
    // Fig. 3.4: per-pixel cost against the directional detail for prc, rc and ic.
    void writeCostPlot() const {
        const std::string base = m_options.outDir + "/radiance_" + m_name;
        std::ostringstream gp;
        gp << "set terminal pngcairo size 900,560 noenhanced font 'sans,11'\n"
           << "set output '" << m_options.outDir << "/radiance_cost_" << m_name << ".png'\n"
           << "set title 'Per-pixel shading cost vs directional detail (" << m_name
           << ", Fig. 3.4)'\nset xlabel 'texels w^2 (prc) or coefficients n^2 (rc)'\n"
           << "set ylabel 'ns per pixel'\nset logscale x\nset grid\nset key top left\n"
           << "set datafile separator ','\nplot ";
        const char* families[] = {"prc", "rc", "ic"};
        for (int i = 0; i < 3; ++i)
            gp << (i ? ", " : "") << "'" << base << ".csv' skip 1 using (strcol(1) eq '"
               << families[i] << "' ? $15 : 1/0):11 with linespoints pt 7 title '" << families[i]
               << "'";
        gp << "\n";
        const std::string script = base + "_cost.gp";
        std::ofstream(script) << gp.str();
        if (std::system("command -v gnuplot >/dev/null 2>&1") == 0)
            (void)std::system(("gnuplot '" + script + "' 2>/dev/null").c_str());
        std::remove(script.c_str());
    }

    // The cheapest prc at least as accurate as rc of order 15, and the ratio of their times.
    void equalErrorSummary() const {
        const bench::SweepRow* rc15 = nullptr;
        for (const auto& r : m_methods.rows())
            if (r.family == "rc" && r.variant == "n=15") rc15 = &r;
        if (!rc15) return;
        const bench::SweepRow* best = nullptr;
        // Any prc configuration with its Jacobian correction (the parameter sweeps included).
        for (const bench::Sweep* sweep : {&m_methods, &m_params})
            for (const auto& r : sweep->rows())
                if (r.family.rfind("prc", 0) == 0 && r.family != "prc-equal-solid-angles" &&
                    r.error <= rc15->error && (!best || r.seconds < best->seconds))
                    best = &r;
        const auto extra = [](const bench::SweepRow& r, const std::string& k) {
            for (const auto& [name, v] : r.extra)
                if (name == k) return v;
            return 0.0;
        };
        if (!best) {
            std::printf("equal error (%s): no prc reaches rc n=15's relative RMSE %.4f\n",
                        m_name.c_str(), rc15->error);
            return;
        }
        const double rcTotal = rc15->seconds + extra(*rc15, "convolve_seconds");
        const double prcTotal = best->seconds + extra(*best, "convolve_seconds");
        std::printf(
            "equal error (%s): rc n=15 relative RMSE %.4f, shading %.4f s (+ projection %.3f s); "
            "%s %s relative RMSE %.4f, shading %.4f s (+ pre-convolution %.3f s): shading "
            "ratio prc/rc %.3f, with the per-cache stage %.3f\n",
            m_name.c_str(), rc15->error, rc15->seconds, extra(*rc15, "convolve_seconds"),
            best->family.c_str(), best->variant.c_str(), best->error, best->seconds,
            extra(*best, "convolve_seconds"), best->seconds / rc15->seconds, prcTotal / rcTotal);
    }

    Frame& m_frame;
    bench::SweepOptions m_options;
    std::string m_name;
    bench::Sweep m_methods, m_params;
};

CachedRenderParams defaults(const bench::SweepOptions& o) {
    CachedRenderParams p;
    p.placement.count = o.smoke ? 128 : 4096;
    p.fill.width = 32;  // the sweeps vary it themselves; the plan would pick 64 for g = 200
    return p;
}

void writeImages(const std::string& path, const std::vector<Image>& images) {
    const int w = images[0].width(), h = images[0].height();
    Image strip(w * int(images.size()), h, 3, 0.0f);
    for (size_t k = 0; k < images.size(); ++k)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c) strip.at(int(k) * w + x, y, c) = images[k].at(x, y, c);
    oiio::writeImage(path, exposedForDisplay(strip, 1.0));
}

void sweepScene(const std::string& name, const std::string& file, const bench::SweepOptions& o) {
    Frame f;
    f.scene = openmesh::readScene(file).scene;
    f.camera = f.scene.cameras.at(0);
    const double aspect = double(f.camera.width) / f.camera.height;
    f.camera.height = o.smoke ? 36 : o.quick ? 180 : 240;
    f.camera.width = int(std::lround(f.camera.height * aspect));
    f.tracer.emplace(f.scene.mesh);
    f.gbuffer = renderGBuffer(f.scene, *f.tracer, f.camera);
    // The reference in two independent halves, averaged; their difference measures its noise.
    RenderParams ref;
    ref.method = RenderMethod::Gather, ref.bounces = 1;
    ref.samplesPerPixel = o.smoke ? 2 : o.quick ? 256 : 1024;
    Timer timer;
    ref.seed = 7;
    const RenderResult half1 = renderFrame(f.scene, *f.tracer, f.camera, ref, {}, 2, nullptr);
    ref.seed = 8;
    const RenderResult half2 = renderFrame(f.scene, *f.tracer, f.camera, ref, {}, 2, nullptr);
    const RenderLayers &a = half1.layers, &b = half2.layers;
    const int width = f.camera.width, height = f.camera.height;
    f.reference = Image(width, height, 3, 0.0f), f.base = Image(width, height, 3, 0.0f);
    f.measured.assign(size_t(width) * size_t(height), 1);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) {
                f.reference.at(x, y, c) = 0.5f * (a.beauty.at(x, y, c) + b.beauty.at(x, y, c));
                f.base.at(x, y, c) = 0.5f * (a.emitted.at(x, y, c) + a.direct.at(x, y, c) +
                                             b.emitted.at(x, y, c) + b.direct.at(x, y, c));
            }
    // Emitters seen directly and the pixels next to them, where a jittered pixel filter (the
    // path tracer's) differs from the gather's centre ray by a share of the light's radiance.
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int u = std::clamp(x + dx, 0, width - 1),
                              v = std::clamp(y + dy, 0, height - 1);
                    if (a.emitted.at(u, v, 0) + a.emitted.at(u, v, 1) + a.emitted.at(u, v, 2) > 0)
                        f.measured[size_t(y) * size_t(width) + size_t(x)] = 0;
                }
    // Halves A and B each carry noise σ in their indirect light (the direct light is the same
    // base for every method): RMSE(A, B) = √2 σ, and their mean's σ / √2.
    f.noise = relativeRmse(indirectOf(a), indirectOf(b), f.measured, &f.reference) / 2;
    std::printf(
        "%s: %dx%d, gather reference 2 x %d spp in %.1f s, its noise (relative RMSE) "
        "%.4f\n",
        name.c_str(), width, height, ref.samplesPerPixel, timer.seconds(), f.noise);

    // The path tracer (its pixels jittered over their area, unlike the gather's and the caches'
    // centre rays: edges differ by their antialiasing).
    RenderParams path;
    path.method = RenderMethod::Path, path.bounces = 2, path.seed = 11;
    path.samplesPerPixel = o.smoke ? 2 : o.quick ? 256 : 1024;
    const RenderResult traced = renderFrame(f.scene, *f.tracer, f.camera, path, {}, 2, nullptr);
    f.path = traced.layers.beauty;

    RadianceSweep sweep(f, o, name);
    const std::vector<int> widths =
        o.smoke ? std::vector<int>{8, 16} : std::vector<int>{8, 16, 32, 64};
    const std::vector<int> orders =
        o.smoke ? std::vector<int>{2, 4} : std::vector<int>{2, 4, 6, 8, 10, 12, 15};
    std::optional<IndirectLight> prc32, rc15, ic;
    for (int w : widths) {
        Config c{"prc", "w=" + std::to_string(w), defaults(o), double(w) * w};
        c.params.fill.width = w;
        IndirectLight l = sweep.run(c);
        if (w == 32) prc32 = std::move(l);
        c.family = "prc-recursion-2";
        c.params.shading.recursionSteps = 2;
        sweep.run(c);
        c.family = "prc-equal-solid-angles";
        c.params.shading.recursionSteps = 0;
        c.params.preconvolution.solidAngleWeights = false;
        sweep.run(c);
    }
    for (int n : orders) {
        Config c{"rc", "n=" + std::to_string(n), defaults(o), double(n) * n};
        c.params.method = CacheMethod::SphericalHarmonics, c.params.shOrder = n;
        IndirectLight l = sweep.run(c);
        if (n == 15) rc15 = std::move(l);
    }
    {
        Config c{"ic", "w=32", defaults(o), 1};
        c.params.method = CacheMethod::Irradiance;
        ic = sweep.run(c);
    }
    for (int d : {8, 16, 32}) {
        Config c{"prc-diffuse-source", "source=" + std::to_string(d), defaults(o), 32 * 32};
        c.params.preconvolution.diffuseSourceWidth = d;
        sweep.run(c);
    }
    for (int k : o.smoke ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 1, 2, 3, 4}) {
        Config c{"prc-recursion", "steps=" + std::to_string(k), defaults(o), 32 * 32};
        c.params.shading.recursionSteps = k;
        sweep.run(c);
    }
    if (!o.smoke) {
        for (int n : o.quick ? std::vector<int>{1024, 4096, 8192}
                             : std::vector<int>{1024, 2048, 4096, 8192, 16384}) {
            Config c{"prc-count", "N=" + std::to_string(n), defaults(o), 32 * 32};
            c.params.placement.count = n;
            sweep.run(c);
        }
        for (int extra : {1024, 4096}) {
            Config c{"prc-densify", "extra=" + std::to_string(extra), defaults(o), 32 * 32};
            c.params.densify.extra = extra;
            sweep.run(c);
        }
        for (double alpha : {1.5, 2.0, 3.0, 4.0, 6.0}) {
            std::ostringstream v;
            v << "alpha=" << alpha;
            Config c{"prc-alpha", v.str(), defaults(o), 32 * 32};
            c.params.alphaRadii = alpha;
            sweep.run(c);
        }
        for (double beta : {10.0, 20.0, 30.0, 45.0, 60.0}) {
            std::ostringstream v;
            v << "beta=" << beta;
            Config c{"prc-beta", v.str(), defaults(o), 32 * 32};
            c.params.shading.betaDegrees = beta;
            sweep.run(c);
        }
    }
    sweep.write();
    if (prc32 && rc15 && ic) {
        const Image prc = withIndirect(f.base, *prc32);
        std::printf(
            "%s: prc w=32 against the path tracer (%d spp, 2 bounces, estimated relative "
            "error %.4f): relative RMSE %.4f, mean dE00 %.3f; against the gather: %.4f "
            "(beyond its noise %.4f), %.3f\n",
            name.c_str(), path.samplesPerPixel, traced.stats.convergence.back().relativeError,
            relativeRmse(prc, traced.layers.beauty, f.measured),
            compareImages(prc, traced.layers.beauty).stats.mean,
            relativeRmse(prc, f.reference, f.measured),
            beyondNoise(relativeRmse(prc, f.reference, f.measured), f.noise),
            compareImages(prc, f.reference).stats.mean);
        writeImages(o.outDir + "/radiance_" + name + "_images.png",
                    {traced.layers.beauty, f.reference, prc, withIndirect(f.base, *rc15),
                     withIndirect(f.base, *ic)});
        std::printf("%s: images (path tracer, gather, prc w=32, rc n=15, ic) in %s\n", name.c_str(),
                    (o.outDir + "/radiance_" + name + "_images.png").c_str());
    }
}

// Filling 4096 caches of 32² against Embree alone casting the same rays: each inside texel's
// ray, and from each hit one shadow ray towards a point on the lights (the fill's one light
// sample), with nothing else done. Both timed in this process, medians.
void fillAgainstRaysAlone(const std::string& name, const std::string& file,
                          const bench::SweepOptions& o) {
    const Scene scene = openmesh::readScene(file).scene;
    const RayTracer tracer(scene.mesh);
    const LightSet lights = collectLights(scene);
    CachePlacementParams placement;
    placement.count = o.smoke ? 64 : 4096;
    const std::vector<CachePoint> points = placeCaches(scene, placement).points;
    CacheFillParams fill;
    fill.width = 32, fill.reflectedOnly = true;
    const ParaboloidGrid grid = paraboloidGrid(fill.width);
    RadianceCaches caches;
    CacheFillStats stats;
    const double fillSeconds = bench::timeMedian(
        [&] { caches = fillCaches(scene, tracer, lights, points, grid, fill, 2, {}, &stats); }, o);
    uint64_t rays = 0;
    const double aloneSeconds = bench::timeMedian(
        [&] {
            std::atomic<uint64_t> cast{0};
            parallelFor(
                0, int64_t(caches.count()),
                [&](int64_t i) {
                    prepareThreadForTracing();
                    Rng rng(7, uint64_t(i));
                    uint64_t n = 0;
                    for (size_t t = 0; t < caches.texelsPerCache(); ++t) {
                        if (!grid.inside(int(t))) continue;
                        const Ray ray = texelRay(caches, grid, size_t(i), t);
                        const Hit hit = tracer.intersect(ray);
                        ++n;
                        if (!hit.hit() || lights.triangles.empty()) continue;
                        const LightPoint lp =
                            sampleLightPoint(lights, rng.uniformDouble(), rng.uniformDouble());
                        Ray shadow;
                        shadow.origin = ray.origin + hit.t * 0.9999f * ray.direction;
                        shadow.direction = glm::vec3(lp.position) - shadow.origin;
                        shadow.tfar = 0.9999f;
                        (void)tracer.occluded(shadow);
                        ++n;
                    }
                    cast += n;
                },
                2);
            rays = cast.load();
        },
        o);
    std::printf(
        "fill (%s, %zu caches of 32²): %.3f s, %.1f M rays; Embree alone casting the "
        "same rays: %.3f s, %.1f M rays; ratio %.2f\n",
        name.c_str(), caches.count(), fillSeconds, double(stats.rays) * 1e-6, aloneSeconds,
        double(rays) * 1e-6, fillSeconds / aloneSeconds);
}

}  // namespace

int main(int argc, char** argv) {
    const bench::SweepOptions o = bench::parseSweepOptions(
        argc, argv, "Radiance caching (prc, rc, ic) error vs shading time against the gather");
    bool any = false;
    for (const auto& [name, file] :
         {std::pair<std::string, std::string>{"cornell_glossy", "cornell_glossy.json"},
          {"bunny_glossy", "bunny_glossy_floor.json"},
          {"cornell", "cornell_box.json"}}) {
        const std::string path = bench::findSample(file);
        if (path.empty()) {
            std::fprintf(stderr, "sweep radiance: sample %s not fetched (scripts/fetch-samples)\n",
                         file.c_str());
            continue;
        }
        sweepScene(name, path, o);
        any = true;
        if (name == "cornell" || o.smoke) fillAgainstRaysAlone(name, path, o);
        if (o.smoke) break;
    }
    return any ? 0 : 77;  // skipped (ctest's SKIP_RETURN_CODE) without the samples
}
