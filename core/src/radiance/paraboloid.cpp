#include <appear/radiance/paraboloid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <appear/util/error.h>

namespace appear {

glm::dvec3 paraboloidDirection(const glm::dvec2& p) {
    const double r2 = p.x * p.x + p.y * p.y;
    if (r2 > 1.0) {
        const double r = std::sqrt(r2);
        return {p.x / r, p.y / r, 0.0};
    }
    return glm::dvec3(2 * p.x, 2 * p.y, 1 - r2) / (1 + r2);
}

double paraboloidJacobian(const glm::dvec2& p) {
    const double s = 1 + p.x * p.x + p.y * p.y;
    return 4 / (s * s);
}

int32_t rimTexel(const ParaboloidGrid& grid, double azimuth) {
    const int w = grid.width;
    const double r = 1 - 1e-9;
    const int i = std::clamp(int(std::floor((r * std::cos(azimuth) + 1) / 2 * w)), 0, w - 1);
    const int j = std::clamp(int(std::floor((r * std::sin(azimuth) + 1) / 2 * w)), 0, w - 1);
    return grid.source[size_t(j) * size_t(w) + size_t(i)];
}

std::vector<BelowHorizonCell> belowHorizonCells(const ParaboloidGrid& grid, int azimuths,
                                                int rings) {
    std::vector<BelowHorizonCell> cells;
    cells.reserve(size_t(azimuths) * size_t(rings));
    const double omega = 2 * std::numbers::pi / (double(azimuths) * rings);
    for (int a = 0; a < azimuths; ++a) {
        const double phi = (a + 0.5) * 2 * std::numbers::pi / azimuths;
        const int32_t texel = rimTexel(grid, phi);
        for (int r = 0; r < rings; ++r) {
            const double z = -(r + 0.5) / rings, s = std::sqrt(1 - z * z);
            cells.push_back({{s * std::cos(phi), s * std::sin(phi), z}, omega, texel});
        }
    }
    return cells;
}

void copyFromSources(const ParaboloidGrid& grid, float* map, int channels) {
    const size_t ch = size_t(channels);
    for (size_t t = 0; t < grid.source.size(); ++t) {
        const size_t s = size_t(grid.source[t]);
        if (s != t) std::copy_n(map + ch * s, ch, map + ch * t);
    }
}

ParaboloidGrid paraboloidGrid(int w, int subdivisions) {
    if (w < 2 || w > 1024)
        throw InputError("paraboloid map: width " + std::to_string(w) + ", must be in [2, 1024]");
    if (subdivisions < 1 || subdivisions > 256)
        throw InputError("paraboloid map: " + std::to_string(subdivisions) +
                         " subdivisions per texel, must be in [1, 256]");
    ParaboloidGrid g;
    g.width = w;
    const size_t n = size_t(w) * size_t(w);
    g.directions.resize(n);
    g.solidAngles.assign(n, 0.0);
    g.equalSolidAngles.assign(n, 0.0);
    g.source.assign(n, -1);
    const double texel = 2.0 / w;
    double total = 0;  // of the solid angles
    const auto centre = [&](int i) { return (i + 0.5) * texel - 1.0; };
    size_t insideCount = 0;
    for (int j = 0; j < w; ++j)
        for (int i = 0; i < w; ++i) {
            const size_t t = size_t(j) * size_t(w) + size_t(i);
            const glm::dvec2 c(centre(i), centre(j));
            if (c.x * c.x + c.y * c.y <= 1.0) g.source[t] = int32_t(t), ++insideCount;
            // ∫ Jacobian over the texel's part of the disk, 8 times finer where the rim crosses it.
            double sum = 0;
            forEachTexelPoint(w, i, j, subdivisions, 8,
                              [&](const glm::dvec2&, double omega) { sum += omega; });
            g.solidAngles[t] = sum;
            total += g.solidAngles[t];
        }
    // Texels whose centre is outside take the nearest inside one's value. The nearest lies on
    // the inside set's boundary (the disk is convex), so only those are searched: once per map
    // size, about w² x 4w.
    const auto isInside = [&](int i, int j) {
        return i >= 0 && j >= 0 && i < w && j < w &&
               g.source[size_t(j) * size_t(w) + size_t(i)] >= 0;
    };
    std::vector<size_t> rim;
    for (int j = 0; j < w; ++j)
        for (int i = 0; i < w; ++i) {
            if (!isInside(i, j)) continue;
            bool boundary = false;
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) boundary = boundary || !isInside(i + di, j + dj);
            if (boundary) rim.push_back(size_t(j) * size_t(w) + size_t(i));
        }
    for (size_t t = 0; t < n; ++t) {
        if (g.source[t] >= 0) continue;
        const int i = int(t % size_t(w)), j = int(t / size_t(w));
        double best = std::numeric_limits<double>::infinity();
        for (size_t s : rim) {
            const double dx = double(int(s % size_t(w)) - i), dy = double(int(s / size_t(w)) - j);
            const double d = dx * dx + dy * dy;
            if (d < best) best = d, g.source[t] = int32_t(s);
        }
    }
    // The midpoint rule's remaining error (under 1e-4 of the sum at w = 8) scaled away, so that
    // the weights integrate the hemisphere exactly.
    const double hemisphere = 2 * std::numbers::pi;
    for (double& a : g.solidAngles) a *= hemisphere / total;
    const double equal = hemisphere / double(insideCount);
    for (size_t t = 0; t < n; ++t) {
        const size_t s = size_t(g.source[t]);
        g.directions[t] =
            paraboloidDirection({centre(int(s % size_t(w))), centre(int(s / size_t(w)))});
        if (g.source[t] == int32_t(t)) g.equalSolidAngles[t] = equal;
    }
    return g;
}

}  // namespace appear
