#include <appear/subspace/colourisation.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <appear/color/convert_image.h>
#include <appear/util/error.h>

namespace appear {
namespace {

// The affinity row of pixel (x, y): its 8 neighbours' indices and normalised weights, from the
// lightness (L / 100) of the 3x3 window.
void affinityRow(const std::vector<double>& Y, int w, int h, int x, int y,
                 std::vector<std::pair<int, double>>& row) {
    row.clear();
    const double centre = Y[size_t(y) * w + x];
    double sum = centre, sum2 = centre * centre, nearest = INFINITY;
    int count = 1;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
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
        v = std::exp(-(v - centre) * (v - centre) / sigma2);  // the paper code: no factor 2
        total += v;
    }
    for (auto& [index, v] : row) v = total > 0 ? v / total : 1.0 / double(row.size());
}

}  // namespace

Image colouriseLevin(ConstImageView query, ConstImageView strokes, int nthreads) {
    if (query.channels < 4 || strokes.channels < 4)
        throw InputError("colourisation: the query and the strokes need alpha");
    if (query.width != strokes.width || query.height != strokes.height)
        throw InputError("colourisation: the strokes differ in size from the query");
    const int w = query.width, h = query.height, n = w * h;
    Image out = Image::copyOf(query);
    Image qrgb(w, h, 3), srgb(w, h, 3), qlab(w, h, 3), slab(w, h, 3);
    bool anyStroke = false;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 3; ++c)
                qrgb.at(x, y, c) = query.pixel(x, y)[c], srgb.at(x, y, c) = strokes.pixel(x, y)[c];
            anyStroke = anyStroke || strokes.pixel(x, y)[3] >= 0.5f;
        }
    if (!anyStroke) return out;
    linearRgbToLabImage(qrgb.view(), qlab.view(), nthreads);
    linearRgbToLabImage(srgb.view(), slab.view(), nthreads);
    std::vector<double> Y(static_cast<size_t>(n));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double L = qlab.at(x, y, 0);
            Y[size_t(y) * w + x] = std::isfinite(L) ? L / 100.0 : 0.0;
        }
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(size_t(n) * 9);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
    std::vector<std::pair<int, double>> row;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int i = y * w + x;
            entries.emplace_back(i, i, 1.0);
            if (strokes.pixel(x, y)[3] >= 0.5f) {
                for (int c = 0; c < 2; ++c) {
                    const double v = slab.at(x, y, 1 + c);
                    rhs(i, c) = std::isfinite(v) ? v : 0.0;
                }
                continue;
            }
            affinityRow(Y, w, h, x, y, row);
            for (const auto& [j, weight] : row) entries.emplace_back(i, j, -weight);
        }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success)
        throw InputError("colourisation: the sparse system could not be factorised");
    const Eigen::MatrixXd ab = lu.solve(rhs);
    Image lab = qlab, rgb(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 2; ++c) {
                const double v = ab(y * w + x, c);
                if (std::isfinite(v)) lab.at(x, y, 1 + c) = float(v);
            }
    labToLinearRgbImage(lab.view(), rgb.view(), nthreads);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (query.pixel(x, y)[3] == 0) continue;  // outside the instance: untouched
            for (int c = 0; c < 3; ++c) {
                const float v = rgb.at(x, y, c);
                out.at(x, y, c) = std::isfinite(v) ? std::max(v, 0.0f) : query.pixel(x, y)[c];
            }
        }
    return out;
}

}  // namespace appear
