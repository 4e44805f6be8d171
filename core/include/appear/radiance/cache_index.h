#pragma once

// The caches near a point, for the per-pixel gathering (thesis §3.2.4's splats of radius α seen
// from the pixel's side): a uniform grid over the caches' positions whose cells are the search
// radius, so that a query visits the 2 x 2 x 2 cells its sphere can overlap (more for a wider
// search). Cells are capped at 2^21; a scene much larger than the radius gets coarser cells,
// which costs time, never results.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <appear/radiance/cache_placement.h>

namespace appear {

class CacheIndex {
  public:
    // `cellSize` > 0: the usual search radius.
    CacheIndex(const std::vector<CachePoint>& points, double cellSize);

    // visit(index, distance) for every cache within `radius` of p (distance < radius).
    template <class Visit>
    void forEachWithin(const glm::dvec3& p, double radius, Visit&& visit) const {
        if (m_positions.empty() || !(radius > 0)) return;
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
            lo[a] = cellCoordinate(p[a] - radius, a), hi[a] = cellCoordinate(p[a] + radius, a);
            if (hi[a] < 0 || lo[a] >= m_cells[a]) return;
            lo[a] = std::max(lo[a], 0), hi[a] = std::min(hi[a], m_cells[a] - 1);
        }
        const double r2 = radius * radius;
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int x = lo[0]; x <= hi[0]; ++x) {
                    const size_t c = cellIndex(x, y, z);
                    for (uint32_t k = m_start[c]; k < m_start[c + 1]; ++k) {
                        const uint32_t i = m_items[k];
                        const glm::dvec3 d = m_positions[i] - p;
                        const double dd = glm::dot(d, d);
                        if (dd < r2) visit(i, std::sqrt(dd));
                    }
                }
    }

  private:
    int cellCoordinate(double v, int axis) const {
        const double c = std::floor((v - m_origin[axis]) / m_cell);
        return int(std::clamp(c, -1.0, double(m_cells[axis])));
    }
    size_t cellIndex(int x, int y, int z) const {
        return (size_t(z) * size_t(m_cells[1]) + size_t(y)) * size_t(m_cells[0]) + size_t(x);
    }

    double m_cell = 1;
    glm::dvec3 m_origin{0.0};
    int m_cells[3] = {1, 1, 1};
    std::vector<uint32_t> m_start, m_items;  // per cell its caches: m_items[m_start[c] ..)
    std::vector<glm::dvec3> m_positions;
};

}  // namespace appear
