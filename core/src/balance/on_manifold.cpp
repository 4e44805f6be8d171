#include <appear/balance/on_manifold.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <appear/balance/baselines.h>
#include <appear/color/angular_error.h>
#include <appear/color/lab.h>
#include <appear/manifold/projection.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/rng.h>

namespace appear {

void OnManifoldParams::validate() const {
    if (tableSize < 5 || tableSize > 129)
        throw InputError("on-manifold white balance: the table size must be in [5, 129]");
    if (samples < 1 || coarseSamples < 1)
        throw InputError("on-manifold white balance: need at least one sample");
    if (!(chromaRange > 0 && chromaRange <= 4))
        throw InputError("on-manifold white balance: the chromaticity range must be in (0, 4]");
    if (!(chromaStep > 0 && chromaStep <= chromaRange))
        throw InputError("on-manifold white balance: bad chromaticity step");
    if (!(intensityStops >= 0 && intensityStops <= 4))
        throw InputError("on-manifold white balance: intensity stops must be in [0, 4]");
    if (intensitySteps < 1 || intensitySteps > 33)
        throw InputError("on-manifold white balance: intensity steps must be in [1, 33]");
    if (!(cap > 0)) throw InputError("on-manifold white balance: the distance cap must be > 0");
    if (!(clip > dark && dark >= 0))
        throw InputError("on-manifold white balance: need 0 <= dark < clip");
    if (!(achromatic >= 0 && achromatic < 1))
        throw InputError("on-manifold white balance: the achromatic tolerance must be in [0, 1)");
}

// The distance to the manifold over the shaper-encoded cube, trilinear, and the shaper as a
// float 1D table: the inner loop of the search is table lookups only.
struct OnManifoldClass::Table {
    OnManifoldParams params;
    HdrShaper shaper;
    int n = 0;
    std::vector<float> grid;  // n^3, red fastest
    std::unique_ptr<ShaperTable> encode;

