#include <appear/image/resize.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <appear/image/sample.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

namespace {

// One output sample as a weighted sum of input indices along one axis.
struct Tap {
    int first = 0;
    std::vector<double> weights;
};

std::vector<Tap> areaTaps(int in, int out) {
    std::vector<Tap> taps(static_cast<size_t>(out));
    const double scale = double(in) / double(out);
    for (int o = 0; o < out; ++o) {
        const double lo = o * scale, hi = (o + 1) * scale;
        const int first = int(std::floor(lo));
        const int last = std::min(in - 1, int(std::ceil(hi)) - 1);
        Tap& t = taps[size_t(o)];
        t.first = first;
        for (int i = first; i <= last; ++i)
            t.weights.push_back((std::min(hi, double(i + 1)) - std::max(lo, double(i))) / scale);
    }
    return taps;
}

std::vector<Tap> cubicTaps(int in, int out) {
    std::vector<Tap> taps(static_cast<size_t>(out));
    const double scale = double(in) / double(out);
    for (int o = 0; o < out; ++o) {
        // Output pixel centre mapped to input pixel-centre coordinates.
        const double x = (o + 0.5) * scale - 0.5;
        const int x0 = int(std::floor(x));
        Tap& t = taps[size_t(o)];
        t.first = x0 - 1;
        for (int k = 0; k < 4; ++k) t.weights.push_back(keysCubic(x - (x0 - 1 + k)));
    }
    return taps;
}

std::vector<Tap> axisTaps(int in, int out) {
    return out < in ? areaTaps(in, out) : cubicTaps(in, out);
}

}  // namespace

Image resize(ConstImageView src, int width, int height, int nthreads) {
    if (src.empty()) throw InputError("resize: the source image is empty");
    if (width < 1 || height < 1)
        throw InputError("resize: target size must be at least 1x1, got " + std::to_string(width) +
                         "x" + std::to_string(height));
    const int ch = src.channels;
    const std::vector<Tap> tx = axisTaps(src.width, width);
    const std::vector<Tap> ty = axisTaps(src.height, height);

    // Horizontal pass into a width x src.height buffer, then vertical.
    Image mid(width, src.height, ch);
    parallelFor(
        0, src.height,
        [&](int64_t y) {
            std::vector<double> acc(static_cast<size_t>(ch));
            for (int x = 0; x < width; ++x) {
                std::fill(acc.begin(), acc.end(), 0.0);
                const Tap& t = tx[size_t(x)];
                for (size_t k = 0; k < t.weights.size(); ++k) {
                    const int xi = std::clamp(t.first + int(k), 0, src.width - 1);
                    const float* p = src.pixel(xi, int(y));
                    for (int c = 0; c < ch; ++c) acc[size_t(c)] += t.weights[k] * p[c];
                }
                for (int c = 0; c < ch; ++c) mid.at(x, int(y), c) = float(acc[size_t(c)]);
            }
        },
        nthreads);
    Image out(width, height, ch);
    parallelFor(
        0, height,
        [&](int64_t y) {
            const Tap& t = ty[size_t(y)];
            std::vector<double> acc(size_t(width) * size_t(ch), 0.0);
            for (size_t k = 0; k < t.weights.size(); ++k) {
                const int yi = std::clamp(t.first + int(k), 0, src.height - 1);
                const float* row = mid.pixel(0, yi);
                for (size_t i = 0; i < acc.size(); ++i) acc[i] += t.weights[k] * row[i];
            }
            float* dst = out.pixel(0, int(y));
            for (size_t i = 0; i < acc.size(); ++i) dst[i] = float(acc[i]);
        },
        nthreads);
    return out;
}

}  // namespace appear
