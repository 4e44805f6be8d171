// Mini-batch self-organising map with CIEDE2000 best-matching units (thesis §7.2.3).

#include <algorithm>
#include <cmath>
#include <numeric>

#include <appear/color/convert_image.h>
#include <appear/color/delta_e_fast.h>
#include <appear/manifold/two_nearest.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

#include "reduce_internal.h"

namespace appear::detail {

namespace {

// Draws colour indices in proportion to density in O(1): Walker's alias method (one uniform
// number picks a column and decides between its own index and its alias).
class DensitySampler {
  public:
    explicit DensitySampler(const std::vector<double>& density)
        : m_prob(density.size()), m_alias(density.size()) {
        const size_t n = density.size();
        double total = 0;
        for (double d : density) total += std::max(0.0, d);
        std::vector<double> scaled(n);
        // All-zero density (clampLow = 0 and nothing dense): uniform.
        for (size_t i = 0; i < n; ++i)
            scaled[i] = total > 0 ? std::max(0.0, density[i]) * double(n) / total : 1.0;
        std::vector<size_t> small, large;
        for (size_t i = 0; i < n; ++i) (scaled[i] < 1.0 ? small : large).push_back(i);
        while (!small.empty() && !large.empty()) {
            const size_t s = small.back(), l = large.back();
            small.pop_back();
            m_prob[s] = scaled[s], m_alias[s] = l;
            scaled[l] -= 1.0 - scaled[s];
            if (scaled[l] < 1.0) large.pop_back(), small.push_back(l);
        }
        for (size_t i : large) m_prob[i] = 1.0, m_alias[i] = i;
        for (size_t i : small) m_prob[i] = 1.0, m_alias[i] = i;  // rounding leftovers
    }
    size_t draw(Rng& rng) const {
        const double u = rng.uniformDouble() * double(m_prob.size());
        const size_t column = std::min(m_prob.size() - 1, size_t(u));
        return u - double(column) < m_prob[column] ? column : m_alias[column];
    }

