// Confidence, confidence-guided blur and locally rigid regularisation of a correspondence field
// (thesis §6.2.1, after the initial patch match).

#include <appear/subspace/pairwise_alignment.h>
#include <appear/util/check.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <appear/image/gaussian_blur.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

Image flowConfidence(const PatchMatch& ba, const Flow& ab, const PairwiseParams& params) {
    params.validate();
    const int w = ba.flow.width(), h = ba.flow.height();
    // The two directions of one pairwise alignment: fields of one canvas.
    APPEAR_CHECK(ab.width() == w && ab.height() == h && ba.curvature.width() == w &&
                 ba.curvature.height() == h);
    const double rNorm = std::max(params.searchRadius * std::max(w, h) * std::sqrt(2.0), 1e-9);
    // κ normalised by its 90th percentile: the curvature's scale depends on the images' contrast.
    std::vector<float> k(ba.curvature.values().begin(), ba.curvature.values().end());
    double k90 = 0;
    if (!k.empty()) {
        const size_t at = std::min(k.size() - 1, size_t(0.9 * double(k.size())));
        std::nth_element(k.begin(), k.begin() + std::ptrdiff_t(at), k.end());
        k90 = k[at];
    }
    Image c(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double kappa = ba.curvature.at(x, y, 0);
            double curvature = 1.0;
            if (params.useCurvature)
                curvature = k90 > 1e-12 ? std::min(1.0, kappa / k90) : (kappa > 1e-12 ? 1.0 : 0.0);
            double agreement = 1.0;
            if (params.useAgreement) {
                const double dx = ba.flow.dx(x, y), dy = ba.flow.dy(x, y);
                const int tx = std::clamp(int(std::lround(x + dx)), 0, w - 1),
                          ty = std::clamp(int(std::lround(y + dy)), 0, h - 1);
                const double ex = dx + ab.dx(tx, ty), ey = dy + ab.dy(tx, ty);
                const double base =
                    std::clamp(1.0 - std::sqrt(ex * ex + ey * ey) / (2.0 * rNorm), 0.0, 1.0);
                agreement = std::pow(base, params.agreementGamma);
            }
            const double v = curvature * agreement;
            c.at(x, y, 0) = float(v >= params.confidenceThreshold ? v : 0.0);
        }
    return c;
}

namespace {

// Gaussian blur with zero outside the image (so that weights only come from inside it): the
// image is padded with a zero margin of the kernel's reach, blurred, and cropped.
Image blurZeroOutside(const Image& img, double sigma, int nthreads) {
    const int m = int(std::ceil(3.0 * sigma)) + 1;
    Image padded(img.width() + 2 * m, img.height() + 2 * m, img.channels(), 0.0f);
    for (int y = 0; y < img.height(); ++y)
        std::copy(img.pixel(0, y), img.pixel(0, y) + size_t(img.width()) * size_t(img.channels()),
                  padded.pixel(m, y + m));
    const Image blurred = gaussianBlur(padded.view(), sigma, nthreads);
    Image out(img.width(), img.height(), img.channels());
    for (int y = 0; y < img.height(); ++y)
        std::copy(blurred.pixel(m, y + m),
                  blurred.pixel(m, y + m) + size_t(img.width()) * size_t(img.channels()),
                  out.pixel(0, y));
    return out;
}

}  // namespace

