// Ray casting throughput (issue 17): appear's RayTracer on the sample scenes, coherent primary
// rays in packets of 8 and one by one, incoherent rays (cosine-distributed from points on the
// surfaces) one by one and in packets, each beside a plain rtcIntersect1 loop over the same rays
// in the same run: the baseline that says what the wrapper costs. Counter Mrays/s; 2 threads.
// Scenes: the samples' Cornell box (OBJ) and CGAL's bunny (OFF), from $APPEAR_SAMPLES.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include <appear/openmesh/scene_io.h>
#include <appear/render/camera_rays.h>
#include <appear/render/direct_light.h>
#include <appear/render/lights.h>
#include <appear/render/ray_tracer.h>
#include <appear/render/render_frame.h>
#include <appear/render/surface.h>
#include <appear/scene/phong.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

#include "bench_images.h"

namespace {

using namespace appear;
using bench::findSample;

struct BenchScene {
    Scene scene;
    std::unique_ptr<RayTracer> tracer;
    std::vector<Ray> primary, incoherent;
};

// The camera looks at the mesh's bounding box from its front (+z side), 640 x 480.
Camera framing(const TriangleMesh& m) {
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const glm::vec3& p : m.positions)
        lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double radius = 0.5 * glm::length(hi - lo);
    Camera c;
    c.target = centre;
    c.eye = centre + glm::dvec3(0, 0, 2.2 * radius);
    c.verticalFovDegrees = 40, c.width = 640, c.height = 480;
    return c;
}

const BenchScene* scene(const std::string& name) {
    static std::map<std::string, std::unique_ptr<BenchScene>> cache;
    if (auto it = cache.find(name); it != cache.end()) return it->second.get();
    const std::string path = findSample(name);
    if (path.empty()) return nullptr;
    auto b = std::make_unique<BenchScene>();
    b->scene = openmesh::readScene(path).scene;
    b->tracer = std::make_unique<RayTracer>(b->scene.mesh);
    const Camera c = framing(b->scene.mesh);
    const CameraFrame f = cameraFrame(c);
    // Primary rays in the order the G-buffer traces them: 4 x 2 blocks, row of blocks by row.
    for (int by = 0; by < c.height / 2; ++by)
        for (int bx = 0; bx < c.width / 4; ++bx)
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 4; ++i)
                    b->primary.push_back(primaryRay(f, 4 * bx + i + 0.5, 2 * by + j + 0.5));
    // Incoherent: from the primary hits, a cosine-distributed bounce each (a diffuse path).
    prepareThreadForTracing();
    Rng rng(7);
    const PhongLobe diffuse{{1, 1, 1}, {}, 1};
    for (const Ray& r : b->primary) {
        const Hit h = b->tracer->intersect(r);
        if (!h.hit()) continue;
        const glm::uvec3 t = b->scene.mesh.triangles[h.triangle];
        const auto& P = b->scene.mesh.positions;
        glm::dvec3 n = glm::normalize(
            glm::cross(glm::dvec3(P[t[1]] - P[t[0]]), glm::dvec3(P[t[2]] - P[t[0]])));
        if (glm::dot(n, glm::dvec3(r.direction)) > 0) n = -n;
        const PhongSample s = samplePhong(diffuse, n, -glm::dvec3(r.direction), 0,
                                          rng.uniformDouble(), rng.uniformDouble());
        Ray bounce;
        bounce.origin = r.origin + h.t * r.direction;
        bounce.direction = glm::vec3(s.wi);
        bounce.tnear = 1e-4f * float(glm::length(glm::dvec3(r.origin)) + 1);
        b->incoherent.push_back(bounce);
    }
    return (cache[name] = std::move(b)).get();
}

