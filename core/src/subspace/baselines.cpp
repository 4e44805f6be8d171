#include <appear/subspace/baselines.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include <appear/color/convert_image.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

namespace {

using C = std::complex<double>;

void requireFinite(const std::vector<PointMove>& moves) {
    for (const PointMove& m : moves)
        for (double v : {m.fromX, m.fromY, m.toX, m.toY})
            if (!std::isfinite(v))
                throw InputError("rigid MLS: a move has a non-finite coordinate");
}

// Backward: from the output (the moves' targets p) to the source (their origins q), at v.
// `extent`: the image's longer side, the scale of the rotation's noise threshold.
C rigidMlsMap(const std::vector<C>& p, const std::vector<C>& q, C v, double extent) {
    for (size_t i = 0; i < p.size(); ++i)
        if (std::norm(p[i] - v) < 1e-12) return q[i];
    double W = 0;
    C ps, qs;
    std::vector<double> w(p.size());
    for (size_t i = 0; i < p.size(); ++i)
        w[i] = 1.0 / std::norm(p[i] - v), W += w[i], ps += w[i] * p[i], qs += w[i] * q[i];
    ps /= W, qs /= W;
    C mu;
    for (size_t i = 0; i < p.size(); ++i) mu += w[i] * (q[i] - qs) * std::conj(p[i] - ps);
    // With one move (or moves that fix no rotation) μ is rounding noise, whose direction would
    // be a random rotation: below a threshold on the image's scale the map is a translation.
    const double r = std::abs(mu), scale = W * extent * extent;
    const C rotation = r > 1e-12 * scale ? mu / r : C(1, 0);
    return rotation * (v - ps) + qs;
}

void controlPoints(const std::vector<PointMove>& moves, std::vector<C>& p, std::vector<C>& q) {
    for (const PointMove& m : moves) p.emplace_back(m.toX, m.toY), q.emplace_back(m.fromX, m.fromY);
}

}  // namespace

Flow rigidMlsFlow(int width, int height, const std::vector<PointMove>& moves, int nthreads) {
    if (width < 1 || height < 1) throw InputError("rigid MLS: the image is empty");
    requireFinite(moves);
    Flow out(width, height);
    if (moves.empty()) return out;
    std::vector<C> p, q;
    controlPoints(moves, p, q);
    const double extent = std::max(width, height);
    parallelFor(
        0, height,
        [&](int64_t yy) {
            for (int x = 0; x < width; ++x) {
                const C v(x + 0.5, double(yy) + 0.5);
                const C mapped = rigidMlsMap(p, q, v, extent);
                out.set(x, int(yy), float(mapped.real() - v.real()),
                        float(mapped.imag() - v.imag()));
            }
        },
        nthreads, 4);
    return out;
}

std::array<double, 2> rigidMlsSource(int width, int height, const std::vector<PointMove>& moves,
                                     double x, double y) {
    requireFinite(moves);
    if (moves.empty()) return {x, y};
    std::vector<C> p, q;
    controlPoints(moves, p, q);
    const C mapped = rigidMlsMap(p, q, C(x, y), std::max(width, height));
    return {mapped.real(), mapped.imag()};
}

void StrokePropagationParams::validate() const {
    filter.validate();
    if (!(std::isfinite(keep) && keep >= 0))
        throw InputError("stroke propagation: λ must be finite and >= 0");
}

Image propagateStrokes(ConstImageView query, ConstImageView strokes,
                       const StrokePropagationParams& params, int nthreads) {
    params.validate();
    if (query.channels < 4 || strokes.channels < 4)
        throw InputError("stroke propagation: the query and the strokes need alpha");
    if (query.width != strokes.width || query.height != strokes.height)
        throw InputError("stroke propagation: the strokes differ in size from the query");
    const int w = query.width, h = query.height;
    Image qrgb(w, h, 3), srgb(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                qrgb.at(x, y, c) = query.pixel(x, y)[c], srgb.at(x, y, c) = strokes.pixel(x, y)[c];
    Image qlab(w, h, 3), slab(w, h, 3), guide(w, h, 3);
    linearRgbToLabImage(qrgb.view(), qlab.view(), nthreads),
        linearRgbToLabImage(srgb.view(), slab.view(), nthreads);
    srgbEncodeImage(qrgb.view(), guide.view(), nthreads);
    Image spread(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float m = std::clamp(strokes.pixel(x, y)[3], 0.0f, 1.0f);
            spread.at(x, y, 0) = m * slab.at(x, y, 1), spread.at(x, y, 1) = m * slab.at(x, y, 2),
                            spread.at(x, y, 2) = m;
        }
    const Image nc = domainTransformFilter(spread.view(), guide.view(), params.filter, nthreads);
    Image lab = qlab;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* n = nc.pixel(x, y);
            const double den = double(n[2]) + params.keep;
            if (!(den > 1e-12)) continue;  // no stroke anywhere and λ = 0: the query's colour
            for (int c = 0; c < 2; ++c)
                lab.at(x, y, 1 + c) = float((n[c] + params.keep * qlab.at(x, y, 1 + c)) / den);
        }
    Image rgb(w, h, 3);
    labToLinearRgbImage(lab.view(), rgb.view(), nthreads);
    Image out(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool outside = query.pixel(x, y)[3] == 0;  // untouched, bit for bit
            for (int c = 0; c < 3; ++c) {
                const float v = rgb.at(x, y, c);
                out.at(x, y, c) =
                    std::isfinite(v) && !outside ? std::max(v, 0.0f) : query.pixel(x, y)[c];
            }
            out.at(x, y, 3) = query.pixel(x, y)[3];
        }
    return out;
}

Image commonApproachEdit(ConstImageView instance, const Image& strokes,
                         const std::vector<PointMove>& moves, int nthreads) {
    Image out = asRgba(instance);
    if (!strokes.empty())
        out = propagateStrokes(out.view(), strokes.view(), StrokePropagationParams{}, nthreads);
    if (!moves.empty())
        out = warpRgbaByFlow(out.view(), rigidMlsFlow(out.width(), out.height(), moves, nthreads),
                             nthreads);
    return out;
}

}  // namespace appear
