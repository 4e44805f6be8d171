#include <appear/radiance/cache_index.h>

#include <string>

#include <appear/util/error.h>

namespace appear {

CacheIndex::CacheIndex(const std::vector<CachePoint>& points, double cellSize) {
    if (!(cellSize > 0) || !std::isfinite(cellSize))
        throw InputError("cache index: the cell size must be a positive number, not " +
                         std::to_string(cellSize));
    if (points.empty()) return;
    glm::dvec3 lo(points[0].position), hi(points[0].position);
    for (const CachePoint& c : points) lo = glm::min(lo, c.position), hi = glm::max(hi, c.position);
    m_origin = lo, m_cell = cellSize;
    constexpr double kMaxCells = double(1 << 21);
    for (;;) {
        double total = 1;
        for (int a = 0; a < 3; ++a) {
            m_cells[a] = int(std::min(1e6, std::floor((hi[a] - lo[a]) / m_cell))) + 1;
            total *= m_cells[a];
        }
        if (total <= kMaxCells) break;
        m_cell *= 2;
    }
    const size_t cells = size_t(m_cells[0]) * size_t(m_cells[1]) * size_t(m_cells[2]);
    std::vector<size_t> cellOf(points.size());
    m_start.assign(cells + 1, 0);
    m_positions.reserve(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::dvec3& p = points[i].position;
        cellOf[i] = cellIndex(std::clamp(cellCoordinate(p.x, 0), 0, m_cells[0] - 1),
                              std::clamp(cellCoordinate(p.y, 1), 0, m_cells[1] - 1),
                              std::clamp(cellCoordinate(p.z, 2), 0, m_cells[2] - 1));
        ++m_start[cellOf[i] + 1];
        m_positions.push_back(p);
    }
    for (size_t c = 0; c < cells; ++c) m_start[c + 1] += m_start[c];
    m_items.resize(points.size());
    std::vector<uint32_t> fill(m_start.begin(), m_start.end() - 1);
    for (size_t i = 0; i < points.size(); ++i) m_items[fill[cellOf[i]]++] = uint32_t(i);
}

}  // namespace appear