  private:
    std::vector<double> m_prob;
    std::vector<size_t> m_alias;
};

// The map trains in the source space (as the thesis's SOM does); only the best-matching-unit
// search looks at CIELAB, through a copy of the nodes converted after every update.
struct SomGrid {
    SourceSpace space = SourceSpace::Lab;
    int w = 0, h = 1;
    std::vector<double> nodes;   // source-space coordinates, 3 per node
    std::vector<float> L, a, b;  // the nodes in CIELAB, structure of arrays for the search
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
        for (size_t k = 0; k < n; ++k)
            L[k] = packed[3 * k], a[k] = packed[3 * k + 1], b[k] = packed[3 * k + 2];
    }
};

// Best-matching node of one colour: CIELAB distance to all nodes (a loop the compiler
// vectorises), then CIEDE2000 among the `candidates` nearest (0: CIEDE2000 over all nodes,
// the reference). The ranking uses deltaE2000Fast (within 2e-3 of the reference).
int bestMatch(const SomGrid& g, const Lab& p, int candidates, std::vector<float>& dist) {
    const size_t n = g.size();
    const float pL = float(p.L), pa = float(p.a), pb = float(p.b);
    if (candidates == 0) {
        int best = 0;
        float bd = INFINITY;
        for (size_t k = 0; k < n; ++k) {
            const float d = deltaE2000Fast(pL, pa, pb, g.L[k], g.a[k], g.b[k]);
            if (d < bd) bd = d, best = int(k);
        }
        return best;
    }
    constexpr int kMax = 8;
    const int c = std::min<int>(std::min(candidates, kMax), int(n));
    float bestD[kMax] = {};
    int bestK[kMax] = {};
    for (int i = 0; i < c; ++i) bestD[i] = INFINITY, bestK[i] = 0;
    const float* L = g.L.data();
    const float* A = g.a.data();
    const float* B = g.b.data();
    if (c == 2) {
        // The default: the two nearest by the SSE2 kernel (two_nearest.h).
        const TwoNearest t = twoNearestSse2(L, A, B, n, pL, pa, pb, dist);
        bestK[0] = t.first, bestK[1] = t.second;
        bestD[0] = t.firstDistance, bestD[1] = t.secondDistance;
    } else {
        dist.resize(n);
        float* d = dist.data();
        for (size_t k = 0; k < n; ++k) {
            const float dL = L[k] - pL, da = A[k] - pa, db = B[k] - pb;
            d[k] = dL * dL + da * da + db * db;
        }
        for (size_t k = 0; k < n; ++k) {
            if (d[k] >= bestD[c - 1]) continue;
            int i = c - 1;
            while (i > 0 && bestD[i - 1] > d[k])
                bestD[i] = bestD[i - 1], bestK[i] = bestK[i - 1], --i;
            bestD[i] = d[k], bestK[i] = int(k);
        }
    }
    if (c == 1) return bestK[0];
    int best = bestK[0];
    float bd = INFINITY;
    for (int i = 0; i < c; ++i) {
        const size_t k = size_t(bestK[i]);
        const float e = deltaE2000Fast(pL, pa, pb, g.L[k], g.a[k], g.b[k]);
        if (e < bd) bd = e, best = bestK[i];
    }
    return best;
}

std::vector<double> initialNodes(const CompactColors& colours, const ReductionParams& params,
                                 const DensitySampler& sampler, int w, int h, int nthreads) {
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
    const Manifold m = p.method == ReductionMethod::Pca ? reducePca(colours, p)
                                                        : reduceMds(colours, p, nthreads, {});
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
    const double sigmaStart = sp.init == SomInit::Random
                                  ? std::max(sigmaEnd, 0.5 * double(std::max(g.w, g.h)))
                                  : sigmaEnd;
    const int s = sp.batch;
    Rng rng(sp.seed, 11);
    std::vector<int> drawn(colours.points.size(), 0);  // per colour, this step
    // The batch's distinct colours with their multiplicity: a BMU search per distinct colour.
    std::vector<std::pair<size_t, int>> distinct;
    std::vector<int> bmu;
    std::vector<double> kernel(size_t(std::max(g.w, g.h)));
    double kernelSigma = -1;
    int reach = 0;  // kernel is zero beyond 3 sigma
    // Per-BMU sums: count and colour sum at each node that won at least once this step.
    std::vector<double> hitCount(n), hitSum(3 * n);
    std::vector<int> hitNodes;
    hitNodes.reserve(size_t(s));
    // Neighbourhood-weighted sums per node; a patch's are separable (rows first, then columns).
    std::vector<double> accCount(n, 0.0), accSum(3 * n, 0.0);
    std::vector<double> rowCount, rowSum;
    if (!curve) rowCount.assign(n, 0.0), rowSum.assign(3 * n, 0.0);
    // Small steps: keep one arena for the whole run, and only split work that is big enough.
    ThreadArena arena(nthreads);
    // About 16k node distances per task: below that (a 1D map's step) the dispatch costs more
    // than it saves (bench_manifold: 46.6 ms serial vs 47.8 ms split in two).
    const int64_t searchGrain = std::max<int64_t>(1, int64_t(16384 / std::max<size_t>(n, 1)));
    arena.run([&] {
        for (int step = 0; step < steps; ++step) {
            const double f = steps > 1 ? double(step) / double(steps - 1) : 1.0;
            const double sigma = sigmaStart * std::pow(sigmaEnd / sigmaStart, f);
            if (sigma != kernelSigma) {
                kernelSigma = sigma;
                reach = std::min(int(kernel.size()) - 1, int(3 * sigma));
                for (size_t d = 0; d < kernel.size(); ++d)
                    kernel[d] =
                        int(d) <= reach ? std::exp(-double(d * d) / (2 * sigma * sigma)) : 0.0;
            }
            const double eta = 0.9 * std::pow(0.05 / 0.9, f);

            distinct.clear();
            for (int i = 0; i < s; ++i) {
                const size_t c = sampler.draw(rng);
                if (drawn[c] == 0) distinct.push_back({c, 0});
                ++drawn[c];
            }
            for (auto& [c, k] : distinct) k = drawn[c], drawn[c] = 0;
            bmu.resize(distinct.size());
            parallelFor(
                0, int64_t(distinct.size()),
                [&](int64_t i) {
                    thread_local std::vector<float> scratch;
                    bmu[size_t(i)] =
                        bestMatch(g, lab[distinct[size_t(i)].first], sp.bmuCandidates, scratch);
                },
                arena.threads(), searchGrain);

            hitNodes.clear();
            for (size_t i = 0; i < distinct.size(); ++i) {
                const size_t m = size_t(bmu[i]);
                if (hitCount[m] == 0) hitNodes.push_back(int(m));
                const Rgb& p = colours.points[distinct[i].first];
                const double k = distinct[i].second;
                hitCount[m] += k, hitSum[3 * m] += k * p.r, hitSum[3 * m + 1] += k * p.g,
                    hitSum[3 * m + 2] += k * p.b;
            }
            auto updateNode = [&](size_t k) {
                const double hk = accCount[k];
                if (!(hk > 0)) return;
                const double rate = eta * std::min(1.0, hk);
                for (size_t c = 0; c < 3; ++c)
                    g.nodes[3 * k + c] += rate * (accSum[3 * k + c] / hk - g.nodes[3 * k + c]);
                accCount[k] = 0;
                for (size_t c = 0; c < 3; ++c) accSum[3 * k + c] = 0;
            };
            if (curve) {
                // Scatter each hit over the nodes within reach.
                for (int m : hitNodes) {
                    const double cnt = hitCount[size_t(m)];
                    const double* sum = &hitSum[3 * size_t(m)];
                    for (int k = std::max(0, m - reach); k <= std::min(g.w - 1, m + reach); ++k) {
                        const double w = kernel[size_t(std::abs(k - m))];
                        accCount[size_t(k)] += w * cnt;
                        for (size_t c = 0; c < 3; ++c) accSum[3 * size_t(k) + c] += w * sum[c];
                    }
                }
                for (size_t k = 0; k < n; ++k) updateNode(k);
            } else {
                // Along t1: spread each hit over its row, within reach.
                std::vector<int> rows;
                for (int m : hitNodes) {
                    const int mi = m % g.w, mj = m / g.w;
                    for (int i = std::max(0, mi - reach); i <= std::min(g.w - 1, mi + reach); ++i) {
                        const double w = kernel[size_t(std::abs(i - mi))];
                        const size_t k = size_t(mj) * size_t(g.w) + size_t(i);
                        rowCount[k] += w * hitCount[size_t(m)];
                        for (size_t c = 0; c < 3; ++c)
                            rowSum[3 * k + c] += w * hitSum[3 * size_t(m) + c];
                    }
                    if (std::find(rows.begin(), rows.end(), mj) == rows.end()) rows.push_back(mj);
                }
                // Along t2: every node gathers from the rows within reach that received anything.
                parallelForRange(
                    0, int64_t(n),
                    [&](int64_t b, int64_t e) {
                        for (int64_t kk = b; kk < e; ++kk) {
                            const size_t k = size_t(kk);
                            const int ki = int(k % size_t(g.w)), kj = int(k / size_t(g.w));
                            for (int r : rows) {
                                if (std::abs(kj - r) > reach) continue;
                                const double w = kernel[size_t(std::abs(kj - r))];
                                const size_t src = size_t(r) * size_t(g.w) + size_t(ki);
                                accCount[k] += w * rowCount[src];
                                for (size_t c = 0; c < 3; ++c)
                                    accSum[3 * k + c] += w * rowSum[3 * src + c];
                            }
                            updateNode(k);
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
            if (progress && (step % 256 == 0 || step + 1 == steps))
                progress(double(step + 1) / steps, "som: training");
        }
    });

    std::vector<Rgb> nodes(n);
    for (size_t k = 0; k < n; ++k)
        nodes[k] = {g.nodes[3 * k], g.nodes[3 * k + 1], g.nodes[3 * k + 2]};
    return finishManifold(colours, params, g.w, g.h, std::move(nodes));
}

}  // namespace appear::detail