    float lookup(const float c[3]) const {
        float u[3];
        for (int k = 0; k < 3; ++k) u[k] = (*encode)(c[k]) * float(n - 1);
        int i0[3];
        float f[3];
        for (int k = 0; k < 3; ++k) {
            int i = int(u[k]);
            if (i > n - 2) i = n - 2;
            i0[k] = i, f[k] = u[k] - float(i);
        }
        const size_t sx = 1, sy = size_t(n), sz = size_t(n) * size_t(n);
        const float* p = &grid[size_t(i0[2]) * sz + size_t(i0[1]) * sy + size_t(i0[0])];
        const float c00 = p[0] + f[0] * (p[sx] - p[0]), c10 = p[sy] + f[0] * (p[sy + sx] - p[sy]);
        const float c01 = p[sz] + f[0] * (p[sz + sx] - p[sz]),
                    c11 = p[sz + sy] + f[0] * (p[sz + sy + sx] - p[sz + sy]);
        const float c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
        return c0 + f[2] * (c1 - c0);
    }
};

OnManifoldClass::OnManifoldClass(const Manifold& manifold, const OnManifoldParams& params,
                                 int nthreads)
    : m_table(std::make_unique<Table>()) {
    params.validate();
    Table& t = *m_table;
    t.params = params;
    // Divided by a dim illuminant guess, class colours can exceed 1: 3 stops of headroom.
    t.shaper.stops = 3;
    t.shaper.sdrFraction = 0.8;
    t.n = params.tableSize;
    const ManifoldProjector projector(manifold);
    t.grid.resize(size_t(t.n) * size_t(t.n) * size_t(t.n));
    const double inv = 1.0 / double(t.n - 1);
    parallelFor(
        0, int64_t(t.grid.size()),
        [&](int64_t idx) {
            const size_t i = size_t(idx);
            const size_t r = i % size_t(t.n), g = (i / size_t(t.n)) % size_t(t.n),
                         b = i / (size_t(t.n) * size_t(t.n));
            const Rgb c{t.shaper.decode(double(r) * inv), t.shaper.decode(double(g) * inv),
                        t.shaper.decode(double(b) * inv)};
            double d = 0;
            const Lab lab = linearRgbToLab(c);
            projector.softNearest(lab, 1.0, d);
            // Relative to lightness (as at L* = 50): dividing by a brighter illuminant darkens
            // every pixel toward black, where a class's shading lines meet, and would shrink plain
            // distances for any wrong chromaticity; relative ones do not.
            t.grid[i] = float(d * 50.0 / std::max(lab.L, 10.0));
        },
        nthreads, 64);
    t.encode = std::make_unique<ShaperTable>(t.shaper, false);
}

OnManifoldClass::~OnManifoldClass() = default;
OnManifoldClass::OnManifoldClass(OnManifoldClass&&) noexcept = default;
const OnManifoldParams& OnManifoldClass::params() const {
    return m_table->params;
}
float OnManifoldClass::distance(const float rgb[3]) const {
    return m_table->lookup(rgb);
}

namespace {

struct Sampled {
    const OnManifoldClass* cls;
    std::vector<float> px;  // 3 per sample
    int64_t usable = 0;
};

// A seeded uniform subsample (reservoir) of the usable class pixels.
Sampled sample(ConstImageView img, const ClassPixels& c, const OnManifoldParams& p, uint64_t seed) {
    Sampled s{c.manifold, {}, 0};
    Rng rng(seed);
    const size_t want = size_t(p.samples);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const size_t i = size_t(y) * size_t(img.width) + size_t(x);
            if (!c.mask.empty() && !c.mask[i]) continue;
            const float* q = img.pixel(x, y);
            if (!usableForIlluminant(q, p.clip, p.dark)) continue;
            ++s.usable;
            if (s.px.size() < 3 * want) {
                s.px.insert(s.px.end(),
                            {std::max(q[0], 0.0f), std::max(q[1], 0.0f), std::max(q[2], 0.0f)});
            } else {
                const uint64_t j =
                    rng.uniformInt(uint32_t(std::min<int64_t>(s.usable, int64_t(UINT32_MAX))));
                if (j < want) std::copy(q, q + 3, s.px.begin() + long(3 * j));
            }
        }
    return s;
}

// The illuminant of chromaticity (u, v) = (log r/g, log b/g) and intensity 2^k, at unit luminance
// for k = 0.
Rgb illuminantAt(double u, double v, double k) {
    const Rgb d = normaliseIlluminant({std::exp(u), 1.0, std::exp(v)});
    const double s = std::exp2(k);
    return {s * d.r, s * d.g, s * d.b};
}

double cost(const std::vector<Sampled>& classes, const Rgb& l, double cap, size_t limitPerClass) {
    const float g[3] = {float(1 / l.r), float(1 / l.g), float(1 / l.b)};
    const double cap2 = cap * cap;
    double sum = 0;
    size_t n = 0;
    for (const Sampled& s : classes) {
        const size_t count = std::min(s.px.size() / 3, limitPerClass);
        for (size_t i = 0; i < count; ++i) {
            const float c[3] = {s.px[3 * i] * g[0], s.px[3 * i + 1] * g[1], s.px[3 * i + 2] * g[2]};
            const double d = s.cls->distance(c);
            sum += std::min(d * d, cap2);
        }
        n += count;
    }
    return n ? sum / double(n) : 0.0;
}

// The share of sampled pixels within `tolerance` of grey (|log r/g| and |log b/g|); pixels with
// a zero channel are chromatic.
constexpr double kAchromaticShare = 0.95;
double achromaticShare(const std::vector<Sampled>& classes, double tolerance) {
    size_t grey = 0, all = 0;
    for (const Sampled& s : classes)
        for (size_t i = 0; i + 2 < s.px.size(); i += 3, ++all) {
            const double r = s.px[i], g = s.px[i + 1], b = s.px[i + 2];
            if (r > 0 && g > 0 && b > 0 && std::abs(std::log(r / g)) <= tolerance &&
                std::abs(std::log(b / g)) <= tolerance)
                ++grey;
        }
    return all ? double(grey) / double(all) : 0.0;
}

}  // namespace

