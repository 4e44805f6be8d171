#include <appear/manifold/chroma_coords.h>

#include <algorithm>
#include <cmath>

#include <appear/util/parallel.h>

namespace appear {

namespace {

double dist2(const RelativeChroma& p, const RelativeChroma& q) {
    const double da = p.a - q.a, db = p.b - q.b;
    return da * da + db * db;
}

// How far the straight continuations reach beyond the curve's ends, in relative chroma: twice
// the table's half-width, so every colour the table covers projects inside them.
constexpr double kExtension = 2.0 * ChromaCoordinates::kTableRange;
// Table side for a patch: its dense grid has ~4000 samples, so a 512^2 brute-force build would
// cost 1e9 distances; the coarser table is followed by a greedy walk on the sample grid.
constexpr int kPatchTableSize = 128;

}  // namespace

ChromaCoordinates::ChromaCoordinates(const Manifold& m) : m_dim(m.dim()) {
    if (m_dim == 1) {
        const int s = (m.width() - 1) * kVerticesPerNode + 1;
        std::vector<RelativeChroma> p(static_cast<size_t>(s));
        double length = 0;
        for (int k = 0; k < s; ++k) {
            p[size_t(k)] = relativeChroma(m.evaluateLab(double(k) / double(s - 1)));
            if (k > 0) length += std::sqrt(dist2(p[size_t(k)], p[size_t(k - 1)]));
        }
        // End directions: the first and last segments of non-zero length ((1, 0) for a curve
        // that is a single point); t continues at the curve's mean speed.
        auto direction = [&](int from, int step) {
            for (int k = from; k + step >= 0 && k + step < s; k += step) {
                const RelativeChroma& a = p[size_t(k)];
                const RelativeChroma& b = p[size_t(k + step)];
                const double d = std::sqrt(dist2(a, b));
                if (d > 1e-12) return RelativeChroma{(b.a - a.a) / d, (b.b - a.b) / d};
            }
            return RelativeChroma{double(step), 0.0};
        };
        const RelativeChroma d0 = direction(0, 1), d1 = direction(s - 1, -1);
        const double tExt = kExtension / std::max(length, 1e-6);
        m_points.push_back({p.front().a - kExtension * d0.a, p.front().b - kExtension * d0.b});
        m_t1.push_back(-tExt);
        for (int k = 0; k < s; ++k)
            m_points.push_back(p[size_t(k)]), m_t1.push_back(double(k) / double(s - 1));
        m_points.push_back({p.back().a - kExtension * d1.a, p.back().b - kExtension * d1.b});
        m_t1.push_back(1.0 + tExt);
        m_w = int(m_points.size()), m_h = 1;
        m_t2.assign(m_points.size(), 0.0);
        // Each segment's unit direction; a zero-length one borrows the nearest non-degenerate
        // neighbour's, so the frame is defined everywhere.
        m_along.assign(size_t(m_w - 1), RelativeChroma{1, 0});
        std::vector<bool> known(size_t(m_w - 1), false);
        for (int k = 0; k + 1 < m_w; ++k) {
            const double d = std::sqrt(dist2(m_points[size_t(k)], m_points[size_t(k + 1)]));
            if (d > 1e-12) {
                m_along[size_t(k)] = {(m_points[size_t(k + 1)].a - m_points[size_t(k)].a) / d,
                                      (m_points[size_t(k + 1)].b - m_points[size_t(k)].b) / d};
                known[size_t(k)] = true;
            }
        }
        for (int pass = 0; pass < 2; ++pass)  // forward then backward fill
            for (int i = 0; i + 1 < m_w; ++i) {
                const int k = pass == 0 ? i : m_w - 2 - i, from = pass == 0 ? k - 1 : k + 1;
                if (!known[size_t(k)] && from >= 0 && from < m_w - 1 && known[size_t(from)])
                    m_along[size_t(k)] = m_along[size_t(from)], known[size_t(k)] = true;
            }
    } else {
        m_w = (m.width() - 1) * kVerticesPerNode + 1, m_h = (m.height() - 1) * kVerticesPerNode + 1;
        for (int j = 0; j < m_h; ++j)
            for (int i = 0; i < m_w; ++i) {
                const double u = double(i) / double(m_w - 1), v = double(j) / double(m_h - 1);
                m_points.push_back(relativeChroma(m.evaluateLab(u, v)));
                m_t1.push_back(u), m_t2.push_back(v);
            }
    }
    const int side = m_dim == 1 ? kTableSize : kPatchTableSize;
    m_table.resize(size_t(side) * size_t(side));
    parallelFor(0, side, [&](int64_t row) {
        for (int col = 0; col < side; ++col) {
            const RelativeChroma c{-kTableRange + 2.0 * kTableRange * (col + 0.5) / side,
                                   -kTableRange + 2.0 * kTableRange * (double(row) + 0.5) / side};
            int best = 0;
            double bd = 1e300;
            for (size_t k = 0; k < m_points.size(); ++k) {
                const double d = dist2(m_points[k], c);
                if (d < bd) bd = d, best = int(k);
            }
            m_table[size_t(row) * size_t(side) + size_t(col)] = best;
        }
    });
    if (m_dim == 1) {
        // The exact nearest position at every cell corner, for the fast path of nearest().
        const int corners = kTableSize + 1;
        m_cornerT.resize(size_t(corners) * size_t(corners));
        m_cornerSegment.resize(m_cornerT.size());
        parallelFor(0, corners, [&](int64_t row) {
            for (int col = 0; col < corners; ++col) {
                const RelativeChroma c{-kTableRange + 2.0 * kTableRange * col / kTableSize,
                                       -kTableRange + 2.0 * kTableRange * double(row) / kTableSize};
                int best = 0;
                double bd = 1e300;
                for (size_t k = 0; k < m_points.size(); ++k) {
                    const double d = dist2(m_points[k], c);
                    if (d < bd) bd = d, best = int(k);
                }
                const double t = nearestOnCurveFrom(best, c);
                int k;
                double f;
                segmentOf(t, k, f);
                m_cornerT[size_t(row) * size_t(corners) + size_t(col)] = float(t);
                m_cornerSegment[size_t(row) * size_t(corners) + size_t(col)] = k;
            }
        });
    }
}

// Inline (defined before its callers): the coder locates a segment two or three times per pixel.
inline void ChromaCoordinates::segmentOf(double t, int& k, double& f) const {
    // Vertices 1..m_w-2 are the samples at t = (j - 1) / (m_w - 3); 0 and m_w - 1 the
    // continuations.
    const int s = m_w - 2;
    if (t >= 0.0 && t < 1.0) {
        // The curve proper: evenly spaced samples, so no search and no division.
        const double x = t * double(s - 1);
        const int j = std::min(int(x), s - 2);
        k = 1 + j, f = x - double(j);
        return;
    }
    k = t >= 1.0 ? m_w - 2 : 0;  // a continuation (NaN: the first)
    const double t0 = m_t1[size_t(k)], t1 = m_t1[size_t(k + 1)];
    f = std::isfinite(t) && t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
}

int ChromaCoordinates::tableCell(const RelativeChroma& q) const {
    const int side = m_dim == 1 ? kTableSize : kPatchTableSize;
    auto index = [&](double v) {
        const double u = (v + kTableRange) / (2.0 * kTableRange) * side;
        return std::isfinite(u) ? std::clamp(int(u), 0, side - 1) : side / 2;  // NaN/Inf: any cell
    };
    return m_table[size_t(index(q.b)) * size_t(side) + size_t(index(q.a))];
}

double ChromaCoordinates::projectOnSegment(int k, const RelativeChroma& q, double& d2) const {
    const RelativeChroma& a = m_points[size_t(k)];
    const RelativeChroma& b = m_points[size_t(k + 1)];
    const double ea = b.a - a.a, eb = b.b - a.b, len2 = ea * ea + eb * eb;
    double f = len2 > 1e-24 ? ((q.a - a.a) * ea + (q.b - a.b) * eb) / len2 : 0.0;
    // The continuations are open-ended: beyond the outer vertex the line goes on.
    const double lo = k == 0 ? -1e300 : 0.0, hi = k + 1 == m_w - 1 ? 1e300 : 1.0;
    f = std::clamp(f, lo, hi);
    d2 = dist2({a.a + f * ea, a.b + f * eb}, q);
    return m_t1[size_t(k)] + f * (m_t1[size_t(k + 1)] - m_t1[size_t(k)]);
}

double ChromaCoordinates::nearestOnCurveFrom(int vertex, const RelativeChroma& q) const {
    double bd = 1e300, best = m_t1[size_t(vertex)];
    auto consider = [&](int k) {
        double d2;
        const double tk = projectOnSegment(k, q, d2);
        if (d2 < bd) bd = d2, best = tk;
    };
    for (int k = std::max(0, vertex - kRefineReach - 1);
         k <= std::min(m_w - 2, vertex + kRefineReach); ++k)
        consider(k);
    // The continuations are long single segments that no nearby vertex stands for.
    consider(0), consider(m_w - 2);
    return best;
}

void ChromaCoordinates::nearest(const RelativeChroma& q, double t[2]) const {
    if (m_dim == 1) {
        t[1] = 0.0;
        // Fast path: inside a table cell whose four corners' nearest points lie within two
        // segments of each other, t is smooth: interpolate it, then project exactly onto the
        // segment it falls in and its two neighbours. Elsewhere (near a fold's medial axis, or
        // outside the table) the exact search from the cell's nearest vertex.
        constexpr double toCell = kTableSize / (2.0 * kTableRange);
        const double u = (q.a + kTableRange) * toCell, v = (q.b + kTableRange) * toCell;
        if (u >= 0.0 && v >= 0.0 && u < kTableSize && v < kTableSize) {
            const int i = int(u), j = int(v);
            const double fu = u - i, fv = v - j;
            const size_t row = size_t(kTableSize + 1);
            const float* c = m_cornerT.data() + size_t(j) * row + size_t(i);
            const double t00 = c[0], t10 = c[1], t01 = c[row], t11 = c[row + 1];
            const int32_t* sg = m_cornerSegment.data() + size_t(j) * row + size_t(i);
            const int lo = std::min(std::min(sg[0], sg[1]), std::min(sg[row], sg[row + 1]));
            const int hi = std::max(std::max(sg[0], sg[1]), std::max(sg[row], sg[row + 1]));
            if (hi - lo <= 2) {
                const double guess =
                    (1 - fv) * ((1 - fu) * t00 + fu * t10) + fv * ((1 - fu) * t01 + fu * t11);
                int k;
                double f;
                segmentOf(guess, k, f);
                double bd = 1e300;
                for (int kk = std::max(0, k - 1); kk <= std::min(m_w - 2, k + 1); ++kk) {
                    double d2;
                    const double tk = projectOnSegment(kk, q, d2);
                    if (d2 < bd) bd = d2, t[0] = tk;
                }
                return;
            }
        }
        t[0] = nearestOnCurveFrom(tableCell(q), q);
        return;
    }
    const int start = tableCell(q);
    // Patch: greedy walk over the 8-neighbourhood from the table's sample to a local minimum.
    int i = start % m_w, j = start / m_w;
    double bd = dist2(m_points[size_t(start)], q);
    for (int step = 0; step < m_w + m_h; ++step) {
        int bi = i, bj = j;
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int ni = i + di, nj = j + dj;
                if (ni < 0 || nj < 0 || ni >= m_w || nj >= m_h) continue;
                const double d = dist2(m_points[size_t(nj) * size_t(m_w) + size_t(ni)], q);
                if (d < bd) bd = d, bi = ni, bj = nj;
            }
        if (bi == i && bj == j) break;
        i = bi, j = bj;
    }
    t[0] = m_t1[size_t(j) * size_t(m_w) + size_t(i)],
    t[1] = m_t2[size_t(j) * size_t(m_w) + size_t(i)];
}

