#include <appear/radiance/preconvolution.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <glm/geometric.hpp>

#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {
namespace {

bool powerOfTwo(int w) {
    return w > 0 && (w & (w - 1)) == 0;
}

// Bilinear in an n x n grid of `C`-channel texels at continuous coordinates (u, v), texel i
// spanning [i, i + 1) (its centre at i + ½), clamped to the edge texels' centres, where the
// outside texels hold their neighbours'. The inner loop of every per-pixel lookup, so written for
// packed floats here rather than through core/image's general sampleBilinear (a third of a
// lookup's time went to its view and channel loop).
template <int C>
inline void bilinearTexels(const float* t, int n, double u, double v, double out[C]) {
    const double hi = n - 1;
    const double x = std::isfinite(u) ? std::clamp(u - 0.5, 0.0, hi) : 0.0;
    const double y = std::isfinite(v) ? std::clamp(v - 0.5, 0.0, hi) : 0.0;
    const int i0 = int(x), j0 = int(y), i1 = std::min(i0 + 1, n - 1), j1 = std::min(j0 + 1, n - 1);
    const double fx = x - i0, fy = y - j0;
    const float *a = t + C * (j0 * n + i0), *b = t + C * (j0 * n + i1), *c = t + C * (j1 * n + i0),
                *d = t + C * (j1 * n + i1);
    for (int k = 0; k < C; ++k) {
        const double top = a[k] + fx * (b[k] - a[k]), bottom = c[k] + fx * (d[k] - c[k]);
        out[k] = top + fy * (bottom - top);
    }
}

// A level's texel-centred lookup at paraboloid point p (of [−1, 1]²).
template <int C>
inline void levelAt(const float* t, int n, const glm::dvec2& p, double out[C]) {
    bilinearTexels<C>(t, n, (p.x + 1) / 2 * n, (p.y + 1) / 2 * n, out);
}

// The level (fractional, clamped) of a Phong exponent at a point of the map with |p|² = r2
// (phongLevel's derivation).
double levelOf(const PreconvolvedCaches& caches, double g, double r2) {
    const double w = caches.width;
    const double a0 = caches.solidAngleWeights ? (2 / w) * 2 / (1 + r2) : std::sqrt(8.0) / w;
    const double spread = 1 / ((std::max(0.0, g) + 3) * a0 * a0);
    const double fourToL = caches.boxFilter ? 4 * spread : (spread + 0.25) * 12.0 / 5.0;
    const double level = 0.5 * std::log2(fourToL);
    return std::clamp(std::isfinite(level) ? level : 0.0, 0.0, double(caches.levels - 1));
}

// Trilinear over a chain of `C`-channel levels, levelData(l) giving level l's texels.
template <int C, class LevelData>
void chainAt(const PreconvolvedCaches& caches, const LevelData& levelData, const glm::dvec2& p,
             double level, double out[C]) {
    const double l = std::clamp(level, 0.0, double(caches.levels - 1));
    const int l0 = int(l), l1 = std::min(l0 + 1, caches.levels - 1);
    const double f = l - l0;
    levelAt<C>(levelData(l0), caches.width >> l0, p, out);
    if (f == 0 || l1 == l0) return;
    double b[C];
    levelAt<C>(levelData(l1), caches.width >> l1, p, b);
    for (int k = 0; k < C; ++k) out[k] += f * (b[k] - out[k]);
}

// The specular chain of `cache` at paraboloid point p and a (fractional) level.
Rgb specularAt(const PreconvolvedCaches& caches, size_t cache, const glm::dvec2& p, double level) {
    double v[3];
    chainAt<3>(
        caches, [&](int l) { return caches.level(cache, l); }, p, level, v);
    return {v[0], v[1], v[2]};
}

// W(n, t) = ∫ ⟨n, ω⟩⁺ dω over texel t's part of the disk, for each lattice normal n (row-major,
// normals x texels): the cosine integrated over the texel rather than taken at its centre, whose
// error at an 8 x 8 source level is 0.9% of a constant sky's π. Midpoint rule on 8² points per
// texel, 4 times finer where the rim crosses it. Without solid-angle weights, the thesis's
// ⟨n, ω_t⟩⁺ times the equal solid angle. With `belowHorizon`, the directions below the horizon
// add to the rim texels they read.
std::vector<double> irradianceWeights(const ParaboloidGrid& g,
                                      const std::vector<glm::dvec3>& normals,
                                      bool solidAngleWeights, bool belowHorizon) {
    const int w = g.width;
    const size_t texels = size_t(w) * size_t(w);
    std::vector<double> W(normals.size() * texels, 0.0);
    for (size_t t = 0; t < texels; ++t) {
        if (!solidAngleWeights) {
            for (size_t d = 0; d < normals.size(); ++d)
                W[d * texels + t] =
                    std::max(0.0, glm::dot(normals[d], g.directions[t])) * g.equalSolidAngles[t];
            continue;
        }
        forEachTexelPoint(w, int(t % size_t(w)), int(t / size_t(w)), 8, 4,
                          [&](const glm::dvec2& p, double omega) {
                              const glm::dvec3 direction = paraboloidDirection(p);
                              for (size_t d = 0; d < normals.size(); ++d)
                                  W[d * texels + t] +=
                                      std::max(0.0, glm::dot(normals[d], direction)) * omega;
                          });
    }
    if (belowHorizon)
        for (const BelowHorizonCell& c : belowHorizonCells(g, 256, 64))
            for (size_t d = 0; d < normals.size(); ++d)
                W[d * texels + size_t(c.texel)] +=
                    std::max(0.0, glm::dot(normals[d], c.direction)) * c.solidAngle;
    return W;
}

// The 4 taps per axis of a parent over its children 2i − 1 .. 2i + 2 (clamped at the edges):
// binomial (1 3 3 1), or the 2 x 2 box.
const double* filterTaps(bool box) {
    static const double kBinomial[4] = {1, 3, 3, 1}, kBox[4] = {0, 1, 1, 0};
    return box ? kBox : kBinomial;
}

// Each parent = Σ t_i t_j ω_c L_c / Σ t_i t_j ω_c over the 4 x 4 children c round it. The
// numerator is the separable filter t ⊗ t of ω L, two passes of 4 taps; the denominator is the
// same for every cache, so it is computed once per level (ChainFilter).
struct ChainFilter {
    std::vector<std::vector<double>> inverseTotals;  // per level l + 1: 1 / Σ t t ω, 0 where none
    std::vector<std::vector<double>> omega;          // per level l: the children's weights
};

ChainFilter chainFilter(int w, int levels, const std::vector<ParaboloidGrid>& grids,
                        const PreconvolutionParams& params) {
    ChainFilter f;
    const double* taps = filterTaps(params.boxFilter);
    for (int l = 0; l + 1 < levels; ++l) {
        const int lw = w >> l, pw = lw / 2;
        std::vector<double> omega(size_t(lw) * size_t(lw), 1.0);
        if (params.solidAngleWeights) omega = grids[size_t(l)].solidAngles;
        std::vector<double> inv(size_t(pw) * size_t(pw), 0.0);
        for (int j = 0; j < pw; ++j)
            for (int i = 0; i < pw; ++i) {
                double total = 0;
                for (int dj = 0; dj < 4; ++dj)
                    for (int di = 0; di < 4; ++di) {
                        const int cx = std::clamp(2 * i - 1 + di, 0, lw - 1);
                        const int cy = std::clamp(2 * j - 1 + dj, 0, lw - 1);
                        total += taps[di] * taps[dj] * omega[size_t(cy) * size_t(lw) + size_t(cx)];
                    }
                inv[size_t(j) * size_t(pw) + size_t(i)] = total > 0 ? 1 / total : 0.0;
            }
        f.omega.push_back(std::move(omega));
        f.inverseTotals.push_back(std::move(inv));
    }
    return f;
}

// Levels 1 .. levels − 1 (into `upper`, packed one after the other) of a chain whose level 0 is
// `level0` (w x w texels of `channels` floats). A parent wholly outside the disk (no weight)
// takes its level's nearest inside texel's value.
void downsampleChain(const float* level0, float* upper, int channels, int w, int levels,
                     const std::vector<ParaboloidGrid>& grids, const ChainFilter& filter,
                     const PreconvolutionParams& params, std::vector<double>& scratch) {
    const double* taps = filterTaps(params.boxFilter);
    const size_t ch = size_t(channels);
    const float* below = level0;
    float* level = upper;
    for (int l = 0; l + 1 < levels; ++l) {
        const int lw = w >> l, pw = lw / 2;
        if (l > 0) below = level, level += size_t(lw) * size_t(lw) * ch;
        const std::vector<double>& omega = filter.omega[size_t(l)];
        // Horizontal pass over ω L: lw rows x pw parents.
        scratch.assign(size_t(lw) * size_t(pw) * ch, 0.0);
        for (int y = 0; y < lw; ++y)
            for (int i = 0; i < pw; ++i) {
                double* h = scratch.data() + (size_t(y) * size_t(pw) + size_t(i)) * ch;
                for (int di = 0; di < 4; ++di) {
                    if (taps[di] == 0) continue;
                    const size_t c =
                        size_t(y) * size_t(lw) + size_t(std::clamp(2 * i - 1 + di, 0, lw - 1));
                    const double a = taps[di] * omega[c];
                    for (size_t k = 0; k < ch; ++k) h[k] += a * below[ch * c + k];
                }
            }
        // Vertical pass, then the division by the level's weight.
        const std::vector<double>& inv = filter.inverseTotals[size_t(l)];
        for (int j = 0; j < pw; ++j)
            for (int i = 0; i < pw; ++i) {
                double sum[3] = {0, 0, 0};
                for (int dj = 0; dj < 4; ++dj) {
                    if (taps[dj] == 0) continue;
                    const int y = std::clamp(2 * j - 1 + dj, 0, lw - 1);
                    const double* h = scratch.data() + (size_t(y) * size_t(pw) + size_t(i)) * ch;
                    for (size_t k = 0; k < ch; ++k) sum[k] += taps[dj] * h[k];
                }
                const size_t p = size_t(j) * size_t(pw) + size_t(i);
                for (size_t k = 0; k < ch; ++k) level[ch * p + k] = float(sum[k] * inv[p]);
            }
        if (pw >= 2)
            for (size_t p = 0; p < inv.size(); ++p)
                if (inv[p] == 0) {
                    const size_t s = size_t(grids[size_t(l) + 1].source[p]);
                    for (size_t k = 0; k < ch; ++k) level[ch * p + k] = level[ch * s + k];
                }
    }
}

}  // namespace

