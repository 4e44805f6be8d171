#include <appear/manifold/acquire.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <appear/color/convert_image.h>
#include <appear/color/delta_e.h>
#include <appear/image/components.h>
#include <appear/image/mask.h>
#include <appear/image/resize.h>
#include <appear/manifold/acquisition.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {

void BackgroundParams::validate() const {
    if (workingSize < 16 || workingSize > 8192)
        throw InputError("background removal: working size must be in [16, 8192]");
    if (!(sigmaSpatial > 0 && sigmaSpatial <= 64) || !(sigmaRange > 0 && sigmaRange <= 10))
        throw InputError("background removal: bilateral sigmas must be in (0, 64] px and (0, 10]");
    if (!(threshold > 0 && threshold <= 100))
        throw InputError("background removal: threshold must be in (0, 100] CIEDE2000");
    if (refineRounds < 0 || refineRounds > 100)
        throw InputError("background removal: refinement rounds must be in [0, 100]");
    if (!(frame > 0 && frame < 0.5))
        throw InputError("background removal: the background frame must be in (0, 0.5) of a side");
    if (refineRounds > 0) {
        GrabCutParams g = grabCut;
        g.iterations = refineRounds;
        g.validate();
    }
}

std::string BackgroundParams::toString() const {
    std::ostringstream os;
    os << "background(working=" << workingSize << "px, bilateral " << sigmaSpatial << "px/"
       << sigmaRange << ", threshold=" << threshold << " dE00";
    if (refineRounds > 0)
        os << ", then " << refineRounds << " GrabCut rounds from the "
           << (start == BackgroundStart::Auto ? "backdrop or frame" : "frame") << ", frame "
           << frame;
    os << ")";
    return os.str();
}

namespace {

// Border pixels per flood-fill component (each border pixel once): a component with any is
// background to the flood fill, and one with nearly all is a plain backdrop.
struct BorderHits {
    std::vector<int64_t> perComponent;
    int64_t total = 0;
};

BorderHits borderHits(const Components& comp, int w, int h) {
    BorderHits b;
    b.perComponent.assign(size_t(comp.count), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1) {
                ++b.perComponent[size_t(comp.labels[size_t(y) * size_t(w) + size_t(x)])];
                ++b.total;
            }
    return b;
}

// A backdrop component along at least this share of the border is a plain backdrop (opencv's
// smarties.png: 0.88, objects touching three sides; the bench's textured rooms and foliage: at
// most 0.64).
constexpr double kPlainBackdropBorderShare = 0.75;

// The cut's start. On a plain backdrop that leaves an object (the thesis's setting: a stamp, a
// product shot) the backdrop is certain background and everything else probably object: the
// cut then only trims the object's outline, and objects the border cuts through stay (a frame
// would teach the background model their colours). Otherwise GrabCut's box: a frame along the
// border is certain background, everything inside probably object.
std::vector<Trimap> startOfCut(const Components& comp, const BorderHits& border,
                               const std::vector<uint8_t>& flood, int w, int h,
                               const BackgroundParams& p) {
    const auto top = std::max_element(border.perComponent.begin(), border.perComponent.end());
    const int32_t backdrop = int32_t(top - border.perComponent.begin());
    const double backdropShare = double(*top) / double(std::max<int64_t>(1, border.total));
    double kept = 0;
    for (uint8_t f : flood) kept += f;
    const bool plain = p.start == BackgroundStart::Auto &&
                       backdropShare >= kPlainBackdropBorderShare &&
                       kept >= kMinBackgroundKeptShare * double(flood.size());
    const int fx = std::max(1, int(std::lround(p.frame * w))),
              fy = std::max(1, int(std::lround(p.frame * h)));
    std::vector<Trimap> trimap(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            const bool background = plain ? comp.labels[i] == backdrop
                                          : (x < fx || y < fy || x >= w - fx || y >= h - fy);
            trimap[i] = background ? Trimap::Background : Trimap::ProbablyForeground;
        }
    return trimap;
}

}  // namespace

