#include <appear/subspace/stroke_folds.h>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/image/components.h>
#include <appear/util/error.h>

namespace appear {

std::vector<StrokeFold> strokeFolds(ConstImageView strokes) {
    requireChannels(strokes, 4, "stroke folds");
    const int w = strokes.width;
    auto painted = [&](int64_t i) { return strokes.pixel(int(i % w), int(i / w))[3] > 0.5f; };
    const Components c =
        ComponentLabeler(w, strokes.height).label(painted, [](int64_t, int64_t) { return true; });
    std::vector<StrokeFold> folds;
    if (c.count < 2) return folds;
    folds.resize(size_t(c.count));
    for (int64_t i = 0; i < int64_t(c.labels.size()); ++i)
        if (c.labels[size_t(i)] >= 0) folds[size_t(c.labels[size_t(i)])].pixels.push_back(i);
    for (StrokeFold& f : folds) {
        f.others = Image::copyOf(strokes);
        for (int64_t i : f.pixels) f.others.at(int(i % w), int(i / w), 3) = 0.0f;
    }
    return folds;
}

double strokeError(ConstImageView image, ConstImageView strokes,
                   const std::vector<int64_t>& pixels) {
    if (pixels.empty()) return 0;
    const int w = strokes.width;
    double sum = 0;
    for (int64_t i : pixels) {
        const float* a = image.pixel(int(i % w), int(i / w));
        const float* b = strokes.pixel(int(i % w), int(i / w));
        sum += deltaE2000(linearRgbToLab({a[0], a[1], a[2]}), linearRgbToLab({b[0], b[1], b[2]}));
    }
    return sum / double(pixels.size());
}

}  // namespace appear
