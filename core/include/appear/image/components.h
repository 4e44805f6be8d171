#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace appear {

enum class Connectivity { Four, Eight };

// Connected components of a width x height pixel grid.
struct Components {
    std::vector<int32_t> labels;  // per pixel (y * width + x): component id in [0, count), or -1
    std::vector<int64_t> sizes;   // pixels per component
    int32_t count = 0;
};

// Union-find over neighbouring pixels: connected(i, j) is asked for each neighbouring pair of
// included pixels (linear indices, i < j) and joins them when it returns true. include(i) says
// whether pixel i takes part at all (excluded pixels get label -1). Ids are assigned in scan
// order of each component's first pixel, so the labelling is deterministic.
class ComponentLabeler {
  public:
    ComponentLabeler(int width, int height, Connectivity connectivity = Connectivity::Four);

    template <class Include, class Connected>
    Components label(Include include, Connected connected);

  private:
    int32_t find(int32_t i);
    void join(int32_t a, int32_t b);
    Components compact(const std::vector<uint8_t>& included);

    int m_width, m_height;
    Connectivity m_connectivity;
    std::vector<int32_t> m_parent;
};

// Labels with every pixel included.
template <class Connected>
Components connectedComponents(int width, int height, Connected connected,
                               Connectivity connectivity = Connectivity::Four) {
    return ComponentLabeler(width, height, connectivity)
        .label([](int64_t) { return true; }, connected);
}

template <class Include, class Connected>
Components ComponentLabeler::label(Include include, Connected connected) {
    const int64_t n = int64_t(m_width) * m_height;
    std::vector<uint8_t> in(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i) in[size_t(i)] = include(i) ? 1 : 0;
    // Backward neighbours only: each pair is visited once.
    const int dx8[4] = {-1, -1, 0, 1}, dy8[4] = {0, -1, -1, -1};
    const int neighbours = m_connectivity == Connectivity::Four ? 2 : 4;
    const int dx4[2] = {-1, 0}, dy4[2] = {0, -1};
    for (int y = 0; y < m_height; ++y) {
        for (int x = 0; x < m_width; ++x) {
            const int64_t i = int64_t(y) * m_width + x;
            if (!in[size_t(i)]) continue;
            for (int k = 0; k < neighbours; ++k) {
                const int nx = x + (neighbours == 2 ? dx4[k] : dx8[k]);
                const int ny = y + (neighbours == 2 ? dy4[k] : dy8[k]);
                if (nx < 0 || ny < 0 || nx >= m_width) continue;
                const int64_t j = int64_t(ny) * m_width + nx;
                if (in[size_t(j)] && connected(j, i)) join(int32_t(i), int32_t(j));
            }
        }
    }
    return compact(in);
}

}  // namespace appear
