#include <appear/render/environment_sampling.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace appear {
namespace {

constexpr double kPi = std::numbers::pi;

// The index of the first cumulative entry above u (clamped into the table).
size_t drawFrom(const double* cdf, size_t n, double u) {
    const double* it = std::upper_bound(cdf, cdf + n, u);
    return std::min(size_t(it - cdf), n - 1);
}

}  // namespace

glm::dvec2 environmentMapPoint(double rotationDegrees, const glm::dvec3& towards) {
    const double turn = rotationDegrees * kPi / 180.0;
    // Turning the map by +θ about +y looks the direction up turned by −θ.
    const double c = std::cos(turn), s = std::sin(turn);
    const double x = c * towards.x - s * towards.z, z = s * towards.x + c * towards.z;
    const double u = 0.5 + std::atan2(x, -z) / (2.0 * kPi);
    const double v = std::acos(std::clamp(towards.y, -1.0, 1.0)) / kPi;
    return {u, v};
}

glm::dvec3 environmentDirection(double rotationDegrees, const glm::dvec2& uv) {
    const double theta = kPi * uv.y, phi = 2.0 * kPi * (uv.x - 0.5);
    const double sinTheta = std::sin(theta);
    const double x = sinTheta * std::sin(phi), z = -sinTheta * std::cos(phi);
    const double turn = rotationDegrees * kPi / 180.0;
    const double c = std::cos(turn), s = std::sin(turn);
    return {c * x + s * z, std::cos(theta), -s * x + c * z};
}

EnvironmentDistribution environmentDistribution(const EnvironmentLight& e) {
    EnvironmentDistribution d;
    const Image& im = e.radiance;
    const int w = im.width(), h = im.height();
    if (w <= 0 || h <= 0) return d;
    std::vector<float> mean(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            mean[size_t(y) * size_t(w) + size_t(x)] =
                std::max(0.0f, (im.at(x, y, 0) + im.at(x, y, 1) + im.at(x, y, 2)) / 3.0f);
    // The distribution's grid: the map's, or coarser for a large map (each cell the brightest of
    // its texels), so that its tables stay in cache: a 1024 x 512 panorama sampled on its own
    // grid spent a third of a render's time in cache misses.
    const int cw = std::min(w, kEnvironmentSamplingWidth),
              ch = std::min(h, kEnvironmentSamplingWidth / 2);
    std::vector<double> weight(size_t(cw) * size_t(ch), 0.0);
    double total = 0;
    for (int cy = 0; cy < ch; ++cy) {
        // The texels of the cell, widened by one on each side: the lookup is bilinear.
        const int y0 = cy * h / ch - 1, y1 = (cy + 1) * h / ch;
        for (int cx = 0; cx < cw; ++cx) {
            const int x0 = cx * w / cw - 1, x1 = (cx + 1) * w / cw;
            float m = 0;
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    // Columns wrap (u repeats); rows clamp at the poles, as the lookup does.
                    const int yy = std::clamp(y, 0, h - 1), xx = (x % w + w) % w;
                    m = std::max(m, mean[size_t(yy) * size_t(w) + size_t(xx)]);
                }
            const double v = double(m) * std::sin(kPi * (cy + 0.5) / ch);
            weight[size_t(cy) * size_t(cw) + size_t(cx)] = v;
            total += v;
        }
    }
    if (!(total > 0) || !std::isfinite(total)) return d;  // black: nothing to sample
    d.width = cw, d.height = ch, d.rotationDegrees = e.rotationDegrees;
    d.texelProbability.resize(weight.size());
    d.columnCdf.resize(weight.size());
    d.rowCdf.resize(size_t(ch));
    double rows = 0;
    for (int y = 0; y < ch; ++y) {
        double row = 0;
        for (int x = 0; x < cw; ++x) {
            const size_t i = size_t(y) * size_t(cw) + size_t(x);
            d.texelProbability[i] = weight[i] / total;
            row += weight[i];
            d.columnCdf[i] = row;
        }
        for (int x = 0; x < cw; ++x) {
            double& c = d.columnCdf[size_t(y) * size_t(cw) + size_t(x)];
            c = row > 0 ? c / row : double(x + 1) / cw;
        }
        d.columnCdf[size_t(y) * size_t(cw) + size_t(cw - 1)] = 1.0;
        rows += row;
        d.rowCdf[size_t(y)] = rows / total;
    }
    d.rowCdf.back() = 1.0;
    return d;
}

EnvironmentSample sampleEnvironment(const EnvironmentDistribution& d, double u1, double u2) {
    EnvironmentSample s;
    if (d.empty()) return s;
    const size_t w = size_t(d.width), h = size_t(d.height);
    const size_t y = drawFrom(d.rowCdf.data(), h, u1);
    // u1 and u2 rescaled inside the chosen row's and column's shares: the point is uniform in
    // the texel and the strata of (u1, u2) stay strata.
    const double rowLo = y > 0 ? d.rowCdf[y - 1] : 0.0, rowShare = d.rowCdf[y] - rowLo;
    const double* columns = d.columnCdf.data() + y * w;
    const size_t x = drawFrom(columns, w, u2);
    const double colLo = x > 0 ? columns[x - 1] : 0.0, colShare = columns[x] - colLo;
    const double fy = rowShare > 0 ? std::clamp((u1 - rowLo) / rowShare, 0.0, 1.0) : 0.5;
    const double fx = colShare > 0 ? std::clamp((u2 - colLo) / colShare, 0.0, 1.0) : 0.5;
    const glm::dvec2 uv((double(x) + fx) / double(w), (double(y) + fy) / double(h));
    s.direction = environmentDirection(d.rotationDegrees, uv);
    const double sinTheta = std::sin(kPi * uv.y);
    const double p = d.texelProbability[y * w + x] * double(w) * double(h);
    s.pdf = sinTheta > 0 ? p / (2.0 * kPi * kPi * sinTheta) : 0.0;
    return s;
}

double environmentPdf(const EnvironmentDistribution& d, const glm::dvec3& direction) {
    if (d.empty()) return 0;
    const glm::dvec2 uv = environmentMapPoint(d.rotationDegrees, direction);
    const int x = std::clamp(int(uv.x * d.width), 0, d.width - 1);
    const int y = std::clamp(int(uv.y * d.height), 0, d.height - 1);
    const double sinTheta = std::sin(kPi * uv.y);
    const double p =
        d.texelProbability[size_t(y) * size_t(d.width) + size_t(x)] * d.width * double(d.height);
    return sinTheta > 0 ? p / (2.0 * kPi * kPi * sinTheta) : 0.0;
}

}  // namespace appear
