#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include <appear/radiance/cache_placement.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

using namespace appear;

namespace {

// Squares in the plane z = 0 (side `side`, lower-left corner at x = `x`), two triangles each,
// wound so that their normal is +z (or −z when `down`).
void addSquare(Scene& s, double x, double side, bool down = false, int object = 0) {
    const auto first = unsigned(s.mesh.positions.size());
    for (const auto& c : {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(1, 1), glm::dvec2(0, 1)})
        s.mesh.positions.push_back(glm::vec3(float(x + side * c.x), float(side * c.y), 0.0f));
    if (down) {
        s.mesh.triangles.push_back({first, first + 2, first + 1});
        s.mesh.triangles.push_back({first, first + 3, first + 2});
    } else {
        s.mesh.triangles.push_back({first, first + 1, first + 2});
        s.mesh.triangles.push_back({first, first + 2, first + 3});
    }
    for (int k = 0; k < 2; ++k) s.mesh.objectIds.push_back(object), s.mesh.materialIds.push_back(0);
}

Scene squares(std::initializer_list<std::pair<double, double>> xs) {
    Scene s;
    for (const auto& [x, side] : xs) addSquare(s, x, side);
    s.objects = {{"plane"}};
    s.materials = {Material{}};
    return s;
}

double minimumDistance(const std::vector<CachePoint>& p) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < p.size(); ++i)
        for (size_t j = i + 1; j < p.size(); ++j)
            best = std::min(best, glm::length(p[i].position - p[j].position));
    return best;
}

// The largest distance from a point of the unit square to its nearest cache (a 100² grid).
double largestGap(const std::vector<CachePoint>& p) {
    double worst = 0;
    for (int j = 0; j <= 100; ++j)
        for (int i = 0; i <= 100; ++i) {
            const glm::dvec3 q(i / 100.0, j / 100.0, 0);
            double best = std::numeric_limits<double>::infinity();
            for (const CachePoint& c : p) best = std::min(best, glm::length(c.position - q));
            worst = std::max(worst, best);
        }
    return worst;
}

}  // namespace

TEST(CachePlacement, BlueNoiseKeepsPointsApartAndLeavesNoHoles) {
    const Scene s = squares({{0, 1}});
    CachePlacementParams p;
    p.count = 400;
    const CachePlacement placed = placeCaches(s, p);
    ASSERT_EQ(placed.points.size(), 400u);
    EXPECT_NEAR(placed.surfaceArea, 1.0, 1e-6);
    const double spacing = 2 * placed.radius;  // the hexagonal packing's distance
    for (const CachePoint& c : placed.points) {
        ASSERT_NEAR(c.position.z, 0, 1e-6);
        ASSERT_NEAR(glm::length(c.normal - glm::dvec3(0, 0, 1)), 0, 1e-12);
    }
    // White noise for comparison: 400 uniform points on the square.
    std::vector<CachePoint> white(400);
    Rng rng(3, 0);
    for (CachePoint& c : white) c.position = {rng.uniformDouble(), rng.uniformDouble(), 0};
    const double blueMin = minimumDistance(placed.points), whiteMin = minimumDistance(white);
    const double blueGap = largestGap(placed.points), whiteGap = largestGap(white);
    EXPECT_GT(blueMin, 0.5 * spacing) << blueMin << " vs spacing " << spacing;
    EXPECT_LT(whiteMin, 0.25 * spacing);
    EXPECT_LT(blueGap, 1.2 * spacing) << blueGap;
    EXPECT_GT(whiteGap, blueGap);
}

TEST(CachePlacement, DensityFollowsArea) {
    // Squares of area 1 and 4, apart: about 100 and 400 of 500 caches.
    const Scene s = squares({{0, 1}, {3, 2}});
    CachePlacementParams p;
    p.count = 500;
    const CachePlacement placed = placeCaches(s, p);
    ASSERT_EQ(placed.points.size(), 500u);
    const auto small = std::count_if(placed.points.begin(), placed.points.end(),
                                     [](const CachePoint& c) { return c.position.x < 2; });
    EXPECT_NEAR(double(small), 100.0, 10.0);
}

TEST(CachePlacement, BothSidesOfAThinWallKeepTheirDensity) {
    Scene s;
    addSquare(s, 0, 1, false, 0);
    addSquare(s, 0, 1, true, 1);  // the same square facing −z
    s.objects = {{"front"}, {"back"}};
    s.materials = {Material{}};
    CachePlacementParams p;
    p.count = 200;
    const CachePlacement placed = placeCaches(s, p);
    ASSERT_EQ(placed.points.size(), 200u);
    const auto back = std::count_if(placed.points.begin(), placed.points.end(),
                                    [](const CachePoint& c) { return c.normal.z < 0; });
    EXPECT_NEAR(double(back), 100.0, 10.0);
    for (const CachePoint& c : placed.points) ASSERT_EQ(c.object, c.normal.z < 0 ? 1 : 0);
    // Each side on its own is blue noise: apart by half the packing distance of its 100.
    std::vector<CachePoint> front;
    for (const CachePoint& c : placed.points)
        if (c.normal.z > 0) front.push_back(c);
    EXPECT_GT(minimumDistance(front), 0.5 * 2 * std::sqrt(1.0 / (2 * std::sqrt(3.0) * 100)));
}

TEST(CachePlacement, SeededAndRefusingBadParameters) {
    const Scene s = squares({{0, 1}});
    CachePlacementParams p;
    p.count = 64;
    const CachePlacement a = placeCaches(s, p), b = placeCaches(s, p);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (size_t i = 0; i < a.points.size(); ++i)
        ASSERT_EQ(a.points[i].position, b.points[i].position);
    p.seed = 2;
    EXPECT_NE(placeCaches(s, p).points[0].position, a.points[0].position);
    p.count = 0;
    EXPECT_THROW(placeCaches(s, p), InputError);
    p.count = 10, p.candidateFactor = 1;
    EXPECT_THROW(placeCaches(s, p), InputError);
    // No area: no caches.
    Scene flat = squares({{0, 1}});
    for (glm::vec3& v : flat.mesh.positions) v = glm::vec3(0.5f, 0.5f, 0.0f);
    p.candidateFactor = 5;
    EXPECT_TRUE(placeCaches(flat, p).points.empty());
}
