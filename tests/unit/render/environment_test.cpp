#include <gtest/gtest.h>

#include <algorithm>

#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/render/direct_light.h>
#include <appear/render/environment_sampling.h>
#include <appear/render/lights.h>
#include <appear/render/path_tracer.h>
#include <appear/render/render_frame.h>
#include <appear/util/rng.h>

#include "floor_scene.h"
#include "furnace_scene.h"

using namespace appear;
using appear::test::meanOf;

namespace {

constexpr double kPi = std::numbers::pi;

// A sky: a vertical gradient and a small sun 20 times brighter at θ ≈ 40°, φ ≈ 60°; `scale`
// times 64 x 32 texels (a large map is sampled on a coarser grid than its own).
EnvironmentLight sky(double rotation = 0, int scale = 1) {
    EnvironmentLight e;
    e.name = "sky";
    const int w = 64 * scale, h = 32 * scale;
    e.radiance = Image(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool sun = x / scale >= 42 && x / scale <= 43 && y / scale == 7 &&
                             (x % scale) < (scale + 1) / 2;
            const float base = 0.2f + 0.6f * float(h - y) / float(h);
            for (int c = 0; c < 3; ++c)
                e.radiance.at(x, y, c) = sun ? 20.0f : base * (1 + 0.1f * float(c));
        }
    e.rotationDegrees = rotation;
    return e;
}

// ∫ f(ω) dω over the sphere by the midpoint rule in (θ, φ).
template <class F>
double overTheSphere(F f, int n = 1024) {
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        const double theta = kPi * (i + 0.5) / n;
        for (int j = 0; j < 2 * n; ++j) {
            const double phi = kPi * (j + 0.5) / n;
            const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::cos(theta),
                               std::sin(theta) * std::sin(phi));
            sum += f(d) * std::sin(theta);
        }
    }
    return sum * (kPi / n) * (kPi / n);
}

double luminance(const Rgb& c) {
    return (c.r + c.g + c.b) / 3.0;
}

// An icosphere of radius 1 about the origin (flat triangles), `levels` times subdivided.
TriangleMesh sphere(int levels) {
    TriangleMesh m;
    const double t = (1 + std::sqrt(5.0)) / 2;
    for (const auto& p : std::vector<glm::dvec3>{{-1, t, 0},
                                                 {1, t, 0},
                                                 {-1, -t, 0},
                                                 {1, -t, 0},
                                                 {0, -1, t},
                                                 {0, 1, t},
                                                 {0, -1, -t},
                                                 {0, 1, -t},
                                                 {t, 0, -1},
                                                 {t, 0, 1},
                                                 {-t, 0, -1},
                                                 {-t, 0, 1}})
        m.positions.push_back(glm::vec3(glm::normalize(p)));
    m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
        const auto middle = [&](uint32_t a, uint32_t b) {
            const auto key = std::minmax(a, b);
            if (auto it = mid.find(key); it != mid.end()) return it->second;
            m.positions.push_back(glm::normalize(m.positions[a] + m.positions[b]));
            return mid[key] = uint32_t(m.positions.size() - 1);
        };
        std::vector<glm::uvec3> next;
        for (const glm::uvec3& f : m.triangles) {
            const uint32_t ab = middle(f[0], f[1]), bc = middle(f[1], f[2]),
                           ca = middle(f[2], f[0]);
            next.insert(next.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
        }
        m.triangles = next;
    }
    m.objectIds.assign(m.triangles.size(), 0);
    m.materialIds.assign(m.triangles.size(), 0);
    return m;
}

Scene sphereUnder(const EnvironmentLight& e, double rho) {
    Scene s;
    s.mesh = sphere(4);
    s.objects = {{"sphere"}};
    Material m;
    m.name = "grey";
    m.kd = {rho, rho, rho};
    s.materials = {m};
    s.environment = e;
    Camera c;
    c.eye = {0, 0, 4}, c.target = {0, 0, 0}, c.width = 32, c.height = 32;
    c.verticalFovDegrees = 20;  // the sphere fills the middle of the frame
    s.cameras = {c};
    s.validate();
    return s;
}

}  // namespace

TEST(Environment, MapPointsAndDirectionsAreInverse) {
    Rng rng(3);
    for (double rotation : {0.0, 90.0, -37.5}) {
        for (int i = 0; i < 200; ++i) {
            const glm::dvec2 uv(rng.uniformDouble(), 0.01 + 0.98 * rng.uniformDouble());
            const glm::dvec3 d = environmentDirection(rotation, uv);
            EXPECT_NEAR(glm::length(d), 1.0, 1e-12);
            const glm::dvec2 back = environmentMapPoint(rotation, d);
            EXPECT_NEAR(std::remainder(back.x - uv.x, 1.0), 0.0, 1e-9);
            EXPECT_NEAR(back.y, uv.y, 1e-9);
        }
    }
}

