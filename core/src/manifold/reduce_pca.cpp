// PCA reduction (thesis §7.2.3): a line or plane through the density-weighted mean.

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "reduce_internal.h"

namespace appear::detail {

Manifold reducePca(const CompactColors& colours, const ReductionParams& params) {
    const size_t l = colours.points.size();
    // Density-weighted mean and covariance; sums in double (l is hundreds, values bounded).
    double total = 0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < l; ++i) {
        const Rgb& p = colours.points[i];
        mean += colours.density[i] * Eigen::Vector3d(p.r, p.g, p.b);
        total += colours.density[i];
    }
    // Densities are clamped to >= clampLow x mean, but clampLow may be 0: fall back to uniform.
    const bool uniform = !(total > 0);
    if (uniform) {
        mean.setZero();
        for (const Rgb& p : colours.points) mean += Eigen::Vector3d(p.r, p.g, p.b);
        total = double(l);
    }
    mean /= total;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (size_t i = 0; i < l; ++i) {
        const Rgb& p = colours.points[i];
        const Eigen::Vector3d d = Eigen::Vector3d(p.r, p.g, p.b) - mean;
        cov += (uniform ? 1.0 : colours.density[i]) * d * d.transpose();
    }
    cov /= total;
    // Eigen sorts eigenvalues ascending; a degenerate covariance (one colour, a line) still has
    // an orthonormal eigenbasis, so the axes are defined and the extent is simply zero.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    Eigen::Vector3d axis[2] = {es.eigenvectors().col(2), es.eigenvectors().col(1)};
    double lo[2] = {0, 0}, hi[2] = {0, 0};
    for (const Rgb& p : colours.points) {
        const Eigen::Vector3d d = Eigen::Vector3d(p.r, p.g, p.b) - mean;
        for (int a = 0; a < 2; ++a) {
            const double s = axis[a].dot(d);
            lo[a] = std::min(lo[a], s);
            hi[a] = std::max(hi[a], s);
        }
    }
    const int w = params.dim == 1 ? params.pca.nodes1D : params.pca.nodes2D;
    const int h = params.dim == 1 ? 1 : params.pca.nodes2D;
    std::vector<Rgb> nodes;
    nodes.reserve(size_t(w) * size_t(h));
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            Eigen::Vector3d p = mean + (lo[0] + (hi[0] - lo[0]) * i / double(w - 1)) * axis[0];
            if (params.dim == 2) p += (lo[1] + (hi[1] - lo[1]) * j / double(h - 1)) * axis[1];
            nodes.push_back({p.x(), p.y(), p.z()});
        }
    return finishManifold(colours, params, w, h, std::move(nodes));
}

}  // namespace appear::detail
