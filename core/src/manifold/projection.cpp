#include <appear/manifold/projection.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <appear/color/delta_e.h>
#include <appear/color/delta_e_batch.h>
#include <appear/color/lab.h>
#include <appear/color/srgb.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

#include "soft_nearest_sums.h"

namespace appear {

void ProjectionParams::validate() const {
    if (samplesPerSegment1D < 1 || samplesPerSegment1D > 64 || samplesPerSegment2D < 1 ||
        samplesPerSegment2D > 16)
        throw InputError(
            "projection: samples per segment must be in [1, 64] (1D) and [1, 16] (2D)");
    if (basins < 1 || basins > 16) throw InputError("projection: basins must be in [1, 16]");
    if (!(tolerance > 0 && tolerance < 0.1))
        throw InputError("projection: tolerance must be in (0, 0.1)");
}

std::string ProjectionParams::toString() const {
    std::ostringstream os;
    os << "projection(samples=" << samplesPerSegment1D << "/" << samplesPerSegment2D
       << ", basins=" << basins << ", tolerance=" << tolerance << ")";
    return os.str();
}

ManifoldProjector::ManifoldProjector(const Manifold& manifold, const ProjectionParams& params)
    : m_manifold(manifold), m_params(params) {
    params.validate();
    if (manifold.empty()) throw InputError("projection: the manifold is empty");
    if (manifold.dim() == 1) {
        m_sw = (manifold.width() - 1) * params.samplesPerSegment1D + 1;
        m_sh = 1;
    } else {
        m_sw = (manifold.width() - 1) * params.samplesPerSegment2D + 1;
        m_sh = (manifold.height() - 1) * params.samplesPerSegment2D + 1;
    }
    const size_t n = size_t(m_sw) * size_t(m_sh);
    m_L.resize(n), m_a.resize(n), m_b.resize(n), m_chroma.resize(n);
    for (int j = 0; j < m_sh; ++j)
        for (int i = 0; i < m_sw; ++i) {
            const double t1 = double(i) / double(m_sw - 1);
            const double t2 = m_sh > 1 ? double(j) / double(m_sh - 1) : 0.0;
            const Lab c = m_manifold.evaluateLab(t1, t2);
            const size_t k = size_t(j) * size_t(m_sw) + size_t(i);
            m_L[k] = float(c.L), m_a[k] = float(c.a), m_b[k] = float(c.b);
            m_chroma[k] = std::sqrt(m_a[k] * m_a[k] + m_b[k] * m_b[k]);
        }
}

double ManifoldProjector::distanceAt(const Lab& q, double t1, double t2) const {
    return deltaE2000(q, m_manifold.evaluateLab(t1, t2));
}

void ManifoldProjector::refine1D(const Lab& q, double& t, double spacing) const {
    // Golden section on [t - spacing, t + spacing] (clamped): the coarse minimum's bracket.
    constexpr double kInvPhi = 0.6180339887498949;
    double a = std::max(0.0, t - spacing), b = std::min(1.0, t + spacing);
    double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
    double f1 = distanceAt(q, x1, 0), f2 = distanceAt(q, x2, 0);
    while (b - a > m_params.tolerance) {
        if (f1 <= f2) {
            b = x2, x2 = x1, f2 = f1;
            x1 = b - kInvPhi * (b - a);
            f1 = distanceAt(q, x1, 0);
        } else {
            a = x1, x1 = x2, f1 = f2;
            x2 = a + kInvPhi * (b - a);
            f2 = distanceAt(q, x2, 0);
        }
    }
    const double mid = 0.5 * (a + b);
    // The bracket's interior minimum, or the start if the refinement found nothing better
    // (e.g. at a clamped end).
    if (distanceAt(q, mid, 0) <= distanceAt(q, t, 0)) t = mid;
}

void ManifoldProjector::refine2D(const Lab& q, double& t1, double& t2, double spacing) const {
    // Compass search: try the four axis steps, move to the best improvement, else halve.
    double best = distanceAt(q, t1, t2);
    double step = spacing;
    const double dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    while (step > m_params.tolerance) {
        int bestDir = -1;
        double bestValue = best;
        for (int d = 0; d < 4; ++d) {
            const double u = std::clamp(t1 + step * dirs[d][0], 0.0, 1.0);
            const double v = std::clamp(t2 + step * dirs[d][1], 0.0, 1.0);
            const double f = distanceAt(q, u, v);
            if (f < bestValue) bestValue = f, bestDir = d;
        }
        if (bestDir < 0) {
            step *= 0.5;
            continue;
        }
        t1 = std::clamp(t1 + step * dirs[bestDir][0], 0.0, 1.0);
        t2 = std::clamp(t2 + step * dirs[bestDir][1], 0.0, 1.0);
        best = bestValue;
    }
}

Lab ManifoldProjector::coarseDistances(const Lab& query, std::vector<float>& d,
                                       float& smallest) const {
    Lab q = query;
    // Non-finite queries have no nearest colour: they are projected as black (documented in
    // docs/cmf.md and the header); the distance is then reported against black.
    if (!std::isfinite(q.L) || !std::isfinite(q.a) || !std::isfinite(q.b)) q = {0, 0, 0};
    // The coarse distance is CIEDE2000 too (single precision): CIELAB distance would rank the
    // basins differently where CIEDE2000 compresses chroma, and miss the nearest one.
    d.resize(m_L.size());
    smallest = deltaE2000FastBatch(float(q.L), float(q.a), float(q.b), m_L.data(), m_a.data(),
                                   m_b.data(), m_chroma.data(), m_L.size(), d.data());
    return q;
}

std::vector<Projection> ManifoldProjector::projectBasins(const Lab& query) const {
    std::vector<float> d;
    float smallest = 0;
    const Lab q = coarseDistances(query, d, smallest);
    // Basins: samples that are no farther than any grid neighbour (plateaus keep the first).
    std::vector<std::pair<float, size_t>> minima;
    for (int j = 0; j < m_sh; ++j)
        for (int i = 0; i < m_sw; ++i) {
            const size_t k = size_t(j) * size_t(m_sw) + size_t(i);
            bool isMin = true;
            for (int dj = -1; dj <= 1 && isMin; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    if (di == 0 && dj == 0) continue;
                    const int ii = i + di, jj = j + dj;
                    if (ii < 0 || jj < 0 || ii >= m_sw || jj >= m_sh) continue;
                    const size_t kk = size_t(jj) * size_t(m_sw) + size_t(ii);
                    if (d[kk] < d[k] || (d[kk] == d[k] && kk < k)) {
                        isMin = false;
                        break;
                    }
                }
            if (isMin) minima.push_back({d[k], k});
        }
    std::sort(minima.begin(), minima.end());
    if (minima.size() > size_t(m_params.basins)) minima.resize(size_t(m_params.basins));

    std::vector<Projection> out;
    for (const auto& [dist, k] : minima) {
        Projection p;
        p.t[0] = double(k % size_t(m_sw)) / double(m_sw - 1);
        p.t[1] = m_sh > 1 ? double(k / size_t(m_sw)) / double(m_sh - 1) : 0.0;
        if (m_manifold.dim() == 1)
            refine1D(q, p.t[0], 1.0 / double(m_sw - 1));
        else
            refine2D(q, p.t[0], p.t[1], 1.0 / double(std::max(m_sw, m_sh) - 1));
        p.deltaE = distanceAt(q, p.t[0], p.t[1]);
        p.coords = m_manifold.evaluate(p.t[0], p.t[1]);
        p.lab = m_manifold.evaluateLab(p.t[0], p.t[1]);
        out.push_back(p);
    }
    // Nearest first; ties go to the smaller t.
    std::sort(out.begin(), out.end(), [](const Projection& a, const Projection& b) {
        if (a.deltaE != b.deltaE) return a.deltaE < b.deltaE;
        return a.t[0] != b.t[0] ? a.t[0] < b.t[0] : a.t[1] < b.t[1];
    });
    return out;
}

Projection ManifoldProjector::project(const Lab& query) const {
    return projectBasins(query).front();
}

Lab ManifoldProjector::softNearest(const Lab& query, double softness, double& nearestDeltaE,
                                   double unneededBeyond) const {
    std::vector<float> d;
    float dmin = 0;
    coarseDistances(query, d, dmin);
    const size_t n = d.size();
    nearestDeltaE = dmin;
    if (double(dmin) >= unneededBeyond) return query;
    // The nearest sample has weight 1, so the weight sum is at least 1.
    const detail::SoftNearestSums sums = detail::softNearestSums(
        d.data(), m_L.data(), m_a.data(), m_b.data(), n, dmin, float(softness));
    return {sums.L / sums.weight, sums.a / sums.weight, sums.b / sums.weight};
}

Projection ManifoldProjector::projectLinear(const Rgb& linear) const {
    return project(linearRgbToLab(linear));
}

Lut3D projectionLut(const ManifoldProjector& projector, int size, int nthreads) {
    return Lut3D::fromFunction(
        size,
        [&](const Rgb& encoded) {
            const Projection p = projector.project(srgbToLab(encoded));
            return labToSrgb(p.lab);
        },
        {0, 0, 0}, {1, 1, 1}, nthreads);
}

LutAccuracy projectionLutAccuracy(const Lut3D& lut, const ManifoldProjector& projector,
                                  LutInterpolation interpolation, int samples, uint64_t seed,
                                  int nthreads) {
    if (samples < 1) throw InputError("LUT accuracy: need at least one sample");
    std::vector<Rgb> inputs(static_cast<size_t>(samples));
    Rng rng(seed);
    for (Rgb& c : inputs) c = {rng.uniformDouble(), rng.uniformDouble(), rng.uniformDouble()};
    std::vector<double> errors(inputs.size());
    parallelFor(
        0, int64_t(inputs.size()),
        [&](int64_t i) {
            const Rgb& in = inputs[size_t(i)];
            const Lab exact = projector.project(srgbToLab(in)).lab;
            const Lab table = srgbToLab(lut.apply(in, interpolation));
            errors[size_t(i)] = deltaE2000(exact, table);
        },
        nthreads, 64);
    LutAccuracy acc;
    acc.samples = samples;
    double sum = 0;
    for (double e : errors) sum += e;
    acc.mean = sum / double(errors.size());
    std::sort(errors.begin(), errors.end());
    acc.p95 = errors[std::min(errors.size() - 1, size_t(0.95 * double(errors.size())))];
    acc.max = errors.back();
    return acc;
}

}  // namespace appear
