#pragma once

// Points hashed into cells of a given size, for "which points lie near p" where points keep
// arriving (the placement's neighbours, the densification's spacing): p's neighbours within
// one cell size lie in the 27 cells round its own. Private to core/radiance.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

namespace appear::detail {

class PointHashGrid {
  public:
    explicit PointHashGrid(double cell) : m_cell(cell) {}

    void add(const glm::dvec3& p, uint32_t index) { m_cells[cellOf(p)].push_back(index); }

    // visit(index) for every point added to the 27 cells round p's, cell by cell (z, y, x
    // ascending) and in the order added within a cell.
    template <class Visit>
    void forEachNear(const glm::dvec3& p, Visit&& visit) const {
        const Cell c = cellOf(p);
        for (int64_t dz = -1; dz <= 1; ++dz)
            for (int64_t dy = -1; dy <= 1; ++dy)
                for (int64_t dx = -1; dx <= 1; ++dx) {
                    const auto it = m_cells.find({c.x + dx, c.y + dy, c.z + dz});
                    if (it == m_cells.end()) continue;
                    for (uint32_t i : it->second) visit(i);
                }
    }

  private:
    struct Cell {
        int64_t x, y, z;
        bool operator==(const Cell&) const = default;
    };
    struct CellHash {
        size_t operator()(const Cell& c) const {
            // Unsigned products: they wrap, where signed ones would overflow.
            return size_t(uint64_t(c.x) * 73856093u) ^ size_t(uint64_t(c.y) * 19349663u) ^
                   size_t(uint64_t(c.z) * 83492791u);
        }
    };
    Cell cellOf(const glm::dvec3& p) const {
        return {int64_t(std::floor(p.x / m_cell)), int64_t(std::floor(p.y / m_cell)),
                int64_t(std::floor(p.z / m_cell))};
    }

    double m_cell;
    std::unordered_map<Cell, std::vector<uint32_t>, CellHash> m_cells;
};

}  // namespace appear::detail