// Embree without appear: the same triangles in a scene of its own, for the baselines.
struct PlainEmbree {
    RTCDevice device = rtcNewDevice(nullptr);
    RTCScene scene = rtcNewScene(device);
    explicit PlainEmbree(const TriangleMesh& mesh) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, mesh.positions.size()));
        auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12, mesh.triangles.size()));
        for (size_t i = 0; i < mesh.positions.size(); ++i)
            for (int c = 0; c < 3; ++c) v[3 * i + size_t(c)] = mesh.positions[i][c];
        for (size_t i = 0; i < mesh.triangles.size(); ++i)
            for (int c = 0; c < 3; ++c) idx[3 * i + size_t(c)] = mesh.triangles[i][c];
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene, g);
        rtcReleaseGeometry(g);
        rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
        rtcCommitScene(scene);
    }
    ~PlainEmbree() {
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    }
    static RTCRay toEmbree(const Ray& r) {
        return {r.origin.x,
                r.origin.y,
                r.origin.z,
                r.tnear,
                r.direction.x,
                r.direction.y,
                r.direction.z,
                0,
                r.tfar,
                0xffffffffu,
                0,
                0};
    }
    unsigned intersect1(std::span<const Ray> rays) const {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        unsigned hits = 0;
        for (const Ray& r : rays) {
            RTCRayHit rh;
            rh.ray = toEmbree(r);
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(scene, &ctx, &rh);
            hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
        return hits;
    }
    unsigned intersect8(std::span<const Ray> rays) const {  // rays.size() a multiple of 8
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        unsigned hits = 0;
        alignas(32) int valid[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
        for (size_t p = 0; p + 8 <= rays.size(); p += 8) {
            alignas(32) RTCRayHit8 rh;
            for (int i = 0; i < 8; ++i) {
                const Ray& r = rays[p + size_t(i)];
                rh.ray.org_x[i] = r.origin.x, rh.ray.org_y[i] = r.origin.y,
                rh.ray.org_z[i] = r.origin.z;
                rh.ray.dir_x[i] = r.direction.x, rh.ray.dir_y[i] = r.direction.y,
                rh.ray.dir_z[i] = r.direction.z;
                rh.ray.tnear[i] = r.tnear, rh.ray.tfar[i] = r.tfar, rh.ray.time[i] = 0;
                rh.ray.mask[i] = 0xffffffffu, rh.ray.id[i] = 0, rh.ray.flags[i] = 0;
                rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
            }
            rtcIntersect8(valid, scene, &ctx, &rh);
            for (int i = 0; i < 8; ++i) hits += rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        }
        return hits;
    }
    unsigned occluded1(std::span<const Ray> rays) const {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        unsigned blocked = 0;
        for (const Ray& r : rays) {
            RTCRay e = toEmbree(r);
            rtcOccluded1(scene, &ctx, &e);
            blocked += e.tfar < 0;
        }
        return blocked;
    }
};

void plainEmbree(benchmark::State& state, const TriangleMesh& mesh, const std::vector<Ray>& rays) {
    const PlainEmbree embree(mesh);
    for (auto _ : state)
        parallelForRange(
            0, int64_t(rays.size()),
            [&](int64_t lo, int64_t hi) {
                prepareThreadForTracing();
                benchmark::DoNotOptimize(
                    embree.intersect1(std::span<const Ray>(rays.data() + lo, size_t(hi - lo))));
            },
            int(state.range(0)), 1024);
}

void appearSingle(benchmark::State& state, const RayTracer& tracer, const std::vector<Ray>& rays) {
    for (auto _ : state)
        parallelForRange(
            0, int64_t(rays.size()),
            [&](int64_t lo, int64_t hi) {
                prepareThreadForTracing();
                unsigned hits = 0;
                for (int64_t i = lo; i < hi; ++i) hits += tracer.intersect(rays[size_t(i)]).hit();
                benchmark::DoNotOptimize(hits);
            },
            int(state.range(0)), 1024);
}

void appearPackets(benchmark::State& state, const RayTracer& tracer, const std::vector<Ray>& rays) {
    for (auto _ : state)
        parallelForRange(
            0, int64_t(rays.size() / 8),
            [&](int64_t lo, int64_t hi) {
                prepareThreadForTracing();
                Hit hits[8];
                unsigned count = 0;
                for (int64_t p = lo; p < hi; ++p) {
                    tracer.intersect8(std::span<const Ray>(rays.data() + 8 * p, 8), hits);
                    for (const Hit& h : hits) count += h.hit();
                }
                benchmark::DoNotOptimize(count);
            },
            int(state.range(0)), 128);
}

enum class Kind { PlainEmbree, Single, Packets };

void run(benchmark::State& state, const char* file, bool coherent, Kind kind) {
    const BenchScene* b = scene(file);
    if (!b) {
        state.SkipWithError("sample scene not fetched (scripts/fetch-samples)");
        return;
    }
    const std::vector<Ray>& rays = coherent ? b->primary : b->incoherent;
    if (kind == Kind::PlainEmbree) plainEmbree(state, b->scene.mesh, rays);
    if (kind == Kind::Single) appearSingle(state, *b->tracer, rays);
    if (kind == Kind::Packets) appearPackets(state, *b->tracer, rays);
    state.counters["Mrays/s"] = benchmark::Counter(
        double(state.iterations()) * double(rays.size()) * 1e-6, benchmark::Counter::kIsRate);
    state.counters["triangles"] = double(b->scene.mesh.triangleCount());
}

#define APPEAR_RAY_BENCH(name, file, coherent, kind) \
    void name(benchmark::State& state) {             \
        run(state, file, coherent, kind);            \
    }                                                \
    BENCHMARK(name)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()

APPEAR_RAY_BENCH(BM_CornellPrimaryPlainEmbree, "cornell_box.obj", true, Kind::PlainEmbree);
APPEAR_RAY_BENCH(BM_CornellPrimarySingle, "cornell_box.obj", true, Kind::Single);
APPEAR_RAY_BENCH(BM_CornellPrimaryPackets, "cornell_box.obj", true, Kind::Packets);
APPEAR_RAY_BENCH(BM_CornellIncoherentPlainEmbree, "cornell_box.obj", false, Kind::PlainEmbree);
APPEAR_RAY_BENCH(BM_CornellIncoherentSingle, "cornell_box.obj", false, Kind::Single);
APPEAR_RAY_BENCH(BM_CornellIncoherentPackets, "cornell_box.obj", false, Kind::Packets);
APPEAR_RAY_BENCH(BM_BunnyPrimaryPlainEmbree, "bunny00.off", true, Kind::PlainEmbree);
APPEAR_RAY_BENCH(BM_BunnyPrimarySingle, "bunny00.off", true, Kind::Single);
APPEAR_RAY_BENCH(BM_BunnyPrimaryPackets, "bunny00.off", true, Kind::Packets);
APPEAR_RAY_BENCH(BM_BunnyIncoherentPlainEmbree, "bunny00.off", false, Kind::PlainEmbree);
APPEAR_RAY_BENCH(BM_BunnyIncoherentSingle, "bunny00.off", false, Kind::Single);
APPEAR_RAY_BENCH(BM_BunnyIncoherentPackets, "bunny00.off", false, Kind::Packets);

// Direct lighting of the Cornell box (its scene file: the light quad emitting 17, 12, 4) at
// 1280 x 720, 4 area-light samples per pixel, beside Embree alone casting a ray set of the same
// size and kind in the same run: the primary rays in packets, then 4 shadow rays per covered
// pixel to stratified points on the light (single rays, as the renderer casts them). The ratio
// of the two is what shading costs on top of tracing.
struct CornellDirect {
    Scene scene;
    Camera camera;
    std::unique_ptr<RayTracer> tracer;
    std::vector<Ray> primary, shadow;
};

const CornellDirect* cornellDirect() {
    static std::unique_ptr<CornellDirect> cached;
    static bool tried = false;
    if (tried) return cached.get();
    tried = true;
    const std::string path = findSample("cornell_box.json");
    if (path.empty()) return nullptr;
    auto c = std::make_unique<CornellDirect>();
    c->scene = openmesh::readScene(path).scene;
    c->camera = c->scene.cameras.at(0);
    c->camera.width = 1280, c->camera.height = 720;
    c->tracer = std::make_unique<RayTracer>(c->scene.mesh);
    const CameraFrame f = cameraFrame(c->camera);
    for (int by = 0; by < c->camera.height / 2; ++by)
        for (int bx = 0; bx < c->camera.width / 4; ++bx)
            for (int j = 0; j < 2; ++j)
                for (int i = 0; i < 4; ++i)
                    c->primary.push_back(primaryRay(f, 4 * bx + i + 0.5, 2 * by + j + 0.5));
    const LightSet lights = collectLights(c->scene);
    prepareThreadForTracing();
    Rng rng(3);
    for (const Ray& r : c->primary) {
        const Hit h = c->tracer->intersect(r);
        if (!h.hit()) continue;
        const SurfacePoint s = surfaceAt(c->scene, h, r);
        for (int k = 0; k < 4; ++k) {
            const EmissiveTriangle& t = lights.triangles[size_t(k % 2) % lights.triangles.size()];
            const glm::dvec3 q =
                pointOnTriangle(t, (k / 2 + rng.uniformDouble()) / 2, rng.uniformDouble());
            c->shadow.push_back(shadowRay(s, q, &t.normal));
        }
    }
    cached = std::move(c);
    return cached.get();
}

void BM_CornellDirect720p(benchmark::State& state) {
    const CornellDirect* c = cornellDirect();
    if (!c) return state.SkipWithError("cornell_box.json not fetched (scripts/fetch-samples)");
    DirectLightParams p;
    p.areaSamples = 4;
    for (auto _ : state)
        benchmark::DoNotOptimize(
            renderDirect(c->scene, *c->tracer, c->camera, p, 1, int(state.range(0))));
    state.counters["Mrays/s"] = benchmark::Counter(
        double(state.iterations()) * double(c->primary.size() + c->shadow.size()) * 1e-6,
        benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CornellDirect720p)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CornellDirect720pEmbreeAlone(benchmark::State& state) {
    const CornellDirect* c = cornellDirect();
    if (!c) return state.SkipWithError("cornell_box.json not fetched (scripts/fetch-samples)");
    const PlainEmbree embree(c->scene.mesh);
    for (auto _ : state) {
        parallelForRange(
            0, int64_t(c->primary.size() / 8),
            [&](int64_t lo, int64_t hi) {
                prepareThreadForTracing();
                benchmark::DoNotOptimize(embree.intersect8(
                    std::span<const Ray>(c->primary.data() + 8 * lo, size_t(8 * (hi - lo)))));
            },
            int(state.range(0)), 128);
        parallelForRange(
            0, int64_t(c->shadow.size()),
            [&](int64_t lo, int64_t hi) {
                prepareThreadForTracing();
                benchmark::DoNotOptimize(
                    embree.occluded1(std::span<const Ray>(c->shadow.data() + lo, size_t(hi - lo))));
            },
            int(state.range(0)), 1024);
    }
    state.counters["Mrays/s"] = benchmark::Counter(
        double(state.iterations()) * double(c->primary.size() + c->shadow.size()) * 1e-6,
        benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CornellDirect720pEmbreeAlone)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The effect plan's saving (issue 17, point 6): the path tracer asked for 64 reflections on a
// sample scene, with the plan (which keeps those whose light can still carry 10^-3 of the
// emitted: 27 for the Cornell box's brightest albedo 0.78) and with --ignore-plan, side by side.
// Counter: the reflections simulated. That the skipped ones change the image by less than the
// plan's tolerance is tests/unit/render/effect_plan_test.cpp's business.
const Scene* planScene(const std::string& name) {
    static std::map<std::string, std::unique_ptr<Scene>> cache;
    if (auto it = cache.find(name); it != cache.end()) return it->second.get();
    const std::string path = findSample(name);
    if (path.empty()) return nullptr;
    auto s = std::make_unique<Scene>(openmesh::readScene(path).scene);
    s->cameras[0].width = 160, s->cameras[0].height = 120;
    return (cache[name] = std::move(s)).get();
}

void planBench(benchmark::State& state, const char* file, bool ignorePlan) {
    const Scene* s = planScene(file);
    if (!s) return state.SkipWithError("sample scene not fetched (scripts/fetch-samples)");
    RenderParams p;
    p.method = RenderMethod::Path, p.samplesPerPixel = 16, p.bounces = 64;
    p.ignorePlan = ignorePlan;
    RenderResult r;
    for (auto _ : state) r = renderFrame(*s, s->cameras[0], p, {}, int(state.range(0)));
    state.counters["reflections"] = ignorePlan ? 64 : r.plan.bounces;
    state.counters["Mrays/s"] = r.stats.mraysPerSecond;
}

#define APPEAR_PLAN_BENCH(name, file, ignore) \
    void name(benchmark::State& state) {      \
        planBench(state, file, ignore);       \
    }                                         \
    BENCHMARK(name)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()

APPEAR_PLAN_BENCH(BM_PlanCornellPath64, "cornell_box.json", false);
APPEAR_PLAN_BENCH(BM_PlanCornellPath64IgnoringThePlan, "cornell_box.json", true);
APPEAR_PLAN_BENCH(BM_PlanBunnyPath64, "bunny_glossy_floor.json", false);
APPEAR_PLAN_BENCH(BM_PlanBunnyPath64IgnoringThePlan, "bunny_glossy_floor.json", true);

void BM_SmokeRays(benchmark::State& state) {
    run(state, "cornell_box.obj", true, Kind::Packets);
}
BENCHMARK(BM_SmokeRays)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
