#include <appear/radiance/sh_caches.h>

#include <appear/radiance/spherical_harmonics.h>
#include <appear/util/parallel.h>

namespace appear {

ShCaches projectCaches(const RadianceCaches& caches, const ParaboloidGrid& grid, int order,
                       bool solidAngleWeights, bool belowHorizon, int nthreads) {
    std::vector<double> probe(size_t(order) * size_t(order));
    evaluateSh(order, {0, 0, 1}, probe.data());  // validates the order before any work
    ShCaches out;
    out.order = order;
    const size_t nc = out.coefficientsPerCache(), texels = caches.texelsPerCache();
    out.coefficients.resize(caches.count() * nc * 3);  // each cache's written whole below
    const std::vector<double>& omega = solidAngleWeights ? grid.solidAngles : grid.equalSolidAngles;
    const std::vector<BelowHorizonCell> below =
        belowHorizon ? belowHorizonCells(grid, 64, 8) : std::vector<BelowHorizonCell>{};
    parallelFor(
        0, int64_t(caches.count()),
        [&](int64_t ii) {
            const size_t i = size_t(ii);
            const glm::dvec3 &t = caches.tangents[i], &b = caches.bitangents[i],
                             &n = caches.points[i].normal;
            const float* L = caches.radianceOf(i);
            std::vector<double> sum(nc * 3, 0.0), y(nc);
            // L of texel k, seen along `local` (the cache's frame) over solid angle `solid`.
            const auto add = [&](const glm::dvec3& local, double solid, size_t k) {
                evaluateSh(order, local.x * t + local.y * b + local.z * n, y.data());
                for (size_t c = 0; c < nc; ++c)
                    for (size_t ch = 0; ch < 3; ++ch)
                        sum[3 * c + ch] += y[c] * solid * L[3 * k + ch];
            };
            for (size_t k = 0; k < texels; ++k)
                if (grid.inside(int(k))) add(grid.directions[k], omega[k], k);
            for (const BelowHorizonCell& cell : below)
                add(cell.direction, cell.solidAngle, size_t(cell.texel));
            float* out_i = out.coefficients.data() + i * nc * 3;
            for (size_t c = 0; c < nc * 3; ++c) out_i[c] = float(sum[c]);
        },
        nthreads);
    return out;
}

}  // namespace appear
