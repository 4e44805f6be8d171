#include <appear/subspace/colour_transfer.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Dense>

#include <appear/image/gaussian_blur.h>
#include <appear/image/sample.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

void RigidColourParams::validate() const {
    if (patch < 1 || patch > 1024)
        throw InputError("colour transfer: the patch must be in [1, 1024] pixels");
    if (!(std::isfinite(delta) && delta > 0))
        throw InputError("colour transfer: δ must be finite and > 0");
    if (step < 1 || step > 64)
        throw InputError("colour transfer: the statistics step must be in [1, 64]");
}

std::string RigidColourParams::toString() const {
    std::ostringstream s;
    s << "patch=" << patch << " delta=" << delta << " step=" << step;
    return s.str();
}

namespace {

// The orthogonal polar factor of m by scaled Newton iteration, X <- (γX + X⁻ᵀ/γ) / 2 (Higham
// 1986); identity when m is (nearly) singular or its factor is a reflection.
Eigen::Matrix3d rotationOf(const Eigen::Matrix3d& m) {
    const double det = m.determinant();
    if (!(det > 1e-18 * std::pow(std::max(m.norm(), 1e-300), 3)))
        return Eigen::Matrix3d::Identity();
    Eigen::Matrix3d x = m;
    for (int it = 0; it < 30; ++it) {
        const Eigen::Matrix3d inv = x.inverse();
        const double g = std::sqrt(inv.norm() / x.norm());
        const Eigen::Matrix3d next = 0.5 * (g * x + inv.transpose() / g);
        const double change = (next - x).norm();
        x = next;
        if (change < 1e-10) break;
    }
    return x.allFinite() ? x : Eigen::Matrix3d::Identity();
}

constexpr int kSums = 16;    // w, w p (3), w q (3), w p_i q_j (9)
constexpr int kFields = 15;  // R (9, row-major), p̄ (3), q̄ (3)

}  // namespace

Image rigidColourTransfer(ConstImageView src, ConstImageView guide, const RigidColourParams& params,
                          int nthreads) {
    params.validate();
    APPEAR_CHECK_GE(src.channels, 4);  // an RGBA canvas
    APPEAR_CHECK_GE(guide.channels, 3);
    APPEAR_CHECK_EQ(src.width, guide.width);  // the guidance is rendered at the source's size
    APPEAR_CHECK_EQ(src.height, guide.height);
    const int w = src.width, h = src.height, st = params.step;
    const int sw = (w + st - 1) / st, sh = (h + st - 1) / st;
    // Block sums of the 16 products.
    Image sums(sw, sh, kSums, 0.0f);
    parallelFor(
        0, sh,
        [&](int64_t by) {
            for (int y = int(by) * st; y < std::min(h, int(by + 1) * st); ++y)
                for (int x = 0; x < w; ++x) {
                    const float* p = src.pixel(x, y);
                    const float* q = guide.pixel(x, y);
                    const float a = std::isfinite(p[3]) ? std::clamp(p[3], 0.0f, 1.0f) : 0.0f;
                    if (a <= 0) continue;
                    float* s = sums.pixel(x / st, int(by));
                    s[0] += a;
                    for (int c = 0; c < 3; ++c) s[1 + c] += a * p[c], s[4 + c] += a * q[c];
                    for (int i = 0; i < 3; ++i)
                        for (int j = 0; j < 3; ++j) s[7 + 3 * i + j] += a * p[i] * q[j];
                }
        },
        nthreads);
    const Image blurred = gaussianBlur(sums.view(), double(params.patch) / 6.0 / st, nthreads);
    // Per block: the rotation and the two centroids.
    Image fields(sw, sh, kFields, 0.0f);
    float maxWeight = 0;
    for (int64_t i = 0; i < blurred.pixelCount(); ++i)
        maxWeight = std::max(maxWeight, blurred.data()[kSums * i]);
    parallelFor(
        0, int64_t(sw) * sh,
        [&](int64_t i) {
            const float* s = blurred.data() + kSums * i;
            float* f = fields.data() + kFields * i;
            Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
            double pm[3] = {0, 0, 0}, qm[3] = {0, 0, 0};
            if (s[0] > 1e-6f * maxWeight && s[0] > 0) {
                const double W = s[0];
                for (int c = 0; c < 3; ++c) pm[c] = s[1 + c] / W, qm[c] = s[4 + c] / W;
                Eigen::Matrix3d A;
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b) A(a, b) = s[7 + 3 * a + b] / W - pm[a] * qm[b];
                // R maximises Σ w (q − q̄)·R(p − p̄): the polar factor of A_pqᵀ (+ δI).
                R = rotationOf(A.transpose() + params.delta * Eigen::Matrix3d::Identity());
            }
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) f[3 * a + b] = float(R(a, b));
            for (int c = 0; c < 3; ++c) f[9 + c] = float(pm[c]), f[12 + c] = float(qm[c]);
            // No opaque pixel in reach: R = I and p̄ = q̄, the colour is kept.
            if (!(s[0] > 1e-6f * maxWeight && s[0] > 0))
                for (int c = 0; c < 3; ++c) f[9 + c] = f[12 + c] = 0.0f;
        },
        nthreads, 256);
    Image out(w, h, 4);
    parallelFor(
        0, h,
        [&](int64_t yy) {
            const int y = int(yy);
            float f[kFields];
            for (int x = 0; x < w; ++x) {
                sampleBilinear(fields.view(), (x + 0.5) / st, (y + 0.5) / st, f);
                const float* p = src.pixel(x, y);
                float* o = out.pixel(x, y);
                const float d[3] = {p[0] - f[9], p[1] - f[10], p[2] - f[11]};
                for (int a = 0; a < 3; ++a) {
                    const float v =
                        f[3 * a] * d[0] + f[3 * a + 1] * d[1] + f[3 * a + 2] * d[2] + f[12 + a];
                    o[a] = std::isfinite(v) ? v : p[a];
                }
                o[3] = p[3];
            }
        },
        nthreads, 8);
    return out;
}

}  // namespace appear
