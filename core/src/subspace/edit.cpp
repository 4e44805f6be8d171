#include <appear/subspace/edit.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Dense>

#include <appear/image/sample.h>
#include <appear/subspace/canvas.h>
#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

void EditParams::validate() const {
    auto ok = [](double v) { return std::isfinite(v) && v >= 0; };
    if (!ok(prior)) throw InputError("edit: the prior weight μ must be finite and >= 0");
    if (!ok(strokeWeight) || strokeWeight == 0)
        throw InputError("edit: the stroke weight must be finite and > 0");
    if (!ok(falloff) || falloff == 0 || falloff > 1)
        throw InputError("edit: the move fall-off must be in (0, 1] of the canvas");
    if (!ok(moveFloor) || moveFloor > 1) throw InputError("edit: the move floor must be in [0, 1]");
    if (!ok(shapeWeight)) throw InputError("edit: the shape weight must be finite and >= 0");
    if (!ok(editRadius))
        throw InputError("edit: the edit radius must be finite and >= 0 (0: no bound)");
}

std::string EditParams::toString() const {
    std::ostringstream s;
    s << "mu=" << prior << " stroke_weight=" << strokeWeight << " colourise=" << colourise
      << " falloff=" << falloff << " floor=" << moveFloor << " shape_weight=" << shapeWeight
      << " edit_radius=" << editRadius << " keep_residual=" << keepResidual
      << " honour_constraints=" << honourConstraints << " validate_change=" << validateChange;
    return s.str();
}

namespace {

// Normalises w[begin, end) to sum to 1 (left at zero when it sums to zero).
void normalise(std::vector<float>& w, size_t begin, size_t end) {
    double sum = 0;
    for (size_t i = begin; i < end; ++i) sum += w[i];
    if (!(sum > 0)) return;
    for (size_t i = begin; i < end; ++i) w[i] = float(w[i] / sum);
}

}  // namespace

PreparedQuery prepareQuery(const Subspace& s, const Image& query, const Flow& toQuery,
                           int nthreads) {
    const int N = s.canvasSize;
    APPEAR_CHECK_EQ(query.width(), N);  // an RGBA canvas of the subspace's size
    APPEAR_CHECK_EQ(query.height(), N);
    APPEAR_CHECK_EQ(query.channels(), 4);
    APPEAR_CHECK_EQ(toQuery.width(), N);  // the query's alignment lies on the canvas
    APPEAR_CHECK_EQ(toQuery.height(), N);
    PreparedQuery q;
    q.vector = imageVector(query, toQuery, s.resolution, &q.alpha, nthreads);
    q.toQuery = toQuery;
    q.fromQuery = invertFlow(toQuery, 30, nthreads);
    return q;
}

EditTarget editTarget(const Subspace& s, const Image& query, const Flow& toQuery,
                      const Image& strokes, const std::vector<PointMove>& moves,
                      const EditParams& params, int nthreads) {
    params.validate();
    return editTarget(s, prepareQuery(s, query, toQuery, nthreads), strokes, moves, params,
                      nthreads);
}

