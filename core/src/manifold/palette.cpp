#include <appear/manifold/palette.h>

#include <algorithm>

#include <appear/color/delta_e.h>
#include <appear/util/error.h>

namespace appear {

std::vector<double> arcLengthParameters(const Manifold& m, const std::vector<double>& fractions,
                                        double fixed, bool alongT2) {
    constexpr int kSteps = 2048;
    std::vector<double> cum(kSteps + 1, 0.0);
    auto at = [&](double t) {
        return alongT2 ? m.evaluateLab(fixed, t) : m.evaluateLab(t, m.dim() == 2 ? fixed : 0.0);
    };
    Lab prev = at(0);
    for (int i = 1; i <= kSteps; ++i) {
        const Lab c = at(double(i) / kSteps);
        cum[size_t(i)] = cum[size_t(i - 1)] + deltaE2000(prev, c);
        prev = c;
    }
    std::vector<double> out;
    out.reserve(fractions.size());
    const double total = cum.back();
    for (double f : fractions) {
        // A constant manifold has no length: spread the parameters uniformly instead.
        if (!(total > 1e-12)) {
            out.push_back(std::clamp(f, 0.0, 1.0));
            continue;
        }
        const double target = std::clamp(f, 0.0, 1.0) * total;
        const auto it = std::lower_bound(cum.begin(), cum.end(), target);
        const size_t i = std::clamp<size_t>(size_t(it - cum.begin()), 1, cum.size() - 1);
        const double span = cum[i] - cum[i - 1];
        const double frac = span > 0 ? (target - cum[i - 1]) / span : 0.0;
        out.push_back((double(i - 1) + frac) / kSteps);
    }
    return out;
}

std::vector<PaletteEntry> equalArcLengthPalette(const Manifold& m, int n) {
    if (n < 1 || n > 256)
        throw InputError("palette: n must be in [1, 256], got " + std::to_string(n));
    if (m.empty()) throw InputError("palette: the manifold is empty");
    std::vector<double> fractions;
    for (int i = 0; i < n; ++i) fractions.push_back(n == 1 ? 0.5 : double(i) / (n - 1));
    const std::vector<double> t1 = arcLengthParameters(m, fractions);
    const std::vector<double> t2 =
        m.dim() == 2 ? arcLengthParameters(m, fractions, 0.5, true) : std::vector<double>{0.0};
    std::vector<PaletteEntry> out;
    for (double v : t2)
        for (double u : t1) {
            PaletteEntry e;
            e.t[0] = u, e.t[1] = v;
            e.linear = m.evaluateLinear(u, v);
            e.lab = m.evaluateLab(u, v);
            out.push_back(e);
        }
    return out;
}

Image renderManifold(const Manifold& m, int width, int height) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        throw InputError("render: picture size must be in [1, 16384]");
    Image img(width, height, 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double u = width > 1 ? double(x) / (width - 1) : 0.5;
            const double v =
                m.dim() == 2 ? (height > 1 ? 1.0 - double(y) / (height - 1) : 0.5) : 0.0;
            const Rgb c = m.evaluateLinear(u, v);
            img.at(x, y, 0) = float(c.r), img.at(x, y, 1) = float(c.g),
                         img.at(x, y, 2) = float(c.b);
        }
    return img;
}

}  // namespace appear
