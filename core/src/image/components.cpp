#include <appear/image/components.h>

#include <string>

#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

ComponentLabeler::ComponentLabeler(int width, int height, Connectivity connectivity)
    : m_width(width), m_height(height), m_connectivity(connectivity) {
    APPEAR_CHECK_GE(width, 0);
    APPEAR_CHECK_GE(height, 0);
    APPEAR_CHECK_LE(int64_t(width) * height, int64_t(INT32_MAX));  // labels are int32
    m_parent.resize(size_t(width) * size_t(height));
    for (size_t i = 0; i < m_parent.size(); ++i) m_parent[i] = int32_t(i);
}

int32_t ComponentLabeler::find(int32_t i) {
    // Path halving keeps the trees shallow without recursion.
    while (m_parent[size_t(i)] != i) {
        m_parent[size_t(i)] = m_parent[size_t(m_parent[size_t(i)])];
        i = m_parent[size_t(i)];
    }
    return i;
}

void ComponentLabeler::join(int32_t a, int32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    // The smaller index becomes the root, so roots are each component's first pixel.
    if (a < b)
        m_parent[size_t(b)] = a;
    else
        m_parent[size_t(a)] = b;
}

Components ComponentLabeler::compact(const std::vector<uint8_t>& included) {
    Components out;
    out.labels.assign(m_parent.size(), -1);
    for (size_t i = 0; i < m_parent.size(); ++i) {
        if (!included[i]) continue;
        const int32_t root = find(int32_t(i));
        if (out.labels[size_t(root)] < 0) {
            out.labels[size_t(root)] = out.count++;
            out.sizes.push_back(0);
        }
        out.labels[i] = out.labels[size_t(root)];
        ++out.sizes[size_t(out.labels[i])];
    }
    return out;
}

}  // namespace appear
