#include <appear/image/grid_cut.h>

#include <gtest/gtest.h>

#include <limits>

#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

struct Problem {
    GridCutWeights p;
    std::vector<double> costForeground, costBackground;
};

Problem randomProblem(int w, int h, uint64_t seed) {
    Problem q;
    q.p.width = w, q.p.height = h;
    Rng rng(seed);
    const size_t n = size_t(w) * size_t(h);
    for (auto* v : {&q.costForeground, &q.costBackground, &q.p.right, &q.p.down, &q.p.downRight,
                    &q.p.downLeft}) {
        v->resize(n);
        for (double& x : *v) x = 3 * rng.uniformDouble();
    }
    return q;
}

double energy(const Problem& q, const std::vector<uint8_t>& label) {
    const GridCutWeights& p = q.p;
    double e = 0;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            const size_t i = size_t(y) * size_t(p.width) + size_t(x);
            e += label[i] ? q.costForeground[i] : q.costBackground[i];
            auto pair = [&](int dx, int dy, double weight) {
                const int xx = x + dx, yy = y + dy;
                if (xx < 0 || xx >= p.width || yy >= p.height) return;
                if (label[i] != label[size_t(yy) * size_t(p.width) + size_t(xx)]) e += weight;
            };
            pair(1, 0, p.right[i]);
            pair(0, 1, p.down[i]);
            pair(1, 1, p.downRight[i]);
            pair(-1, 1, p.downLeft[i]);
        }
    return e;
}

TEST(GridCut, FindsTheGlobalMinimumOfEveryLabellingOfSmallGrids) {
    // 4 x 3 = 12 pixels: all 4096 labellings are tried by brute force. One graph serves several
    // data terms, as GrabCut's rounds use it.
    for (uint64_t seed = 1; seed <= 20; ++seed) {
        Problem p = randomProblem(4, 3, seed);
        GridCut cut(p.p);
        for (int round = 0; round < 2; ++round) {
            if (round == 1) p.costForeground = randomProblem(4, 3, seed + 100).costForeground;
            double best = std::numeric_limits<double>::infinity();
            for (uint32_t bits = 0; bits < (1u << 12); ++bits) {
                std::vector<uint8_t> label(12);
                for (int i = 0; i < 12; ++i) label[size_t(i)] = (bits >> i) & 1u;
                best = std::min(best, energy(p, label));
            }
            EXPECT_NEAR(energy(p, cut.solve(p.costForeground, p.costBackground)), best, 1e-9)
                << "seed " << seed << ", round " << round;
        }
    }
}

TEST(GridCut, HardCostsAreNeverOverruled) {
    Problem p = randomProblem(6, 5, 3);
    GridCut cut(p.p);
    p.costForeground[0] = cut.hardCost();   // pixel 0 must be background
    p.costBackground[29] = cut.hardCost();  // the last must be foreground
    const std::vector<uint8_t> label = cut.solve(p.costForeground, p.costBackground);
    EXPECT_EQ(label[0], 0);
    EXPECT_EQ(label[29], 1);
}

TEST(GridCut, RefusesNegativeOrNonFiniteWeightsAndWrongSizes) {
    Problem p = randomProblem(3, 3, 1);
    p.p.right[4] = -1;
    EXPECT_THROW(GridCut{p.p}, InputError);
    p.p.right[4] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(GridCut{p.p}, InputError);
    p = randomProblem(3, 3, 1);
    p.p.down.pop_back();
    EXPECT_THROW(GridCut{p.p}, InputError);
    EXPECT_THROW(GridCut{GridCutWeights{}}, InputError);
    p = randomProblem(3, 3, 1);
    GridCut cut(p.p);
    p.costBackground[2] = -0.5;
    EXPECT_THROW(cut.solve(p.costForeground, p.costBackground), InputError);
    EXPECT_THROW(cut.solve(p.costForeground, {1.0}), InputError);
}

}  // namespace
}  // namespace appear