EditTarget editTarget(const Subspace& s, const PreparedQuery& query, const Image& strokes,
                      const std::vector<PointMove>& moves, const EditParams& params, int nthreads) {
    params.validate();
    const int N = s.canvasSize, r = s.resolution, n = s.pixels();
    APPEAR_CHECK_EQ(query.vector.size(), size_t(s.dimension()));  // prepared for this subspace
    APPEAR_CHECK_EQ(query.alpha.size(), size_t(n));
    if (!strokes.empty()) {  // strokes are warped onto the canvas before they get here
        APPEAR_CHECK_EQ(strokes.width(), N);
        APPEAR_CHECK_EQ(strokes.height(), N);
        APPEAR_CHECK_EQ(strokes.channels(), 4);
    }
    for (const PointMove& m : moves)
        for (double v : {m.fromX, m.fromY, m.toX, m.toY})
            if (!std::isfinite(v)) throw InputError("edit: a move has a non-finite coordinate");
    EditTarget t;
    const std::vector<float>& alpha = query.alpha;
    t.vector = query.vector;
    t.weight.assign(size_t(s.dimension()), 0.0f);
    // Colour: 1 inside the alpha; strokes paint their colour in at strokeWeight.
    std::vector<float> strokeAlpha(size_t(n), 0.0f);
    std::vector<float> strokeVector;
    if (!strokes.empty())
        strokeVector = imageVector(strokes, query.toQuery, r, &strokeAlpha, nthreads);
    for (int i = 0; i < n; ++i) {
        const float a = alpha[size_t(i)], sa = strokeAlpha[size_t(i)];
        float w = params.colourise ? 0.0f : a;
        if (sa > 0) {
            for (int c = 0; c < 3; ++c) {
                float& v = t.vector[size_t(3 * i + c)];
                v = (1 - sa) * v + sa * strokeVector[size_t(3 * i + c)];
            }
            w = float(std::max(double(w), params.strokeWeight * sa));
        }
        for (int c = 0; c < 3; ++c) t.weight[size_t(3 * i + c)] = w;
    }
    // Where the query is transparent its colour is unknown: the mean's, at zero weight.
    for (int i = 0; i < n; ++i)
        if (alpha[size_t(i)] <= 0 && strokeAlpha[size_t(i)] <= 0)
            for (int c = 0; c < 3; ++c) t.vector[size_t(3 * i + c)] = s.mean[size_t(3 * i + c)];
    // Deformation: each move's source found on the reference grid (through the inverse of the
    // alignment), its wanted displacement written there, weights falling off around it.
    const size_t def = size_t(3 * n);
    for (int i = 0; i < n; ++i)
        t.weight[def + size_t(2 * i)] = t.weight[def + size_t(2 * i + 1)] = float(params.moveFloor);
    if (!moves.empty()) {
        const Flow& inverse = query.fromQuery;
        const double cell = double(N) / r;        // canvas pixels per subspace sample
        const double sigma = params.falloff * r;  // in samples
        for (const PointMove& m : moves) {
            float g[2];
            sampleBilinear(inverse.field.view(), m.fromX, m.fromY, g);
            const double rx = m.fromX + g[0],
                         ry = m.fromY + g[1];  // the reference point that lands on `from`
            // Where it lies between the samples (centres at integers); constraints outside the
            // canvas clamp to its edge.
            const double px = std::clamp(rx / cell - 0.5, 0.0, r - 1.0),
                         py = std::clamp(ry / cell - 0.5, 0.0, r - 1.0);
            // The point should move by to − from: the neighbourhood's deformation by the same
            // offset (canvas units), weighted by the fall-off around the point itself.
            const double offX = (m.toX - m.fromX) / N, offY = (m.toY - m.fromY) / N;
            for (int y = 0; y < r; ++y)
                for (int x = 0; x < r; ++x) {
                    const double dd = (x - px) * (x - px) + (y - py) * (y - py);
                    const double w = std::exp(-dd / (2 * sigma * sigma));
                    const size_t k = def + size_t(2 * (y * r + x));
                    t.vector[k] += float(w * offX), t.vector[k + 1] += float(w * offY);
                    t.weight[k] = std::max(t.weight[k], float(w)),
                    t.weight[k + 1] = std::max(t.weight[k + 1], float(w));
                }
        }
    }
    normalise(t.weight, 0, def), normalise(t.weight, def, t.weight.size());
    // Without moves the query's own shape weighs only shapeWeight against its colour: colour
    // strokes may then change the shape as the class's correlations say (Fig. 6.16).
    if (moves.empty())
        for (size_t i = def; i < t.weight.size(); ++i) t.weight[i] *= float(params.shapeWeight);
    return t;
}