Flow confidenceBlur(const Flow& flow, const Image& confidence, const PairwiseParams& params,
                    int nthreads) {
    params.validate();
    const int w = flow.width(), h = flow.height();
    if (confidence.width() != w || confidence.height() != h || confidence.channels() != 1)
        throw InputError("confidence blur: the confidence must be one channel of the flow's size");
    // c Δ and c, and the confidence-weighted mean flow for pixels no confident pixel reaches.
    Image weighted(w, h, 3);
    double sum[3] = {0, 0, 0};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float c = std::clamp(confidence.at(x, y, 0), 0.0f, 1.0f);
            float* p = weighted.pixel(x, y);
            p[0] = c * flow.dx(x, y), p[1] = c * flow.dy(x, y), p[2] = c;
            for (int k = 0; k < 3; ++k) sum[k] += p[k];
        }
    Flow out(w, h);
    if (!(sum[2] > 0)) return out;  // no confidence anywhere: the identity
    const float meanDx = float(sum[0] / sum[2]), meanDy = float(sum[1] / sum[2]);
    const int K = params.blurLevels;
    const double side = std::max(w, h);
    std::vector<Image> levels;
    for (int k = 0; k < K; ++k) {
        const double precision =
            params.blurSigmaD + params.blurSigmaC * (K > 1 ? double(k) / (K - 1) : 0.0);
        levels.push_back(blurZeroOutside(weighted, side / std::sqrt(2.0 * precision), nthreads));
    }
    // The ratio at each level, falling back to the mean flow where the denominator vanishes.
    float maxDen = 0;
    for (const Image& l : levels)
        for (int64_t i = 0; i < l.pixelCount(); ++i) maxDen = std::max(maxDen, l.data()[3 * i + 2]);
    const float tiny = 1e-12f * maxDen;
    auto ratio = [&](const Image& l, int x, int y, float& dx, float& dy) {
        const float* p = l.pixel(x, y);
        if (p[2] > tiny && p[2] > 0)
            dx = p[0] / p[2], dy = p[1] / p[2];
        else
            dx = meanDx, dy = meanDy;
    };
    parallelFor(
        0, h,
        [&](int64_t yy) {
            const int y = int(yy);
            for (int x = 0; x < w; ++x) {
                const double u = std::clamp(double(confidence.at(x, y, 0)), 0.0, 1.0) * (K - 1);
                const int k0 = std::min(int(u), K - 1), k1 = std::min(k0 + 1, K - 1);
                const float f = float(u - k0);
                float x0, y0, x1, y1;
                ratio(levels[size_t(k0)], x, y, x0, y0), ratio(levels[size_t(k1)], x, y, x1, y1);
                out.set(x, y, x0 + f * (x1 - x0), y0 + f * (y1 - y0));
            }
        },
        nthreads, 8);
    return out;
}

Flow rigidRegularize(const Flow& flow, int size, int nthreads) {
    if (flow.empty()) throw InputError("rigid regularisation: the flow is empty");
    if (size < 1) throw InputError("rigid regularisation: the neighbourhood must be >= 1 pixel");
    const int w = flow.width(), h = flow.height();
    // Summed-area tables (one row and column of zeros in front) of the 9 sums a 2D Procrustes
    // fit needs: count, p, q, and the four products p_i q_j, with p the pixel centre and q its
    // correspondence. Coordinates are taken relative to the image centre to keep sums small.
    constexpr int kSums = 9;
    const size_t W = size_t(w) + 1;
    std::vector<double> sat(W * (size_t(h) + 1) * kSums, 0.0);
    auto cell = [&](int x, int y) { return sat.data() + (size_t(y) * W + size_t(x)) * kSums; };
    const double cx = 0.5 * w, cy = 0.5 * h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double px = x + 0.5 - cx, py = y + 0.5 - cy;
            const double qx = px + flow.dx(x, y), qy = py + flow.dy(x, y);
            const double v[kSums] = {1, px, py, qx, qy, px * qx, px * qy, py * qx, py * qy};
            double* o = cell(x + 1, y + 1);
            const double *up = cell(x + 1, y), *left = cell(x, y + 1), *diag = cell(x, y);
            for (int k = 0; k < kSums; ++k) o[k] = v[k] + up[k] + left[k] - diag[k];
        }
    Flow out(w, h);
    const int lo = size / 2, hi = size - lo;  // [x - lo, x + hi)
    parallelFor(
        0, h,
        [&](int64_t yy) {
            const int y = int(yy);
            for (int x = 0; x < w; ++x) {
                const int x0 = std::max(0, x - lo), x1 = std::min(w, x + hi),
                          y0 = std::max(0, y - lo), y1 = std::min(h, y + hi);
                double s[kSums];
                const double *a = cell(x1, y1), *b = cell(x0, y1), *c = cell(x1, y0),
                             *d = cell(x0, y0);
                for (int k = 0; k < kSums; ++k) s[k] = a[k] - b[k] - c[k] + d[k];
                const double n = s[0];
                const double mpx = s[1] / n, mpy = s[2] / n, mqx = s[3] / n, mqy = s[4] / n;
                // Centred cross-covariances; the rotation maximising Σ q'·R p'.
                const double sxx = s[5] - n * mpx * mqx, sxy = s[6] - n * mpx * mqy,
                             syx = s[7] - n * mpy * mqx, syy = s[8] - n * mpy * mqy;
                const double theta = std::atan2(sxy - syx, sxx + syy);
                const double co = std::cos(theta), si = std::sin(theta);
                const double px = x + 0.5 - cx - mpx, py = y + 0.5 - cy - mpy;
                const double hx = co * px - si * py + mqx, hy = si * px + co * py + mqy;
                out.set(x, y, float(hx - (x + 0.5 - cx)), float(hy - (y + 0.5 - cy)));
            }
        },
        nthreads, 8);
    return out;
}

}  // namespace appear
