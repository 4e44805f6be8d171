#include "bench_fruit.h"

#include <appear/manifold/acquire.h>
#include <appear/manifold/reduce.h>
#include <appear/util/rng.h>
#include "fixtures/synthetic.h"

#include "bench_images.h"

namespace appear::bench {

FruitData fruitData(bool smoke, int maxPixels) {
    FruitData d;
    std::vector<Image> images = benchSampleImages("stamps/food/fruit", smoke ? 4 : 64, &d.source);
    if (images.empty()) {
        d.source = "synthetic helix (samples not fetched)";
        Image img(256, 256, 4, 1.0f);
        const auto c = syntheticColours(SyntheticShape::Helix, 256 * 256, true, 3);
        for (size_t i = 0; i < c.size(); ++i)
            for (int k = 0; k < 3; ++k)
                img.values()[4 * i + size_t(k)] = float(k == 0   ? c[i].rgb.r
                                                        : k == 1 ? c[i].rgb.g
                                                                 : c[i].rgb.b);
        images.push_back(img);
    }
    Histogram3 h(SourceSpace::Lab, 16);
    const int64_t share = 4000000 / int64_t(images.size());
    for (size_t i = 0; i < images.size(); ++i)
        addImageSamples(h, images[i], alphaMask(images[i]), share, 1, i);
    ReductionParams p;
    p.method = ReductionMethod::Som;
    d.manifold = reduce(compactColors(h, DensityParams{}), p, 2);
    d.manifold.info().className = "fruit";
    std::vector<Rgb> all;
    for (const Image& img : images)
        for (int64_t i = 0; i < img.pixelCount(); ++i) {
            const float* px = img.data() + 4 * i;
            if (px[3] >= 0.5f) all.push_back({px[0], px[1], px[2]});
        }
    Rng rng(17);
    for (int i = 0; i < maxPixels && !all.empty(); ++i)
        d.pixels.push_back(all[rng.uniformInt(uint32_t(all.size()))]);
    return d;
}

}  // namespace appear::bench
