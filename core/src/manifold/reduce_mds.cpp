// Geodesic classical MDS with RBF reconstruction (thesis §7.2.3).

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>

#include <Eigen/Core>

#include <appear/util/error.h>
#include <appear/util/parallel.h>

#include "reduce_internal.h"

namespace appear::detail {

namespace {

struct Edge {
    int to;
    double length;
};

// 26-neighbour graph over the occupied lattice cells.
std::vector<std::vector<Edge>> latticeGraph(const CompactColors& c) {
    std::map<std::array<int, 3>, int> byCell;
    for (size_t i = 0; i < c.cells.size(); ++i) byCell[c.cells[i]] = int(i);
    std::vector<std::vector<Edge>> g(c.cells.size());
    for (size_t i = 0; i < c.cells.size(); ++i)
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if (!dx && !dy && !dz) continue;
                    const auto& ci = c.cells[i];
                    const auto it = byCell.find({ci[0] + dx, ci[1] + dy, ci[2] + dz});
                    if (it == byCell.end()) continue;
                    const int j = it->second;
                    const double lattice = std::sqrt(double(dx * dx + dy * dy + dz * dz));
                    g[i].push_back({j, 0.5 * (c.density[i] + c.density[size_t(j)]) * lattice});
                }
    return g;
}

// Connected components of the graph: a component index per node, numbered in the order of
// each component's first node.
std::vector<int> componentsOf(const std::vector<std::vector<Edge>>& g, int& count) {
    std::vector<int> comp(g.size(), -1);
    count = 0;
    for (size_t s = 0; s < g.size(); ++s) {
        if (comp[s] >= 0) continue;
        std::vector<int> members{int(s)};
        comp[s] = count;
        for (size_t q = 0; q < members.size(); ++q)
            for (const Edge& e : g[size_t(members[q])])
                if (comp[size_t(e.to)] < 0) comp[size_t(e.to)] = count, members.push_back(e.to);
        ++count;
    }
    return comp;
}

// Joins the components by their shortest bridges, a minimum spanning tree over the components
// with the closest pair of cells (Euclidean lattice distance) as the length between two of them:
// Prim's algorithm grown from the first component, each step taking the shortest bridge from
// the tree to a cell outside it and bringing that cell's whole component in. Each bridge is added
// in both directions with the lattice edges' length rule (mean density x lattice distance).
// Every colour stays on the manifold, and the geodesic distance across a gap is as long as the
// gap. O(n^2) time and O(n) memory in the colours (n <= maxColours). Returns the bridges added.
int bridgeComponents(const CompactColors& c, std::vector<std::vector<Edge>>& g) {
    int count = 0;
    const std::vector<int> comp = componentsOf(g, count);
    if (count <= 1) return 0;
    const size_t n = g.size();
    auto lattice2 = [&](size_t i, size_t j) {
        double d2 = 0;
        for (int k = 0; k < 3; ++k) {
            const double d = c.cells[i][size_t(k)] - c.cells[j][size_t(k)];
            d2 += d * d;
        }
        return d2;
    };
    // For every cell outside the tree: its squared distance to the tree and the tree cell there.
    std::vector<double> toTree(n, INFINITY);
    std::vector<int> nearest(n, -1);
    std::vector<bool> inTree(n, false);
    auto bringIn = [&](int component) {
        for (size_t i = 0; i < n; ++i)
            if (comp[i] == component) inTree[i] = true;
        for (size_t i = 0; i < n; ++i) {
            if (comp[i] != component) continue;
            for (size_t j = 0; j < n; ++j)
                if (!inTree[j])
                    if (const double d2 = lattice2(i, j); d2 < toTree[j])
                        toTree[j] = d2, nearest[j] = int(i);
        }
    };
    bringIn(0);
    for (int added = 0; added < count - 1; ++added) {
        size_t next = n;  // the outside cell nearest the tree (the first one on ties)
        for (size_t j = 0; j < n; ++j)
            if (!inTree[j] && (next == n || toTree[j] < toTree[next])) next = j;
        const size_t from = size_t(nearest[next]);
        const double length = 0.5 * (c.density[from] + c.density[next]) * std::sqrt(toTree[next]);
        g[from].push_back({int(next), length});
        g[next].push_back({int(from), length});
        bringIn(comp[next]);
    }
    return count - 1;
}

}  // namespace