std::vector<PointMove> movesOnCanvas(const std::vector<PointMove>& moves, int width, int height,
                                     int canvasSize) {
    const CanvasRegion r = canvasRegion(width, height, canvasSize);
    const double k = double(r.width) / std::max(width, 1);
    std::vector<PointMove> out;
    for (const PointMove& m : moves)
        out.push_back({r.x + m.fromX * k, r.y + m.fromY * k, r.x + m.toX * k, r.y + m.toY * k});
    return out;
}

std::vector<float> solveEdit(const Subspace& s, const EditTarget& t, const EditParams& params,
                             const std::vector<float>* centre) {
    params.validate();
    const size_t d = size_t(s.dimension());
    APPEAR_CHECK_EQ(t.vector.size(), d);  // a target built for this subspace
    APPEAR_CHECK_EQ(t.weight.size(), d);
    const int m = s.size();
    std::vector<float> x(size_t(m), 0.0f);
    if (m == 0) return x;
    const size_t split = size_t(3 * s.pixels());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
    // Σ_i k_i b_ji b_li and Σ_i k_i b_ji W(v − mean)_i, in double.
    for (size_t i = 0; i < d; ++i) {
        const double k = t.weight[i];
        if (k == 0) continue;
        const double w = i < split ? s.colourWeight : 1.0 - s.colourWeight;
        const double target = w * (double(t.vector[i]) - s.mean[i]);
        for (int j = 0; j < m; ++j) {
            const double bj = k * s.basis[size_t(j)][i];
            rhs(j) += bj * target;
            for (int l = j; l < m; ++l) A(j, l) += bj * s.basis[size_t(l)][i];
        }
    }
    for (int j = 0; j < m; ++j)
        for (int l = 0; l < j; ++l) A(j, l) = A(l, j);
    Eigen::VectorXd inverseVariance(m);
    for (int j = 0; j < m; ++j)
        inverseVariance(j) = 1.0 / std::max(s.eigenvalues[size_t(j)], 1e-300);
    for (int j = 0; j < m; ++j) A(j, j) += params.prior * inverseVariance(j);
    Eigen::VectorXd sol = A.completeOrthogonalDecomposition().solve(rhs);
    for (int j = 0; j < m; ++j)
        if (!std::isfinite(sol(j))) sol(j) = 0;
    // The edit's reach: x within params.editRadius (Mahalanobis, in σ) of the centre, the query's
    // own projection. A solve beyond it is drawn back along the line to the centre onto the
    // boundary (an empty edit, x = centre, is left exactly as it is).
    if (centre != nullptr && params.editRadius > 0) {
        Eigen::VectorXd c = Eigen::VectorXd::Zero(m);
        for (int j = 0; j < m && j < int(centre->size()); ++j) c(j) = (*centre)[size_t(j)];
        const double distance =
            std::sqrt(((sol - c).array().square() * inverseVariance.array()).sum());
        if (distance > params.editRadius) sol = c + (sol - c) * (params.editRadius / distance);
    }
    for (int j = 0; j < m; ++j) x[size_t(j)] = float(sol(j));
    return x;
}

std::vector<float> editedVector(const Subspace& s, const PreparedQuery& query,
                                const std::vector<float>& edited, const std::vector<float>& own) {
    APPEAR_CHECK_EQ(query.vector.size(), size_t(s.dimension()));
    APPEAR_CHECK_EQ(edited.size(), query.vector.size());
    APPEAR_CHECK_EQ(own.size(), query.vector.size());
    std::vector<float> v(edited.size());
    const size_t n = size_t(s.pixels()), colourEnd = 3 * n;
    for (size_t i = 0; i < v.size(); ++i) {
        const bool unknown = i < colourEnd && !(query.alpha[i / 3] > 0);
        v[i] = unknown ? edited[i] : query.vector[i] + (edited[i] - own[i]);
    }
    return v;
}

}  // namespace appear
