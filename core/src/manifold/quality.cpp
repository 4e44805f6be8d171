#include <appear/manifold/quality.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include <appear/util/parallel.h>
#include <appear/util/statistics.h>

#include "reduce_internal.h"

namespace appear {

namespace {

Eigen::Vector3d labVec(const Lab& c) {
    return {c.L, c.a, c.b};
}

// Turning angles and second differences along one grid line given by node indices.
void lineSmoothness(const std::vector<Eigen::Vector3d>& p, double& angleSum, int& angles,
                    double& diffSum, int& diffs) {
    for (size_t i = 1; i + 1 < p.size(); ++i) {
        diffSum += (p[i + 1] - 2 * p[i] + p[i - 1]).norm();
        ++diffs;
        const Eigen::Vector3d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
        // Zero-length segments have no direction: skipped (a constant manifold has no angles).
        if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
        const double c = std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0);
        angleSum += std::acos(c) * 180.0 / std::numbers::pi;
        ++angles;
    }
}

}  // namespace

ManifoldQuality measureQuality(const Manifold& m, const CompactColors& colours,
                               const ProjectionParams& pp, int nthreads) {
    ManifoldQuality q;
    q.colours = int(colours.points.size());
    const ManifoldProjector projector(m, pp);
    const std::vector<Lab> lab = detail::coloursAsLab(colours);
    const size_t n = lab.size();
    std::vector<double> dist(n), length(n, -1);
    parallelFor(
        0, int64_t(n),
        [&](int64_t i) {
            const Projection p = projector.project(lab[size_t(i)]);
            dist[size_t(i)] = p.deltaE;
            // Local speed of f at the projection, by central differences a grid step wide.
            const double h1 = 0.5 / double(m.width() - 1);
            auto d = [&](double du, double dv) {
                const double u0 = std::clamp(p.t[0] - du, 0.0, 1.0),
                             u1 = std::clamp(p.t[0] + du, 0.0, 1.0);
                const double v0 = std::clamp(p.t[1] - dv, 0.0, 1.0),
                             v1 = std::clamp(p.t[1] + dv, 0.0, 1.0);
                const double span = (u1 - u0) + (v1 - v0);
                return Eigen::Vector3d(
                    (labVec(m.evaluateLab(u1, v1)) - labVec(m.evaluateLab(u0, v0))) / span);
            };
            double measure;
            if (m.dim() == 1) {
                measure = d(h1, 0).norm();
            } else {
                const double h2 = 0.5 / double(m.height() - 1);
                const Eigen::Vector3d a = d(h1, 0), b = d(0, h2);
                measure = std::sqrt(
                    std::max(0.0, a.squaredNorm() * b.squaredNorm() - a.dot(b) * a.dot(b)));
            }
            if (measure > 1e-9 && std::isfinite(measure)) length[size_t(i)] = 1.0 / measure;
        },
        nthreads, 16);
    q.coverageMean = weightedMean(dist, colours.density);
    q.coverageP95 = weightedQuantile(dist, colours.density, 0.95);
    std::vector<double> dens, len;
    for (size_t i = 0; i < n; ++i)
        if (length[i] > 0) dens.push_back(colours.density[i]), len.push_back(length[i]);
    q.densityCorrelation = spearman(dens, len);

    double angleSum = 0, diffSum = 0;
    int angles = 0, diffs = 0;
    std::vector<Eigen::Vector3d> line;
    for (int j = 0; j < m.height(); ++j) {
        line.clear();
        for (int i = 0; i < m.width(); ++i)
            line.push_back(labVec(detail::sourceToLab(m.space(), m.node(i, j))));
        lineSmoothness(line, angleSum, angles, diffSum, diffs);
    }
    if (m.dim() == 2)
        for (int i = 0; i < m.width(); ++i) {
            line.clear();
            for (int j = 0; j < m.height(); ++j)
                line.push_back(labVec(detail::sourceToLab(m.space(), m.node(i, j))));
            lineSmoothness(line, angleSum, angles, diffSum, diffs);
        }
    q.turningAngleDeg = angles ? angleSum / angles : 0.0;
    q.secondDifference = diffs ? diffSum / diffs : 0.0;
    return q;
}

}  // namespace appear
