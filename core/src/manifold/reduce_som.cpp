// Mini-batch self-organising map with CIEDE2000 best-matching units (thesis §7.2.3).

#include <algorithm>
#include <cmath>
#include <numeric>

#include <appear/color/convert_image.h>
#include <appear/color/delta_e.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

#include "reduce_internal.h"

namespace appear::detail {

namespace {

// Draws colour indices in proportion to density (inverse CDF by binary search).
class DensitySampler {
public:
    explicit DensitySampler(const std::vector<double>& density) : m_cdf(density.size()) {
        double acc = 0;
        for (size_t i = 0; i < density.size(); ++i) m_cdf[i] = acc += std::max(0.0, density[i]);
        // All-zero density (clampLow = 0 and nothing dense): uniform.
        if (!(acc > 0))
            for (size_t i = 0; i < density.size(); ++i) m_cdf[i] = acc = double(i + 1);
        m_total = acc;
    }
    size_t draw(Rng& rng) const {
        const double u = rng.uniformDouble() * m_total;
        return std::min(m_cdf.size() - 1, size_t(std::upper_bound(m_cdf.begin(), m_cdf.end(), u) - m_cdf.begin()));
    }

private:
    std::vector<double> m_cdf;
    double m_total = 0;
};

// The map trains in the source space (as the thesis's SOM does); only the best-matching-unit
// search looks at CIELAB, through a copy of the nodes converted after every update.
struct SomGrid {
    SourceSpace space = SourceSpace::Lab;
    int w = 0, h = 1;
    std::vector<double> nodes;   // source-space coordinates, 3 per node
    std::vector<float> L, a, b;  // the nodes in CIELAB, structure of arrays for the search
    std::vector<double> lab;     // the same in double for CIEDE2000
    std::vector<float> packed;   // scratch for the batch conversion
    size_t size() const { return size_t(w) * size_t(h); }
    void sync() {
        const size_t n = size();
        packed.resize(3 * n);
        for (size_t i = 0; i < 3 * n; ++i) packed[i] = float(nodes[i]);
        if (space != SourceSpace::Lab) {
            // Batch conversion (float, table-driven): a scalar double conversion per node per
            // step would cost more than the training itself.
            const ConstImageView src = ConstImageView::packed(packed.data(), int(n), 1, 3);
            const ImageView dst = ImageView::packed(packed.data(), int(n), 1, 3);
            if (space == SourceSpace::LinearRgb)
                linearRgbToLabImage(src, dst, 1);
            else
                srgbToLabImage(src, dst, 1);
        }
        lab.resize(3 * n);
        for (size_t k = 0; k < n; ++k) {
            L[k] = packed[3 * k], a[k] = packed[3 * k + 1], b[k] = packed[3 * k + 2];
            for (int c = 0; c < 3; ++c) lab[3 * k + size_t(c)] = double(packed[3 * k + size_t(c)]);
        }
    }
};

// Best-matching node of one colour: CIELAB distance to all nodes, then CIEDE2000 among the
// `candidates` nearest (0: CIEDE2000 over all nodes).
int bestMatch(const SomGrid& g, const Lab& p, int candidates) {
    const size_t n = g.size();
    if (candidates == 0) {
        int best = 0;
        double bd = INFINITY;
        for (size_t k = 0; k < n; ++k) {
            const double d = deltaE2000(p, {g.lab[3 * k], g.lab[3 * k + 1], g.lab[3 * k + 2]});
            if (d < bd) bd = d, best = int(k);
        }
        return best;
    }
    constexpr int kMax = 8;
    const int c = std::min<int>(std::min(candidates, kMax), int(n));
    float bestD[kMax] = {};
    int bestK[kMax] = {};
    for (int i = 0; i < c; ++i) bestD[i] = INFINITY, bestK[i] = 0;
    const float pL = float(p.L), pa = float(p.a), pb = float(p.b);
    for (size_t k = 0; k < n; ++k) {
        const float dL = g.L[k] - pL, da = g.a[k] - pa, db = g.b[k] - pb;
        const float d = dL * dL + da * da + db * db;
        if (d >= bestD[c - 1]) continue;
        int i = c - 1;
        while (i > 0 && bestD[i - 1] > d) bestD[i] = bestD[i - 1], bestK[i] = bestK[i - 1], --i;
        bestD[i] = d, bestK[i] = int(k);
    }
    if (c == 1) return bestK[0];
    int best = bestK[0];
    double bd = INFINITY;
    for (int i = 0; i < c; ++i) {
        const size_t k = size_t(bestK[i]);
        const double d = deltaE2000(p, {g.lab[3 * k], g.lab[3 * k + 1], g.lab[3 * k + 2]});
        if (d < bd) bd = d, best = bestK[i];
    }
    return best;
}

std::vector<double> initialNodes(const CompactColors& colours, const ReductionParams& params,
                                 const DensitySampler& sampler, int w, int h,
                                 int nthreads) {
    std::vector<double> nodes(3 * size_t(w) * size_t(h));
    if (params.som.init == SomInit::Random) {
        Rng rng(params.som.seed, 7);
        for (size_t k = 0; k < size_t(w) * size_t(h); ++k) {
            const Rgb& c = colours.points[sampler.draw(rng)];
            nodes[3 * k] = c.r, nodes[3 * k + 1] = c.g, nodes[3 * k + 2] = c.b;
        }
        return nodes;
    }
    ReductionParams p = params;
    p.method = params.som.init == SomInit::Pca ? ReductionMethod::Pca : ReductionMethod::Mds;
    p.pca.nodes1D = p.mds.nodes1D = w;
    p.pca.nodes2D = p.mds.nodes2D = w;
    const Manifold m = p.method == ReductionMethod::Pca ? reducePca(colours, p) : reduceMds(colours, p, nthreads, {});
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const Rgb c = m.evaluate(double(i) / (w - 1), h > 1 ? double(j) / (h - 1) : 0.0);
            const size_t k = size_t(j) * size_t(w) + size_t(i);
            nodes[3 * k] = c.r, nodes[3 * k + 1] = c.g, nodes[3 * k + 2] = c.b;
        }
    return nodes;
}

}  // namespace

