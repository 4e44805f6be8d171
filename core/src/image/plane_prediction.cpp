#include <appear/image/plane_prediction.h>

#include <algorithm>
#include <string>

#include <appear/util/error.h>

namespace appear {
namespace {

void checkPlane(std::span<const uint16_t> values, int width, int height, int bits,
                const char* what) {
    if (bits < 1 || bits > 16)
        throw InputError("plane prediction: bits must be in [1, 16], got " + std::to_string(bits));
    if (width < 0 || height < 0 || values.size() != size_t(width) * size_t(height))
        throw InputError("plane prediction: " + std::to_string(values.size()) + " " + what +
                         " for a " + std::to_string(width) + "x" + std::to_string(height) +
                         " plane");
    const uint32_t limit = uint32_t(1) << bits;
    for (uint16_t v : values)
        if (v >= limit)
            throw InputError(std::string("plane prediction: one of the ") + what + " (" +
                             std::to_string(v) + ") does not fit in " + std::to_string(bits) +
                             " bits");
}

// The median edge detector on the already known neighbours of (x, y) in `plane`.
inline uint32_t predicted(const uint16_t* plane, int width, int x, int y) {
    const size_t i = size_t(y) * size_t(width) + size_t(x);
    if (y == 0) return x == 0 ? 0 : plane[i - 1];
    if (x == 0) return plane[i - size_t(width)];
    const int a = plane[i - 1], b = plane[i - size_t(width)], c = plane[i - size_t(width) - 1];
    if (c >= std::max(a, b)) return uint32_t(std::min(a, b));
    if (c <= std::min(a, b)) return uint32_t(std::max(a, b));
    return uint32_t(a + b - c);  // in [min(a, b), max(a, b)]: c lies strictly between them
}

// (code - prediction) mod 2^bits, as a signed error in [-2^(bits-1), 2^(bits-1)), folded.
inline uint16_t fold(uint32_t code, uint32_t prediction, int bits) {
    const uint32_t m = uint32_t(1) << bits;
    const int32_t half = int32_t(m >> 1);
    int32_t e = int32_t((code - prediction) & (m - 1));
    if (e >= half) e -= int32_t(m);
    return uint16_t(e >= 0 ? 2 * e : -2 * e - 1);
}

inline uint16_t unfold(uint32_t residual, uint32_t prediction, int bits) {
    const uint32_t m = uint32_t(1) << bits;
    const int32_t e = (residual & 1) ? -int32_t((residual + 1) >> 1) : int32_t(residual >> 1);
    return uint16_t((prediction + uint32_t(e)) & (m - 1));
}

}  // namespace

std::vector<uint16_t> predictionResiduals(std::span<const uint16_t> codes, int width, int height,
                                          int bits) {
    checkPlane(codes, width, height, bits, "codes");
    std::vector<uint16_t> r(codes.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t i = size_t(y) * size_t(width) + size_t(x);
            r[i] = fold(codes[i], predicted(codes.data(), width, x, y), bits);
        }
    return r;
}

std::vector<uint16_t> codesFromResiduals(std::span<const uint16_t> residuals, int width, int height,
                                         int bits) {
    checkPlane(residuals, width, height, bits, "residuals");
    std::vector<uint16_t> c(residuals.size());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t i = size_t(y) * size_t(width) + size_t(x);
            c[i] = unfold(residuals[i], predicted(c.data(), width, x, y), bits);
        }
    return c;
}

}  // namespace appear
