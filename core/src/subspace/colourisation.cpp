#include <appear/subspace/colourisation.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <appear/color/convert_image.h>
#include <appear/image/components.h>
#include <appear/util/error.h>

namespace appear {
namespace {

// The affinity row of pixel (x, y): its neighbours' indices and normalised weights, from the
// lightness (L / 100) of the 3x3 window; neighbours outside the instance take no part.
void affinityRow(const std::vector<double>& Y, const std::vector<bool>& inside, int w, int h, int x,
                 int y, std::vector<std::pair<int, double>>& row) {
    row.clear();
    const double centre = Y[size_t(y) * w + x];
    double sum = centre, sum2 = centre * centre, nearest = INFINITY;
    int count = 1;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            if (!inside[size_t(ny) * w + nx]) continue;
            const double v = Y[size_t(ny) * w + nx];
            sum += v, sum2 += v * v, ++count;
            nearest = std::min(nearest, (v - centre) * (v - centre));
            row.emplace_back(ny * w + nx, v);
        }
    const double m = sum / count, variance = std::max(0.0, sum2 / count - m * m);
    // The paper's floors: the most similar neighbour keeps a weight of at least 0.01 of the
    // centre's, and σ² never falls below 2e-6 (a flat window weighs its neighbours alike).
    const double sigma2 = std::max({0.6 * variance, nearest / std::log(100.0), 2e-6});
    double total = 0;
    for (auto& [index, v] : row) {
        v = std::exp(-(v - centre) * (v - centre) / sigma2);  // the paper's code: no factor 2
        total += v;
    }
    for (auto& [index, v] : row) v = total > 0 ? v / total : 1.0 / double(row.size());
}

struct Prepared {
    int w = 0, h = 0;
    Image lab, strokeLab;
    std::vector<double> Y;
    std::vector<bool> inside, stroke;
    bool anyStroke = false;
};

Prepared prepare(ConstImageView image, ConstImageView strokes, const char* what, int nthreads) {
    if (image.channels < 4 || strokes.channels < 4)
        throw InputError(std::string(what) + ": the image and the strokes need alpha");
    if (image.width != strokes.width || image.height != strokes.height)
        throw InputError(std::string(what) + ": the strokes differ in size from the image");
    Prepared p;
    p.w = image.width, p.h = image.height;
    const size_t n = size_t(p.w) * size_t(p.h);
    Image rgb(p.w, p.h, 3), srgb(p.w, p.h, 3);
    p.inside.assign(n, false), p.stroke.assign(n, false), p.Y.assign(n, 0.0);
    for (int y = 0; y < p.h; ++y)
        for (int x = 0; x < p.w; ++x) {
            for (int c = 0; c < 3; ++c)
                rgb.at(x, y, c) = image.pixel(x, y)[c], srgb.at(x, y, c) = strokes.pixel(x, y)[c];
            const size_t i = size_t(y) * p.w + x;
            p.inside[i] = image.pixel(x, y)[3] > 0;
            p.stroke[i] = p.inside[i] && strokes.pixel(x, y)[3] >= 0.5f;
            p.anyStroke = p.anyStroke || p.stroke[i];
        }
    p.lab = Image(p.w, p.h, 3), p.strokeLab = Image(p.w, p.h, 3);
    linearRgbToLabImage(rgb.view(), p.lab.view(), nthreads);
    linearRgbToLabImage(srgb.view(), p.strokeLab.view(), nthreads);
    for (int y = 0; y < p.h; ++y)
        for (int x = 0; x < p.w; ++x) {
            const double L = p.lab.at(x, y, 0);
            p.Y[size_t(y) * p.w + x] = std::isfinite(L) ? L / 100.0 : 0.0;
        }
    return p;
}

// A part of the instance that no stroke reaches (a detached piece) would leave the system
// singular (constants solve it); each free pixel is held to `own` with this weight against its
// neighbours' 1, so such a part keeps its own value and elsewhere nothing measurable changes.
constexpr double kAnchor = 1e-8;

// Solves the system for the columns of `fixed` (only its rows on the stroke pixels are read) and
// `own` (what a free pixel is anchored to): u = fixed on the strokes,
// (1 + ε) u(r) − Σ w_rs u(s) = ε own(r) inside the instance, u = 0 outside it. Returns n x k.
Eigen::MatrixXd solveAffinity(const Prepared& p, const Eigen::MatrixXd& fixed,
                              const Eigen::MatrixXd& own) {
    const int n = p.w * p.h;
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(size_t(n) * 9);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, fixed.cols());
    std::vector<std::pair<int, double>> row;
    for (int y = 0; y < p.h; ++y)
        for (int x = 0; x < p.w; ++x) {
            const int i = y * p.w + x;
            entries.emplace_back(i, i, 1.0);
            if (p.stroke[size_t(i)]) {
                rhs.row(i) = fixed.row(i);
                continue;
            }
            if (!p.inside[size_t(i)]) continue;
            entries.emplace_back(i, i, kAnchor);
            rhs.row(i) = kAnchor * own.row(i);
            affinityRow(p.Y, p.inside, p.w, p.h, x, y, row);
            for (const auto& [j, weight] : row) entries.emplace_back(i, j, -weight);
        }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success)
        throw InputError("colourisation: the sparse system could not be factorised");
    return lu.solve(rhs);
}

