#include <appear/subspace/subspace.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include <appear/image/resize.h>
#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

void SubspaceParams::validate() const {
    if (resolution < 2 || resolution > 256)
        throw InputError("subspace: the resolution must be in [2, 256]");
    if (!(std::isfinite(colourWeight) && colourWeight >= 0 && colourWeight <= 1))
        throw InputError("subspace: the colour weight must be in [0, 1]");
    if (basisVectors < 0 || basisVectors > 1000)
        throw InputError("subspace: the number of basis vectors must be in [0, 1000]");
}

std::string SubspaceParams::toString() const {
    std::ostringstream s;
    s << "resolution=" << resolution << " alpha=" << colourWeight << " m=" << basisVectors;
    return s.str();
}

void Subspace::validate() const {
    const size_t d = size_t(dimension());
    auto finite = [](const std::vector<float>& v) {
        return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
    };
    if (resolution < 2 || mean.size() != d || !finite(mean))
        throw InputError("subspace: the mean does not match the resolution or is not finite");
    if (eigenvalues.size() != basis.size())
        throw InputError("subspace: one eigenvalue per basis vector is needed");
    for (size_t j = 0; j < basis.size(); ++j) {
        if (basis[j].size() != d || !finite(basis[j]))
            throw InputError("subspace: basis vector " + std::to_string(j) + " is malformed");
        if (!(std::isfinite(eigenvalues[j]) && eigenvalues[j] >= 0))
            throw InputError("subspace: eigenvalue " + std::to_string(j) +
                             " is negative or not finite");
    }
    if (!(colourWeight >= 0 && colourWeight <= 1))
        throw InputError("subspace: the colour weight is outside [0, 1]");
}

namespace {

double blockWeight(const Subspace& s, size_t i) {
    return i < size_t(3 * s.pixels()) ? s.colourWeight : 1.0 - s.colourWeight;
}

}  // namespace

std::vector<float> imageVector(const Image& canvas, const Flow& backward, int resolution,
                               std::vector<float>* alpha, int nthreads) {
    APPEAR_CHECK_GE(canvas.channels(), 4);  // canvases are RGBA by construction
    const Image aligned = warpByFlow(canvas.view(), backward, nthreads);
    // Premultiplied before the area average, so that transparent colours do not bleed in.
    Image pre(aligned.width(), aligned.height(), 4);
    for (int64_t i = 0; i < aligned.pixelCount(); ++i) {
        const float* p = aligned.data() + 4 * i;
        float* o = pre.data() + 4 * i;
        for (int c = 0; c < 3; ++c) o[c] = p[c] * p[3];
        o[3] = p[3];
    }
    const Image small = resize(pre.view(), resolution, resolution, nthreads);
    const Flow flow = resizeFlow(backward, resolution, resolution, nthreads);
    const int n = resolution * resolution;
    std::vector<float> v(size_t(5 * n));
    if (alpha) alpha->assign(size_t(n), 0.0f);
    // The flow was resized to the subspace grid (displacements in its pixels): one canvas is
    // `resolution` of them.
    const float side = float(resolution);
    for (int i = 0; i < n; ++i) {
        const float* p = small.data() + 4 * i;
        const float a = std::clamp(p[3], 0.0f, 1.0f);
        for (int c = 0; c < 3; ++c) v[size_t(3 * i + c)] = a > 1e-6f ? p[c] / a : 0.0f;
        if (alpha) (*alpha)[size_t(i)] = a;
        v[size_t(3 * n + 2 * i)] = flow.field.data()[2 * i] / side;
        v[size_t(3 * n + 2 * i + 1)] = flow.field.data()[2 * i + 1] / side;
    }
    return v;
}

