#include <appear/manifold/chart.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include <appear/util/error.h>

namespace appear {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 toVec(const Lab& c) {
    return {c.L, c.a, c.b};
}
Lab toLab(const Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

// Dense samples per grid segment for the coarse nearest-point search and the 1D frame.
constexpr int kSamples1D = 8;
constexpr int kSamples2D = 2;
// Finite-difference step in t for the derivatives of the (extended) manifold.
constexpr double kStep = 1e-4;
constexpr int kMaxIterations = 60;

// A unit vector orthogonal to `tangent`, as close as possible to `preferred`; the lightness axis
// or the a axis when `preferred` is (nearly) parallel to it.
Vec3 orthogonalUnit(const Vec3& tangent, const Vec3& preferred) {
    for (const Vec3& p : {preferred, Vec3(1, 0, 0), Vec3(0, 1, 0)}) {
        const Vec3 v = p - p.dot(tangent) * tangent;
        if (v.norm() > 1e-6) return v.normalized();
    }
    return Vec3(0, 0, 1);  // unreachable for a unit tangent
}

Vec3 unitOr(const Vec3& v, const Vec3& fallback) {
    const double n = v.norm();
    return n > 1e-12 ? Vec3(v / n) : fallback;
}

}  // namespace

ManifoldChart::ManifoldChart(const Manifold& manifold) : m_manifold(manifold) {
    if (manifold.empty()) throw InputError("chart: the manifold is empty");
    if (manifold.dim() == 1) {
        m_sw = (manifold.width() - 1) * kSamples1D + 1;
        m_sh = 1;
    } else {
        m_sw = (manifold.width() - 1) * kSamples2D + 1;
        m_sh = (manifold.height() - 1) * kSamples2D + 1;
    }
    m_samples.resize(size_t(m_sw) * size_t(m_sh));
    for (int j = 0; j < m_sh; ++j)
        for (int i = 0; i < m_sw; ++i) {
            const double t1 = double(i) / double(m_sw - 1),
                         t2 = m_sh > 1 ? double(j) / double(m_sh - 1) : 0.0;
            m_samples[size_t(j) * size_t(m_sw) + size_t(i)] = toVec(manifold.evaluateLab(t1, t2));
        }
    if (manifold.dim() != 1) return;
    // Rotation-minimising frame by double reflection (Wang et al. 2008): the first normal turns
    // as little as the curve allows, so offsets stay comparable along the whole curve.
    std::vector<Vec3> tangents(static_cast<size_t>(m_sw));
    Vec3 previous(1, 0, 0);
    for (int i = 0; i < m_sw; ++i) {
        Vec3 d1, d2;
        derivatives(double(i) / double(m_sw - 1), 0, d1, d2);
        tangents[size_t(i)] = previous = unitOr(d1, previous);
    }
    m_n1.resize(size_t(m_sw));
    m_n1[0] = orthogonalUnit(tangents[0], Vec3(1, 0, 0));
    for (int i = 0; i + 1 < m_sw; ++i) {
        const Vec3 v1 = m_samples[size_t(i) + 1] - m_samples[size_t(i)];
        const double c1 = v1.squaredNorm();
        Vec3 r = m_n1[size_t(i)], tl = tangents[size_t(i)];
        if (c1 > 1e-20) {
            r -= (2 / c1) * v1.dot(r) * v1;
            tl -= (2 / c1) * v1.dot(tl) * v1;
        }
        const Vec3 v2 = tangents[size_t(i) + 1] - tl;
        const double c2 = v2.squaredNorm();
        if (c2 > 1e-20) r -= (2 / c2) * v2.dot(r) * v2;
        m_n1[size_t(i) + 1] = orthogonalUnit(tangents[size_t(i) + 1], r);
    }
}

Vec3 ManifoldChart::point(double t1, double t2) const {
    // Inside [0, 1]: f. Outside: f at the nearest edge plus the edge's one-sided derivative
    // times the excess, per axis (a C1 continuation).
    const double c1 = std::clamp(t1, 0.0, 1.0);
    const double c2 = m_manifold.dim() == 2 ? std::clamp(t2, 0.0, 1.0) : 0.0;
    Vec3 p = toVec(m_manifold.evaluateLab(c1, c2));
    auto edgeDerivative = [&](int axis, double c) {
        // Second-order one-sided difference into the manifold, so the continuation's slope
        // matches the inside's to O(h^2) and the distance has no noticeable kink at the edge.
        const double dir = c > 0.5 ? -1.0 : 1.0;
        auto at = [&](double u) {
            return axis == 0 ? toVec(m_manifold.evaluateLab(u, c2))
                             : toVec(m_manifold.evaluateLab(c1, u));
        };
        return Vec3(dir * (-3 * at(c) + 4 * at(c + dir * kStep) - at(c + 2 * dir * kStep)) /
                    (2 * kStep));
    };
    if (t1 != c1) p += edgeDerivative(0, c1) * (t1 - c1);
    if (m_manifold.dim() == 2 && t2 != c2) p += edgeDerivative(1, c2) * (t2 - c2);
    return p;
}

void ManifoldChart::derivatives(double t1, double t2, Vec3& d1, Vec3& d2) const {
    // Central differences of the extended f, the same function decode() uses, so the nearest
    // point's residual is orthogonal to exactly these tangents.
    d1 = (point(t1 + kStep, t2) - point(t1 - kStep, t2)) / (2 * kStep);
    d2 = m_manifold.dim() == 2 ? Vec3((point(t1, t2 + kStep) - point(t1, t2 - kStep)) / (2 * kStep))
                               : Vec3::Zero();
}

ManifoldChart::Frame ManifoldChart::curveFrame(double t) const {
    Vec3 d1, d2;
    derivatives(t, 0, d1, d2);
    const double x = std::clamp(t, 0.0, 1.0) * double(m_sw - 1);
    const int k = std::min(int(x), m_sw - 2);
    const double w = x - double(k);
    const Vec3 n = (1 - w) * m_n1[size_t(k)] + w * m_n1[size_t(k) + 1];
    Frame f;
    // A degenerate tangent (repeated nodes) borrows the frame's own: n1 is then already normal.
    f.tangent = unitOr(d1, unitOr(m_n1[size_t(k)].cross(Vec3(0, 0, 1)), Vec3(0, 1, 0)));
    f.n1 = orthogonalUnit(f.tangent, n);
    f.n2 = f.tangent.cross(f.n1);
    return f;
}

Vec3 ManifoldChart::patchNormal(double t1, double t2) const {
    Vec3 d1, d2;
    derivatives(t1, t2, d1, d2);
    return unitOr(d1.cross(d2), Vec3(1, 0, 0));
}

void ManifoldChart::refine(const Vec3& c, double& t1, double& t2) const {
    // Damped Gauss-Newton (Levenberg-Marquardt) on |f(t) - c|^2: a step is taken only if it
    // lowers the distance, so the iteration cannot diverge, and it stops at a stationary point.
    const bool twoD = m_manifold.dim() == 2;
    double best = (point(t1, t2) - c).squaredNorm();
    double lambda = 1e-3;
    for (int it = 0; it < kMaxIterations; ++it) {
        Vec3 d1, d2;
        derivatives(t1, t2, d1, d2);
        const Vec3 r = c - point(t1, t2);
        double s1 = 0, s2 = 0;
        bool moved = false;
        for (int attempt = 0; attempt < 12 && !moved; ++attempt) {
            if (twoD) {
                const double a = d1.squaredNorm() * (1 + lambda), b = d1.dot(d2),
                             d = d2.squaredNorm() * (1 + lambda);
                const double det = a * d - b * b;
                if (!(std::abs(det) > 1e-300)) break;
                const double g1 = d1.dot(r), g2 = d2.dot(r);
                s1 = (d * g1 - b * g2) / det, s2 = (a * g2 - b * g1) / det;
            } else {
                const double a = d1.squaredNorm() * (1 + lambda);
                if (!(a > 1e-300)) break;
                s1 = d1.dot(r) / a;
            }
            const double e = (point(t1 + s1, t2 + s2) - c).squaredNorm();
            if (e < best) {
                best = e, moved = true;
                lambda = std::max(lambda * 0.1, 1e-12);
            } else {
                lambda *= 10;
            }
        }
        if (!moved) break;
        t1 += s1, t2 += s2;
        if (std::abs(s1) + std::abs(s2) < 1e-13) break;
    }
    polish(c, t1, t2);
}

void ManifoldChart::polish(const Vec3& c, double& t1, double& t2) const {
    // Gauss-Newton creeps when the residual is large against the radius of curvature. What
    // decode() needs is exact stationarity, g(t) = J^T (c - f(t)) = 0 (the residual orthogonal
    // to the tangents), so finish with Newton's method on g itself, each step accepted only if it
    // shrinks |g| (a root of g near the minimum found above).
    const bool twoD = m_manifold.dim() == 2;
    auto g = [&](double u, double v) {
        Vec3 d1, d2;
        derivatives(u, v, d1, d2);
        const Vec3 r = c - point(u, v);
        return Eigen::Vector2d(r.dot(d1), twoD ? r.dot(d2) : 0.0);
    };
    constexpr double h = 1e-4;
    Eigen::Vector2d gt = g(t1, t2);
    for (int it = 0; it < 60 && gt.norm() > 1e-13; ++it) {
        Eigen::Vector2d step;
        const Eigen::Vector2d j1 = (g(t1 + h, t2) - g(t1 - h, t2)) / (2 * h);
        if (twoD) {
            const Eigen::Vector2d j2 = (g(t1, t2 + h) - g(t1, t2 - h)) / (2 * h);
            Eigen::Matrix2d J;
            J << j1, j2;
            const double det = J.determinant();
            if (!(std::abs(det) > 1e-300)) return;
            step = -J.inverse() * gt;
        } else {
            if (!(std::abs(j1.x()) > 1e-300)) return;
            step = {-gt.x() / j1.x(), 0.0};
        }
        const double len = step.norm();
        if (!std::isfinite(len)) return;
        if (len > 0.02) step *= 0.02 / len;  // stay near the minimum's basin
        bool accepted = false;
        for (int halve = 0; halve < 20 && !accepted; ++halve, step *= 0.5) {
            const Eigen::Vector2d gn = g(t1 + step.x(), t2 + step.y());
            if (gn.norm() < gt.norm()) {
                t1 += step.x(), t2 += step.y(), gt = gn, accepted = true;
            }
        }
        if (!accepted) return;
    }
}

ChartCoords ManifoldChart::encode(const Lab& lab) const {
    const Vec3 c = toVec(lab);
    ChartCoords out;
    if (!c.allFinite()) return out;  // callers sanitise; an unusable query gets the origin
    // Coarse: the two best local minima of the distance to the dense samples (both branches of a
    // fold), each refined; the nearer wins.
    std::vector<std::pair<double, size_t>> candidates;
    std::vector<double> d(m_samples.size());
    for (size_t k = 0; k < m_samples.size(); ++k) d[k] = (m_samples[k] - c).squaredNorm();
    for (int j = 0; j < m_sh; ++j)
        for (int i = 0; i < m_sw; ++i) {
            const size_t k = size_t(j) * size_t(m_sw) + size_t(i);
            bool isMin = true;
            for (int dj = -1; dj <= 1 && isMin; ++dj)
                for (int di = -1; di <= 1 && isMin; ++di) {
                    const int ii = i + di, jj = j + dj;
                    if ((di == 0 && dj == 0) || ii < 0 || jj < 0 || ii >= m_sw || jj >= m_sh)
                        continue;
                    const size_t kk = size_t(jj) * size_t(m_sw) + size_t(ii);
                    if (d[kk] < d[k] || (d[kk] == d[k] && kk < k)) isMin = false;
                }
            if (isMin) candidates.push_back({d[k], k});
        }
    std::sort(candidates.begin(), candidates.end());
    if (candidates.size() > 2) candidates.resize(2);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [dist, k] : candidates) {
        double t1 = double(k % size_t(m_sw)) / double(m_sw - 1);
        double t2 = m_sh > 1 ? double(k / size_t(m_sw)) / double(m_sh - 1) : 0.0;
        refine(c, t1, t2);
        const double e = (point(t1, t2) - c).squaredNorm();
        if (e < best) best = e, out.t[0] = t1, out.t[1] = t2;
    }
    const Vec3 r = c - point(out.t[0], out.t[1]);
    if (m_manifold.dim() == 1) {
        const Frame f = curveFrame(out.t[0]);
        out.offset[0] = r.dot(f.n1);
        out.offset[1] = r.dot(f.n2);
    } else {
        out.offset[0] = r.dot(patchNormal(out.t[0], out.t[1]));
    }
    return out;
}

Lab ManifoldChart::decode(const ChartCoords& x) const {
    if (m_manifold.dim() == 1) {
        const Frame f = curveFrame(x.t[0]);
        return toLab(point(x.t[0], 0) + x.offset[0] * f.n1 + x.offset[1] * f.n2);
    }
    return toLab(point(x.t[0], x.t[1]) + x.offset[0] * patchNormal(x.t[0], x.t[1]));
}

Lab ManifoldChart::pointAt(double t1, double t2) const {
    return toLab(point(t1, t2));
}

}  // namespace appear
