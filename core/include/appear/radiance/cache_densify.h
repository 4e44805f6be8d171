#pragma once

// Caches added where a camera's G-buffer shows geometric detail (issue 18, point 1, optional):
// the blue-noise placement spreads caches by area alone, so a crease, a tight curve or a
// silhouette at the scale of a few pixels gets as few as a flat wall, and its pixels
// interpolate across the change. A sample is a candidate where its normal turns from a
// neighbouring sample's by more than `angleDegrees` (both on a surface); candidates are taken
// in order of the turn, each kept only at least `spacing` r from every cache so far (r the
// placement's packing radius), until `extra` are added. A candidate whose visible side is the
// back of its triangle is skipped: caches see the winding side. Deterministic.

#include <vector>

#include <appear/radiance/cache_placement.h>
#include <appear/render/gbuffer.h>
#include <appear/scene/scene.h>

namespace appear {

struct CacheDensifyParams {
    int extra = 0;               // caches to add at most, in [0, 10^6]
    double angleDegrees = 10.0;  // the turn between neighbouring samples' normals, (0, 90)
    double spacing = 0.5;        // the closest an added cache comes to another, in r, (0, 4]
    void validate() const;
};

// The caches to add (at most params.extra) for the cameras' G-buffers, given the placement.
std::vector<CachePoint> densifyCaches(const Scene& scene, const std::vector<GBuffer>& gbuffers,
                                      const CachePlacement& placement,
                                      const CacheDensifyParams& params);

}  // namespace appear
