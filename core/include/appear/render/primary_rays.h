#pragma once

// The camera's primary rays over a width x height grid of samples, traced in packets of 8 over
// 4 x 2 sample blocks (coherent: RayTracer::intersect8), block rows spread over threads. Every
// renderer and the G-buffer shade through this one loop.

#include <array>
#include <cstdint>
#include <utility>

#include <appear/render/camera_rays.h>
#include <appear/render/ray_tracer.h>
#include <appear/util/parallel.h>

namespace appear {

// shade(x, y, ray, hit) for every sample (x, y) of the grid, hit or not; the sample's image
// point is ((x + 0.5) / scale, (y + 0.5) / scale) in the camera's pixels (scale > 1:
// supersampling). Calls for different samples may run at once on different threads.
template <class Shade>
void forEachPrimaryRay(const RayTracer& tracer, const CameraFrame& frame, int width, int height,
                       double scale, Shade&& shade, int nthreads = 0) {
    const int blocksX = (width + 3) / 4, blocksY = (height + 1) / 2;
    parallelFor(
        0, int64_t(blocksY),
        [&](int64_t by) {
            prepareThreadForTracing();
            for (int bx = 0; bx < blocksX; ++bx) {
                std::array<Ray, 8> rays;
                std::array<Hit, 8> hits;
                std::array<std::pair<int, int>, 8> where;
                size_t count = 0;
                for (int j = 0; j < 2; ++j)
                    for (int i = 0; i < 4; ++i) {
                        const int x = 4 * bx + i, y = 2 * int(by) + j;
                        if (x >= width || y >= height) continue;
                        rays[count] = primaryRay(frame, (x + 0.5) / scale, (y + 0.5) / scale);
                        where[count++] = {x, y};
                    }
                tracer.intersect8(std::span<const Ray>(rays.data(), count),
                                  std::span<Hit>(hits.data(), count));
                for (size_t r = 0; r < count; ++r)
                    shade(where[r].first, where[r].second, rays[r], hits[r]);
            }
        },
        nthreads, 1);
}

}  // namespace appear