Manifold reduceSom(const CompactColors& colours, const ReductionParams& params, int nthreads,
                   const ProgressCallback& progress) {
    const SomParams& sp = params.som;
    const bool curve = params.dim == 1;
    SomGrid g;
    g.space = colours.space;
    g.w = curve ? sp.grid1D : sp.grid2D;
    g.h = curve ? 1 : sp.grid2D;
    const size_t n = g.size();
    const std::vector<Lab> lab = coloursAsLab(colours);
    const DensitySampler sampler(colours.density);
    g.nodes = initialNodes(colours, params, sampler, g.w, g.h, nthreads);
    g.L.resize(n), g.a.resize(n), g.b.resize(n);
    g.sync();

    const int steps = curve ? sp.steps1D : sp.steps2D;
    const double r0 = curve ? sp.minRadius1D : sp.minRadius2D;
    const double sigmaEnd = r0 / 3.0;
    // A random start needs an ordering phase with a neighbourhood as wide as half the map; a
    // PCA or MDS start is already ordered and only refines at the final neighbourhood.
    const double sigmaStart =
        sp.init == SomInit::Random ? std::max(sigmaEnd, 0.5 * double(std::max(g.w, g.h))) : sigmaEnd;
    const int s = sp.batch;
    Rng rng(sp.seed, 11);
    std::vector<size_t> batch(static_cast<size_t>(s));
    std::vector<int> bmu(static_cast<size_t>(s));
    std::vector<double> kernel(size_t(std::max(g.w, g.h)));
    // Per-BMU sums: count and colour sum at each node that won at least once this step.
    std::vector<double> hitCount(n), hitSum(3 * n);
    std::vector<int> hitNodes;
    hitNodes.reserve(size_t(s));
    // 2D update is separable: first along t1 into rows, then along t2.
    std::vector<double> rowCount, rowSum;
    if (!curve) rowCount.assign(n, 0.0), rowSum.assign(3 * n, 0.0);
    // Small steps: keep one arena for the whole run, and only split work that is big enough.
    ThreadArena arena(nthreads);
    const int64_t searchGrain = std::max<int64_t>(1, int64_t(65536 / std::max<size_t>(n, 1)));
    arena.run([&] {
        for (int step = 0; step < steps; ++step) {
            const double f = steps > 1 ? double(step) / double(steps - 1) : 1.0;
            const double sigma = sigmaStart * std::pow(sigmaEnd / sigmaStart, f);
            for (size_t d = 0; d < kernel.size(); ++d)
                kernel[d] = double(d) <= 3 * sigma ? std::exp(-double(d * d) / (2 * sigma * sigma)) : 0.0;
            const double eta = 0.9 * std::pow(0.05 / 0.9, f);

            for (int i = 0; i < s; ++i) batch[size_t(i)] = sampler.draw(rng);
            parallelFor(
                0, s, [&](int64_t i) { bmu[size_t(i)] = bestMatch(g, lab[batch[size_t(i)]], sp.bmuCandidates); },
                arena.threads(), searchGrain);

            hitNodes.clear();
            for (int i = 0; i < s; ++i) {
                const size_t m = size_t(bmu[size_t(i)]);
                if (hitCount[m] == 0) hitNodes.push_back(int(m));
                const Rgb& p = colours.points[batch[size_t(i)]];
                hitCount[m] += 1, hitSum[3 * m] += p.r, hitSum[3 * m + 1] += p.g, hitSum[3 * m + 2] += p.b;
            }
            auto updateNode = [&](size_t k, double hk, const double* mk) {
                if (!(hk > 0)) return;
                const double rate = eta * std::min(1.0, hk);
                for (int c = 0; c < 3; ++c) g.nodes[3 * k + size_t(c)] += rate * (mk[c] / hk - g.nodes[3 * k + size_t(c)]);
            };
            if (curve) {
                for (size_t k = 0; k < n; ++k) {
                    double hk = 0, mk[3] = {0, 0, 0};
                    for (int m : hitNodes) {
                        const double w = kernel[size_t(std::abs(int(k) - m))];
                        if (w == 0) continue;
                        hk += w * hitCount[size_t(m)];
                        for (int c = 0; c < 3; ++c) mk[c] += w * hitSum[3 * size_t(m) + size_t(c)];
                    }
                    updateNode(k, hk, mk);
                }
            } else {
                // Along t1: spread each hit over its row.
                std::vector<int> rows;
                for (int m : hitNodes) {
                    const int mi = m % g.w, mj = m / g.w;
                    for (int i = 0; i < g.w; ++i) {
                        const double w = kernel[size_t(std::abs(i - mi))];
                        if (w == 0) continue;
                        const size_t k = size_t(mj) * size_t(g.w) + size_t(i);
                        rowCount[k] += w * hitCount[size_t(m)];
                        for (int c = 0; c < 3; ++c) rowSum[3 * k + size_t(c)] += w * hitSum[3 * size_t(m) + size_t(c)];
                    }
                    if (std::find(rows.begin(), rows.end(), mj) == rows.end()) rows.push_back(mj);
                }
                // Along t2: every node gathers from the rows that received anything.
                parallelForRange(
                    0, int64_t(n),
                    [&](int64_t b, int64_t e) {
                        for (int64_t kk = b; kk < e; ++kk) {
                            const size_t k = size_t(kk);
                            const int ki = int(k % size_t(g.w)), kj = int(k / size_t(g.w));
                            double hk = 0, mk[3] = {0, 0, 0};
                            for (int r : rows) {
                                const double w = kernel[size_t(std::abs(kj - r))];
                                if (w == 0) continue;
                                const size_t src = size_t(r) * size_t(g.w) + size_t(ki);
                                hk += w * rowCount[src];
                                for (int c = 0; c < 3; ++c) mk[c] += w * rowSum[3 * src + size_t(c)];
                            }
                            updateNode(k, hk, mk);
                        }
                    },
                    arena.threads(), 256);
                for (int r : rows) {
                    std::fill_n(rowCount.begin() + r * g.w, g.w, 0.0);
                    std::fill_n(rowSum.begin() + 3 * r * g.w, 3 * g.w, 0.0);
                }
            }
            for (int m : hitNodes) {
                hitCount[size_t(m)] = 0;
                for (int c = 0; c < 3; ++c) hitSum[3 * size_t(m) + size_t(c)] = 0;
            }
            g.sync();
            if (progress && (step % 256 == 0 || step + 1 == steps)) progress(double(step + 1) / steps, "som: training");
        }
    });

    std::vector<Rgb> nodes(n);
    for (size_t k = 0; k < n; ++k)
        nodes[k] = {g.nodes[3 * k], g.nodes[3 * k + 1], g.nodes[3 * k + 2]};
    return finishManifold(colours, params, g.w, g.h, std::move(nodes));
}

}  // namespace appear::detail
