#include <appear/subspace/alignment_ground_truth.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <appear/color/convert_image.h>
#include <appear/subspace/canvas.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

namespace appear {

void SyntheticCollectionParams::validate() const {
    if (images < 1 || images > 1000)
        throw InputError("synthetic collection: images must be in [1, 1000]");
    auto ok = [](double v, double hi) { return std::isfinite(v) && v >= 0 && v <= hi; };
    if (!ok(deformation, 0.5) || !ok(jitter, 0.2))
        throw InputError("synthetic collection: deformations must be in [0, 0.5] of the canvas");
    if (!ok(hueTurn, 6.3))
        throw InputError("synthetic collection: the hue turn must be in [0, 2 pi]");
    if (!ok(lightnessScale, 1.0))
        throw InputError("synthetic collection: the lightness scale must be in [0, 1]");
}

namespace {

// A smooth random field of at most `amplitude` pixels: three low-frequency sinusoids per axis.
Flow smoothField(int w, int h, double amplitude, Rng& rng) {
    double px[3][4], py[3][4];
    for (auto* set : {&px, &py})
        for (auto& t : *set)
            t[0] = rng.uniformDouble() * 1.2, t[1] = rng.uniformDouble() * 1.2,
            t[2] = rng.uniformDouble() * 6.2831853, t[3] = 2 * rng.uniformDouble() - 1;
    Flow f(w, h);
    const double side = std::max(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double X = (x + 0.5) / side * 6.2831853, Y = (y + 0.5) / side * 6.2831853;
            double dx = 0, dy = 0;
            for (auto& t : px) dx += t[3] * std::sin(t[0] * X + t[1] * Y + t[2]);
            for (auto& t : py) dy += t[3] * std::sin(t[0] * X + t[1] * Y + t[2]);
            f.set(x, y, float(amplitude * dx / 3), float(amplitude * dy / 3));
        }
    return f;
}

}  // namespace

SyntheticCollection makeSyntheticCollection(ConstImageView base,
                                            const SyntheticCollectionParams& params, int nthreads) {
    params.validate();
    if (base.channels < 4 || base.empty())
        throw InputError("synthetic collection: the base must be a 4-channel canvas");
    const int w = base.width, h = base.height;
    const double side = std::max(w, h);
    Rng rng(params.seed);
    const Flow A = smoothField(w, h, params.deformation * side, rng);
    const Image baseLab = canvasLab(base, CanvasParams{w}, nthreads);
    // The alpha channel alone, to find each image's object.
    Image alpha(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) alpha.at(x, y, 0) = base.pixel(x, y)[3];
    SyntheticCollection out;
    for (int k = 0; k < params.images; ++k) {
        const double uk = params.images > 1 ? double(k) / (params.images - 1) - 0.5 : 0.0;
        Flow d = smoothField(w, h, params.jitter * side, rng);
        for (int64_t i = 0; i < d.field.pixelCount(); ++i)
            for (int c = 0; c < 2; ++c)
                d.field.data()[2 * i + c] += float(uk) * A.field.data()[2 * i + c];
        Image lab = warpByFlow(baseLab.view(), d, nthreads);
        const Image a = warpByFlow(alpha.view(), d, nthreads);
        const double theta = uk * params.hueTurn, scale = 1.0 + uk * params.lightnessScale;
        const double co = std::cos(theta), si = std::sin(theta);
        std::vector<uint8_t> object(size_t(w) * size_t(h));
        for (int64_t i = 0; i < lab.pixelCount(); ++i) {
            float* p = lab.data() + 3 * i;
            const double A0 = p[1], B0 = p[2];
            p[0] = float(std::clamp(50.0 + (p[0] - 50.0) * scale, 0.0, 100.0));
            p[1] = float(co * A0 - si * B0), p[2] = float(si * A0 + co * B0);
            object[size_t(i)] = a.data()[i] > 0.5f;
        }
        out.labs.push_back(std::move(lab)), out.deformation.push_back(std::move(d)),
            out.object.push_back(std::move(object));
    }
    return out;
}

Image memberCanvas(const SyntheticCollection& c, int k, int nthreads) {
    if (k < 0 || size_t(k) >= c.labs.size())
        throw InputError("synthetic collection: no member " + std::to_string(k));
    const Image& lab = c.labs[size_t(k)];
    Image rgb(lab.width(), lab.height(), 3);
    labToLinearRgbImage(lab.view(), rgb.view(), nthreads);
    return asRgba(rgb.view());
}

Flow trueFlow(const Flow& from, const Flow& to, int nthreads) {
    if (from.width() != to.width() || from.height() != to.height())
        throw InputError("true flow: the deformations differ in size");
    // y with y + D_to(y) = x + D_from(x): the inverse of D_to, at the base point x + D_from(x).
    return composeFlows(from, invertFlow(to, 30, nthreads), nthreads);
}

AlignmentScore scoreAlignment(const CollectionAlignment& al, const SyntheticCollection& truth,
                              double successPixels, int nthreads) {
    const size_t n = truth.labs.size();
    if (al.backward.size() != n)
        throw InputError("alignment score: the alignment and the collection differ in size");
    const int ref = al.graph.reference;
    AlignmentScore s;
    s.endPointError.assign(n, std::numeric_limits<double>::quiet_NaN());
    std::vector<double> values;
    for (size_t i = 0; i < n; ++i) {
        if (int(i) == ref) continue;
        const Flow t = trueFlow(truth.deformation[size_t(ref)], truth.deformation[i], nthreads);
        s.endPointError[i] = meanEndPointError(al.backward[i], t, truth.object[size_t(ref)]);
        values.push_back(s.endPointError[i]);
    }
    if (values.empty()) return s;
    double sum = 0;
    int ok = 0;
    for (double v : values) sum += v, ok += v < successPixels;
    s.mean = sum / double(values.size());
    s.successRate = double(ok) / double(values.size());
    std::sort(values.begin(), values.end());
    const size_t m = values.size();
    s.median = m % 2 ? values[m / 2] : 0.5 * (values[m / 2 - 1] + values[m / 2]);
    return s;
}

}  // namespace appear
