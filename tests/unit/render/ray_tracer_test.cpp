#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <appear/render/ray_tracer.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

using namespace appear;

namespace {

// A unit square in the z = 0 plane (two triangles) and a smaller one behind it at z = -1.
TriangleMesh twoSquares() {
    TriangleMesh m;
    m.positions = {{0, 0, 0},          {1, 0, 0},          {1, 1, 0},          {0, 1, 0},
                   {0.25f, 0.25f, -1}, {0.75f, 0.25f, -1}, {0.75f, 0.75f, -1}, {0.25f, 0.75f, -1}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
    m.objectIds = {0, 0, 1, 1};
    m.materialIds = {0, 0, 0, 0};
    return m;
}

}  // namespace

TEST(RayTracer, TheNearestHitWithItsTriangleDistanceAndBarycentrics) {
    prepareThreadForTracing();
    const RayTracer tracer(twoSquares());
    EXPECT_EQ(tracer.triangleCount(), 4u);
    EXPECT_GT(tracer.memoryBytes(), 0u);
    // From z = 2 straight down at (0.6, 0.3): the front square's first triangle, t = 2.
    const Hit h = tracer.intersect({{0.6f, 0.3f, 2}, {0, 0, -1}});
    ASSERT_TRUE(h.hit());
    EXPECT_EQ(h.triangle, 0u);
    EXPECT_NEAR(h.t, 2.0f, 1e-6f);
    // (1 − u − v) a + u b + v c with a = (0,0), b = (1,0), c = (1,1): u = 0.3, v = 0.3.
    EXPECT_NEAR(h.u, 0.3f, 1e-6f);
    EXPECT_NEAR(h.v, 0.3f, 1e-6f);
    // tnear past the front square: the back one, at t = 3; tfar short of it: nothing.
    Ray past{{0.5f, 0.5f, 2}, {0, 0, -1}, 2.5f};
    EXPECT_GE(tracer.intersect(past).triangle, 2u);
    EXPECT_NEAR(tracer.intersect(past).t, 3.0f, 1e-6f);
    Ray shortRay{{0.5f, 0.5f, 2}, {0, 0, -1}, 0, 1.5f};
    EXPECT_FALSE(tracer.intersect(shortRay).hit());
    EXPECT_FALSE(tracer.occluded(shortRay));
    EXPECT_TRUE(tracer.occluded({{0.5f, 0.5f, 2}, {0, 0, -1}}));
    // Off the squares, and pointing away: misses.
    EXPECT_FALSE(tracer.intersect({{2, 2, 2}, {0, 0, -1}}).hit());
    EXPECT_FALSE(tracer.intersect({{0.5f, 0.5f, 2}, {0, 0, 1}}).hit());
}

TEST(RayTracer, PacketsGiveTheSingleRaysHits) {
    prepareThreadForTracing();
    const RayTracer tracer(twoSquares());
    Rng rng(3);
    for (int round = 0; round < 50; ++round) {
        const size_t n = 1 + size_t(round % 8);
        std::vector<Ray> rays(n);
        for (Ray& r : rays) {
            r.origin = {float(rng.uniformDouble() * 1.4 - 0.2),
                        float(rng.uniformDouble() * 1.4 - 0.2), 2};
            r.direction = {float(rng.uniformDouble() * 0.2 - 0.1),
                           float(rng.uniformDouble() * 0.2 - 0.1), -1};
        }
        std::vector<Hit> hits(n);
        tracer.intersect8(rays, hits);
        for (size_t i = 0; i < n; ++i) {
            const Hit one = tracer.intersect(rays[i]);
            ASSERT_EQ(hits[i].triangle, one.triangle) << round << " " << i;
            if (one.hit()) {
                ASSERT_EQ(hits[i].t, one.t);
                ASSERT_EQ(hits[i].u, one.u);
            }
        }
    }
}

TEST(RayTracer, BadRaysMissAndBadMeshesAreRefused) {
    prepareThreadForTracing();
    TriangleMesh m = twoSquares();
    m.positions.push_back({5, 5, 5});  // a degenerate triangle: three times one point
    m.triangles.push_back({8, 8, 8});
    m.objectIds.push_back(0), m.materialIds.push_back(0);
    const RayTracer tracer(m);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (const Ray& r : {Ray{{nan, 0.5f, 2}, {0, 0, -1}}, Ray{{0.5f, 0.5f, 2}, {0, inf, -1}},
                         Ray{{0.5f, 0.5f, 2}, {0, 0, 0}}, Ray{{5, 5, 6}, {0, 0, -1}}}) {
        EXPECT_FALSE(tracer.intersect(r).hit());
        EXPECT_FALSE(tracer.occluded(r));
        Hit h;
        tracer.intersect8(std::span<const Ray>(&r, 1), std::span<Hit>(&h, 1));
        EXPECT_FALSE(h.hit());
    }
    EXPECT_THROW(RayTracer(TriangleMesh{}), InputError);
    TriangleMesh broken = twoSquares();
    broken.positions[1].x = nan;
    EXPECT_THROW(RayTracer{broken}, InputError);
}
