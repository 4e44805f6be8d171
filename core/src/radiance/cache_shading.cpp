#include <appear/radiance/cache_shading.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/radiance/cache_index.h>
#include <appear/radiance/spherical_harmonics.h>
#include <appear/scene/phong.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>
#include <appear/util/text.h>
#include <appear/util/timer.h>

namespace appear {
namespace {

constexpr double kPi = std::numbers::pi;

// What a sample asks of the caches.
struct Query {
    glm::dvec3 x, n, wr;  // point, shading normal (towards the eye), reflected view direction
    double g = 1;
    bool diffuse = false, glossy = false;
};

struct Weighted {
    uint32_t cache;
    double weight;
};

// The weighted means D̄ and S̄ (the header's), from one method's per-cache data.
struct Means {
    Rgb D, S;
};

glm::dvec3 toLocal(const RadianceCaches& c, size_t i, const glm::dvec3& v) {
    return {glm::dot(v, c.tangents[i]), glm::dot(v, c.bitangents[i]),
            glm::dot(v, c.points[i].normal)};
}

// PRC: the direction cache i is asked for the pixel's reflected ray, refined `steps` times (the
// header's iteration): fixed-point steps, then from the third on secant steps on the distance
// mismatch f(t) = |x + t ωr − x_c| − 1 / ρ(r(t)) through the last two estimates.
glm::dvec3 recursiveDirection(const RadianceCaches& c, const PreconvolvedCaches& pc, size_t i,
                              const Query& q, double level, int steps) {
    const glm::dvec3& xc = c.points[i].position;
    const glm::dvec3& nc = c.points[i].normal;
    const auto directionAt = [&](double t, glm::dvec3& r) {
        const glm::dvec3 towards = q.x + t * q.wr - xc;
        const double len = glm::length(towards);
        if (!(len > 0) || !std::isfinite(len)) return false;
        r = towards / len;
        return glm::dot(r, nc) > 0;  // inside the cache's hemisphere
    };
    glm::dvec3 r = q.wr;
    double tPrev = 0, fPrev = 0, t = 0;
    for (int s = 0; s < steps; ++s) {
        const double rho = lookupInverseDistance(pc, i, toLocal(c, i, r), level);
        if (!(rho > 0)) break;  // the cache sees infinity: every point sees that direction
        // The point the cache sees along r, projected onto the pixel's ray.
        double next = glm::dot(xc + r / rho - q.x, q.wr);
        if (s >= 1) {
            const double f = glm::length(q.x + t * q.wr - xc) - 1 / rho;
            if (s >= 2 && std::abs(f - fPrev) > 1e-12 * (std::abs(f) + std::abs(fPrev))) {
                const double secant = t - f * (t - tPrev) / (f - fPrev);
                if (secant > 0 && std::isfinite(secant)) next = secant;
            }
            tPrev = t, fPrev = f;
        }
        if (!(next > 0) || !std::isfinite(next)) break;
        glm::dvec3 candidate;
        if (!directionAt(next, candidate)) break;
        t = next, r = candidate;
    }
    return r;
}

Means preconvolvedMeans(const CacheShadingInput& in, const Query& q,
                        const std::vector<Weighted>& near, int steps) {
    const RadianceCaches& c = *in.caches;
    const PreconvolvedCaches& pc = *in.preconvolved;
    Means m;
    for (const Weighted& w : near) {
        const size_t i = w.cache;
        if (q.diffuse) m.D += lookupDiffuse(pc, i, toLocal(c, i, q.n)) * w.weight;
        if (q.glossy) {
            glm::dvec3 r = toLocal(c, i, q.wr);
            if (steps > 0)
                r = toLocal(c, i, recursiveDirection(c, pc, i, q, phongLevel(pc, q.g, r), steps));
            m.S += lookupPhong(pc, i, r, q.g) * w.weight;
        }
    }
    m.S = m.S * (2 * kPi / (q.g + 1));  // the lobe's mean radiance times its integral
    return m;
}

Means irradianceMeans(const std::vector<Rgb>& irradiance, const Query& q,
                      const std::vector<Weighted>& near) {
    Means m;
    if (q.diffuse)
        for (const Weighted& w : near) m.D += irradiance[w.cache] * w.weight;
    return m;
}

// SH-RC's per-thread scratch: the blended coefficients, the basis at the two lobe axes, and the
// zonal weights of the last exponent seen (a material's pixels share it).
struct ShScratch {
    std::vector<double> blend, y, cosineWeights, phongWeights;
    double phongG = -1;
};

Means shMeans(const ShCaches& sh, const Query& q, const std::vector<Weighted>& near, ShScratch& s) {
    const int n = sh.order;
    const size_t nc = sh.coefficientsPerCache();
    s.blend.assign(nc * 3, 0.0);
    s.y.resize(nc);
    for (const Weighted& w : near) {
        const float* L = sh.of(w.cache);
        for (size_t k = 0; k < nc * 3; ++k) s.blend[k] += w.weight * L[k];
    }
    const auto convolve = [&](const glm::dvec3& axis, const std::vector<double>& lambda) {
        evaluateSh(n, axis, s.y.data());
        double out[3] = {0, 0, 0};
        for (int l = 0; l < n; ++l)
            for (int k = l * l; k < (l + 1) * (l + 1); ++k) {
                const double a = lambda[size_t(l)] * s.y[size_t(k)];
                for (int ch = 0; ch < 3; ++ch) out[ch] += a * s.blend[3 * size_t(k) + size_t(ch)];
            }
        return Rgb{out[0], out[1], out[2]};
    };
    Means m;
    if (q.diffuse) {
        if (s.cosineWeights.empty()) s.cosineWeights = phongZonalWeights(n, 1.0);
        m.D = convolve(q.n, s.cosineWeights);
    }
    if (q.glossy) {
        if (q.g != s.phongG) s.phongWeights = phongZonalWeights(n, q.g), s.phongG = q.g;
        m.S = convolve(q.wr, s.phongWeights);
    }
    return m;
}

// The caches in reach of q into `near` with their weights (the header's rule), normalised: within
// α, else 2α, 4α, ... (`widenings` times). Returns the attempt that found some (0: within α), or
// −1 when none did.
int gatherCaches(const CacheIndex& index, const RadianceCaches& caches, const Query& q,
                 const CacheShadingParams& params, double cosBeta, std::vector<Weighted>& near) {
    double radius = params.alpha;
    for (int attempt = 0; attempt <= params.widenings; ++attempt, radius *= 2) {
        near.clear();
        double total = 0;
        index.forEachWithin(q.x, radius, [&](uint32_t i, double d) {
            const double c = glm::dot(q.n, caches.points[i].normal);
            if (c <= cosBeta) return;
            const double w = (1 - d / radius) * (c - cosBeta) / (1 - cosBeta);
            if (w > 0) near.push_back({i, w}), total += w;
        });
        if (total > 0) {
            for (Weighted& w : near) w.weight /= total;
            return attempt;
        }
    }
    return -1;
}

// A channel clamped to [0, ∞) and finite; counts what was negative.
double nonNegative(double v, uint64_t& clamped) {
    if (v < 0) ++clamped;
    return std::isfinite(v) && v > 0 ? v : 0.0;
}

}  // namespace

std::string cacheMethodName(CacheMethod m) {
    switch (m) {
        case CacheMethod::Preconvolved:
            return "prc";
        case CacheMethod::Irradiance:
            return "ic";
        case CacheMethod::SphericalHarmonics:
            return "rc";
    }
    return "?";
}

CacheMethod parseCacheMethod(const std::string& name) {
    for (CacheMethod m :
         {CacheMethod::Preconvolved, CacheMethod::Irradiance, CacheMethod::SphericalHarmonics})
        if (cacheMethodName(m) == name) return m;
    throw InputError("cache method '" + name + "': choose prc, ic or rc");
}

void CacheShadingParams::validate() const {
    if (!(alpha > 0) || !std::isfinite(alpha))
        throw InputError(concat("cache shading: the search radius alpha must be > 0, not ", alpha));
    if (!(betaDegrees > 0 && betaDegrees <= 90))
        throw InputError(concat(
            "cache shading: the normal angle beta must be in (0, 90] degrees, not ", betaDegrees));
    if (widenings < 0 || widenings > 8)
        throw InputError(concat("cache shading: widenings must be in [0, 8], not ", widenings));
    if (recursionSteps < 0 || recursionSteps > 8)
        throw InputError(
            concat("cache shading: recursion steps must be in [0, 8], not ", recursionSteps));
}

namespace {

// The shading loop; viewerOf(p) is where sample p is seen from.
template <class ViewerOf>
IndirectLight shade(const GBuffer& gb, const ViewerOf& viewerOf, CacheMethod method,
                    const CacheShadingInput& in, const CacheShadingParams& params, int nthreads,
                    CacheShadingStats* stats) {
    params.validate();
    if (!in.caches) throw InputError("cache shading: no caches");
    const RadianceCaches& caches = *in.caches;
    if (method != CacheMethod::SphericalHarmonics &&
        (!in.preconvolved || in.preconvolved->count() != caches.count()))
        throw InputError("cache shading: " + cacheMethodName(method) +
                         " needs the caches' pre-convolution");
    if (method == CacheMethod::SphericalHarmonics &&
        (!in.sh ||
         in.sh->coefficients.size() != caches.count() * in.sh->coefficientsPerCache() * 3))
        throw InputError("cache shading: rc needs the caches' SH projection");
    if (method == CacheMethod::Preconvolved && params.recursionSteps > 0 &&
        in.preconvolved->inverseDistance.empty())
        throw InputError("cache shading: recursive lookups need the caches' distance chain");
    Timer timer;
    const size_t samples = size_t(gb.width) * size_t(gb.height);
    IndirectLight out;
    out.diffuse.assign(samples, Rgb{}), out.glossy.assign(samples, Rgb{});
    const CacheIndex index(caches.points, params.alpha);
    std::vector<Rgb> irradiance;
    if (method == CacheMethod::Irradiance) {
        irradiance.resize(caches.count());
        for (size_t i = 0; i < caches.count(); ++i)
            irradiance[i] = lookupDiffuse(*in.preconvolved, i, {0, 0, 1});
    }
    const double cosBeta = std::cos(params.betaDegrees * kPi / 180);
    std::atomic<uint64_t> evaluations{0}, shaded{0}, widened{0}, uncached{0}, clamped{0};
    // Over the samples in runs of 256 (not rows: the texels' surfaces are one long row).
    parallelForRange(
        0, int64_t(samples),
        [&](int64_t p0, int64_t p1) {
            std::vector<Weighted> near;
            ShScratch scratch;
            uint64_t ev = 0, sh = 0, wi = 0, un = 0, cl = 0;
            for (int64_t pp = p0; pp < p1; ++pp) {
                const size_t p = size_t(pp);
                if (gb.object[p] < 0) continue;
                ++sh;
                Query q;
                q.x = glm::dvec3(gb.position[p]), q.n = glm::dvec3(gb.normal[p]);
                const double nl = glm::length(q.n);
                glm::dvec3 wo = viewerOf(p) - q.x;
                const double wl = glm::length(wo);
                if (!(nl > 0.5) || !(wl > 0) || !std::isfinite(nl + wl)) {
                    ++un;  // a degenerate normal or a point at the eye: direct light only
                    continue;
                }
                q.n /= nl, wo /= wl;
                const double cosO = std::max(0.0, glm::dot(q.n, wo));
                q.wr = 2 * glm::dot(q.n, wo) * q.n - wo;
                q.g = std::max(0.0, double(gb.g[p]));
                const Rgb kd = gb.kd[p], ks = gb.ks[p];
                q.diffuse = kd.r > 0 || kd.g > 0 || kd.b > 0;
                q.glossy = method != CacheMethod::Irradiance && cosO > 0 &&
                           (ks.r > 0 || ks.g > 0 || ks.b > 0) &&
                           (method != CacheMethod::Preconvolved || in.preconvolved->hasSpecular);
                if (!q.diffuse && !q.glossy) continue;
                const int attempt = gatherCaches(index, caches, q, params, cosBeta, near);
                if (attempt < 0) {
                    ++un;
                    continue;
                }
                if (attempt > 0) ++wi;
                ev += near.size();
                Means m;
                if (method == CacheMethod::Preconvolved)
                    m = preconvolvedMeans(in, q, near, params.recursionSteps);
                else if (method == CacheMethod::Irradiance)
                    m = irradianceMeans(irradiance, q, near);
                else
                    m = shMeans(*in.sh, q, near, scratch);
                const double spec = phongNormalisation(q.g) * cosO;
                const Rgb d = kd * (1 / kPi), s = ks * spec;
                out.diffuse[p] = {nonNegative(d.r * m.D.r, cl), nonNegative(d.g * m.D.g, cl),
                                  nonNegative(d.b * m.D.b, cl)};
                if (q.glossy)
                    out.glossy[p] = {nonNegative(s.r * m.S.r, cl), nonNegative(s.g * m.S.g, cl),
                                     nonNegative(s.b * m.S.b, cl)};
            }
            evaluations += ev, shaded += sh, widened += wi, uncached += un, clamped += cl;
        },
        nthreads, 256);
    if (stats) {
        stats->seconds = timer.seconds();
        stats->cacheEvaluations = evaluations, stats->shadedSamples = shaded;
        stats->widenedSamples = widened, stats->uncachedSamples = uncached;
        stats->negativeClamped = clamped;
    }
    return out;
}

}  // namespace

IndirectLight shadeFromCaches(const GBuffer& gb, const glm::dvec3& eye, CacheMethod method,
                              const CacheShadingInput& in, const CacheShadingParams& params,
                              int nthreads, CacheShadingStats* stats) {
    return shade(
        gb, [&](size_t) { return eye; }, method, in, params, nthreads, stats);
}

IndirectLight shadeFromCaches(const GBuffer& gb, const std::vector<glm::vec3>& viewers,
                              CacheMethod method, const CacheShadingInput& in,
                              const CacheShadingParams& params, int nthreads,
                              CacheShadingStats* stats) {
    if (viewers.size() != gb.position.size())
        throw InputError(concat("cache shading: ", viewers.size(), " viewers for ",
                                gb.position.size(), " samples"));
    return shade(
        gb, [&](size_t p) { return glm::dvec3(viewers[p]); }, method, in, params, nthreads, stats);
}

}  // namespace appear
