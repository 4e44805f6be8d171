#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/render/direct_light.h>
#include <appear/render/surface.h>
#include <appear/util/error.h>

using namespace appear;

namespace {

constexpr double kPi = std::numbers::pi;

// A 20 x 20 diffuse floor at y = 0 (kd 0.5, normals up), material 0; more triangles may follow.
Scene floorScene() {
    Scene s;
    s.mesh.positions = {{-10, 0, -10}, {10, 0, -10}, {10, 0, 10}, {-10, 0, 10}};
    s.mesh.triangles = {{0, 2, 1}, {0, 3, 2}};  // wound so that (b − a) x (c − a) points up
    s.mesh.objectIds = {0, 0};
    s.mesh.materialIds = {0, 0};
    s.objects = {{"floor"}};
    Material m;
    m.name = "grey";
    m.kd = {0.5, 0.5, 0.5};
    s.materials = {m};
    return s;
}

// A square of side `side` at height h centred above (0, 0), facing down (or up), emitting L.
void addSquareLight(Scene& s, double side, double h, double L, bool facingDown = true) {
    const unsigned base = unsigned(s.mesh.positions.size());
    const float a = float(side / 2), y = float(h);
    s.mesh.positions.insert(s.mesh.positions.end(),
                            {{-a, y, -a}, {a, y, -a}, {a, y, a}, {-a, y, a}});
    if (facingDown)
        s.mesh.triangles.insert(s.mesh.triangles.end(),
                                {{base, base + 1, base + 2}, {base, base + 2, base + 3}});
    else
        s.mesh.triangles.insert(s.mesh.triangles.end(),
                                {{base, base + 2, base + 1}, {base, base + 3, base + 2}});
    s.mesh.objectIds.insert(s.mesh.objectIds.end(), {1, 1});
    s.mesh.materialIds.insert(s.mesh.materialIds.end(), {1, 1});
    s.objects.push_back({"lamp"});
    Material e;
    e.name = "emitter";
    e.kd = {0, 0, 0};
    e.emission = {L, L, L};
    s.materials.push_back(e);
}

// The floor's surface point at (x, 0, z), as a ray from above finds it.
SurfacePoint floorAt(const Scene& s, const RayTracer& tracer, double x, double z) {
    const Ray down{{float(x), 0.01f, float(z)}, {0, -1, 0}};
    const Hit h = tracer.intersect(down);
    EXPECT_TRUE(h.hit());
    return surfaceAt(s, h, down);
}

// Form factor from a point to a parallel rectangle a x b whose corner lies straight above it at
// height h (the standard corner formula), for the irradiance E = π L F of a diffuse emitter.
double cornerFormFactor(double a, double b, double h) {
    const double X = a / h, Y = b / h;
    return 1 / (2 * kPi) *
           (X / std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) +
            Y / std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)));
}

}  // namespace

TEST(DirectLight, APointLightOnADiffusePlaneIsICosThetaOverRSquared) {
    Scene s = floorScene();
    s.pointLights = {{"lamp", {1.0, 2.0, 0.5}, {8, 4, 2}}};
    const RayTracer tracer(s.mesh);
    const LightSet lights = collectLights(s);
    Rng rng(1);
    for (const auto& [x, z] : {std::pair{0.0, 0.0}, {3.0, -2.0}, {-7.5, 6.0}}) {
        const SurfacePoint p = floorAt(s, tracer, x, z);
        const glm::dvec3 d = glm::dvec3(1.0, 2.0, 0.5) - p.position;
        const double r2 = glm::dot(d, d), cosine = 2.0 / std::sqrt(r2);
        const Rgb L = directLight(tracer, lights, p, {0, 1, 0}, {}, rng);
        // kd / π E, E = I cos θ / r²: per channel, to float rounding.
        EXPECT_NEAR(L.r, 0.5 / kPi * 8 * cosine / r2, 1e-6 * L.r) << x << "," << z;
        EXPECT_NEAR(L.b, 0.5 / kPi * 2 * cosine / r2, 1e-6 * L.r) << x << "," << z;
    }
    // Below the floor the light is on the other side: nothing, and a blocker casts a shadow.
    s.pointLights[0].position = {0, -1, 0};
    EXPECT_EQ(directLight(tracer, collectLights(s), floorAt(s, tracer, 0, 0), {0, 1, 0}, {}, rng).r,
              0.0);
    Scene blocked = floorScene();
    blocked.pointLights = {{"lamp", {0, 4, 0}, {8, 8, 8}}};
    addSquareLight(blocked, 1.0, 2.0, 0.0);  // a non-emitting square as the blocker
    const RayTracer t2(blocked.mesh);
    EXPECT_EQ(
        directLight(t2, collectLights(blocked), floorAt(blocked, t2, 0, 0), {0, 1, 0}, {}, rng).g,
        0.0);
    EXPECT_GT(
        directLight(t2, collectLights(blocked), floorAt(blocked, t2, 3, 0), {0, 1, 0}, {}, rng).g,
        0.0);
}

