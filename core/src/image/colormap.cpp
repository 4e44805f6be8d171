#include <appear/image/colormap.h>

#include <array>
#include <cmath>

#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

namespace {

// Inferno at t = 0, 0.25, 0.5, 0.75, 1, as sRGB-encoded values; decoded per pixel below.
constexpr std::array<std::array<float, 3>, 5> kInferno = {{{0.0015f, 0.0005f, 0.0139f},
                                                           {0.3415f, 0.0623f, 0.4294f},
                                                           {0.7331f, 0.2138f, 0.3301f},
                                                           {0.9769f, 0.5497f, 0.0384f},
                                                           {0.9884f, 0.9984f, 0.6449f}}};

float decode(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

Image falseColor(ConstImageView scalar, double lo, double hi, int nthreads) {
    requireChannels(scalar, 1, "false colour");
    if (!(hi > lo)) throw InputError("false colour: the range must have hi > lo");
    Image out(scalar.width, scalar.height, 3);
    parallelFor(
        0, scalar.height,
        [&](int64_t y) {
            for (int x = 0; x < scalar.width; ++x) {
                double t = (double(scalar.at(x, int(y), 0)) - lo) / (hi - lo);
                t = t > 0 ? (t < 1 ? t : 1) : 0;  // NaN -> 0
                const double s = t * double(kInferno.size() - 1);
                const size_t i = std::min(size_t(s), kInferno.size() - 2);
                const float f = float(s - double(i));
                for (int c = 0; c < 3; ++c) {
                    const float e = kInferno[i][size_t(c)] +
                                    f * (kInferno[i + 1][size_t(c)] - kInferno[i][size_t(c)]);
                    out.at(x, int(y), c) = decode(e);
                }
            }
        },
        nthreads);
    return out;
}

}  // namespace appear