std::vector<uint8_t> removeBackground(ConstImageView src, const BackgroundParams& p, int nthreads) {
    p.validate();
    requireChannels(src, 3, "background removal");
    const int w = src.width, h = src.height;
    std::vector<uint8_t> keep(size_t(w) * size_t(h), 0);
    if (src.empty()) return keep;
    const double scale = std::min(1.0, double(p.workingSize) / double(std::max(w, h)));
    const int sw = std::max(1, int(std::lround(w * scale))),
              sh = std::max(1, int(std::lround(h * scale)));
    // Downscale first (the full-resolution image is never copied), then zero non-finite values
    // (they are never sampled anyway) and keep RGB only.
    const Image scaled = (sw == w && sh == h) ? Image::copyOf(src) : resize(src, sw, sh, nthreads);
    Image small(sw, sh, 3);
    for (int y = 0; y < sh; ++y)
        for (int x = 0; x < sw; ++x)
            for (int c = 0; c < 3; ++c) {
                const float v = scaled.at(x, y, c);
                small.at(x, y, c) = std::isfinite(v) ? v : 0.0f;
            }
    BilateralParams bp;
    bp.sigmaSpatial = p.sigmaSpatial;
    bp.sigmaRange = p.sigmaRange;
    // At a few pixels of sigma the exact filter on a 2-sigma window is cheaper than the lattice
    // (whose vertices then outnumber the pixels) and exact.
    bp.method = BilateralMethod::Exact;
    bp.truncate = 2.0;
    const Image blurred = bilateralFilter(small, bp, nthreads);
    Image lab(sw, sh, 3);
    linearRgbToLabImage(blurred, lab, nthreads);
    auto labAt = [&](int64_t i) {
        const float* px = lab.data() + 3 * i;
        return Lab{px[0], px[1], px[2]};
    };
    const Components comp = connectedComponents(
        sw, sh, [&](int64_t a, int64_t b) { return deltaE2000(labAt(a), labAt(b)) < p.threshold; });
    const BorderHits border = borderHits(comp, sw, sh);
    std::vector<uint8_t> labels(size_t(sw) * size_t(sh));
    for (size_t i = 0; i < labels.size(); ++i)
        labels[i] = border.perComponent[size_t(comp.labels[i])] > 0 ? 0 : 1;
    if (p.refineRounds > 0) {
        GrabCutParams g = p.grabCut;
        g.iterations = p.refineRounds;
        labels = grabCut(lab, startOfCut(comp, border, labels, sw, sh, p), g);
    }
    for (int y = 0; y < h; ++y) {
        const int yy = std::min(sh - 1, int(double(y) * sh / h));
        for (int x = 0; x < w; ++x) {
            const int xx = std::min(sw - 1, int(double(x) * sw / w));
            keep[size_t(y) * size_t(w) + size_t(x)] = labels[size_t(yy) * size_t(sw) + size_t(xx)];
        }
    }
    return keep;
}

std::vector<uint8_t> alphaMask(ConstImageView rgba) {
    requireChannels(rgba, 4, "alpha mask");
    return maskFromChannel(rgba, 3);
}

