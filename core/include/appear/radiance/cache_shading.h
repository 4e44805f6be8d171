#pragma once

// Shading a G-buffer from radiance caches (thesis §3.2.2 and §3.2.4; issue 18, point 4), by the
// three methods of Fig. 3.2 on the same caches:
//
//  - preconvolved (PRC, the thesis's): per cache two lookups, the irradiance D at the pixel's
//    normal and the specular chain at the reflected view direction from the level of the
//    pixel's gloss (preconvolution.h), each in the cache's frame;
//  - irradiance (IC): per cache its scalar irradiance at its own normal; diffuse only (the
//    thesis drops specular irradiance caching for its speckles);
//  - spherical harmonics (SH-RC of order n): the caches' coefficients blended, then the cosine
//    and Phong lobes as zonal harmonics about the normal and the reflected direction: 2 n² terms
//    per cache and the lobes' n² basis values once per pixel (no rotation: world-space SH).
//
// Gathering: the caches within distance α of the pixel's point whose normal is within β of the
// pixel's, weighted w = (1 − d / α) (cos θ − cos β) / (1 − cos β) (zero at both limits, so the
// image is continuous as caches enter and leave) and normalised by their sum. A pixel with no
// weight searches again at 2α, 4α, ... (`widenings` times), then gets no indirect light (the
// direct term alone), and is counted.
//
// The outgoing indirect radiance in the Phong model of phong.h:
//     diffuse = kd / π · D̄,   glossy = ks (g + 2) / (2π) · ⟨n, ωo⟩⁺ · S̄,
// D̄ and S̄ the weighted means of the caches' D(n) and S(ωr, g) = ∫ L cos^g(ωr, ω) dω; the cosine
// of the incident direction, which the lobe's integral leaves out, is taken at the lobe's axis,
// where it is ⟨n, ωr⟩ = ⟨n, ωo⟩ (Heidrich and Seidel 1999). Negative values (SH ringing) are
// clamped to zero and counted; every output is finite. Caches pre-convolved without their
// specular chain (a scene the plan found diffuse) give no glossy light.
//
// Recursive lookups (§3.2.3, after Szirmay-Kalos et al. 2005's distance impostors): a cache at
// x_c seeing the pixel's reflected ray x + t ωr should be asked for the direction towards where
// that ray hits, not for ωr. With `recursionSteps` k, the direction r is refined k times:
// r ← normalize(x + t ωr − x_c), the first two steps by the fixed-point update t = ⟨x_c +
// r / ρ(r) − x, ωr⟩ (ρ the cache's mean inverse distance at the lookup's level, preconvolution.h:
// the point the cache sees along r, projected onto the pixel's ray), later ones by the secant
// through the last two estimates on the distance mismatch f(t) = |x + t ωr − x_c| − 1 / ρ(r(t))
// (Szirmay-Kalos et al.'s refinement). It stops where the cache sees infinity (ρ = 0: every
// point sees the same direction there), where t ≤ 0, or where r leaves the cache's hemisphere.

#include <cstdint>
#include <string>
#include <vector>

#include <appear/color/types.h>
#include <appear/radiance/cache_fill.h>
#include <appear/radiance/preconvolution.h>
#include <appear/radiance/sh_caches.h>
#include <appear/render/gbuffer.h>

namespace appear {

enum class CacheMethod { Preconvolved, Irradiance, SphericalHarmonics };
// "prc", "ic", "rc"; parse throws InputError naming the choices.
std::string cacheMethodName(CacheMethod method);
CacheMethod parseCacheMethod(const std::string& name);

struct CacheShadingParams {
    double alpha = 1.0;  // the search radius (scene units), > 0
    // The widest normal angle, in (0, 90]: 45 rather than a tighter 30, which on the glossy bunny
    // scene raised the relative RMSE from 0.017 to 0.025 (sweep_radiance, family prc-beta).
    double betaDegrees = 45;
    int widenings = 2;       // searches at 2α, 4α, ... before giving up, in [0, 8]
    int recursionSteps = 0;  // PRC's recursive lookups, in [0, 8]
    void validate() const;
};

struct CacheShadingStats {
    double seconds = 0;
    uint64_t cacheEvaluations = 0;  // (pixel, cache) pairs evaluated
    uint64_t shadedSamples = 0;     // G-buffer samples on a surface
    uint64_t widenedSamples = 0;    // found their caches only in a wider search
    uint64_t uncachedSamples = 0;   // found none: direct light alone
    uint64_t negativeClamped = 0;   // channel values below zero set to zero (SH ringing)
    double meanCachesPerSample() const {
        return shadedSamples > 0 ? double(cacheEvaluations) / double(shadedSamples) : 0.0;
    }
};

// Per G-buffer sample (its index), the outgoing indirect radiance towards the eye; zero for the
// background. Finite and non-negative.
struct IndirectLight {
    std::vector<Rgb> diffuse, glossy;
};

// What each method reads: the caches (points and frames) always, then its own per-cache data.
struct CacheShadingInput {
    const RadianceCaches* caches = nullptr;
    const PreconvolvedCaches* preconvolved = nullptr;  // prc and ic
    const ShCaches* sh = nullptr;                      // rc
};

// Shades every covered sample of `gbuffer`, seen from `eye`, by `method`; throws InputError when
// the method's data is missing (or recursion asks for a missing distance chain).
IndirectLight shadeFromCaches(const GBuffer& gbuffer, const glm::dvec3& eye, CacheMethod method,
                              const CacheShadingInput& input, const CacheShadingParams& params,
                              int nthreads = 0, CacheShadingStats* stats = nullptr);
// The same with each sample seen from its own viewer (the surfaces the caches' texels see, each
// seen from its cache: the further bounces).
IndirectLight shadeFromCaches(const GBuffer& gbuffer, const std::vector<glm::vec3>& viewers,
                              CacheMethod method, const CacheShadingInput& input,
                              const CacheShadingParams& params, int nthreads = 0,
                              CacheShadingStats* stats = nullptr);

}  // namespace appear
