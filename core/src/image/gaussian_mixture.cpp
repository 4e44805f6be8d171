#include <appear/image/gaussian_mixture.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {
namespace {

double squaredDistance(const Vec3d& a, const Vec3d& b) {
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return dx * dx + dy * dy + dz * dz;
}

// k-means++ seeding, then Lloyd rounds: the initial split GrabCut refines.
std::vector<int> kMeans(const std::vector<Vec3d>& points, int k, uint64_t seed, int iterations) {
    Rng rng(seed, 7);
    std::vector<Vec3d> centres{points[rng.uniformInt(uint32_t(points.size()))]};
    std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
    while (int(centres.size()) < k) {
        double total = 0;
        for (size_t i = 0; i < points.size(); ++i)
            total += nearest[i] = std::min(nearest[i], squaredDistance(points[i], centres.back()));
        if (!(total > 0)) break;  // fewer distinct points than components
        double r = rng.uniformDouble() * total;
        size_t pick = points.size() - 1;
        for (size_t i = 0; i < points.size(); ++i)
            if ((r -= nearest[i]) < 0) {
                pick = i;
                break;
            }
        centres.push_back(points[pick]);
    }
    std::vector<int> assignment(points.size(), 0);
    for (int round = 0; round < iterations; ++round) {
        for (size_t i = 0; i < points.size(); ++i) {
            double best = std::numeric_limits<double>::infinity();
            for (size_t c = 0; c < centres.size(); ++c) {
                const double d = squaredDistance(points[i], centres[c]);
                if (d < best) best = d, assignment[i] = int(c);
            }
        }
        std::vector<Vec3d> sum(centres.size(), Vec3d{});
        std::vector<double> count(centres.size(), 0);
        for (size_t i = 0; i < points.size(); ++i) {
            for (int d = 0; d < 3; ++d)
                sum[size_t(assignment[i])][size_t(d)] += points[i][size_t(d)];
            count[size_t(assignment[i])] += 1;
        }
        for (size_t c = 0; c < centres.size(); ++c)
            if (count[c] > 0)
                for (int d = 0; d < 3; ++d) centres[c][size_t(d)] = sum[c][size_t(d)] / count[c];
    }
    return assignment;
}

}  // namespace

GaussianMixture3 GaussianMixture3::fit(const std::vector<Vec3d>& points, int components,
                                       uint64_t seed, double regulariser, int kmeansIterations) {
    if (points.empty()) throw InputError("gaussian mixture: no points to fit");
    if (components < 1) throw InputError("gaussian mixture: at least one component");
    if (!(regulariser > 0)) throw InputError("gaussian mixture: the regulariser must be > 0");
    GaussianMixture3 g;
    g.m_regulariser = regulariser;
    const std::vector<int> assignment = kMeans(points, components, seed, kmeansIterations);
    g.m_components.assign(size_t(*std::max_element(assignment.begin(), assignment.end()) + 1), {});
    g.estimate(points, assignment);
    return g;
}

void GaussianMixture3::refit(const std::vector<Vec3d>& points, const std::vector<int>& assignment) {
    estimate(points, assignment);
}

void GaussianMixture3::estimate(const std::vector<Vec3d>& points,
                                const std::vector<int>& assignment) {
    const size_t k = m_components.size();
    std::vector<double> count(k, 0);
    std::vector<Vec3d> sum(k, Vec3d{});
    std::vector<std::array<double, 9>> outer(k, std::array<double, 9>{});
    for (size_t i = 0; i < points.size(); ++i) {
        const size_t c = size_t(assignment[i]);
        count[c] += 1;
        for (int a = 0; a < 3; ++a) {
            sum[c][size_t(a)] += points[i][size_t(a)];
            for (int b = 0; b < 3; ++b)
                outer[c][size_t(3 * a + b)] += points[i][size_t(a)] * points[i][size_t(b)];
        }
    }
    double total = 0;
    for (double c : count) total += c;
    for (size_t c = 0; c < k; ++c) {
        Component& comp = m_components[c];
        if (count[c] < 1) {
            comp.weight = 0;  // dropped: it no longer explains any point
            continue;
        }
        comp.weight = count[c] / total;
        for (int a = 0; a < 3; ++a) comp.mean[size_t(a)] = sum[c][size_t(a)] / count[c];
        std::array<double, 9> cov{};
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                cov[size_t(3 * a + b)] = outer[c][size_t(3 * a + b)] / count[c] -
                                         comp.mean[size_t(a)] * comp.mean[size_t(b)];
        for (int a = 0; a < 3; ++a) cov[size_t(4 * a)] += m_regulariser;
        // The inverse by cofactors; the regulariser keeps det >= regulariser^3 > 0.
        const auto& m = cov;
        const double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8],
                     c02 = m[3] * m[7] - m[4] * m[6];
        const double det = std::max(m[0] * c00 + m[1] * c01 + m[2] * c02,
                                    m_regulariser * m_regulariser * m_regulariser);
        comp.inverse = {
            c00 / det, (m[2] * m[7] - m[1] * m[8]) / det, (m[1] * m[5] - m[2] * m[4]) / det,
            c01 / det, (m[0] * m[8] - m[2] * m[6]) / det, (m[2] * m[3] - m[0] * m[5]) / det,
            c02 / det, (m[1] * m[6] - m[0] * m[7]) / det, (m[0] * m[4] - m[1] * m[3]) / det};
        comp.logNormaliser = std::log(comp.weight) - 1.5 * std::log(2 * M_PI) - 0.5 * std::log(det);
    }
}

double GaussianMixture3::logWeightedDensity(int k, const Vec3d& x) const {
    const Component& c = m_components[size_t(k)];
    if (!(c.weight > 0)) return -std::numeric_limits<double>::infinity();
    const double d[3] = {x[0] - c.mean[0], x[1] - c.mean[1], x[2] - c.mean[2]};
    double q = 0;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) q += d[a] * c.inverse[size_t(3 * a + b)] * d[b];
    return c.logNormaliser - 0.5 * q;
}

int GaussianMixture3::mostLikely(const Vec3d& x) const {
    int best = 0;
    double bestLog = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < components(); ++k) {
        const double l = logWeightedDensity(k, x);
        if (l > bestLog) bestLog = l, best = k;
    }
    return best;
}

double GaussianMixture3::negLogDensity(const Vec3d& x) const {
    double top = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < components(); ++k) top = std::max(top, logWeightedDensity(k, x));
    if (!std::isfinite(top)) return std::numeric_limits<double>::max();
    double sum = 0;
    for (int k = 0; k < components(); ++k) sum += std::exp(logWeightedDensity(k, x) - top);
    return -(top + std::log(sum));
}

}  // namespace appear