// The image with its CIELAB replaced by `lab` inside the instance (non-finite results keep the
// image's colour).
Image withLab(ConstImageView image, const Image& lab, int nthreads) {
    Image rgb(lab.width(), lab.height(), 3), out = Image::copyOf(image);
    labToLinearRgbImage(lab.view(), rgb.view(), nthreads);
    for (int y = 0; y < lab.height(); ++y)
        for (int x = 0; x < lab.width(); ++x) {
            if (image.pixel(x, y)[3] == 0) continue;  // outside the instance: untouched
            for (int c = 0; c < 3; ++c) {
                const float v = rgb.at(x, y, c);
                if (std::isfinite(v)) out.at(x, y, c) = std::max(v, 0.0f);
            }
        }
    return out;
}

// Channels [first, first + count) of a 3-channel image as an n x count matrix (non-finite: 0).
Eigen::MatrixXd channels(const Image& im, int first, int count) {
    const int64_t n = im.pixelCount();
    Eigen::MatrixXd m(n, count);
    for (int64_t i = 0; i < n; ++i)
        for (int c = 0; c < count; ++c) {
            const double v = im.data()[3 * i + first + c];
            m(i, c) = std::isfinite(v) ? v : 0.0;
        }
    return m;
}

}  // namespace

Image colouriseLevin(ConstImageView query, ConstImageView strokes, int nthreads) {
    const Prepared p = prepare(query, strokes, "colourisation", nthreads);
    if (!p.anyStroke) return Image::copyOf(query);
    const int n = p.w * p.h;
    const Eigen::MatrixXd ab = solveAffinity(p, channels(p.strokeLab, 1, 2), channels(p.lab, 1, 2));
    Image lab = p.lab;
    for (int i = 0; i < n; ++i)
        if (p.inside[size_t(i)])
            for (int c = 0; c < 2; ++c)
                if (std::isfinite(ab(i, c)))
                    lab.data()[3 * size_t(i) + 1 + size_t(c)] = float(ab(i, c));
    return withLab(query, lab, nthreads);
}

Image propagateResidualLevin(ConstImageView image, ConstImageView strokes, int nthreads) {
    const Prepared p = prepare(image, strokes, "residual propagation", nthreads);
    if (!p.anyStroke) return Image::copyOf(image);
    const int n = p.w * p.h;
    Eigen::MatrixXd fixed = channels(p.strokeLab, 0, 3) - channels(p.lab, 0, 3);
    // A stroke is painted in one flat colour over the image's texture: its chroma is meant
    // pixel by pixel, its lightness as the stroke's mean (the texture's light and shade stay, and
    // do not spread from the stroke into its surroundings as a negative of themselves).
    const Components painted =
        ComponentLabeler(p.w, p.h).label([&](int64_t i) { return bool(p.stroke[size_t(i)]); },
                                         [](int64_t, int64_t) { return true; });
    std::vector<double> sum(size_t(painted.count), 0.0);
    for (int i = 0; i < n; ++i)
        if (painted.labels[size_t(i)] >= 0) sum[size_t(painted.labels[size_t(i)])] += fixed(i, 0);
    for (int i = 0; i < n; ++i)
        if (const int32_t k = painted.labels[size_t(i)]; k >= 0)
            fixed(i, 0) = sum[size_t(k)] / double(painted.sizes[size_t(k)]);
    const Eigen::MatrixXd r = solveAffinity(p, fixed, Eigen::MatrixXd::Zero(n, 3));
    Image lab = p.lab;
    for (int i = 0; i < n; ++i)
        if (p.inside[size_t(i)])
            for (int c = 0; c < 3; ++c)
                if (std::isfinite(r(i, c))) lab.data()[3 * size_t(i) + size_t(c)] += float(r(i, c));
    return withLab(image, lab, nthreads);
}

}  // namespace appear
