#pragma once

// Real spherical harmonics for the SH radiance-caching baseline (Křivánek et al. 2005; thesis
// §3.3, Fig. 3.2 second row): a cache's incident radiance projected onto the first n bands
// (order n, n² coefficients, l = 0 .. n − 1), and the Phong lobe about the reflected direction as
// zonal harmonics, so that a pixel's glossy reflection is one dot product of n² terms per cache.
//
// Convention: Y_lm, m = −l .. l, at index l² + l + m, orthonormal over the sphere; m > 0 carries
// cos(mφ), m < 0 sin(|m|φ), φ the azimuth about +z from +x (Sloan 2008, without the
// Condon–Shortley phase).
//
// The Funk–Hecke theorem gives the convolution with a rotationally symmetric kernel h(⟨ωr, ω⟩):
// ∫ h L dω = Σ_l Λ_l Σ_m L_lm Y_lm(ωr), Λ_l = 2π ∫ h(t) P_l(t) dt over [−1, 1]. For the clamped
// Phong lobe h(t) = max(0, t)^g that is Λ_l = 2π ∫_0^1 t^g P_l(t) dt (phongZonalWeights), and for
// the clamped cosine (the irradiance) g = 1.

#include <vector>

#include <glm/vec3.hpp>

namespace appear {

constexpr int kMaxShOrder = 24;  // bands; 576 coefficients

// Y_lm(direction) for l < order into out[0 .. order² − 1]; direction unit, order in [1, 24].
void evaluateSh(int order, const glm::dvec3& direction, double* out);

// Λ_l for l < order of the clamped Phong lobe max(0, t)^g, g ≥ 0 (finite; 10^4 and beyond are
// fine: the recurrence runs in the exponent, not the band, see the source).
std::vector<double> phongZonalWeights(int order, double g);

}  // namespace appear
