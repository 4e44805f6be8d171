#include <appear/image/grab_cut.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <appear/image/gaussian_mixture.h>
#include <appear/image/grid_cut.h>
#include <appear/util/error.h>

namespace appear {

void GrabCutParams::validate() const {
    if (components < 1 || components > 32)
        throw InputError("grabcut: components must be in [1, 32]");
    if (iterations < 1 || iterations > 100)
        throw InputError("grabcut: iterations must be in [1, 100]");
    if (!(smoothness >= 0 && smoothness <= 1e4))
        throw InputError("grabcut: smoothness must be in [0, 1e4]");
    if (!(regulariser > 0 && regulariser <= 1e4))
        throw InputError("grabcut: regulariser must be in (0, 1e4]");
}

std::string GrabCutParams::toString() const {
    std::ostringstream os;
    os << "grabcut(K=" << components << ", " << iterations << " rounds, gamma=" << smoothness
       << ")";
    return os.str();
}

namespace {

bool isForeground(Trimap t) {
    return t == Trimap::Foreground || t == Trimap::ProbablyForeground;
}

// The contrast-sensitive weights gamma exp(-beta |z_i - z_j|^2) / distance with the paper's
// beta = 1 / (2 <|z_i - z_j|^2>) over all neighbouring pairs: edges across strong colour
// changes are cheap to cut.
GridCutWeights smoothness(int w, int h, const std::vector<Vec3d>& z, double gamma) {
    GridCutWeights p;
    p.width = w, p.height = h;
    auto diff = [&](size_t a, size_t b) {
        double s = 0;
        for (int c = 0; c < 3; ++c)
            s += (z[a][size_t(c)] - z[b][size_t(c)]) * (z[a][size_t(c)] - z[b][size_t(c)]);
        return s;
    };
    const int dx[4] = {1, 0, 1, -1}, dy[4] = {0, 1, 1, 1};
    std::vector<double>* weights[4] = {&p.right, &p.down, &p.downRight, &p.downLeft};
    double sum = 0;
    int64_t pairs = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int d = 0; d < 4; ++d) {
                const int xx = x + dx[d], yy = y + dy[d];
                if (xx < 0 || xx >= w || yy >= h) continue;
                sum += diff(size_t(y) * size_t(w) + size_t(x), size_t(yy) * size_t(w) + size_t(xx));
                ++pairs;
            }
    // A flat image has no contrast to be sensitive to: every edge then weighs gamma.
    const double beta = sum > 0 ? double(pairs) / (2 * sum) : 0;
    for (int d = 0; d < 4; ++d) weights[d]->assign(size_t(w) * size_t(h), 0.0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int d = 0; d < 4; ++d) {
                const int xx = x + dx[d], yy = y + dy[d];
                if (xx < 0 || xx >= w || yy >= h) continue;
                const size_t i = size_t(y) * size_t(w) + size_t(x);
                const double distance = (dx[d] != 0 && dy[d] != 0) ? std::sqrt(2.0) : 1.0;
                (*weights[d])[i] = gamma *
                                   std::exp(-beta * diff(i, size_t(yy) * size_t(w) + size_t(xx))) /
                                   distance;
            }
    return p;
}

}  // namespace

std::vector<uint8_t> grabCut(ConstImageView colour, const std::vector<Trimap>& trimap,
                             const GrabCutParams& params) {
    params.validate();
    if (colour.channels < 3) throw InputError("grabcut: the image needs 3 colour channels");
    const int w = colour.width, h = colour.height;
    const size_t n = size_t(w) * size_t(h);
    if (trimap.size() != n) throw InputError("grabcut: the trimap differs in size from the image");
    std::vector<uint8_t> label(n);
    for (size_t i = 0; i < n; ++i) label[i] = isForeground(trimap[i]) ? 1 : 0;
    std::vector<Vec3d> z(n);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* px = colour.pixel(x, y);
            for (int c = 0; c < 3; ++c) {
                if (!std::isfinite(px[c]))
                    throw InputError("grabcut: the image has a non-finite value");
                z[size_t(y) * size_t(w) + size_t(x)][size_t(c)] = px[c];
            }
        }
    GridCut cut(smoothness(w, h, z, params.smoothness));
    const double hard = cut.hardCost();
    std::vector<double> costForeground(n), costBackground(n);
    // k-means starts each model; every later round assigns each pixel to the most likely
    // component of its current label's model and re-estimates the components (the paper's
    // steps 1 and 2).
    std::vector<GaussianMixture3> models;
    for (int round = 0; round < params.iterations; ++round) {
        std::vector<Vec3d> points[2];
        for (size_t i = 0; i < n; ++i) points[label[i]].push_back(z[i]);
        if (points[0].empty() || points[1].empty()) return label;
        for (int l = 0; l < 2; ++l) {
            if (round == 0) {
                models.push_back(GaussianMixture3::fit(
                    points[l], params.components, params.seed + uint64_t(l), params.regulariser));
                continue;
            }
            std::vector<int> assignment(points[l].size());
            for (size_t i = 0; i < points[l].size(); ++i)
                assignment[i] = models[size_t(l)].mostLikely(points[l][i]);
            models[size_t(l)].refit(points[l], assignment);
        }
        for (size_t i = 0; i < n; ++i) {
            switch (trimap[i]) {
                case Trimap::Background:
                    costForeground[i] = hard, costBackground[i] = 0;
                    break;
                case Trimap::Foreground:
                    costForeground[i] = 0, costBackground[i] = hard;
                    break;
                default:
                    costForeground[i] = models[1].negLogDensity(z[i]);
                    costBackground[i] = models[0].negLogDensity(z[i]);
            }
        }
        // -log densities can be negative (a peaked model): only their difference matters, so
        // each pixel's pair is shifted to a minimum of zero, and clamped to the hard cost (a
        // colour both models rule out must not overflow the flow's sums).
        for (size_t i = 0; i < n; ++i) {
            const double low = std::min(costForeground[i], costBackground[i]);
            costForeground[i] = std::min(costForeground[i] - low, hard);
            costBackground[i] = std::min(costBackground[i] - low, hard);
        }
        std::vector<uint8_t> next = cut.solve(costForeground, costBackground);
        if (next == label) break;
        label = std::move(next);
    }
    return label;
}

}  // namespace appear
