#pragma once

#include <vector>

#include <appear/image/image.h>
#include <appear/manifold/histogram.h>
#include <appear/manifold/manifold.h>

namespace appear {

// A picture of colours in the RGB cube (thesis Fig. 7.7 "1D in 3D" / "2D in 3D"): the kept
// colours as discs sized by density, the manifold as a path (curve) or a wireframe (patch) drawn
// in its own colours with a dark outline, the cube's edges in grey; orthographic view from
// azimuth/elevation (degrees), positions in sRGB-encoded coordinates. Linear RGB out.
struct CubeViewParams {
    int size = 512;
    double azimuth = 35, elevation = 25;
    double maxDiscRadius = 9;  // pixels, for the densest colour
    void validate() const;
};

Image renderCubeView(const CompactColors* colours, const Manifold* manifold,
                     const CubeViewParams& params = {});

}  // namespace appear
