#include <appear/color/convert_image.h>

#include <array>
#include <cmath>

#include <appear/color/lab.h>
#include <appear/color/srgb.h>
#include <appear/color/xyz.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

#include "fast_color.h"

namespace appear {

namespace detail {

namespace {
constexpr int kDecodeIntervals = 4096;

struct DecodeTable {
    std::array<float, kDecodeIntervals + 2> values{};
    DecodeTable() {
        for (int i = 0; i <= kDecodeIntervals + 1; ++i)
            values[size_t(i)] = float(srgbDecode(double(i) / kDecodeIntervals));
    }
};
}  // namespace

float srgbDecodeTable(float v) {
    static const DecodeTable table;
    if (!(v >= 0.0f && v <= 1.0f)) return srgbDecodeF(v);
    const float t = v * kDecodeIntervals;
    const int i = int(t);
    const float f = t - float(i);
    const float a = table.values[size_t(i)], b = table.values[size_t(i) + 1];
    return a + f * (b - a);
}

}  // namespace detail

namespace {

using Mat3f = std::array<float, 9>;

Mat3f toFloat(const Mat3& m) {
    return {float(m(0, 0)), float(m(0, 1)), float(m(0, 2)), float(m(1, 0)), float(m(1, 1)),
            float(m(1, 2)), float(m(2, 0)), float(m(2, 1)), float(m(2, 2))};
}

inline void mul(const Mat3f& m, const float in[3], float out[3]) {
    const float a = in[0], b = in[1], c = in[2];
    out[0] = m[0] * a + m[1] * b + m[2] * c;
    out[1] = m[3] * a + m[4] * b + m[5] * c;
    out[2] = m[6] * a + m[7] * b + m[8] * c;
}

// Runs kernel(in, out) over every pixel; copies the channels after the third.
template <class Kernel>
void forEachPixel(ConstImageView src, ImageView dst, int nthreads, const char* what,
                  Kernel kernel) {
    if (src.channels < 3 || dst.channels < 3)
        throw InputError(std::string(what) + ": images need 3 or more channels");
    requireSameSize(src, dst, what);
    const int extra = std::min(src.channels, dst.channels) - 3;
    parallelForRange(
        0, src.height,
        [&](int64_t y0, int64_t y1) {
            for (int y = int(y0); y < int(y1); ++y) {
                for (int x = 0; x < src.width; ++x) {
                    const float* s = src.pixel(x, y);
                    float* d = dst.pixel(x, y);
                    const float in[3] = {s[0], s[1], s[2]};
                    for (int c = 0; c < extra; ++c) d[3 + c] = s[3 + c];
                    kernel(in, d);
                }
            }
        },
        nthreads, 8);
}

struct LabConstants {
    Mat3f toXyz, fromXyz;
    float invWhite[3], white[3];
    LabConstants() : toXyz(toFloat(rec709ToXyzMatrix())), fromXyz(toFloat(xyzToRec709Matrix())) {
        const Xyz w = whiteD65();
        white[0] = float(w.x);
        white[1] = float(w.y);
        white[2] = float(w.z);
        // Reciprocals of the white, so the per-pixel kernel multiplies instead of dividing.
        for (int c = 0; c < 3; ++c) invWhite[c] = float(1.0 / (c == 0 ? w.x : c == 1 ? w.y : w.z));
    }
};

const LabConstants& labConstants() {
    static const LabConstants k;
    return k;
}

inline void xyzToLabKernel(const float xyz[3], const float invWhite[3], float out[3]) {
    const float fx = detail::labF(xyz[0] * invWhite[0]);
    const float fy = detail::labF(xyz[1] * invWhite[1]);
    const float fz = detail::labF(xyz[2] * invWhite[2]);
    out[0] = 116.0f * fy - 16.0f;
    out[1] = 500.0f * (fx - fy);
    out[2] = 200.0f * (fy - fz);
}

inline void linearToLabKernel(const LabConstants& k, const float rgb[3], float out[3]) {
    float xyz[3];
    mul(k.toXyz, rgb, xyz);
    xyzToLabKernel(xyz, k.invWhite, out);
}

}  // namespace

void srgb8ToLinearImage(const uint8_t* src, int srcChannels, int alphaChannel, ImageView dst,
                        int nthreads) {
    APPEAR_CHECK(srcChannels >= 1 && srcChannels <= 4);  // 8-bit grey, grey+alpha, RGB, RGBA
    APPEAR_CHECK_GE(dst.channels, 3);
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = float(srgbDecode(double(i) / 255.0));
        return t;
    }();
    const int colour = srcChannels - (alphaChannel >= 0 ? 1 : 0);
    parallelFor(
        0, dst.height,
        [&](int64_t y) {
            const uint8_t* row = src + size_t(y) * size_t(dst.width) * size_t(srcChannels);
            for (int x = 0; x < dst.width; ++x) {
                const uint8_t* s = row + size_t(x) * size_t(srcChannels);
                float* d = dst.pixel(x, int(y));
                for (int c = 0; c < 3; ++c) d[c] = table[s[colour >= 3 ? c : 0]];
                if (dst.channels >= 4)
                    d[3] = alphaChannel >= 0 ? float(s[alphaChannel]) / 255.0f : 1.0f;
            }
        },
        nthreads, 16);
}