PreconvolvedCaches preconvolve(const RadianceCaches& caches, const ParaboloidGrid& grid,
                               const PreconvolutionParams& params, int nthreads) {
    const int w = caches.width;
    if (!powerOfTwo(w))
        throw InputError("pre-convolution: cache width " + std::to_string(w) +
                         " is not a power of two (the MIP chain halves it down to 1)");
    if (grid.width != w)
        throw InputError("pre-convolution: a paraboloid grid of width " +
                         std::to_string(grid.width) + " for caches of width " + std::to_string(w));
    if (!powerOfTwo(params.diffuseSourceWidth))
        throw InputError("pre-convolution: the diffuse source width " +
                         std::to_string(params.diffuseSourceWidth) + " is not a power of two");
    PreconvolvedCaches out;
    out.width = w, out.solidAngleWeights = params.solidAngleWeights;
    out.boxFilter = params.boxFilter;
    if (params.diffuseWidth < 1 || params.diffuseWidth > 64)
        throw InputError("pre-convolution: a diffuse lattice of " +
                         std::to_string(params.diffuseWidth) + " cells, must be in [1, 64]");
    out.diffuseWidth = params.diffuseWidth;
    for (int lw = w; lw >= 1; lw /= 2) {
        out.levelOffsets.push_back(out.floatsPerCache);
        out.floatsPerCache += size_t(lw) * size_t(lw) * 3;
        ++out.levels;
    }
    // Per level its grid (solid angles and the nearest inside texel); level 0's is the caches'.
    std::vector<ParaboloidGrid> grids;
    grids.push_back(grid);
    for (int lw = w / 2; lw >= 2; lw /= 2) grids.push_back(paraboloidGrid(lw));
    const int diffuseLevel =
        std::clamp(int(std::lround(std::log2(double(w) / std::min(w, params.diffuseSourceWidth)))),
                   0, int(grids.size()) - 1);
    // The diffuse lattice's vertices at (−1 + 2i/d, −1 + 2j/d), beyond the rim on the horizon.
    const int dv = out.diffuseWidth + 1;
    const size_t n = caches.count(), dVertices = size_t(dv) * size_t(dv);
    std::vector<glm::dvec3> latticeNormals(dVertices);
    for (int j = 0; j < dv; ++j)
        for (int i = 0; i < dv; ++i)
            latticeNormals[size_t(j * dv + i)] = paraboloidDirection(
                {-1 + 2.0 * i / out.diffuseWidth, -1 + 2.0 * j / out.diffuseWidth});
    const ChainFilter filter = chainFilter(w, out.levels, grids, params);
    const std::vector<double> cosineWeights = irradianceWeights(
        grids[size_t(diffuseLevel)], latticeNormals, params.solidAngleWeights, params.belowHorizon);
    const Eigen::Index sourceTexels =
        Eigen::Index(grids[size_t(diffuseLevel)].width) * grids[size_t(diffuseLevel)].width;
    const Eigen::MatrixXf W =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            cosineWeights.data(), Eigen::Index(dVertices), sourceTexels)
            .cast<float>();
    // Every element is written by the thread that fills its cache (util/memory.h).
    out.caches = n, out.maps = caches.radiance.data();
    out.hasSpecular = params.specular;
    // Without the specular chain, each cache's levels up to the irradiance's source in a scratch.
    const int computedLevels = params.specular ? out.levels : diffuseLevel + 1;
    const size_t scratchFloats =
        params.specular || diffuseLevel == 0
            ? 0
            : out.levelOffsets[size_t(diffuseLevel)] - out.levelOffsets[1] +
                  size_t(w >> diffuseLevel) * size_t(w >> diffuseLevel) * 3;
    if (params.specular) out.specular.resize(n * out.upperFloatsPerCache());
    out.diffuse.resize(n * dVertices * 3);
    if (params.distances) out.inverseDistance.resize(n * (out.floatsPerCache / 3));
    adviseHugePages(out.specular.data(), out.specular.size() * sizeof(float));
    parallelFor(
        0, int64_t(n),
        [&](int64_t ii) {
            const size_t i = size_t(ii);
            std::vector<double> scratch;
            std::vector<float> ownLevels(scratchFloats);
            float* upper = params.specular ? out.specular.data() + i * out.upperFloatsPerCache()
                                           : ownLevels.data();
            downsampleChain(caches.radianceOf(i), upper, 3, w, computedLevels, grids, filter,
                            params, scratch);
            if (params.distances) {
                // 1 / distance, 0 for what lies at infinity: its mean over a texel is the
                // harmonic mean of the distances, which a texel seeing the sky does not spoil.
                float* inv = out.inverseDistance.data() + i * (out.floatsPerCache / 3);
                const float* d = caches.distance.data() + i * caches.texelsPerCache();
                for (size_t t = 0; t < caches.texelsPerCache(); ++t)
                    inv[t] = std::isfinite(d[t]) && d[t] > 0 ? 1.0f / d[t] : 0.0f;
                downsampleChain(inv, inv + caches.texelsPerCache(), 1, w, out.levels, grids, filter,
                                params, scratch);
            }
            // D(n) = Σ_t W(n, t) L_t over the source level's texels: (vertices x texels) times
            // (texels x 3), a small matrix product (Eigen's kernel: 4x the plain loop's speed).
            const float* source =
                params.specular || diffuseLevel == 0
                    ? out.level(i, diffuseLevel)
                    : upper + (out.levelOffsets[size_t(diffuseLevel)] - out.levelOffsets[1]);
            using Rgbs = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;
            Eigen::Map<Rgbs>(out.diffuse.data() + i * dVertices * 3, Eigen::Index(dVertices), 3)
                .noalias() = W * Eigen::Map<const Rgbs>(source, W.cols(), 3);
        },
        nthreads);
    return out;
}

