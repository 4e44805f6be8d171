#include <appear/manifold/look_table.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <appear/util/error.h>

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

LookTable tabulateLook(const ManifoldLook& look, const HdrShaper& shaper, int size, int nthreads) {
    shaper.validate();
    if (size < 3 || size > 129)
        throw InputError("look table: the size must be in [3, 129] (OpenColorIO's 3D LUT limit), got " +
                         std::to_string(size));
    LookTable t;
    t.shaper = shaper;
    // The shaper's knee (linear 1.0, where the sRGB curve meets the log segment) goes on a
    // table node: a cell straddling the kink would interpolate across it (on a fruit manifold at
    // 65^3 the max error over a photo fell from 2.4 to 2.1 CIEDE2000, the mean from 0.11 to 0.05).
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
            const Rgb x = t.shaperIn ? Rgb{shaper.decode(node.r), shaper.decode(node.g), shaper.decode(node.b)} : node;
            const Rgb y = look.apply(x);
            return t.shaperOut ? Rgb{shaper.encode(y.r), shaper.encode(y.g), shaper.encode(y.b)} : y;
        },
        lo, hi, nthreads);
    return t;
}

}  // namespace appear