void srgbDecodeImage(ConstImageView src, ImageView dst, int nthreads) {
    forEachPixel(src, dst, nthreads, "sRGB decode", [](const float in[3], float* out) {
        for (int c = 0; c < 3; ++c) out[c] = detail::srgbDecodeTable(in[c]);
    });
}

void srgbEncodeImage(ConstImageView src, ImageView dst, int nthreads) {
    forEachPixel(src, dst, nthreads, "sRGB encode", [](const float in[3], float* out) {
        for (int c = 0; c < 3; ++c) out[c] = srgbEncodeF(in[c]);
    });
}

void linearRgbToXyzImage(ConstImageView src, ImageView dst, int nthreads) {
    const Mat3f m = labConstants().toXyz;
    forEachPixel(src, dst, nthreads, "RGB to XYZ",
                 [&m](const float in[3], float* out) { mul(m, in, out); });
}

void xyzToLinearRgbImage(ConstImageView src, ImageView dst, int nthreads) {
    const Mat3f m = labConstants().fromXyz;
    forEachPixel(src, dst, nthreads, "XYZ to RGB",
                 [&m](const float in[3], float* out) { mul(m, in, out); });
}

void linearRgbToLabImage(ConstImageView src, ImageView dst, int nthreads) {
    const LabConstants& k = labConstants();
    forEachPixel(src, dst, nthreads, "RGB to Lab",
                 [&k](const float in[3], float* out) { linearToLabKernel(k, in, out); });
}

void srgbToLabImage(ConstImageView src, ImageView dst, int nthreads) {
    const LabConstants& k = labConstants();
    forEachPixel(src, dst, nthreads, "sRGB to Lab", [&k](const float in[3], float* out) {
        const float lin[3] = {detail::srgbDecodeTable(in[0]), detail::srgbDecodeTable(in[1]),
                              detail::srgbDecodeTable(in[2])};
        linearToLabKernel(k, lin, out);
    });
}

Image labToFiniteLinearRgb(ConstImageView lab, int nthreads) {
    Image out(lab.width, lab.height, 3);
    labToLinearRgbImage(lab, out.view(), nthreads);
    for (float& v : out.values())
        if (!std::isfinite(v)) v = 0.0f;
    return out;
}

void labToLinearRgbImage(ConstImageView src, ImageView dst, int nthreads) {
    const LabConstants& k = labConstants();
    forEachPixel(src, dst, nthreads, "Lab to RGB", [&k](const float in[3], float* out) {
        const float fy = (in[0] + 16.0f) * (1.0f / 116.0f);
        const float fx = fy + in[1] * (1.0f / 500.0f);
        const float fz = fy - in[2] * (1.0f / 200.0f);
        const float xyz[3] = {k.white[0] * detail::labFInverse(fx),
                              k.white[1] * detail::labFInverse(fy),
                              k.white[2] * detail::labFInverse(fz)};
        mul(k.fromXyz, xyz, out);
    });
}

}  // namespace appear
