#pragma once

// The effect plan (issue 17, the design card's "simulate only the effects a scene calls for"):
// before rendering, the scene's materials, lights and geometry say which light transport is worth
// simulating, and every result carries the plan with its reasons.
//
// Bounces: light that has been reflected k times carries at most a^k of the emitted power, a the
// brightest albedo in the scene (max over materials and channels of kd + ks, textures at their
// brightest texel); the plan keeps reflections while a^k ≥ `bounceThreshold`, i.e.
// k ≤ log(threshold) / log(a), capped by the request.
//
// Gloss range, one policy for the renderers, the radiance caches and the surface-light-field
// editor: a texel of a w x w paraboloid map spans about 4 / w rad at its centre and 2 / w at its
// rim; a Phong lobe cos^g has an angular radius of about sqrt(2 / g) (where it falls to 1/e), so a
// map resolves lobes down to one texel: g ≤ 2 (w / 4)² at the centre, the figure the plan reports
// (32² resolves g ≤ 128). Sharper lobes, up to 10^4, are traced per pixel by the references
// (the path tracer and the gather samples the lobe itself); the caches of the next issue clamp or
// trace them as the plan says.

#include <string>
#include <vector>

#include <appear/scene/scene.h>

namespace appear {

struct EffectPlanParams {
    // Reflections stop once the brightest albedo^k falls below this share of the emitted light.
    double bounceThreshold = 1e-3;
    // A Phong exponent from which a glossy surface counts as a near mirror (caustics).
    double mirrorExponent = 1000.0;
    // The paraboloid map resolution of the caches (w of w x w) the gloss policy refers to.
    int mapResolution = 32;
    void validate() const;
};

struct EffectDecision {
    std::string effect;
    bool on = false;
    std::string reason;
};

struct EffectPlan {
    bool glossy = false;            // some material reflects specularly (ks > 0)
    double sharpestExponent = 0.0;  // the largest Phong exponent with ks > 0
    double mapExponentLimit = 0.0;  // the sharpest lobe a mapResolution² map resolves
    bool sharperThanMaps = false;   // lobes beyond mapExponentLimit: traced per pixel
    bool pointLights = false;       // shadow rays towards point lights
    bool areaLights = false;        // emissive triangles, sampled
    bool environment = false;       // an environment map, looked up where paths escape
    bool caustics = false;          // near-mirror surfaces and light to reflect
    bool textures = false, bumps = false;
    double brightestAlbedo = 0.0;
    int requestedBounces = 0, bounces = 0;  // what was asked, what the plan keeps
    std::vector<EffectDecision> decisions;  // each of the above with its reason, for reports
};

// The plan for rendering `scene` (valid) with up to `requestedBounces` reflections.
EffectPlan planEffects(const Scene& scene, int requestedBounces,
                       const EffectPlanParams& params = {});

}  // namespace appear
