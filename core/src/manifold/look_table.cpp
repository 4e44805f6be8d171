#include <appear/manifold/look_table.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>

#include <appear/util/check.h>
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

namespace {

// A table node's indices from its offset r + n (g + n b), red fastest as Lut3D stores them.
void nodeCoordinates(size_t node, int n, int& r, int& g, int& b) {
    const size_t dg = size_t(n), db = size_t(n) * size_t(n);
    r = int(node % dg), g = int((node / dg) % dg), b = int(node / db);
}

// Offsets of a cell's 8 corners from its lowest one, in a table of n nodes per axis.
std::array<size_t, 8> cellCorners(int n) {
    const size_t dg = size_t(n), db = size_t(n) * size_t(n);
    return {0, 1, dg, dg + 1, db, db + 1, db + dg, db + dg + 1};
}

}  // namespace

struct PackedLookTable::OnDemand {
    const ManifoldLook* look = nullptr;
    std::mutex fill;                 // held while nodes are evaluated
    std::vector<uint8_t> evaluated;  // per node (under fill)
    // Per cell: its 8 corners hold the look. Read without the lock (acquire), set after the
    // corners are written (release), so a reader that sees 1 sees the corners' values.
    std::vector<uint8_t> ready;
    size_t count = 0;  // nodes evaluated (under fill)
};

PackedLookTable::PackedLookTable(LookTable table, LutInterpolation interpolation, int shaperEntries)
    : m_table(std::move(table)),
      m_interpolation(interpolation),
      m_forward(m_table.shaper, false, shaperEntries),
      m_inverse(m_table.shaper, true, shaperEntries),
      m_colourRange(m_table.shaperIn && m_table.shaperOut),
      m_maxLinear(float(m_table.shaper.maxLinear())) {}

PackedLookTable::~PackedLookTable() = default;
PackedLookTable::PackedLookTable(PackedLookTable&&) noexcept = default;
PackedLookTable& PackedLookTable::operator=(PackedLookTable&&) noexcept = default;

PackedLookTable PackedLookTable::onDemand(const ManifoldLook& look, const HdrShaper& shaper,
                                          int size, LutInterpolation interpolation,
                                          int shaperEntries) {
    PackedLookTable t(untabulatedLook(look, shaper, size), interpolation, shaperEntries);
    t.m_onDemand = std::make_unique<OnDemand>();
    t.m_onDemand->look = &look;
    const size_t nodes = size_t(size) * size_t(size) * size_t(size);
    t.m_onDemand->evaluated.assign(nodes, 0);
    t.m_onDemand->ready.assign(nodes, 0);
    return t;
}

size_t PackedLookTable::nodesEvaluated() const {
    const size_t n = size_t(m_table.table.size());
    if (!m_onDemand) return n * n * n;
    std::lock_guard lock(m_onDemand->fill);
    return m_onDemand->count;
}

LookTableNodes PackedLookTable::evaluatedNodes() const {
    LookTableNodes nodes;
    nodes.size = m_table.table.size();
    if (!m_onDemand) return nodes;
    std::lock_guard lock(m_onDemand->fill);
    const std::vector<float>& entries = m_table.table.table();
    for (size_t i = 0; i < m_onDemand->evaluated.size(); ++i) {
        if (!m_onDemand->evaluated[i]) continue;
        nodes.index.push_back(uint32_t(i));
        nodes.value.insert(nodes.value.end(), entries.begin() + ptrdiff_t(3 * i),
                           entries.begin() + ptrdiff_t(3 * i + 3));
    }
    return nodes;
}

bool PackedLookTable::adoptNodes(const LookTableNodes& nodes, int spotChecks) const {
    APPEAR_CHECK(m_onDemand != nullptr);  // only an on-demand table takes nodes
    const Lut3D& lut = m_table.table;
    const int n = lut.size();
    const size_t count = nodes.index.size(), all = m_onDemand->evaluated.size();
    if (nodes.size != n || nodes.value.size() != 3 * count || count > all) return false;
    for (size_t k = 0; k < count; ++k)
        if (nodes.index[k] >= all || (k > 0 && nodes.index[k] <= nodes.index[k - 1])) return false;
    if (!std::all_of(nodes.value.begin(), nodes.value.end(),
                     [](float v) { return std::isfinite(v); }))
        return false;
    const std::array<size_t, 8> corners = cellCorners(n);
    // Spot checks spread evenly over the set: each is evaluated as an apply would and must
    // match bit for bit.
    const size_t checks = std::min(count, size_t(std::max(spotChecks, 0)));
    for (size_t c = 0; c < checks; ++c) {
        const size_t k = (c * count) / checks;
        int r, g, b;
        nodeCoordinates(nodes.index[k], n, r, g, b);
        const Rgb v = lookTableNode(*m_onDemand->look, m_table, lut.nodeInput(r, g, b));
        const float expect[3] = {float(v.r), float(v.g), float(v.b)};
        for (int ch = 0; ch < 3; ++ch)
            if (std::memcmp(&expect[ch], &nodes.value[3 * k + size_t(ch)], sizeof(float)) != 0)
                return false;
    }
    std::lock_guard lock(m_onDemand->fill);
    std::vector<uint8_t>& done = m_onDemand->evaluated;
    for (size_t k = 0; k < count; ++k) {
        int r, g, b;
        nodeCoordinates(nodes.index[k], n, r, g, b);
        const float* v = &nodes.value[3 * k];
        if (!done[nodes.index[k]]) ++m_onDemand->count;
        done[nodes.index[k]] = 1;
        m_table.table.setEntry(r, g, b, Rgb{v[0], v[1], v[2]});
    }
    // A cell is ready when its 8 corners are (cells are indexed by their lowest corner).
    for (size_t c = 0; c < all; ++c) {
        int r, g, b;
        nodeCoordinates(c, n, r, g, b);
        if (r == n - 1 || g == n - 1 || b == n - 1) continue;
        bool all8 = true;
        for (size_t corner : corners) all8 = all8 && done[c + corner];
        if (all8)
            std::atomic_ref<uint8_t>(m_onDemand->ready[c]).store(1, std::memory_order_release);
    }
    return true;
}