Subspace buildSubspace(const std::vector<Image>& canvases, const CollectionAlignment& al,
                       const SubspaceParams& params, const float background[3], int nthreads) {
    params.validate();
    APPEAR_CHECK(!canvases.empty());
    APPEAR_CHECK_EQ(canvases.size(), al.backward.size());  // one canvas per aligned image
    APPEAR_CHECK_EQ(canvases.size(), al.kept.size());
    const int side = canvases[0].width();
    for (const Image& c : canvases) {  // square RGBA canvases of one size
        APPEAR_CHECK_EQ(c.width(), side);
        APPEAR_CHECK_EQ(c.height(), side);
        APPEAR_CHECK_GE(c.channels(), 4);
    }
    Subspace s;
    s.resolution = params.resolution, s.colourWeight = params.colourWeight, s.canvasSize = side;
    std::copy(background, background + 3, s.background);
    s.reference = canvases[size_t(al.graph.reference)];
    const int n = s.pixels();
    const size_t d = size_t(s.dimension());
    std::vector<std::vector<float>> vectors, alphas;
    for (size_t i = 0; i < canvases.size(); ++i) {
        if (!al.kept[i]) continue;
        std::vector<float> a;
        vectors.push_back(
            imageVector(canvases[i], al.backward[i], params.resolution, &a, nthreads));
        alphas.push_back(std::move(a));
    }
    // One image spans no direction: its subspace would have no basis and claim all variance.
    if (vectors.size() < 2)
        throw InputError("subspace: the alignment kept " + std::to_string(vectors.size()) + " of " +
                         std::to_string(canvases.size()) +
                         " images; a subspace needs at least 2 usable images of the class");
    const size_t N = vectors.size();
    // Transparent samples take the mean colour of the other images that are opaque there.
    for (int p = 0; p < n; ++p) {
        double sum[3] = {0, 0, 0}, wsum = 0;
        for (size_t k = 0; k < N; ++k) {
            const double a = alphas[k][size_t(p)];
            if (a <= 0) continue;
            for (int c = 0; c < 3; ++c) sum[c] += a * vectors[k][size_t(3 * p + c)];
            wsum += a;
        }
        for (size_t k = 0; k < N; ++k) {
            const double a = alphas[k][size_t(p)];
            if (a >= 1.0) continue;
            // Mean of the others, excluding this image's own partial contribution.
            const double others = wsum - std::max(a, 0.0);
            for (int c = 0; c < 3; ++c) {
                const double fill =
                    others > 1e-9
                        ? (sum[c] - std::max(a, 0.0) * vectors[k][size_t(3 * p + c)]) / others
                        : background[c];
                float& v = vectors[k][size_t(3 * p + c)];
                v = float(std::max(a, 0.0) * v + (1 - std::max(a, 0.0)) * fill);
            }
        }
    }
    // Mean, then the weighted, centred data and its Gram matrix (N x N: N is small, 5n is not).
    s.mean.assign(d, 0.0f);
    for (size_t i = 0; i < d; ++i) {
        double m = 0;
        for (const auto& v : vectors) m += v[i];
        s.mean[i] = float(m / double(N));
    }
    Eigen::MatrixXd X(static_cast<Eigen::Index>(N), static_cast<Eigen::Index>(d));
    for (size_t k = 0; k < N; ++k)
        for (size_t i = 0; i < d; ++i)
            X(Eigen::Index(k), Eigen::Index(i)) =
                blockWeight(s, i) * (double(vectors[k][i]) - s.mean[i]);
    const double denom = N > 1 ? double(N - 1) : 1.0;
    for (size_t i = 0; i < d; ++i) {
        const double v = X.col(Eigen::Index(i)).squaredNorm() / denom;
        s.totalVariance += v;
        (i < size_t(3 * n) ? s.colourVariance : s.deformationVariance) += v;
    }
    const int m = std::min<int>(params.basisVectors, int(N) - 1);
    if (m > 0) {
        const Eigen::MatrixXd G = X * X.transpose() / denom;
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(G);
        for (int j = 0; j < m; ++j) {
            const Eigen::Index col = Eigen::Index(N) - 1 - j;
            const double lambda = std::max(0.0, es.eigenvalues()(col));
            // Directions of (numerically) zero variance carry no information: stop there.
            if (!(lambda > 1e-12 * std::max(s.totalVariance, 1e-300))) break;
            Eigen::VectorXd b = X.transpose() * es.eigenvectors().col(col);
            const double norm = b.norm();
            if (!(norm > 0)) break;
            b /= norm;
            s.basis.emplace_back(d);
            for (size_t i = 0; i < d; ++i) s.basis.back()[i] = float(b(Eigen::Index(i)));
            s.eigenvalues.push_back(lambda);
        }
    }
    for (size_t k = 0; k < N; ++k) {
        std::vector<float> x(s.basis.size());
        for (size_t j = 0; j < s.basis.size(); ++j) {
            double dot = 0;
            for (size_t i = 0; i < d; ++i)
                dot += double(s.basis[j][i]) * X(Eigen::Index(k), Eigen::Index(i));
            x[j] = float(dot);
        }
        s.coordinates.push_back(std::move(x));
    }
    return s;
}

VarianceExplained varianceExplained(const Subspace& s, int m) {
    VarianceExplained v;
    const size_t split = size_t(3 * s.pixels());
    double all = 0, colour = 0, deformation = 0;
    for (int j = 0; j < std::min(m, s.size()); ++j) {
        double c = 0;
        for (size_t i = 0; i < split; ++i)
            c += double(s.basis[size_t(j)][i]) * s.basis[size_t(j)][i];
        all += s.eigenvalues[size_t(j)];
        colour += c * s.eigenvalues[size_t(j)], deformation += (1.0 - c) * s.eigenvalues[size_t(j)];
    }
    v.total = s.totalVariance > 0 ? all / s.totalVariance : 1.0;
    v.colour = s.colourVariance > 0 ? colour / s.colourVariance : 1.0;
    v.deformation = s.deformationVariance > 0 ? deformation / s.deformationVariance : 1.0;
    return v;
}

std::vector<float> reconstruct(const Subspace& s, const std::vector<float>& x) {
    std::vector<double> v(s.mean.begin(), s.mean.end());
    for (size_t j = 0; j < std::min(x.size(), s.basis.size()); ++j)
        for (size_t i = 0; i < v.size(); ++i) v[i] += double(x[j]) * s.basis[j][i];
    std::vector<float> out(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
        const double w = blockWeight(s, i);
        // v holds mean + W b x; undo W around the mean. A block of weight 0 has no basis part.
        out[i] = w > 0 ? float(s.mean[i] + (v[i] - s.mean[i]) / w) : s.mean[i];
    }
    return out;
}

}  // namespace appear
