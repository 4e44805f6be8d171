#include <appear/manifold/manifold.h>

#include <algorithm>
#include <cmath>

#include <appear/color/lab.h>
#include <appear/color/srgb.h>
#include <appear/util/error.h>

namespace appear {

const char* toString(ReductionMethod m) {
    switch (m) {
        case ReductionMethod::Pca:
            return "pca";
        case ReductionMethod::Mds:
            return "mds";
        case ReductionMethod::Som:
            return "som";
    }
    return "?";
}

ReductionMethod parseReductionMethod(const std::string& text) {
    if (text == "pca") return ReductionMethod::Pca;
    if (text == "mds") return ReductionMethod::Mds;
    if (text == "som") return ReductionMethod::Som;
    throw InputError("unknown reduction method '" + text + "' (expected pca, mds or som)");
}

bool operator==(const ManifoldInfo& a, const ManifoldInfo& b) {
    return a.className == b.className && a.method == b.method && a.parameters == b.parameters &&
           a.provenance == b.provenance;
}

uint16_t Manifold::quantizeCoord(SourceSpace space, int axis, double v) {
    double lo[3], hi[3];
    sourceSpaceBounds(space, lo, hi);
    const double u = std::clamp((v - lo[axis]) / (hi[axis] - lo[axis]), 0.0, 1.0);
    return uint16_t(std::lround(u * 65535.0));
}

double Manifold::dequantizeCoord(SourceSpace space, int axis, uint16_t q) {
    double lo[3], hi[3];
    sourceSpaceBounds(space, lo, hi);
    return lo[axis] + (hi[axis] - lo[axis]) * (double(q) / 65535.0);
}

Manifold::Manifold(SourceSpace space, int dim, int width, int height, std::vector<Rgb> nodes,
                   std::vector<double> density, ManifoldInfo info)
    : m_space(space), m_dim(dim), m_width(width), m_height(height), m_info(std::move(info)) {
    if (dim != 1 && dim != 2)
        throw InputError("manifold: dimension must be 1 or 2, got " + std::to_string(dim));
    if (width < 2 || width > 4096)
        throw InputError("manifold: need 2..4096 nodes along t1, got " + std::to_string(width));
    if (dim == 1 && height != 1) throw InputError("manifold: a 1D manifold has height 1");
    if (dim == 2 && (height < 2 || height > 4096))
        throw InputError("manifold: need 2..4096 nodes along t2, got " + std::to_string(height));
    const size_t n = size_t(width) * size_t(height);
    if (nodes.size() != n || density.size() != n)
        throw InputError("manifold: " + std::to_string(nodes.size()) + " nodes and " +
                         std::to_string(density.size()) + " densities for a " +
                         std::to_string(width) + "x" + std::to_string(height) + " grid");
    double maxDensity = 0;
    for (size_t i = 0; i < n; ++i) {
        const Rgb& c = nodes[i];
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b))
            throw InputError("manifold: node " + std::to_string(i) + " is not finite");
        if (!(density[i] >= 0) || !std::isfinite(density[i]))
            throw InputError("manifold: density of node " + std::to_string(i) +
                             " is negative or not finite");
        maxDensity = std::max(maxDensity, density[i]);
    }
    m_nodes.resize(n);
    m_density.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const double v[3] = {nodes[i].r, nodes[i].g, nodes[i].b};
        double q[3];
        for (int a = 0; a < 3; ++a) q[a] = dequantizeCoord(space, a, quantizeCoord(space, a, v[a]));
        m_nodes[i] = {q[0], q[1], q[2]};
        // Relative to the densest node; all zero (no information) means uniform.
        const double rel = maxDensity > 0 ? density[i] / maxDensity : 1.0;
        m_density[i] = double(std::lround(rel * 65535.0)) / 65535.0;
    }
}

namespace {

// Catmull-Rom weights for the four nodes around a segment at fraction u in [0, 1].
void catmullRomWeights(double u, double w[4]) {
    const double u2 = u * u, u3 = u2 * u;
    w[0] = 0.5 * (-u3 + 2 * u2 - u);
    w[1] = 0.5 * (3 * u3 - 5 * u2 + 2);
    w[2] = 0.5 * (-3 * u3 + 4 * u2 + u);
    w[3] = 0.5 * (u3 - u2);
}

// Grid position of t in [0, 1] over n nodes: segment index and fraction.
void locate(double t, int n, int& i, double& u) {
    const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * double(n - 1);
    i = std::min(n - 2, int(x));
    u = x - double(i);
}

}  // namespace

Rgb Manifold::evaluate(double t1, double t2) const {
    int i, j = 0;
    double u, v = 0;
    locate(t1, m_width, i, u);
    double wu[4], wv[4] = {0, 1, 0, 0};
    catmullRomWeights(u, wu);
    if (m_dim == 2) {
        locate(t2, m_height, j, v);
        catmullRomWeights(v, wv);
    }
    double acc[3] = {0, 0, 0};
    for (int b = 0; b < 4; ++b) {
        if (wv[b] == 0) continue;
        const int jj = m_dim == 2 ? std::clamp(j - 1 + b, 0, m_height - 1) : 0;
        for (int a = 0; a < 4; ++a) {
            const int ii = std::clamp(i - 1 + a, 0, m_width - 1);
            const double w = wu[a] * wv[b];
            const Rgb& c = node(ii, jj);
            acc[0] += w * c.r;
            acc[1] += w * c.g;
            acc[2] += w * c.b;
        }
    }
    return {acc[0], acc[1], acc[2]};
}

Lab Manifold::evaluateLab(double t1, double t2) const {
    const Rgb c = evaluate(t1, t2);
    if (m_space == SourceSpace::Lab) return {c.r, c.g, c.b};
    return linearRgbToLab(fromSourceSpace(m_space, c));
}

Rgb Manifold::evaluateLinear(double t1, double t2) const {
    return fromSourceSpace(m_space, evaluate(t1, t2));
}

double Manifold::densityAt(double t1, double t2) const {
    int i, j = 0;
    double u, v = 0;
    locate(t1, m_width, i, u);
    if (m_dim == 2) locate(t2, m_height, j, v);
    auto d = [&](int a, int b) { return m_density[size_t(b) * size_t(m_width) + size_t(a)]; };
    const int j1 = m_dim == 2 ? j + 1 : j;
    return (1 - v) * ((1 - u) * d(i, j) + u * d(i + 1, j)) +
           v * ((1 - u) * d(i, j1) + u * d(i + 1, j1));
}

bool operator==(const Manifold& a, const Manifold& b) {
    auto same = [](const Rgb& x, const Rgb& y) { return x.r == y.r && x.g == y.g && x.b == y.b; };
    if (a.m_space != b.m_space || a.m_dim != b.m_dim || a.m_width != b.m_width ||
        a.m_height != b.m_height || !(a.m_info == b.m_info) || a.m_density != b.m_density)
        return false;
    for (size_t i = 0; i < a.m_nodes.size(); ++i)
        if (!same(a.m_nodes[i], b.m_nodes[i])) return false;
    return true;
}

double sourceLuminance(SourceSpace space, const Rgb& c) {
    if (space == SourceSpace::Lab) return c.r;
    const Rgb lin = fromSourceSpace(space, c);
    return 0.2126 * lin.r + 0.7152 * lin.g + 0.0722 * lin.b;
}

}  // namespace appear