double phongLevel(const PreconvolvedCaches& caches, double g, const glm::dvec3& localDirection) {
    // The level whose filter has the lobe's spread (docs/radiance.md): a Phong lobe cos^g about
    // its axis spreads 1 / (g + 3) per axis (E[sin² α] = 2 / (g + 3)); a texel of level 0 spans
    // a0 radians there (the map is conformal: 2 / (1 + r²) radians per unit), and the lookup at
    // level l spreads V(l) a0², V(l) = (4^l − 1) / 4 + 4^l / 6 for the binomial pyramid (its
    // (1 3 3 1) / 8 steps add 3/4 of the finer texel² each, the bilinear lookup a sixth of the
    // level's texel²), 4^l / 4 for the box MIP map.
    const glm::dvec2 p = paraboloidPoint(localDirection);
    return levelOf(caches, g, p.x * p.x + p.y * p.y);
}

Rgb lookupSpecular(const PreconvolvedCaches& caches, size_t cache, const glm::dvec3& localDirection,
                   double level) {
    return specularAt(caches, cache, paraboloidPoint(localDirection), level);
}

Rgb lookupPhong(const PreconvolvedCaches& caches, size_t cache, const glm::dvec3& localDirection,
                double g) {
    const glm::dvec2 p = paraboloidPoint(localDirection);
    return specularAt(caches, cache, p, levelOf(caches, g, p.x * p.x + p.y * p.y));
}

double lookupInverseDistance(const PreconvolvedCaches& caches, size_t cache,
                             const glm::dvec3& localDirection, double level) {
    const float* chain = caches.inverseDistance.data() + cache * (caches.floatsPerCache / 3);
    double v[1];
    chainAt<1>(
        caches, [&](int l) { return chain + caches.levelOffsets[size_t(l)] / 3; },
        paraboloidPoint(localDirection), level, v);
    return v[0];
}

Rgb lookupDiffuse(const PreconvolvedCaches& caches, size_t cache, const glm::dvec3& localNormal) {
    // The lattice's vertices sit at i / d of [−1, 1]²: vertex i's "centre" at continuous
    // coordinate i + ½ of a (d + 1)-texel grid.
    const int dv = caches.diffuseWidth + 1;
    const glm::dvec2 p = paraboloidPoint(localNormal);
    double v[3];
    bilinearTexels<3>(caches.diffuse.data() + cache * size_t(dv) * size_t(dv) * 3, dv,
                      (p.x + 1) / 2 * caches.diffuseWidth + 0.5,
                      (p.y + 1) / 2 * caches.diffuseWidth + 0.5, v);
    return {v[0], v[1], v[2]};
}

}  // namespace appear