void PackedLookTable::shape(const float* p, float in[3]) const {
    for (int k = 0; k < 3; ++k) in[k] = m_table.shaperIn ? m_forward(p[k]) : p[k];
}

void PackedLookTable::interpolate(const Lut3D::Cell& cell, float* p) const {
    // Beyond the table's range (colour styles): the look's change at the nearest colour in range,
    // carried to the value itself, so HDR and negative values pass through as the exact look
    // passes them (an identity stays an identity everywhere). Non-finite values add nothing: NaN
    // reads as 0 and infinity as the range's end, so the output stays finite.
    float beyond[3] = {0, 0, 0};
    if (m_colourRange)
        for (int k = 0; k < 3; ++k)
            if (std::isfinite(p[k])) beyond[k] = p[k] - std::clamp(p[k], 0.0f, m_maxLinear);
    m_table.table.interpolate(cell, p, m_interpolation);
    if (m_table.shaperOut)
        for (int k = 0; k < 3; ++k) p[k] = m_inverse(p[k]) + beyond[k];
}

void PackedLookTable::applyPixel(float* p) const {
    float in[3];
    shape(p, in);
    interpolate(m_table.table.cellOf(in), p);
}

void PackedLookTable::evaluateCells(const std::vector<uint8_t>& cells, int nthreads) const {
    const Lut3D& lut = m_table.table;
    const int n = lut.size();
    const size_t nodes = cells.size();
    std::lock_guard lock(m_onDemand->fill);
    std::vector<uint8_t>& done = m_onDemand->evaluated;
    std::vector<size_t> todo;
    const std::array<size_t, 8> corners = cellCorners(n);
    for (size_t c = 0; c < nodes; ++c) {
        if (!cells[c]) continue;
        for (size_t corner : corners)
            if (!done[c + corner]) done[c + corner] = 1, todo.push_back(c + corner);
    }
    parallelFor(
        0, int64_t(todo.size()),
        [&](int64_t k) {
            int r, g, b;
            nodeCoordinates(todo[size_t(k)], n, r, g, b);
            m_table.table.setEntry(
                r, g, b, lookTableNode(*m_onDemand->look, m_table, lut.nodeInput(r, g, b)));
        },
        nthreads, 64);
    m_onDemand->count += todo.size();
    for (size_t c = 0; c < nodes; ++c)
        if (cells[c])
            std::atomic_ref<uint8_t>(m_onDemand->ready[c]).store(1, std::memory_order_release);
}

void PackedLookTable::apply(float* data, size_t pixels, int channels, int nthreads) const {
    APPEAR_CHECK(channels == 3 || channels == 4);  // packed RGB or RGBA, as OCIO hands them
    auto at = [&](int64_t i) { return data + size_t(i) * size_t(channels); };
    if (!m_onDemand) {
        parallelForRange(
            0, int64_t(pixels),
            [&](int64_t b, int64_t e) {
                for (int64_t i = b; i < e; ++i) applyPixel(at(i));
            },
            nthreads, 4096);
        return;
    }
    // One pass: pixels whose cell is ready are done; the others are left as they are and
    // deferred (as runs, at most one range long) until their cells' corners are evaluated.
    const Lut3D& lut = m_table.table;
    std::mutex deferredMutex;
    std::vector<PixelRun> deferred;
    // The cells of the deferred pixels; concurrent stores of the same 1 are atomic, relaxed.
    std::vector<uint8_t> cells(m_onDemand->ready.size(), 0);
    parallelForRange(
        0, int64_t(pixels),
        [&](int64_t b, int64_t e) {
            std::vector<PixelRun> mine;
            for (int64_t i = b; i < e; ++i) {
                float in[3];
                shape(at(i), in);
                const Lut3D::Cell cell = lut.cellOf(in);
                const bool ready = std::atomic_ref<uint8_t>(m_onDemand->ready[cell.node])
                                       .load(std::memory_order_acquire);
                if (ready) {
                    interpolate(cell, at(i));
                    continue;
                }
                std::atomic_ref<uint8_t>(cells[cell.node]).store(1, std::memory_order_relaxed);
                if (!mine.empty() && mine.back().end == i)
                    ++mine.back().end;
                else
                    mine.push_back({i, i + 1});
            }
            if (mine.empty()) return;
            std::lock_guard lock(deferredMutex);
            deferred.insert(deferred.end(), mine.begin(), mine.end());
        },
        nthreads, 1 << 14);
    if (deferred.empty()) return;
    evaluateCells(cells, nthreads);
    parallelFor(
        0, int64_t(deferred.size()),
        [&](int64_t r) {
            for (int64_t i = deferred[size_t(r)].begin; i < deferred[size_t(r)].end; ++i)
                applyPixel(at(i));
        },
        nthreads, 1);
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

LookTable tabulateLook(const ManifoldLook& look, const HdrShaper& shaper, int size, int nthreads,
                       const ProgressCallback& progress) {
    LookTable t = untabulatedLook(look, shaper, size);
    ProgressCounter done(progress, "look table", int64_t(size) * size * size);
    t.table = Lut3D::fromFunction(
        size,
        [&](const Rgb& node) {
            const Rgb v = lookTableNode(look, t, node);
            done.add();
            return v;
        },
        t.table.domainMin(), t.table.domainMax(), nthreads);
    done.finish();
    return t;
}

}  // namespace appear