ImageSamples addImageSamples(Histogram3& hist, ConstImageView img, const std::vector<uint8_t>& mask,
                             int64_t samples, uint64_t seed, uint64_t imageIndex) {
    requireChannels(img, 3, "acquisition");
    if (samples < 1) throw InputError("acquisition: samples per image must be >= 1");
    const int64_t n = img.pixelCount();
    if (!mask.empty() && int64_t(mask.size()) != n)
        throw InputError("acquisition: mask size differs from the image");
    ImageSamples r;
    r.pixels = n;
    const int w = img.width;
    auto finiteAt = [&](int x, int y) {
        const float* px = img.pixel(x, y);
        return std::isfinite(px[0]) && std::isfinite(px[1]) && std::isfinite(px[2]);
    };
    for (int y = 0; y < img.height; ++y) {
        const uint8_t* m = mask.empty() ? nullptr : &mask[size_t(y) * size_t(w)];
        for (int x = 0; x < w; ++x) {
            if (m && !m[x]) continue;
            if (finiteAt(x, y))
                ++r.kept;
            else
                ++r.nonFinite;
        }
    }
    if (r.kept == 0) return r;
    // The chosen pixels are gathered and converted to the source space in one batch (the
    // single-precision table-driven conversion: a scalar one per sample would dominate).
    const int64_t count = std::min(r.kept, samples);
    std::vector<float> picked(3 * size_t(count));
    std::vector<double> weights(static_cast<size_t>(count));
    size_t filled = 0;
    auto pick = [&](int x, int y, double weight) {
        const float* px = img.pixel(x, y);
        float* dst = &picked[3 * filled];
        dst[0] = px[0], dst[1] = px[1], dst[2] = px[2];
        weights[filled++] = weight;
    };
    auto usable = [&](int64_t i) {
        const int x = int(i % w), y = int(i / w);
        return (mask.empty() || mask[size_t(i)]) && finiteAt(x, y);
    };
    if (r.kept <= samples) {
        const double weight = double(samples) / double(r.kept);
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < w; ++x)
                if ((mask.empty() || mask[size_t(y) * size_t(w) + size_t(x)]) && finiteAt(x, y))
                    pick(x, y, weight);
    } else {
        // One stream per image: the same image index draws the same pixels in any shard.
        Rng rng(seed, 2 * imageIndex + 1);
        if (r.kept * 4 >= n) {
            // Mostly usable: draw pixels and redraw the unusable ones (uniform over the usable
            // pixels, without a list of them: a 1 MPixel image would need 8 MB for it).
            for (int64_t s = 0; s < samples;) {
                const int64_t i = int64_t(rng.uniformDouble() * double(n)) % n;
                if (!usable(i)) continue;
                pick(int(i % w), int(i / w), 1.0);
                ++s;
            }
        } else {
            std::vector<int64_t> kept;
            kept.reserve(size_t(r.kept));
            for (int y = 0; y < img.height; ++y)
                for (int x = 0; x < w; ++x)
                    if ((mask.empty() || mask[size_t(y) * size_t(w) + size_t(x)]) && finiteAt(x, y))
                        kept.push_back(int64_t(y) * w + x);
            for (int64_t s = 0; s < samples; ++s) {
                const int64_t i = kept[size_t(rng.uniformInt(uint32_t(kept.size())))];
                pick(int(i % w), int(i / w), 1.0);
            }
        }
    }
    APPEAR_CHECK_EQ(filled, size_t(count));
    const ImageView batch = ImageView::packed(picked.data(), int(count), 1, 3);
    if (hist.space() == SourceSpace::Lab) linearRgbToLabImage(batch, batch, 1);
    if (hist.space() == SourceSpace::SrgbEncoded) srgbEncodeImage(batch, batch, 1);
    for (size_t i = 0; i < filled; ++i)
        hist.add({picked[3 * i], picked[3 * i + 1], picked[3 * i + 2]}, weights[i]);
    r.drawn = count;
    return r;
}

ImageSamples addColourSamples(Histogram3& hist, const std::vector<Rgb>& linear,
                              const std::vector<double>& weights, int64_t share) {
    APPEAR_CHECK_EQ(linear.size(), weights.size());  // the readers give one weight per colour
    if (share < 1) throw InputError("acquisition: samples per input must be >= 1");
    ImageSamples r;
    r.pixels = int64_t(linear.size());
    double total = 0;
    for (size_t i = 0; i < linear.size(); ++i) {
        const Rgb& c = linear[i];
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) ||
            !(weights[i] >= 0) || !std::isfinite(weights[i])) {
            ++r.nonFinite;
            continue;
        }
        total += weights[i];
    }
    if (!(total > 0)) return r;
    for (size_t i = 0; i < linear.size(); ++i) {
        const Rgb& c = linear[i];
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) ||
            !(weights[i] > 0) || !std::isfinite(weights[i]))
            continue;
        hist.add(toSourceSpace(hist.space(), c), weights[i] * double(share) / total);
        ++r.kept, ++r.drawn;
    }
    return r;
}

}  // namespace appear
