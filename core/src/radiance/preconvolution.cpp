#include <appear/radiance/preconvolution.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include <appear/image/sample.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {
namespace {

bool powerOfTwo(int w) {
    return w > 0 && (w & (w - 1)) == 0;
}

// Bilinear in an n x n RGB grid of values at (i + ½) / n of [−1, 1]² (a level's texel centres,
// or with `vertices` the (d + 1)² vertices of a d-cell lattice, at i / d), at the paraboloid
// point of `direction`; clamped at the edges, where the outside texels hold their neighbours'.
Rgb bilinear(const float* values, int n, const glm::dvec3& direction, bool vertices = false) {
    const glm::dvec2 p = paraboloidPoint(direction);
    const double cells = vertices ? n - 1 : n, offset = vertices ? 0.5 : 0.0;
    float out[3];
    sampleBilinear(ConstImageView::packed(values, n, n, 3), (p.x + 1) / 2 * cells + offset,
                   (p.y + 1) / 2 * cells + offset, out);
    return {out[0], out[1], out[2]};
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
    const auto weights = [&](int level) -> const std::vector<double>& {
        return params.solidAngleWeights ? grids[size_t(level)].solidAngles
                                        : grids[size_t(level)].equalSolidAngles;
    };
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
    out.specular.assign(n * out.floatsPerCache, 0.0f);
    out.diffuse.assign(n * dVertices * 3, 0.0f);
    parallelFor(
        0, int64_t(n),
        [&](int64_t ii) {
            const size_t i = size_t(ii);
            float* chain = out.specular.data() + i * out.floatsPerCache;
            std::copy_n(caches.radianceOf(i), caches.texelsPerCache() * 3, chain);
            for (int l = 0; l + 1 < out.levels; ++l) {
                const int lw = w >> l, pw = lw / 2;
                const float* below = chain + out.levelOffsets[size_t(l)];
                float* level = chain + out.levelOffsets[size_t(l) + 1];
                // The thesis's plain mean of four where the weights are equal or absent.
                const std::vector<double>* omega = params.solidAngleWeights ? &weights(l) : nullptr;
                std::vector<bool> defined(size_t(pw) * size_t(pw), true);
                // Each parent from the 4 x 4 children round it with binomial weights (1 3 3 1) / 8
                // per axis (a box of 2 x 2 when `boxFilter`), times their solid angles.
                static const double kBinomial[4] = {1, 3, 3, 1}, kBox[4] = {0, 1, 1, 0};
                const double* taps = params.boxFilter ? kBox : kBinomial;
                for (int j = 0; j < pw; ++j)
                    for (int i2 = 0; i2 < pw; ++i2) {
                        double sum[3] = {0, 0, 0}, total = 0;
                        for (int dj = 0; dj < 4; ++dj)
                            for (int di = 0; di < 4; ++di) {
                                const int cx = std::clamp(2 * i2 - 1 + di, 0, lw - 1);
                                const int cy = std::clamp(2 * j - 1 + dj, 0, lw - 1);
                                const size_t c = size_t(cy) * size_t(lw) + size_t(cx);
                                const double a = taps[di] * taps[dj] * (omega ? (*omega)[c] : 1.0);
                                if (a == 0) continue;
                                for (int k = 0; k < 3; ++k) sum[k] += a * below[3 * c + size_t(k)];
                                total += a;
                            }
                        const size_t p = size_t(j) * size_t(pw) + size_t(i2);
                        if (!(total > 0)) {
                            defined[p] = false;
                            continue;
                        }
                        for (int k = 0; k < 3; ++k)
                            level[3 * p + size_t(k)] = float(sum[k] / total);
                    }
                // A texel wholly outside the disk takes its level's nearest inside one.
                if (pw >= 2)
                    for (size_t p = 0; p < defined.size(); ++p)
                        if (!defined[p]) {
                            const size_t s = size_t(grids[size_t(l) + 1].source[p]);
                            for (int k = 0; k < 3; ++k)
                                level[3 * p + size_t(k)] = level[3 * s + size_t(k)];
                        }
            }
            // D(n) = Σ L ⟨n, ω⟩⁺ Ω over the source level, for the normal through each vertex of
            // the diffuse lattice (so the cache's own normal, the map's centre, is a sample).
            const int sw = w >> diffuseLevel;
            const float* source = chain + out.levelOffsets[size_t(diffuseLevel)];
            const ParaboloidGrid& sg = grids[size_t(diffuseLevel)];
            const std::vector<double>& sa =
                params.solidAngleWeights ? sg.solidAngles : sg.equalSolidAngles;
            float* D = out.diffuse.data() + i * dVertices * 3;
            for (size_t d = 0; d < dVertices; ++d) {
                const glm::dvec3& normal = latticeNormals[d];
                double sum[3] = {0, 0, 0};
                for (size_t t = 0; t < size_t(sw) * size_t(sw); ++t) {
                    const double c = std::max(0.0, glm::dot(normal, sg.directions[t])) * sa[t];
                    for (int k = 0; k < 3; ++k) sum[k] += c * source[3 * t + size_t(k)];
                }
                for (int k = 0; k < 3; ++k) D[3 * d + size_t(k)] = float(sum[k]);
            }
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
    const double w = caches.width;
    const double a0 =
        caches.solidAngleWeights
            ? (2 / w) * 2 /
                  (1 + glm::dot(paraboloidPoint(localDirection), paraboloidPoint(localDirection)))
            : std::sqrt(8.0) / w;  // the thesis: every texel the disk's mean solid angle
    const double spread = 1 / ((std::max(0.0, g) + 3) * a0 * a0);
    const double fourToL = caches.boxFilter ? 4 * spread : (spread + 0.25) * 12.0 / 5.0;
    const double level = 0.5 * std::log2(fourToL);
    return std::clamp(std::isfinite(level) ? level : 0.0, 0.0, double(caches.levels - 1));
}

Rgb lookupSpecular(const PreconvolvedCaches& caches, size_t cache, const glm::dvec3& localDirection,
                   double level) {
    const float* chain = caches.specular.data() + cache * caches.floatsPerCache;
    const double l = std::clamp(level, 0.0, double(caches.levels - 1));
    const int l0 = int(l), l1 = std::min(l0 + 1, caches.levels - 1);
    const double f = l - l0;
    const Rgb a =
        bilinear(chain + caches.levelOffsets[size_t(l0)], caches.width >> l0, localDirection);
    if (f == 0 || l1 == l0) return a;
    const Rgb b =
        bilinear(chain + caches.levelOffsets[size_t(l1)], caches.width >> l1, localDirection);
    return a * (1 - f) + b * f;
}

Rgb lookupDiffuse(const PreconvolvedCaches& caches, size_t cache, const glm::dvec3& localNormal) {
    const int dv = caches.diffuseWidth + 1;
    return bilinear(caches.diffuse.data() + cache * size_t(dv) * size_t(dv) * 3, dv, localNormal,
                    true);
}

}  // namespace appear