TEST(DirectLight, ASquareAreaLightGivesTheFormFactorsIrradiance) {
    // Side 2 at height 1, radiance 3: E = π L 4 F_corner(1, 1, 1) straight below its centre.
    Scene s = floorScene();
    addSquareLight(s, 2.0, 1.0, 3.0);
    const RayTracer tracer(s.mesh);
    const LightSet lights = collectLights(s);
    ASSERT_EQ(lights.triangles.size(), 2u);
    const SurfacePoint p = floorAt(s, tracer, 0, 0);
    const double expected = 0.5 / kPi * kPi * 3.0 * 4 * cornerFormFactor(1, 1, 1);
    // The mean of many estimates, 16 stratified samples each, against the closed form.
    DirectLightParams params;
    params.areaSamples = 16;
    Rng rng(9);
    double sum = 0, sum2 = 0;
    const int runs = 4000;
    for (int i = 0; i < runs; ++i) {
        const double v = directLight(tracer, lights, p, {0, 1, 0}, params, rng).r;
        ASSERT_TRUE(std::isfinite(v));
        sum += v, sum2 += v * v;
    }
    const double mean = sum / runs, sd = std::sqrt(std::max(0.0, sum2 / runs - mean * mean));
    EXPECT_NEAR(mean, expected, 4 * sd / std::sqrt(runs) + 1e-4 * expected);
    // Stratified: below the spread of 16 independent samples (one sample's spread / 4).
    DirectLightParams one;
    one.areaSamples = 1;
    double s1 = 0, s1sq = 0;
    for (int i = 0; i < runs; ++i) {
        const double v = directLight(tracer, lights, p, {0, 1, 0}, one, rng).r;
        s1 += v, s1sq += v * v;
    }
    const double sd1 = std::sqrt(std::max(0.0, s1sq / runs - (s1 / runs) * (s1 / runs)));
    EXPECT_LT(sd, 0.8 * sd1 / 4) << sd << " against " << sd1;
    // Off-centre under a corner of the light: the corner formula once.
    const SurfacePoint q = floorAt(s, tracer, 1, 1);
    double qs = 0;
    for (int i = 0; i < runs; ++i) qs += directLight(tracer, lights, q, {0, 1, 0}, params, rng).r;
    EXPECT_NEAR(qs / runs, 0.5 * 3.0 * cornerFormFactor(2, 2, 1),
                0.01 * 0.5 * 3.0 * cornerFormFactor(2, 2, 1));
}

TEST(DirectLight, TheBackOfAnEmitterIsDarkAndImagesAreThreadIndependent) {
    Scene s = floorScene();
    addSquareLight(s, 2.0, 1.0, 3.0, false);  // facing up: the floor sees its back
    const RayTracer tracer(s.mesh);
    Rng rng(2);
    EXPECT_EQ(directLight(tracer, collectLights(s), floorAt(s, tracer, 0, 0), {0, 1, 0}, {}, rng).r,
              0.0);

    Scene lit = floorScene();
    addSquareLight(lit, 2.0, 1.0, 3.0);
    lit.pointLights = {{"lamp", {2, 3, 2}, {5, 5, 5}}};
    Camera c;
    c.eye = {0, 4, 6}, c.target = {0, 0, 0}, c.width = 37, c.height = 21;
    lit.cameras = {c};
    lit.validate();
    const RayTracer t2(lit.mesh);
    const Image one = renderDirect(lit, t2, c, {}, 5, 1), two = renderDirect(lit, t2, c, {}, 5, 2);
    EXPECT_EQ(one.values(), two.values());
    double total = 0;
    for (float v : one.values()) {
        ASSERT_TRUE(std::isfinite(v));
        total += v;
    }
    EXPECT_GT(total, 0);
    DirectLightParams bad;
    bad.areaSamples = 0;
    EXPECT_THROW(renderDirect(lit, t2, c, bad), InputError);
}
