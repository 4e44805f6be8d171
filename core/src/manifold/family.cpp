#include <appear/manifold/family.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <appear/util/error.h>

namespace appear {

ManifoldFamily::ManifoldFamily(std::vector<double> params, std::vector<Manifold> members) {
    if (params.empty() || params.size() != members.size())
        throw InputError("family: need one parameter value per member, and at least one member");
    std::vector<size_t> order(params.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return params[a] < params[b]; });
    for (size_t i : order) {
        if (!std::isfinite(params[i])) throw InputError("family: parameter values must be finite");
        if (!m_params.empty() && params[i] == m_params.back())
            throw InputError("family: two members share the parameter value " +
                             std::to_string(params[i]));
        const Manifold& m = members[i];
        if (!m_members.empty()) {
            const Manifold& f = m_members.front();
            if (m.space() != f.space() || m.dim() != f.dim() || m.width() != f.width() ||
                m.height() != f.height())
                throw InputError("family: members differ in space, dimension or grid size");
        }
        m_params.push_back(params[i]);
        m_members.push_back(m);
    }
}

Manifold ManifoldFamily::at(double t) const {
    if (m_members.size() == 1 || !(t > m_params.front())) return m_members.front();
    if (t >= m_params.back()) return m_members.back();
    const size_t hi =
        size_t(std::upper_bound(m_params.begin(), m_params.end(), t) - m_params.begin());
    const size_t lo = hi - 1;
    const double f = (t - m_params[lo]) / (m_params[hi] - m_params[lo]);
    const Manifold& a = m_members[lo];
    const Manifold& b = m_members[hi];
    std::vector<Rgb> nodes(a.nodes().size());
    std::vector<double> density(a.nodes().size());
    for (size_t k = 0; k < nodes.size(); ++k) {
        const Rgb& x = a.nodes()[k];
        const Rgb& y = b.nodes()[k];
        nodes[k] = {x.r + f * (y.r - x.r), x.g + f * (y.g - x.g), x.b + f * (y.b - x.b)};
        density[k] = a.density()[k] + f * (b.density()[k] - a.density()[k]);
    }
    ManifoldInfo info = a.info();
    info.provenance.push_back("family member interpolated at t = " + std::to_string(t));
    return Manifold(a.space(), a.dim(), a.width(), a.height(), std::move(nodes), std::move(density),
                    std::move(info));
}

Image renderFamily(const ManifoldFamily& family, int width, int height) {
    if (width < 2 || height < 2 || width > 8192 || height > 8192)
        throw InputError("family picture: size must be in [2, 8192]");
    Image img(width, height, 3);
    const double t0 = family.params().front(), t1 = family.params().back();
    for (int x = 0; x < width; ++x) {
        const Manifold m = family.at(t0 + (t1 - t0) * double(x) / (width - 1));
        for (int y = 0; y < height; ++y) {
            const double s = 1.0 - double(y) / (height - 1);
            const Rgb c = m.evaluateLinear(s, 0.5);
            img.at(x, y, 0) = float(c.r), img.at(x, y, 1) = float(c.g),
                         img.at(x, y, 2) = float(c.b);
        }
    }
    return img;
}

double exposeToPercentile(ImageView img, double percentile) {
    if (!(percentile > 0 && percentile <= 1))
        throw InputError("exposure: percentile must be in (0, 1]");
    std::vector<float> lum;
    lum.reserve(size_t(img.pixelCount()));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float* p = img.pixel(x, y);
            const float l = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
            if (std::isfinite(l) && l > 0) lum.push_back(l);
        }
    if (lum.empty()) return 1.0;
    const size_t k = std::min(lum.size() - 1, size_t(percentile * double(lum.size())));
    std::nth_element(lum.begin(), lum.begin() + std::ptrdiff_t(k), lum.end());
    const double ref = lum[k];
    if (!(ref > 0)) return 1.0;
    const float scale = float(1.0 / ref);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c) img.at(x, y, c) *= scale;
    return 1.0 / ref;
}

std::vector<uint8_t> topRowsMask(int width, int height, double fraction) {
    if (!(fraction > 0 && fraction <= 1))
        throw InputError("region: the fraction of rows must be in (0, 1]");
    std::vector<uint8_t> m(size_t(width) * size_t(height), 0);
    const int rows = std::max(1, int(std::lround(fraction * height)));
    std::fill(m.begin(), m.begin() + std::ptrdiff_t(size_t(rows) * size_t(width)), uint8_t(1));
    return m;
}

}  // namespace appear
