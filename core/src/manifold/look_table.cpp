#include <appear/manifold/look_table.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <string>

#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

void decodeDomain(int manifoldDim, Rgb& lo, Rgb& hi) {
    if (manifoldDim == 1) {
        lo = {0, -0.5, -0.5}, hi = {1, 0.5, 0.5};
    } else {
        lo = {0, 0, -0.5}, hi = {1, 1, 0.5};
    }
}

Rgb LookTable::apply(const Rgb& input, LutInterpolation interpolation) const {
    const Rgb c = sanitizeColour(input);
    const Rgb in = shaperIn ? Rgb{shaper.encode(c.r), shaper.encode(c.g), shaper.encode(c.b)} : c;
    const Rgb out = table.apply(in, interpolation);
    return shaperOut ? Rgb{shaper.decode(out.r), shaper.decode(out.g), shaper.decode(out.b)} : out;
}

struct PackedLookTable::OnDemand {
    const ManifoldLook* look = nullptr;
    std::mutex fill;
    std::vector<uint8_t> evaluated;  // per node
    size_t count = 0;
};

PackedLookTable::PackedLookTable(LookTable table, LutInterpolation interpolation, int shaperEntries)
    : m_table(std::move(table)),
      m_interpolation(interpolation),
      m_forward(m_table.shaper, false, shaperEntries),
      m_inverse(m_table.shaper, true, shaperEntries) {}

PackedLookTable::~PackedLookTable() = default;
PackedLookTable::PackedLookTable(PackedLookTable&&) noexcept = default;
PackedLookTable& PackedLookTable::operator=(PackedLookTable&&) noexcept = default;

PackedLookTable PackedLookTable::onDemand(const ManifoldLook& look, const HdrShaper& shaper,
                                          int size, LutInterpolation interpolation,
                                          int shaperEntries) {
    PackedLookTable t(untabulatedLook(look, shaper, size), interpolation, shaperEntries);
    t.m_onDemand = std::make_unique<OnDemand>();
    t.m_onDemand->look = &look;
    t.m_onDemand->evaluated.assign(size_t(size) * size_t(size) * size_t(size), 0);
    return t;
}

size_t PackedLookTable::nodesEvaluated() const {
    if (!m_onDemand) return size_t(std::pow(double(m_table.table.size()), 3.0));
    std::lock_guard lock(m_onDemand->fill);
    return m_onDemand->count;
}

void PackedLookTable::evaluateNeededNodes(float* data, size_t pixels, int channels,
                                          int nthreads) const {
    const Lut3D& lut = m_table.table;
    const int n = lut.size();
    const size_t nodes = size_t(n) * size_t(n) * size_t(n);
    // The cells the pixels fall in (concurrent stores of the same 1: atomic, relaxed). The
    // shaper's output is left in the pixels, for the table to take without computing it again.
    std::vector<uint8_t> cells(nodes, 0);
    parallelForRange(
        0, int64_t(pixels),
        [&](int64_t b, int64_t e) {
            for (int64_t i = b; i < e; ++i) {
                float* p = data + size_t(i) * size_t(channels);
                if (m_table.shaperIn)
                    for (int k = 0; k < 3; ++k) p[k] = m_forward(p[k]);
                std::atomic_ref<uint8_t>(cells[lut.cellIndex(p)])
                    .store(1, std::memory_order_relaxed);
            }
        },
        nthreads, 1 << 14);
    std::lock_guard lock(m_onDemand->fill);
    std::vector<uint8_t>& done = m_onDemand->evaluated;
    std::vector<size_t> todo;
    const size_t dg = size_t(n), db = size_t(n) * size_t(n);
    for (size_t c = 0; c < nodes; ++c) {
        if (!cells[c]) continue;
        for (size_t corner : {size_t(0), size_t(1), dg, dg + 1, db, db + 1, db + dg, db + dg + 1})
            if (!done[c + corner]) done[c + corner] = 1, todo.push_back(c + corner);
    }
    parallelFor(
        0, int64_t(todo.size()),
        [&](int64_t k) {
            const size_t i = todo[size_t(k)];
            const int r = int(i % dg), g = int((i / dg) % dg), b = int(i / db);
            m_table.table.setEntry(
                r, g, b, lookTableNode(*m_onDemand->look, m_table, lut.nodeInput(r, g, b)));
        },
        nthreads, 64);
    m_onDemand->count += todo.size();
}

void PackedLookTable::applyPixel(float* p, bool shaped) const {
    float in[3];
    for (int k = 0; k < 3; ++k) in[k] = m_table.shaperIn && !shaped ? m_forward(p[k]) : p[k];
    m_table.table.applyFloat(in, p, m_interpolation);
    if (m_table.shaperOut)
        for (int k = 0; k < 3; ++k) p[k] = m_inverse(p[k]);
}

void PackedLookTable::apply(float* data, size_t pixels, int channels, int nthreads) const {
    if (channels != 3 && channels != 4)
        throw InputError("look table: packed buffers must have 3 or 4 channels");
    const bool shaped = m_onDemand != nullptr;
    if (m_onDemand) evaluateNeededNodes(data, pixels, channels, nthreads);
    parallelForRange(
        0, int64_t(pixels),
        [&](int64_t b, int64_t e) {
            for (int64_t i = b; i < e; ++i) applyPixel(data + size_t(i) * size_t(channels), shaped);
        },
        nthreads, 4096);
}

LookTable untabulatedLook(const ManifoldLook& look, const HdrShaper& shaper, int size) {
    shaper.validate();
    if (size < 3 || size > 129)
        throw InputError(
            "look table: the size must be in [3, 129] (OpenColorIO's 3D LUT limit), got " +
            std::to_string(size));
    LookTable t;
    t.shaper = shaper;
    // The shaper's knee (linear 1.0, where the sRGB curve meets the log segment) goes on a
    // table node: a cell straddling the kink would interpolate across it (measured on a fruit
    // manifold at 65^3 with the sRGB-curve shaper of the time: max error over a photo 2.4 -> 2.1).
    if (shaper.stops > 0) {
        const double nodes = std::round(shaper.sdrFraction * double(size - 1));
        t.shaper.sdrFraction = std::clamp(nodes, 1.0, double(size - 2)) / double(size - 1);
    }
    const LookStyle style = look.params().style;
    t.shaperIn = style != LookStyle::Decode;
    t.shaperOut = style == LookStyle::Project || style == LookStyle::Shift;
    Rgb lo{0, 0, 0}, hi{1, 1, 1};
    if (!t.shaperIn) decodeDomain(look.manifold().dim(), lo, hi);
    t.table = Lut3D(size, lo, hi);
    return t;
}

Rgb lookTableNode(const ManifoldLook& look, const LookTable& t, const Rgb& node) {
    // The node-aligned shaper, the one a host applies around the table.
    const HdrShaper& s = t.shaper;
    const Rgb x = t.shaperIn ? Rgb{s.decode(node.r), s.decode(node.g), s.decode(node.b)} : node;
    const Rgb y = look.apply(x);
    return t.shaperOut ? Rgb{s.encode(y.r), s.encode(y.g), s.encode(y.b)} : y;
}

LookTable tabulateLook(const ManifoldLook& look, const HdrShaper& shaper, int size, int nthreads) {
    LookTable t = untabulatedLook(look, shaper, size);
    t.table = Lut3D::fromFunction(
        size, [&](const Rgb& node) { return lookTableNode(look, t, node); }, t.table.domainMin(),
        t.table.domainMax(), nthreads);
    return t;
}

}  // namespace appear
