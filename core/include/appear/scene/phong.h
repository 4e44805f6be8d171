#pragma once

// The thesis's reflectance model (§3.3, §4.3.1, §5.3): physically plausible Phong (Lewis 1994;
// Lafortune and Willems 1994), per colour channel
//
//     f(ωi, ωo) = kd / π + ks (g + 2) / (2π) max(0, ⟨ωr, ωi⟩)^g,   ωr = 2⟨n, ωo⟩n − ωo,
//
// kd the diffuse and ks the specular albedo, g ≥ 0 the Phong exponent (glossiness). The
// normalisation (g + 2) / (2π) makes the specular part reflect exactly ks of the light at normal
// incidence (∫ cos^g α cos α dω over the hemisphere is 2π / (g + 2)) and less towards grazing,
// where the lobe dips below the horizon; so kd + ks ≤ 1 per channel conserves energy for every g
// and view. In the thesis's split L_o = ρd D(n) + ρs S(ωr, g), with D the cosine-weighted and S
// the cos^g-weighted integral of the incident radiance, ρd = kd / π and ρs = ks (g + 2) / (2π);
// S leaves out the cos θi that f's integral carries, an approximation of the pre-convolution.
// Directions are unit vectors pointing away from the surface, in one frame with the normal.

#include <glm/vec3.hpp>

#include <appear/color/types.h>

namespace appear {

struct PhongLobe {
    Rgb kd, ks;      // albedos in [0, 1]
    double g = 1.0;  // Phong exponent, ≥ 0 (10^4 is a near mirror)
};

// (g + 2) / (2π): the specular lobe's normalisation.
double phongNormalisation(double g);

// f(ωi, ωo), 1/sr. 0 when either direction lies below the surface (⟨n, ω⟩ ≤ 0).
Rgb phongBrdf(const PhongLobe& lobe, const glm::dvec3& n, const glm::dvec3& wo,
              const glm::dvec3& wi);

// Importance sampling of f cos θi: the diffuse part by the cosine, the specular part by the
// lobe about ωr, pdf (g + 1) / (2π) cos^g α; each part chosen with a probability in proportion
// to its albedo's mean over the channels (kd and ks; at least 1% each where non-zero so that
// neither is starved).
struct PhongSample {
    glm::dvec3 wi{0.0};
    Rgb weight;             // f cos θi / pdf; 0 for a direction below the surface
    double pdf = 0.0;       // 1/sr, of the mixture, over the sphere
    bool specular = false;  // drawn from the specular part (else the diffuse one)
};
// u1 chooses the part, (u2, u3) the direction; all uniform in [0, 1).
PhongSample samplePhong(const PhongLobe& lobe, const glm::dvec3& n, const glm::dvec3& wo, double u1,
                        double u2, double u3);
// The pdf samplePhong draws wi with (1/sr, over the sphere): for multiple importance sampling.
double phongPdf(const PhongLobe& lobe, const glm::dvec3& n, const glm::dvec3& wo,
                const glm::dvec3& wi);

// Two unit vectors that make (t, b, n) a right-handed orthonormal frame (Duff et al. 2017:
// continuous and exact for every unit n).
void orthonormalBasis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b);

}  // namespace appear
