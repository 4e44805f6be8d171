#include <appear/subspace/pairwise_alignment.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

#include <appear/image/resize.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

#include "patch_planes.h"

namespace appear {
namespace {

using detail::PaddedPlanes;

// The hot loops are compiled for AVX2 and for the baseline, chosen at load time.
#define APPEAR_KERNEL __attribute__((target_clones("avx2", "default")))

struct Candidate {
    float cost = std::numeric_limits<float>::infinity();
    int dx = 0, dy = 0;
};

// Strict order on (cost, |d|², dy, dx): the result does not depend on how the search was split
// over threads.
bool better(float cost, int dx, int dy, const Candidate& c) {
    if (cost != c.cost) return cost < c.cost;
    const int m = dx * dx + dy * dy, mc = c.dx * c.dx + c.dy * c.dy;
    if (m != mc) return m < mc;
    return dy != c.dy ? dy < c.dy : dx < c.dx;
}

// The problem at one pyramid level.
struct Level {
    const PaddedPlanes& b;  // padded by l
    const PaddedPlanes& a;  // padded by radius + l + 1
    const std::vector<float>& weights;
    float weightNorm;  // 1 / (Σ w)², the 2D normalisation
    int l, radius;
    float magnitudeScale;  // w_mag × (full-size pixels per level pixel) / ‖r‖
    float magnitude(int dx, int dy) const {
        return magnitudeScale * std::sqrt(float(dx * dx + dy * dy));
    }
};

// E at pixel (x, y) of b for displacement (dx, dy), summed directly over the patch.
APPEAR_KERNEL float patchCost(const Level& lv, int x, int y, int dx, int dy) {
    float total = 0;
    const int l = lv.l;
    for (int zy = -l; zy <= l; ++zy) {
        const float *b0 = lv.b.at(0, x - l, y + zy), *b1 = lv.b.at(1, x - l, y + zy),
                    *b2 = lv.b.at(2, x - l, y + zy);
        const float *a0 = lv.a.at(0, x + dx - l, y + dy + zy),
                    *a1 = lv.a.at(1, x + dx - l, y + dy + zy),
                    *a2 = lv.a.at(2, x + dx - l, y + dy + zy);
        float row = 0;
        for (int k = 0; k <= 2 * l; ++k) {
            const float d0 = b0[k] - a0[k], d1 = b1[k] - a1[k], d2 = b2[k] - a2[k];
            row += lv.weights[size_t(k)] * std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
        }
        total += lv.weights[size_t(zy + l)] * row;
    }
    return total * lv.weightNorm + lv.magnitude(dx, dy);
}

// E_dat for one displacement over the whole level, separably: the difference image over b's
// padded extent, filtered along x then y. Writes w x h costs (magnitude term included).
APPEAR_KERNEL void displacementCosts(const Level& lv, int dx, int dy, std::vector<float>& diff,
                                     std::vector<float>& rowSum, std::vector<float>& out) {
    const int w = lv.b.width, h = lv.b.height, l = lv.l, pw = w + 2 * l;
    for (int y = -l; y < h + l; ++y) {
        const float *b0 = lv.b.at(0, -l, y), *b1 = lv.b.at(1, -l, y), *b2 = lv.b.at(2, -l, y);
        const float *a0 = lv.a.at(0, dx - l, y + dy), *a1 = lv.a.at(1, dx - l, y + dy),
                    *a2 = lv.a.at(2, dx - l, y + dy);
        float* d = diff.data() + size_t(y + l) * size_t(pw);
        for (int x = 0; x < pw; ++x) {
            const float d0 = b0[x] - a0[x], d1 = b1[x] - a1[x], d2 = b2[x] - a2[x];
            d[x] = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
        }
    }
    for (int y = 0; y < h + 2 * l; ++y) {
        const float* d = diff.data() + size_t(y) * size_t(pw);
        float* r = rowSum.data() + size_t(y) * size_t(w);
        for (int x = 0; x < w; ++x) r[x] = 0;
        for (int k = 0; k <= 2 * l; ++k) {
            const float wk = lv.weights[size_t(k)];
            for (int x = 0; x < w; ++x) r[x] += wk * d[x + k];
        }
    }
    const float mag = lv.magnitude(dx, dy);
    for (int y = 0; y < h; ++y) {
        float* o = out.data() + size_t(y) * size_t(w);
        for (int x = 0; x < w; ++x) o[x] = 0;
        for (int k = 0; k <= 2 * l; ++k) {
            const float wk = lv.weights[size_t(k)];
            const float* r = rowSum.data() + size_t(y + k) * size_t(w);
            for (int x = 0; x < w; ++x) o[x] += wk * r[x];
        }
        for (int x = 0; x < w; ++x) o[x] = o[x] * lv.weightNorm + mag;
    }
}

// Every displacement of the window, in parallel over its rows; per-chunk bests merged by `better`.
std::vector<Candidate> exhaustiveSearch(const Level& lv, int nthreads) {
    const int w = lv.b.width, h = lv.b.height, l = lv.l, R = lv.radius;
    std::vector<Candidate> best(size_t(w) * size_t(h));
    std::mutex m;
    parallelForRange(
        -R, R + 1,
        [&](int64_t y0, int64_t y1) {
            std::vector<float> diff(size_t(w + 2 * l) * size_t(h + 2 * l)),
                rowSum(size_t(w) * size_t(h + 2 * l)), cost(size_t(w) * size_t(h));
            std::vector<Candidate> local(best.size());
            for (int dy = int(y0); dy < int(y1); ++dy)
                for (int dx = -R; dx <= R; ++dx) {
                    displacementCosts(lv, dx, dy, diff, rowSum, cost);
                    for (size_t i = 0; i < cost.size(); ++i)
                        if (better(cost[i], dx, dy, local[i])) local[i] = {cost[i], dx, dy};
                }
            const std::lock_guard<std::mutex> lock(m);
            for (size_t i = 0; i < best.size(); ++i)
                if (better(local[i].cost, local[i].dx, local[i].dy, best[i])) best[i] = local[i];
        },
        nthreads, 1);
    return best;
}

// ±refine around twice the coarser level's displacement (nearest coarser pixel), kept inside
// the window.
std::vector<Candidate> refineSearch(const Level& lv, const std::vector<Candidate>& coarse, int cw,
                                    int ch, int refine, int nthreads) {
    const int w = lv.b.width, h = lv.b.height, R = lv.radius;
    std::vector<Candidate> best(size_t(w) * size_t(h));
    parallelFor(
        0, h,
        [&](int64_t yy) {
            const int y = int(yy);
            for (int x = 0; x < w; ++x) {
                const Candidate& c = coarse[size_t(std::min(y / 2, ch - 1)) * size_t(cw) +
                                            size_t(std::min(x / 2, cw - 1))];
                Candidate& out = best[size_t(y) * size_t(w) + size_t(x)];
                for (int oy = -refine; oy <= refine; ++oy)
                    for (int ox = -refine; ox <= refine; ++ox) {
                        const int dx = std::clamp(2 * c.dx + ox, -R, R),
                                  dy = std::clamp(2 * c.dy + oy, -R, R);
                        const float e = patchCost(lv, x, y, dx, dy);
                        if (better(e, dx, dy, out)) out = {e, dx, dy};
                    }
            }
        },
        nthreads, 4);
    return best;
}

void checkLab(ConstImageView lab, const char* which) {
    if (lab.channels < 3)
        throw InputError(std::string("alignment: image ") + which + " needs three CIELAB channels");
    if (lab.empty()) throw InputError(std::string("alignment: image ") + which + " is empty");
    for (int y = 0; y < lab.height; ++y)
        for (int x = 0; x < lab.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (!std::isfinite(lab.pixel(x, y)[c]))
                    throw InputError(std::string("alignment: image ") + which +
                                     " has non-finite values");
}

}  // namespace

PatchMatch matchPatches(ConstImageView labB, ConstImageView labA, const PairwiseParams& params,
                        int nthreads) {
    params.validate();
    checkLab(labB, "b"), checkLab(labA, "a");
    APPEAR_CHECK_EQ(labA.width, labB.width);  // canvases of one size
    APPEAR_CHECK_EQ(labA.height, labB.height);
    const int fullW = labB.width, fullH = labB.height;
    const double fullRadius = params.searchRadius * std::max(fullW, fullH);
    const double rNorm = std::max(fullRadius * std::sqrt(2.0), 1e-9);
    // The pyramid: level 0 is the full size; each level halves (area average), never below 8 px.
    std::vector<Image> pyrA{Image::copyOf(labA)}, pyrB{Image::copyOf(labB)};
    for (int k = 1; k < params.levels; ++k) {
        const int w = (pyrA.back().width() + 1) / 2, h = (pyrA.back().height() + 1) / 2;
        if (std::min(w, h) < 8) break;
        pyrA.push_back(resize(pyrA.back().view(), w, h, nthreads)),
            pyrB.push_back(resize(pyrB.back().view(), w, h, nthreads));
    }
    const std::vector<float> weights = detail::patchWeights(params.patchRadius, params.patchSigma);
    float wsum = 0;
    for (float v : weights) wsum += v;
    // CIELAB in units of 100 (L in [0, 1]): the scale at which the thesis's w_mag = 0.1 weighs a
    // flow across the whole window like a colour difference of 10 ΔE.
    const float weightNorm = 1.0f / (wsum * wsum * float(kLabUnit));
    std::vector<Candidate> found;
    int cw = 0, ch = 0;
    std::vector<float> bestCost;
    PatchMatch out;
    for (int k = int(pyrA.size()) - 1; k >= 0; --k) {
        const int scale = 1 << k;
        const int R = std::max(0, int(std::lround(fullRadius / scale)));
        const PaddedPlanes b(pyrB[size_t(k)].view(), params.patchRadius),
            a(pyrA[size_t(k)].view(), R + params.patchRadius + 1);
        const Level lv{b,
                       a,
                       weights,
                       weightNorm,
                       params.patchRadius,
                       R,
                       float(params.magnitudeWeight * scale / rNorm)};
        found = k == int(pyrA.size()) - 1
                    ? exhaustiveSearch(lv, nthreads)
                    : refineSearch(lv, found, cw, ch, params.refineRadius, nthreads);
        cw = b.width, ch = b.height;
        if (k == 0) {
            out.flow = Flow(fullW, fullH);
            out.cost = Image(fullW, fullH, 1), out.curvature = Image(fullW, fullH, 1);
            parallelFor(
                0, fullH,
                [&](int64_t yy) {
                    const int y = int(yy);
                    for (int x = 0; x < fullW; ++x) {
                        const Candidate& c = found[size_t(y) * size_t(fullW) + size_t(x)];
                        out.flow.set(x, y, float(c.dx), float(c.dy));
                        out.cost.at(x, y, 0) = c.cost;
                        // Curvature of the data term from the four neighbours of the minimum (the
                        // pad covers R + 1). The magnitude term is left out: its cone has the same
                        // curvature everywhere, so on a flat background it would make every pixel
                        // look as reliable as a textured one and drown the object's flow in zeros.
                        auto dat = [&](int dx, int dy) {
                            return patchCost(lv, x, y, dx, dy) - lv.magnitude(dx, dy);
                        };
                        const float e0 = dat(c.dx, c.dy);
                        const float kx = dat(c.dx + 1, c.dy) + dat(c.dx - 1, c.dy) - 2 * e0;
                        const float ky = dat(c.dx, c.dy + 1) + dat(c.dx, c.dy - 1) - 2 * e0;
                        out.curvature.at(x, y, 0) = std::max(0.0f, kx + ky);
                    }
                },
                nthreads, 4);
        }
    }
    return out;
}

}  // namespace appear
