#include <appear/subspace/alignment_graph.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {
namespace {

// Per-pixel Euclidean CIELAB difference between a(p) and b(p + u), edges clamped.
void differenceAt(ConstImageView a, ConstImageView b, int ux, int uy, std::vector<float>& out) {
    const int w = a.width, h = a.height;
    for (int y = 0; y < h; ++y) {
        const int by = std::clamp(y + uy, 0, h - 1);
        for (int x = 0; x < w; ++x) {
            const float* pa = a.pixel(x, y);
            const float* pb = b.pixel(std::clamp(x + ux, 0, w - 1), by);
            const float d0 = pa[0] - pb[0], d1 = pa[1] - pb[1], d2 = pa[2] - pb[2];
            out[size_t(y) * size_t(w) + size_t(x)] = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
        }
    }
}

// out(x) = min over o in [lo, hi] of in(x + o) along one axis (stride 1 = rows, w = columns),
// positions clamped to the image.
void minFilterAxis(const std::vector<float>& in, std::vector<float>& out, int w, int h, bool alongX,
                   int lo, int hi) {
    const int n = alongX ? w : h, lines = alongX ? h : w;
    for (int line = 0; line < lines; ++line)
        for (int i = 0; i < n; ++i) {
            float m = std::numeric_limits<float>::infinity();
            for (int o = lo; o <= hi; ++o) {
                const int j = std::clamp(i + o, 0, n - 1);
                const size_t idx = alongX ? size_t(line) * size_t(w) + size_t(j)
                                          : size_t(j) * size_t(w) + size_t(line);
                m = std::min(m, in[idx]);
            }
            out[alongX ? size_t(line) * size_t(w) + size_t(i)
                       : size_t(i) * size_t(w) + size_t(line)] = m;
        }
}

}  // namespace

double minPooledDistance(ConstImageView a, ConstImageView b, int s, int nthreads) {
    APPEAR_CHECK_GE(a.channels, 3);  // CIELAB canvases
    APPEAR_CHECK_GE(b.channels, 3);
    APPEAR_CHECK_EQ(a.width, b.width);  // canvases of one size
    APPEAR_CHECK_EQ(a.height, b.height);
    APPEAR_CHECK(!a.empty());
    APPEAR_CHECK_GE(s, 0);  // derived from a validated pooling fraction
    const int w = a.width, h = a.height;
    const size_t n = size_t(w) * size_t(h);
    const int side = 4 * s + 1;
    // One min image per offset u, computed in parallel over the offsets, then reduced.
    std::vector<float> result(n, std::numeric_limits<float>::infinity());
    std::vector<std::vector<float>> partial(size_t(side) * size_t(side));
    parallelFor(
        0, int64_t(side) * side,
        [&](int64_t k) {
            const int ux = int(k % side) - 2 * s, uy = int(k / side) - 2 * s;
            std::vector<float> d(n), t(n);
            differenceAt(a, b, ux, uy, d);
            // y in [-s, s]^2 with z = y + u in [-s, s]^2 as well.
            minFilterAxis(d, t, w, h, true, std::max(-s, -s - ux), std::min(s, s - ux));
            minFilterAxis(t, d, w, h, false, std::max(-s, -s - uy), std::min(s, s - uy));
            partial[size_t(k)] = std::move(d);
        },
        nthreads);
    for (const std::vector<float>& p : partial)
        for (size_t i = 0; i < n; ++i) result[i] = std::min(result[i], p[i]);
    double sum = 0;
    for (float v : result) sum += double(v);
    return sum / double(n);
}

std::vector<int> AlignmentGraph::pathToReference(int image) const {
    APPEAR_CHECK_GE(image, 0);
    APPEAR_CHECK_LT(image, size());
    std::vector<int> path{image};
    while (parent[size_t(path.back())] >= 0) path.push_back(parent[size_t(path.back())]);
    return path;
}

AlignmentGraph buildAlignmentGraph(const std::vector<std::vector<double>>& distance,
                                   double epsilon) {
    const size_t n = distance.size();
    APPEAR_CHECK_GT(n, size_t(0));
    if (!(std::isfinite(epsilon) && epsilon >= 0))
        throw InputError("alignment graph: epsilon must be finite and >= 0");
    for (size_t i = 0; i < n; ++i) {
        APPEAR_CHECK_EQ(distance[i].size(), n);  // a square distance matrix
        for (size_t j = 0; j < n; ++j) {
            const double d = distance[i][j];
            if (!(std::isfinite(d) && d >= 0))
                throw InputError("alignment graph: distance(" + std::to_string(i) + ", " +
                                 std::to_string(j) + ") is negative or not finite");
            if (std::abs(d - distance[j][i]) > 1e-9 * std::max(1.0, std::abs(d)))
                throw InputError("alignment graph: the distance matrix is not symmetric at (" +
                                 std::to_string(i) + ", " + std::to_string(j) + ")");
        }
    }
    AlignmentGraph g;
    g.edge.assign(n, std::vector<double>(n, 0.0));
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) g.edge[i][j] = i == j ? 0.0 : distance[i][j] + epsilon;
    // Floyd–Warshall: the classes are tens to hundreds of images.
    std::vector<std::vector<double>> sp = g.edge;
    std::vector<std::vector<int>> next(n, std::vector<int>(n));
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) next[i][j] = int(j);
    for (size_t k = 0; k < n; ++k)
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j)
                if (sp[i][k] + sp[k][j] < sp[i][j] - 1e-12)
                    sp[i][j] = sp[i][k] + sp[k][j], next[i][j] = next[i][k];
    g.totalLength.assign(n, 0.0);
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) g.totalLength[i] += sp[i][j];
    g.reference =
        int(std::min_element(g.totalLength.begin(), g.totalLength.end()) - g.totalLength.begin());
    g.parent.assign(n, -1);
    g.pathLength.assign(n, 0.0);
    for (size_t i = 0; i < n; ++i) {
        g.pathLength[i] = sp[i][size_t(g.reference)];
        if (int(i) != g.reference) g.parent[i] = next[i][size_t(g.reference)];
    }
    return g;
}

}  // namespace appear
