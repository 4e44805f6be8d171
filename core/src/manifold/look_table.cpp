#include <appear/manifold/look_table.h>

#include <algorithm>
#include <cmath>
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

PackedLookTable::PackedLookTable(LookTable table, LutInterpolation interpolation, int shaperEntries)
    : m_table(std::move(table)),
      m_interpolation(interpolation),
      m_forward(m_table.shaper, false, shaperEntries),
      m_inverse(m_table.shaper, true, shaperEntries) {}

void PackedLookTable::applyPixel(float* p) const {
    float in[3];
    for (int k = 0; k < 3; ++k) in[k] = m_table.shaperIn ? m_forward(p[k]) : p[k];
    m_table.table.applyFloat(in, p, m_interpolation);
    if (m_table.shaperOut)
        for (int k = 0; k < 3; ++k) p[k] = m_inverse(p[k]);
}

void PackedLookTable::apply(float* data, size_t pixels, int channels, int nthreads) const {
    if (channels != 3 && channels != 4)
        throw InputError("look table: packed buffers must have 3 or 4 channels");
    parallelForRange(
        0, int64_t(pixels),
        [&](int64_t b, int64_t e) {
            for (int64_t i = b; i < e; ++i) applyPixel(data + size_t(i) * size_t(channels));
        },
        nthreads, 4096);
}

LookTable tabulateLook(const ManifoldLook& look, const HdrShaper& shaper, int size, int nthreads) {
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
    t.table = Lut3D::fromFunction(
        size,
        [&](const Rgb& node) {
            // The node-aligned shaper, the one a host applies around the table.
            const HdrShaper& s = t.shaper;
            const Rgb x =
                t.shaperIn ? Rgb{s.decode(node.r), s.decode(node.g), s.decode(node.b)} : node;
            const Rgb y = look.apply(x);
            return t.shaperOut ? Rgb{s.encode(y.r), s.encode(y.g), s.encode(y.b)} : y;
        },
        lo, hi, nthreads);
    return t;
}

}  // namespace appear
