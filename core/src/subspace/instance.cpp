#include <appear/subspace/instance.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <appear/image/fill_holes.h>
#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {
namespace {

float coverageAt(std::span<const float> coverage, size_t i) {
    const float c = coverage[i];
    return std::isfinite(c) ? std::clamp(c, 0.0f, 1.0f) : 0.0f;
}

void requireCoverage(std::span<const float> coverage, ConstImageView photo) {
    APPEAR_CHECK_EQ(coverage.size(), size_t(photo.pixelCount()));  // one value per pixel
}

// The bounding box of the pixels covered above 1/255; empty when none is.
PixelBox coveredBox(std::span<const float> coverage, int width, int height) {
    int x0 = width, y0 = height, x1 = -1, y1 = -1;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (coverageAt(coverage, size_t(y) * width + x) > 1.0f / 255)
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
                y1 = std::max(y1, y);
    return x1 < 0 ? PixelBox{} : PixelBox{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

// Where the photo shows only background: neither covered nor within kEdgeReach pixels of a
// covered pixel. An anti-aliased edge mixes the instance into the background's pixels beside it;
// filling from those would leave a ghost of the old outline.
constexpr int kEdgeReach = 2;

std::vector<float> backgroundWeights(std::span<const float> coverage, int width, int height) {
    std::vector<float> known(coverage.size(), 1.0f);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (coverageAt(coverage, size_t(y) * width + x) <= 1.0f / 255) continue;
            for (int v = std::max(0, y - kEdgeReach); v <= std::min(height - 1, y + kEdgeReach);
                 ++v)
                for (int u = std::max(0, x - kEdgeReach); u <= std::min(width - 1, x + kEdgeReach);
                     ++u)
                    known[size_t(v) * width + u] = 0.0f;
        }
    return known;
}

// Only pixels near the instance change, so the fill runs on its bounding box grown by the edge
// reach and some known context around it, not on the whole photograph.
constexpr int kFillContext = 16;

void fillInstance(Image& photo, std::span<const float> coverage, int nthreads) {
    const int w = photo.width(), h = photo.height();
    const PixelBox covered = coveredBox(coverage, w, h);
    if (covered.empty()) return;  // nothing covered: nothing to fill
    const int grow = kEdgeReach + kFillContext;
    const int x0 = std::max(0, covered.x - grow), y0 = std::max(0, covered.y - grow);
    const int x1 = std::min(w - 1, covered.x + covered.width - 1 + grow),
              y1 = std::min(h - 1, covered.y + covered.height - 1 + grow);
    const int rw = x1 - x0 + 1, rh = y1 - y0 + 1;
    std::vector<float> regionCoverage(size_t(rw) * size_t(rh));
    for (int y = 0; y < rh; ++y)
        for (int x = 0; x < rw; ++x)
            regionCoverage[size_t(y) * rw + x] =
                coverageAt(coverage, size_t(y0 + y) * w + size_t(x0 + x));
    const std::vector<float> known = backgroundWeights(regionCoverage, rw, rh);
    const Image filled = fillHoles(photo.view().region(x0, y0, rw, rh), known, nthreads);
    for (int y = 0; y < rh; ++y)
        for (int x = 0; x < rw; ++x)
            if (known[size_t(y) * rw + x] < 1)
                for (int k = 0; k < photo.channels(); ++k)
                    photo.at(x0 + x, y0 + y, k) = filled.at(x, y, k);
}

}  // namespace

PixelBox instanceBox(std::span<const float> coverage, int width, int height, double margin) {
    APPEAR_CHECK_EQ(coverage.size(), size_t(width) * size_t(std::max(height, 0)));
    if (!(std::isfinite(margin) && margin >= 0))
        throw InputError("instance: the margin must be finite and >= 0");
    const PixelBox c = coveredBox(coverage, width, height);
    if (c.empty()) throw InputError("instance: the mask marks no pixel (nothing to edit)");
    const int mx = int(std::ceil(margin * c.width)), my = int(std::ceil(margin * c.height));
    PixelBox b;
    b.x = std::max(0, c.x - mx), b.y = std::max(0, c.y - my);
    b.width = std::min(width, c.x + c.width + mx) - b.x,
    b.height = std::min(height, c.y + c.height + my) - b.y;
    return b;
}

Image cutInstance(ConstImageView photo, std::span<const float> coverage, const PixelBox& box) {
    requireChannels(photo, 3, "instance: the photograph");
    requireCoverage(coverage, photo);
    if (box.empty() || box.x < 0 || box.y < 0 || box.x + box.width > photo.width ||
        box.y + box.height > photo.height)
        throw InputError("instance: the box does not lie inside the photograph");
    Image out(box.width, box.height, 4);
    for (int y = 0; y < box.height; ++y)
        for (int x = 0; x < box.width; ++x) {
            const float* p = photo.pixel(box.x + x, box.y + y);
            float* q = out.pixel(x, y);
            for (int k = 0; k < 3; ++k) q[k] = p[k];
            const float own = photo.channels >= 4
                                  ? (std::isfinite(p[3]) ? std::clamp(p[3], 0.0f, 1.0f) : 0.0f)
                                  : 1.0f;
            q[3] = own * coverageAt(coverage, size_t(box.y + y) * photo.width + size_t(box.x + x));
        }
    return out;
}

void translateEdit(ImageEdit& e, double dx, double dy) {
    for (PointMove& m : e.moves) m.fromX += dx, m.toX += dx, m.fromY += dy, m.toY += dy;
    for (PointMove& c : e.correspondences)
        c.fromX += dx, c.fromY += dy;  // the reference's side stays on its canvas
}

ImageEdit editOfInstance(const ImageEdit& e, const PixelBox& box) {
    ImageEdit out = e;
    translateEdit(out, -box.x, -box.y);
    if (!e.strokes.empty()) {
        if (box.x + box.width > e.strokes.width() || box.y + box.height > e.strokes.height())
            throw InputError("instance: the strokes must have the photograph's size");
        out.strokes = Image::copyOf(e.strokes.view().region(box.x, box.y, box.width, box.height));
    }
    return out;
}

Image pasteInstance(ConstImageView photo, std::span<const float> coverage, const PixelBox& box,
                    const Image& edited, PasteMode mode, int dx, int dy, int nthreads) {
    requireChannels(photo, 3, "instance: the photograph");
    if (mode == PasteMode::InPlace || !coverage.empty()) requireCoverage(coverage, photo);
    if (edited.width() != box.width || edited.height() != box.height || edited.channels() != 4)
        throw InputError("instance: the edited instance must be RGBA of the box's size");
    Image out;
    if (mode == PasteMode::InPlace) {
        out = Image::copyOf(photo);
        fillInstance(out, coverage, nthreads);
        dx = dy = 0;
    } else {
        out = Image::copyOf(photo);
    }
    const int c = out.channels();
    for (int y = 0; y < box.height; ++y) {
        const int ty = box.y + y + dy;
        if (ty < 0 || ty >= out.height()) continue;
        for (int x = 0; x < box.width; ++x) {
            const int tx = box.x + x + dx;
            if (tx < 0 || tx >= out.width()) continue;
            const float* e = edited.pixel(x, y);
            const float a = std::isfinite(e[3]) ? std::clamp(e[3], 0.0f, 1.0f) : 0.0f;
            if (a <= 0) continue;
            float* q = out.pixel(tx, ty);
            // "Over" with the photo's colour taken as premultiplied by its alpha where it has one.
            const float below = c >= 4 ? q[3] : 1.0f, outAlpha = a + (1 - a) * below;
            for (int k = 0; k < 3; ++k)
                q[k] = outAlpha > 0 ? (a * e[k] + (1 - a) * below * q[k]) / outAlpha : 0.0f;
            if (c >= 4) q[3] = outAlpha;
        }
    }
    return out;
}

InstanceCut cutOut(ConstImageView photo, std::span<const float> mask, const ImageEdit& e,
                   double margin) {
    requireChannels(photo, 3, "instance: the photograph");
    if (mask.empty()) return {asRgba(photo), e, PixelBox{0, 0, photo.width, photo.height}};
    const PixelBox box = instanceBox(mask, photo.width, photo.height, margin);
    return {cutInstance(photo, mask, box), editOfInstance(e, box), box};
}

Image placeEdited(ConstImageView photo, std::span<const float> mask, const InstanceCut& cut,
                  const Image& edited, PasteMode mode, int dx, int dy, int nthreads) {
    // Without a mask the image is the instance: in place the edit is the result, and a clone goes
    // over the image as it is.
    if (mask.empty() && mode == PasteMode::InPlace) return edited;
    return pasteInstance(photo, mask, cut.box, edited, mode, dx, dy, nthreads);
}

}  // namespace appear