Manifold reduceMds(const CompactColors& colours, const ReductionParams& params, int nthreads,
                   const ProgressCallback& progress) {
    if (int(colours.points.size()) > params.mds.maxColours)
        throw InputError("MDS: " + std::to_string(colours.points.size()) +
                         " kept colours exceed the limit of " +
                         std::to_string(params.mds.maxColours) +
                         "; use fewer lattice bins or a smaller keep fraction");
    auto graph = latticeGraph(colours);
    std::vector<std::string> notes;
    if (const int bridges = bridgeComponents(colours, graph); bridges > 0)
        notes.push_back("mds: the lattice graph had " + std::to_string(bridges + 1) +
                        " connected components, joined by their " + std::to_string(bridges) +
                        " shortest bridges; all " + std::to_string(graph.size()) + " colours kept");
    const int l = int(graph.size());

    // All-pairs geodesic distances: Dijkstra from every node (sparse graph, in parallel), the
    // same distances as the thesis's Floyd-Warshall at O(l^2 log l) instead of O(l^3).
    Eigen::MatrixXd d2(l, l);
    parallelFor(
        0, l,
        [&](int64_t s) {
            std::vector<double> dist(size_t(l), INFINITY);
            using Item = std::pair<double, int>;
            std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
            dist[size_t(s)] = 0;
            pq.push({0.0, int(s)});
            while (!pq.empty()) {
                const auto [du, u] = pq.top();
                pq.pop();
                if (du > dist[size_t(u)]) continue;
                for (const Edge& e : graph[size_t(u)]) {
                    const int v = e.to;
                    const double nd = du + e.length;
                    if (nd < dist[size_t(v)]) dist[size_t(v)] = nd, pq.push({nd, v});
                }
            }
            for (int j = 0; j < l; ++j) d2(s, j) = dist[size_t(j)] * dist[size_t(j)];
        },
        nthreads, 8);
    if (progress) progress(0.5, "mds: geodesic distances");

    // Classical MDS: B = -1/2 J D^2 J, coordinates from the leading eigenpairs.
    const Eigen::VectorXd rowMean = d2.rowwise().mean();
    const double allMean = rowMean.mean();
    Eigen::MatrixXd b(l, l);
    for (int j = 0; j < l; ++j)
        for (int i = 0; i < l; ++i) b(i, j) = -0.5 * (d2(i, j) - rowMean(i) - rowMean(j) + allMean);
    const int n = params.dim;
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(l, n);
    if (l >= 2) {
        const TopEigen eig = topEigenpairs(b, n, nthreads);
        for (int c = 0; c < std::min<int>(n, int(eig.values.size())); ++c)
            x.col(c) = eig.vectors.col(c) * std::sqrt(std::max(0.0, eig.values(c)));
        notes.push_back("mds: eigen residual " + std::to_string(eig.residual) + " after " +
                        std::to_string(eig.iterations) + " iterations");
    }
    if (progress) progress(0.8, "mds: embedding");

    std::vector<double> lum(static_cast<size_t>(l));
    for (int i = 0; i < l; ++i)
        lum[size_t(i)] = sourceLuminance(colours.space, colours.points[size_t(i)]);
    if (n == 2) {
        // Rotate so the direction along which luminance varies most is the first axis: the
        // covariance of the coordinates with luminance is that direction.
        const double lm = std::accumulate(lum.begin(), lum.end(), 0.0) / double(l);
        Eigen::Vector2d g = Eigen::Vector2d::Zero();
        const Eigen::Vector2d xm = x.colwise().mean();
        for (int i = 0; i < l; ++i) g += (x.row(i).transpose() - xm) * (lum[size_t(i)] - lm);
        if (g.norm() > 1e-12) {
            g.normalize();
            Eigen::Matrix2d r;
            r << g.x(), g.y(), -g.y(), g.x();
            x = (x * r.transpose()).eval();
        }
    }
    // Normalise each axis to [0, 1]; a flat axis (degenerate input) sits at 0.5.
    for (int c = 0; c < n; ++c) {
        const double lo = x.col(c).minCoeff(), hi = x.col(c).maxCoeff();
        if (hi - lo > 1e-12 * std::max(1.0, std::abs(hi)))
            x.col(c) = (x.col(c).array() - lo) / (hi - lo);
        else
            x.col(c).setConstant(0.5);
    }

    // RBF reconstruction on the grid. Exponents are shifted by their maximum so the kernel sum
    // never underflows to 0/0 far from every colour.
    const int w = n == 1 ? params.mds.nodes1D : params.mds.nodes2D;
    const int h = n == 1 ? 1 : params.mds.nodes2D;
    const double sm = n == 1 ? params.mds.smoothness1D : params.mds.smoothness2D;
    std::vector<Rgb> nodes(size_t(w) * size_t(h));
    parallelFor(
        0, int64_t(nodes.size()),
        [&](int64_t k) {
            const double u = double(k % w) / double(w - 1);
            const double v = h > 1 ? double(k / w) / double(h - 1) : 0.0;
            std::vector<double> e(static_cast<size_t>(l));
            double emax = -INFINITY;
            for (int i = 0; i < l; ++i) {
                double dd = (x(i, 0) - u) * (x(i, 0) - u);
                if (n == 2) dd += (x(i, 1) - v) * (x(i, 1) - v);
                e[size_t(i)] = -sm * sm * dd;
                emax = std::max(emax, e[size_t(i)]);
            }
            double ws = 0, acc[3] = {0, 0, 0};
            for (int i = 0; i < l; ++i) {
                const double r = std::exp(e[size_t(i)] - emax);
                const Rgb& bp = colours.points[size_t(i)];
                ws += r, acc[0] += r * bp.r, acc[1] += r * bp.g, acc[2] += r * bp.b;
            }
            nodes[size_t(k)] = {acc[0] / ws, acc[1] / ws, acc[2] / ws};
        },
        nthreads, 16);
    if (progress) progress(1.0, "mds: reconstruction");
    return finishManifold(colours, params, w, h, std::move(nodes), std::move(notes));
}

}  // namespace appear::detail
