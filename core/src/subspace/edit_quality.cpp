#include <appear/subspace/edit_quality.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/util/error.h>

namespace appear {
namespace {

Lab compositeLab(ConstImageView im, int x, int y, const float bg[3]) {
    const float* p = im.pixel(x, y);
    const double a = std::clamp(double(p[3]), 0.0, 1.0);
    Rgb c;
    c.r = a * p[0] + (1 - a) * bg[0], c.g = a * p[1] + (1 - a) * bg[1],
    c.b = a * p[2] + (1 - a) * bg[2];
    return linearRgbToLab(c);
}

// Distances to the manifold memoised on a 1-unit CIELAB lattice: an edit's pixels repeat
// colours, and an error below 1 ΔE is immaterial against a 10 ΔE threshold.
class ManifoldDistance {
  public:
    explicit ManifoldDistance(const ManifoldProjector& p) : m_projector(p) {}
    double operator()(const Lab& c) {
        const int64_t key = (int64_t(std::lround(c.L)) * 1024 + std::lround(c.a) + 512) * 1024 +
                            std::lround(c.b) + 512;
        auto it = m_cache.find(key);
        if (it != m_cache.end()) return it->second;
        const double d = m_projector.project(c).deltaE;
        m_cache.emplace(key, d);
        return d;
    }

  private:
    const ManifoldProjector& m_projector;
    std::unordered_map<int64_t, double> m_cache;
};

}  // namespace

double implausibleShare(ConstImageView im, const ManifoldProjector& classColours, double beyond) {
    requireChannels(im, 4, "edit quality: the image");
    ManifoldDistance distance(classColours);
    int64_t inside = 0, far = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            if (!(im.pixel(x, y)[3] >= 0.5f)) continue;
            ++inside;
            // Straight colour, not composited: the instance's own colour is what is judged.
            const float* p = im.pixel(x, y);
            const Lab c = linearRgbToLab(Rgb{p[0], p[1], p[2]});
            if (std::isfinite(c.L) && distance(c) > beyond) ++far;
        }
    return inside > 0 ? double(far) / double(inside) : 0.0;
}

EditQuality measureEdit(const EditTask& task, ConstImageView result,
                        const ManifoldProjector& classColours, const EditQualityParams& params) {
    requireChannels(result, 4, "edit quality: the result");
    requireSameSize(result, task.target.view(), "edit quality: the result against the target");
    EditQuality q;
    const ConstImageView target = task.target.view(), start = task.start.view();
    double sum = 0, strokeSum = 0;
    int64_t covered = 0, strokePixels = 0, both = 0, either = 0;
    for (int y = 0; y < result.height; ++y)
        for (int x = 0; x < result.width; ++x) {
            const bool inResult = result.pixel(x, y)[3] >= 0.5f;
            const bool inTarget = target.pixel(x, y)[3] >= 0.5f;
            both += inResult && inTarget, either += inResult || inTarget;
            if (inResult || inTarget) {
                const double d = deltaE2000(compositeLab(result, x, y, params.background),
                                            compositeLab(target, x, y, params.background));
                if (std::isfinite(d)) sum += d, ++covered;
            }
            if (task.kind == EditTaskKind::Colour && task.strokes.at(x, y, 3) >= 0.5f) {
                const float* s = task.strokes.pixel(x, y);
                const double d = deltaE2000(compositeLab(result, x, y, params.background),
                                            linearRgbToLab(Rgb{s[0], s[1], s[2]}));
                if (std::isfinite(d)) strokeSum += d, ++strokePixels;
            }
        }
    q.deltaE = covered > 0 ? sum / double(covered) : 0.0;
    q.strokeDeltaE = task.kind == EditTaskKind::Colour && strokePixels > 0
                         ? strokeSum / double(strokePixels)
                         : NAN;
    q.alphaIoU = either > 0 ? double(both) / double(either) : 1.0;
    q.implausible = implausibleShare(result, classColours, params.implausibleBeyond);
    q.outsideChanged = task.kind == EditTaskKind::Colour ? 0 : -1;
    if (task.kind == EditTaskKind::Colour)
        for (int y = 0; y < result.height; ++y)
            for (int x = 0; x < result.width; ++x)
                if (start.pixel(x, y)[3] == 0 &&
                    std::memcmp(start.pixel(x, y), result.pixel(x, y), 4 * sizeof(float)) != 0)
                    ++q.outsideChanged;
    return q;
}

}  // namespace appear
