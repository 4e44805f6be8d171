#pragma once

#include <string>

#include <appear/manifold/histogram.h>
#include <appear/manifold/manifold.h>
#include <appear/manifold/projection.h>

namespace appear {

// How well a manifold describes the class's kept colours (issue 3, `appear manifold inspect`).
struct ManifoldQuality {
    // Coverage: CIEDE2000 from each kept colour to its projection, density-weighted.
    double coverageMean = 0, coverageP95 = 0;
    // Smoothness: mean turning angle between successive grid segments (degrees; along both grid
    // directions for a patch) and mean second difference |n[i+1] - 2 n[i] + n[i-1]| in CIELAB.
    double turningAngleDeg = 0, secondDifference = 0;
    // Density preservation: Spearman correlation between a kept colour's density and the
    // parameter length (area) the manifold gives it per unit of colour length (area) there,
    // 1 / |df/dt| (1 / sqrt(det J^T J) for a patch). Positive: dense colours get more slider.
    double densityCorrelation = 0;
    int colours = 0;
};

ManifoldQuality measureQuality(const Manifold& manifold, const CompactColors& colours,
                               const ProjectionParams& projection = {}, int nthreads = 0);

}  // namespace appear