OnManifoldEstimate estimateOnManifold(ConstImageView img, const std::vector<ClassPixels>& classes,
                                      int nthreads, const IlluminantPrior& prior) {
    if (img.channels < 3)
        throw InputError("on-manifold white balance: the image needs three colour channels");
    prior.validate();
    OnManifoldEstimate out;
    if (classes.empty()) {
        out.fallback = true, out.reason = "no class given";
        return out;
    }
    const OnManifoldParams& p = classes.front().manifold->params();
    std::vector<Sampled> sampled;
    for (size_t c = 0; c < classes.size(); ++c) {
        APPEAR_CHECK(classes[c].manifold != nullptr);
        if (!classes[c].mask.empty() &&
            classes[c].mask.size() != size_t(img.width) * size_t(img.height))
            throw InputError(
                "on-manifold white balance: a class mask's size does not match the image's");
        Sampled s = sample(img, classes[c], p, p.seed + 7919 * c);
        out.usedPixels += s.usable;
        if (!s.px.empty()) sampled.push_back(std::move(s));
    }
    if (sampled.empty()) {
        out.fallback = true,
        out.reason = "no usable class pixel (empty mask, or all saturated or black)";
        return out;
    }
    if (achromaticShare(sampled, p.achromatic) >= kAchromaticShare) {
        out.fallback = true,
        out.reason = "no colour evidence: the class pixels are achromatic (grey)";
        return out;
    }
    // The exhaustive coarse grid.
    const int nc = int(std::floor(p.chromaRange / p.chromaStep + 1e-9));
    const int side = 2 * nc + 1;
    const int ni = p.intensityStops > 0 ? p.intensitySteps : 1;
    const double kStep = ni > 1 ? 2 * p.intensityStops / double(ni - 1) : 0.0;
    struct Point {
        double u, v, k, c;
    };
    // Grid index -> chromaticity (u fastest, then v) and intensity.
    auto gridPoint = [&](size_t idx) {
        const size_t plane = size_t(side) * size_t(side), ik = idx / plane;
        return Point{(double(idx % size_t(side)) - nc) * p.chromaStep,
                     (double((idx / size_t(side)) % size_t(side)) - nc) * p.chromaStep,
                     ni > 1 ? -p.intensityStops + kStep * double(ik) : 0.0, 0};
    };
    // A candidate's cost on the first `limit` samples of each class, plus the prior's penalty:
    // the one place the search's objective is written.
    auto score = [&](const Point& x, int limit) {
        return cost(sampled, illuminantAt(x.u, x.v, x.k), p.cap, size_t(limit)) +
               prior.penalty(x.u, x.v);
    };
    std::vector<double> costs(size_t(side) * size_t(side) * size_t(ni));
    parallelFor(
        0, int64_t(costs.size()),
        [&](int64_t idx) { costs[size_t(idx)] = score(gridPoint(size_t(idx)), p.coarseSamples); },
        nthreads, 16);
    // The best few grid points start compass searches on the full samples.
    std::vector<size_t> order(costs.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    const size_t starts = std::min<size_t>(6, order.size());
    std::partial_sort(order.begin(), order.begin() + long(starts), order.end(),
                      [&](size_t a, size_t b) { return costs[a] < costs[b]; });
    std::vector<Point> refined(starts);
    parallelFor(
        0, int64_t(starts),
        [&](int64_t s) {
            Point q = gridPoint(order[size_t(s)]);
            auto eval = [&](const Point& x) { return score(x, p.samples); };
            q.c = eval(q);
            double step[3] = {p.chromaStep, p.chromaStep, ni > 1 ? kStep : 0.0};
            while (step[0] > 1e-3) {
                bool moved = false;
                for (int axis = 0; axis < 3; ++axis) {
                    if (step[axis] == 0) continue;
                    for (double dir : {1.0, -1.0}) {
                        Point t = q;
                        (axis == 0 ? t.u : axis == 1 ? t.v : t.k) += dir * step[axis];
                        t.u = std::clamp(t.u, -p.chromaRange, p.chromaRange);
                        t.v = std::clamp(t.v, -p.chromaRange, p.chromaRange);
                        t.k = std::clamp(t.k, -p.intensityStops, p.intensityStops);
                        t.c = eval(t);
                        if (t.c < q.c) q = t, moved = true;
                    }
                }
                if (!moved)
                    for (double& st : step) st *= 0.5;
            }
            refined[size_t(s)] = q;
        },
        nthreads);
    const Point best = *std::min_element(refined.begin(), refined.end(),
                                         [](const Point& a, const Point& b) { return a.c < b.c; });
    out.illuminant = illuminantAt(best.u, best.v, best.k);
    out.cost = best.c;
    // Confidence: against the best grid illuminant more than 5 degrees away (full samples).
    double far = std::numeric_limits<double>::infinity();
    size_t farIdx = costs.size();
    for (size_t i = 0; i < costs.size(); ++i) {
        const Point g = gridPoint(i);
        if (angularErrorDegrees(illuminantAt(g.u, g.v, 0), out.illuminant) > 5 && costs[i] < far)
            far = costs[i], farIdx = i;
    }
    if (farIdx < costs.size()) {
        const double farFull = score(gridPoint(farIdx), p.samples);
        out.confidence = farFull > 0 ? std::clamp(1.0 - best.c / farFull, 0.0, 1.0) : 0.0;
    }
    return out;
}

}  // namespace appear