// The pdf is a density over the sphere, the samples carry the pdf they were drawn with, and
// L / pdf estimates the map's integral.
TEST(Environment, TheSamplingIsADensityThatFindsTheSun) {
    for (int scale : {1, 9}) {  // 64 x 32 on its own grid; 576 x 288 on the 256 x 128 one
        SCOPED_TRACE(scale);
        const EnvironmentLight e = sky(30, scale);
        const EnvironmentDistribution d = environmentDistribution(e);
        ASSERT_FALSE(d.empty());
        EXPECT_NEAR(overTheSphere([&](const glm::dvec3& w) { return environmentPdf(d, w); }), 1.0,
                    2e-3);
        const double truth = overTheSphere(
            [&](const glm::dvec3& w) { return luminance(environmentRadiance(e, w)); });
        Rng rng(5);
        double sum = 0, sunHits = 0;
        const int n = 200000;
        for (int i = 0; i < n; ++i) {
            const EnvironmentSample s =
                sampleEnvironment(d, rng.uniformDouble(), rng.uniformDouble());
            ASSERT_GT(s.pdf, 0.0);
            ASSERT_NEAR(s.pdf, environmentPdf(d, s.direction), 1e-6 * s.pdf);
            sum += luminance(environmentRadiance(e, s.direction)) / s.pdf;
            sunHits += luminance(environmentRadiance(e, s.direction)) > 5;
        }
        EXPECT_NEAR(sum / n, truth, 0.005 * truth);
        // The sun covers a fraction of a percent of the sphere and carries a few percent of the
        // light: the samples find it tens of times more often than uniform ones would.
        const double sunShare = overTheSphere([&](const glm::dvec3& w) {
                                    return luminance(environmentRadiance(e, w)) > 5 ? 1.0 : 0.0;
                                }) /
                                (4 * kPi);
        EXPECT_GT(sunHits / n, 20 * sunShare) << sunShare;
    }
}

TEST(Environment, ABlackMapHasNothingToSample) {
    EnvironmentLight e = sky();
    e.radiance = Image(8, 4, 3, 0.0f);
    EXPECT_TRUE(environmentDistribution(e).empty());
    const Scene s = sphereUnder(e, 0.5);
    const RenderResult r = renderFrame(s, s.cameras[0], {});
    EXPECT_EQ(meanOf(r.layers.beauty, 0), 0.0);
}

// The furnace's outdoor form: a convex diffuse sphere of albedo rho under a uniform sky of
// radiance L sees nothing but the sky, so it has radiance rho L everywhere, for any bounces.
TEST(Environment, ASphereUnderAUniformSkyIsRhoTimesTheSky) {
    EnvironmentLight e;
    e.name = "uniform";
    e.radiance = Image(16, 8, 3, 1.0f);
    e.scale = 1.5;
    const double rho = 0.6;
    Scene s = sphereUnder(e, rho);
    s.cameras[0].verticalFovDegrees = 40;  // the sphere (14.5 degrees each way) and sky round it
    // Pixels whose neighbours are all sky, or all sphere: no jittered sample crosses the rim.
    const auto only = [](const Image& id, int x, int y, bool sky) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int xx = std::clamp(x + dx, 0, 31), yy = std::clamp(y + dy, 0, 31);
                if ((id.at(xx, yy, 0) < 0) != sky) return false;
            }
        return true;
    };
    for (RenderMethod m : {RenderMethod::Direct, RenderMethod::Path, RenderMethod::Gather}) {
        RenderParams p;
        p.method = m, p.samplesPerPixel = 64, p.bounces = 4;
        const RenderResult r = renderFrame(s, s.cameras[0], p);
        double onSphere = 0, n = 0, skies = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                if (only(r.layers.objectId, x, y, true)) {  // the sky seen straight, by all
                    ASSERT_NEAR(r.layers.beauty.at(x, y, 0), 1.5, 1e-5) << renderMethodName(m);
                    ++skies;
                }
                if (only(r.layers.objectId, x, y, false))
                    onSphere += r.layers.beauty.at(x, y, 1), ++n;
            }
        ASSERT_GT(n, 100);
        ASSERT_GT(skies, 300);
        if (m == RenderMethod::Gather) continue;  // one bounce: not the furnace's sum
        EXPECT_NEAR(onSphere / n, rho * 1.5, 0.01 * rho * 1.5) << renderMethodName(m);
    }
}

// A diffuse floor under the sky with its sun: radiance rho / π ∫ L cos θ dω over the upper
// hemisphere, by quadrature; the direct light's MIS estimate and the path tracer agree with it.
TEST(Environment, AFloorUnderTheSunIsItsIrradiance) {
    const EnvironmentLight e = sky(45);
    const double rho = 0.5;
    const double irradiance = overTheSphere(
        [&](const glm::dvec3& w) { return w.y > 0 ? environmentRadiance(e, w).g * w.y : 0.0; });
    Scene s = test::diffuseFloor(1, rho);
    s.environment = e;
    Camera c;
    c.eye = {0, 2, 0.01}, c.target = {0, 0, 0}, c.width = 16, c.height = 16;
    c.verticalFovDegrees = 30;
    s.cameras = {c};
    s.validate();
    const LightSet lights = collectLights(s);
    const RayTracer tracer(s.mesh);
    Hit h;
    h.triangle = 0, h.u = 0.3f, h.v = 0.3f, h.t = 2;
    Ray down;
    down.origin = {0, 2, 0}, down.direction = {0, -1, 0};
    const SurfacePoint sp = surfaceAt(s, h, down);
    DirectLightParams dp;
    dp.areaSamples = 16;
    Rng rng(9);
    double direct = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) direct += directLight(tracer, lights, sp, {0, 1, 0}, dp, rng).g;
    EXPECT_NEAR(direct / n, rho / kPi * irradiance, 0.01 * rho / kPi * irradiance);
    PathTracerParams pp;
    pp.maxBounces = 1;
    double path = 0;
    for (int i = 0; i < 20 * n; ++i) path += tracePath(s, tracer, lights, down, pp, rng).g;
    EXPECT_NEAR(path / (20 * n), rho / kPi * irradiance, 0.01 * rho / kPi * irradiance);
}
