// Block subspace iteration with Rayleigh-Ritz for the few largest eigenpairs of a symmetric
// matrix (classical MDS needs 1 or 2 of several hundred).

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <appear/util/parallel.h>
#include <appear/util/rng.h>

#include "reduce_internal.h"

namespace appear::detail {

TopEigen topEigenpairs(const Eigen::MatrixXd& a, int k, int nthreads) {
    const int n = int(a.rows());
    TopEigen out;
    if (n <= 64) {
        // Small: the dense solver is exact and cheap.
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
        k = std::min(k, n);
        out.values.resize(k);
        out.vectors.resize(n, k);
        for (int c = 0; c < k; ++c) {
            out.values(c) = es.eigenvalues()(n - 1 - c);
            out.vectors.col(c) = es.eigenvectors().col(n - 1 - c);
        }
    } else {
        // A few extra vectors speed convergence (rate |lambda_{p+1} / lambda_k|).
        const int p = std::min(n, k + 6);
        Rng rng(12345);
        Eigen::MatrixXd x(n, p);
        for (int c = 0; c < p; ++c)
            for (int r = 0; r < n; ++r) x(r, c) = rng.normal();
        const double norm = std::max(a.cwiseAbs().rowwise().sum().maxCoeff(), 1e-300);
        Eigen::MatrixXd y(n, p);
        for (int it = 1; it <= 1000; ++it) {
            // Y = A X, split over rows (the only O(n^2 p) step).
            parallelForRange(
                0, n,
                [&](int64_t b, int64_t e) {
                    y.middleRows(b, e - b).noalias() = a.middleRows(b, e - b) * x;
                },
                nthreads, 32);
            Eigen::HouseholderQR<Eigen::MatrixXd> qr(y);
            Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
            Eigen::MatrixXd aq(n, p);
            parallelForRange(
                0, n,
                [&](int64_t b, int64_t e) {
                    aq.middleRows(b, e - b).noalias() = a.middleRows(b, e - b) * q;
                },
                nthreads, 32);
            const Eigen::MatrixXd t = q.transpose() * aq;
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (t + t.transpose()));
            // Ritz vectors, largest algebraic first.
            Eigen::MatrixXd v(p, p);
            Eigen::VectorXd lambda(p);
            for (int c = 0; c < p; ++c) {
                v.col(c) = es.eigenvectors().col(p - 1 - c);
                lambda(c) = es.eigenvalues()(p - 1 - c);
            }
            x = q * v;
            const Eigen::MatrixXd ax = aq * v;
            double residual = 0;
            for (int c = 0; c < k; ++c)
                residual = std::max(residual, (ax.col(c) - lambda(c) * x.col(c)).norm() / norm);
            out.iterations = it;
            out.residual = residual;
            out.values = lambda.head(k);
            out.vectors = x.leftCols(k);
            if (residual < 1e-10) break;
        }
    }
    for (int c = 0; c < out.vectors.cols(); ++c) {
        Eigen::Index imax = 0;
        out.vectors.col(c).cwiseAbs().maxCoeff(&imax);
        if (out.vectors(imax, c) < 0) out.vectors.col(c) *= -1.0;
    }
    return out;
}

}  // namespace appear::detail