RelativeChroma ChromaCoordinates::at(const double t[2]) const {
    if (m_dim == 1) {
        int k;
        double f;
        segmentOf(t[0], k, f);
        const RelativeChroma& a = m_points[size_t(k)];
        const RelativeChroma& b = m_points[size_t(k + 1)];
        return {a.a + f * (b.a - a.a), a.b + f * (b.b - a.b)};
    }
    // Patch positions are always sample coordinates or their quantised values: bilinear.
    auto locate = [](double v, int n, int& i, double& u) {
        const double x = std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0) * double(n - 1);
        i = std::min(int(x), n - 2), u = x - double(i);
    };
    int i, j;
    double u, v;
    locate(t[0], m_w, i, u), locate(t[1], m_h, j, v);
    auto p = [&](int a, int b) { return m_points[size_t(b) * size_t(m_w) + size_t(a)]; };
    const RelativeChroma p00 = p(i, j), p10 = p(i + 1, j), p01 = p(i, j + 1), p11 = p(i + 1, j + 1);
    return {(1 - v) * ((1 - u) * p00.a + u * p10.a) + v * ((1 - u) * p01.a + u * p11.a),
            (1 - v) * ((1 - u) * p00.b + u * p10.b) + v * ((1 - u) * p01.b + u * p11.b)};
}

void ChromaCoordinates::frame(const double t[2], RelativeChroma& e0, RelativeChroma& e1) const {
    if (m_dim == 2) {
        e0 = {1, 0}, e1 = {0, 1};
        return;
    }
    int k;
    double f;
    segmentOf(t[0], k, f);
    e1 = m_along[size_t(k)];
    e0 = {-e1.b, e1.a};  // across: the left normal
}

RelativeChroma ChromaCoordinates::atWithFrame(const double t[2], RelativeChroma& e0,
                                              RelativeChroma& e1) const {
    if (m_dim == 2) {
        e0 = {1, 0}, e1 = {0, 1};
        return at(t);
    }
    int k;
    double f;
    segmentOf(t[0], k, f);
    e1 = m_along[size_t(k)];
    e0 = {-e1.b, e1.a};
    const RelativeChroma& a = m_points[size_t(k)];
    const RelativeChroma& b = m_points[size_t(k + 1)];
    return {a.a + f * (b.a - a.a), a.b + f * (b.b - a.b)};
}

}  // namespace appear
