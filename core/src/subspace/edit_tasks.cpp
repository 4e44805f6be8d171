#include <appear/subspace/edit_tasks.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <appear/color/convert_image.h>
#include <appear/image/compose.h>
#include <appear/subspace/canvas.h>
#include <appear/subspace/flow.h>
#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {

const char* toString(EditTaskKind kind) {
    switch (kind) {
        case EditTaskKind::Colour:
            return "colour";
        case EditTaskKind::Shape:
            return "shape";
        case EditTaskKind::Warp:
            return "warp";
    }
    return "?";
}

void EditTaskParams::validate() const {
    for (double a : hueRotations)
        if (!std::isfinite(a)) throw InputError("edit tasks: a hue rotation is not finite");
    auto fraction = [](double v) { return std::isfinite(v) && v > 0 && v < 1; };
    if (strokes < 1 || moves < 1) throw InputError("edit tasks: give at least one stroke and move");
    if (!fraction(strokeRadius) || !fraction(warpAmplitude) || !fraction(warpScale))
        throw InputError("edit tasks: radius, amplitude and scale are fractions in (0, 1)");
    if (!(std::isfinite(padding) && padding >= 0 && padding <= 1))
        throw InputError("edit tasks: the padding must be in [0, 1]");
    if (!(std::isfinite(classShapeShare) && classShapeShare > 0 && classShapeShare <= 1))
        throw InputError("edit tasks: the class shape share must be in (0, 1]");
}

namespace {

bool opaque(const Image& im, int x, int y) {
    return x >= 0 && y >= 0 && x < im.width() && y < im.height() && im.at(x, y, 3) >= 0.99f;
}

// Up to `count` points of `im` where a disc of `radius` is opaque throughout, at least
// 2.5 radii apart, drawn by rejection from the opaque pixels.
std::vector<std::pair<int, int>> spreadPoints(const Image& im, int count, int radius, Rng& rng) {
    std::vector<std::pair<int, int>> candidates, chosen;
    for (int y = 0; y < im.height(); ++y)
        for (int x = 0; x < im.width(); ++x)
            if (opaque(im, x, y)) candidates.emplace_back(x, y);
    auto discOpaque = [&](int cx, int cy) {
        for (int dy = -radius; dy <= radius; ++dy)
            for (int dx = -radius; dx <= radius; ++dx)
                if (dx * dx + dy * dy <= radius * radius && !opaque(im, cx + dx, cy + dy))
                    return false;
        return true;
    };
    const double apart = 2.5 * radius;
    for (int attempt = 0; attempt < 2000 && int(chosen.size()) < count && !candidates.empty();
         ++attempt) {
        const auto [x, y] = candidates[rng.uniformInt(uint32_t(candidates.size()))];
        bool far = true;
        for (const auto& [px, py] : chosen) far = far && std::hypot(px - x, py - y) >= apart;
        if (far && discOpaque(x, y)) chosen.emplace_back(x, y);
    }
    return chosen;
}

// CIELAB mean and standard deviation per channel over the opaque pixels.
void labStatistics(const Image& lab, const Image& rgba, double mean[3], double sd[3]) {
    double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0}, n = 0;
    for (int y = 0; y < lab.height(); ++y)
        for (int x = 0; x < lab.width(); ++x) {
            if (!(rgba.at(x, y, 3) >= 0.5f)) continue;
            for (int c = 0; c < 3; ++c)
                sum[c] += lab.at(x, y, c), sum2[c] += lab.at(x, y, c) * lab.at(x, y, c);
            ++n;
        }
    for (int c = 0; c < 3; ++c) {
        mean[c] = n > 0 ? sum[c] / n : 0;
        sd[c] = n > 0 ? std::sqrt(std::max(0.0, sum2[c] / n - mean[c] * mean[c])) : 0;
    }
}

Image labOf(const Image& rgba) {
    Image rgb(rgba.width(), rgba.height(), 3), lab(rgba.width(), rgba.height(), 3);
    for (int y = 0; y < rgba.height(); ++y)
        for (int x = 0; x < rgba.width(); ++x)
            for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = rgba.at(x, y, c);
    linearRgbToLabImage(rgb.view(), lab.view());
    return lab;
}

// The member's colours as CIELAB values, mapped back into the member (clipped to the cube where
// a mapped colour leaves it); transparent pixels untouched.
Image fromLab(const Image& member, Image lab) {
    const int w = member.width(), h = member.height();
    Image rgb(w, h, 3);
    labToLinearRgbImage(lab.view(), rgb.view());
    Image out = member;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (member.at(x, y, 3) == 0) continue;
            for (int c = 0; c < 3; ++c) {
                const float v = rgb.at(x, y, c);
                out.at(x, y, c) = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
            }
        }
    return out;
}

Image paletteTransferred(const Image& member, const Image& palette) {
    Image lab = labOf(member);
    double m[3], sd[3], pm[3], psd[3];
    labStatistics(lab, member, m, sd);
    labStatistics(labOf(palette), palette, pm, psd);
    for (int y = 0; y < lab.height(); ++y)
        for (int x = 0; x < lab.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                const double scale = sd[c] > 1e-6 ? psd[c] / sd[c] : 1.0;  // a flat channel shifts
                lab.at(x, y, c) = float((lab.at(x, y, c) - m[c]) * scale + pm[c]);
            }
    return fromLab(member, std::move(lab));
}

Image hueRotated(const Image& member, double degrees) {
    Image lab = labOf(member);
    const double t = degrees * std::numbers::pi / 180, cs = std::cos(t), sn = std::sin(t);
    for (int y = 0; y < lab.height(); ++y)
        for (int x = 0; x < lab.width(); ++x) {
            const double a = lab.at(x, y, 1), b = lab.at(x, y, 2);
            lab.at(x, y, 1) = float(cs * a - sn * b), lab.at(x, y, 2) = float(sn * a + cs * b);
        }
    return fromLab(member, std::move(lab));
}

EditTask colourTask(const Image& member, Image start, std::string label, const EditTaskParams& p,
                    Rng& rng) {
    EditTask t;
    t.kind = EditTaskKind::Colour;
    t.label = std::move(label);
    t.target = member;
    t.start = std::move(start);
    const int w = member.width(), h = member.height();
    const int radius = std::max(1, int(std::lround(p.strokeRadius * std::max(w, h))));
    t.strokes = Image(w, h, 4, 0.0f);
    for (const auto& [cx, cy] : spreadPoints(member, p.strokes, radius, rng)) {
        double sum[3] = {0, 0, 0};
        int count = 0;
        for (int pass = 0; pass < 2; ++pass)
            for (int dy = -radius; dy <= radius; ++dy)
                for (int dx = -radius; dx <= radius; ++dx) {
                    if (dx * dx + dy * dy > radius * radius) continue;
                    if (pass == 0) {
                        for (int c = 0; c < 3; ++c) sum[c] += member.at(cx + dx, cy + dy, c);
                        ++count;
                    } else {
                        for (int c = 0; c < 3; ++c)
                            t.strokes.at(cx + dx, cy + dy, c) = float(sum[c] / count);
                        t.strokes.at(cx + dx, cy + dy, 3) = 1;
                    }
                }
    }
    return t;
}

// start(x) = member(x + d(x)) by the two Gaussian bumps of EditTaskParams.
Flow bumpWarp(int w, int h, const EditTaskParams& p, Rng& rng) {
    const double size = std::max(w, h), sigma = p.warpScale * size;
    const double amplitude = p.warpAmplitude * size;
    struct Bump {
        double x, y, dx, dy;
    };
    std::vector<Bump> bumps;
    for (int k = 0; k < 2; ++k) {
        const double angle = 2 * std::numbers::pi * rng.uniformDouble();
        bumps.push_back({w * (0.25 + 0.5 * rng.uniformDouble()),
                         h * (0.25 + 0.5 * rng.uniformDouble()), amplitude * std::cos(angle),
                         amplitude * std::sin(angle)});
    }
    Flow flow(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double dx = 0, dy = 0;
            for (const Bump& b : bumps) {
                const double r2 =
                    (x + 0.5 - b.x) * (x + 0.5 - b.x) + (y + 0.5 - b.y) * (y + 0.5 - b.y);
                const double g = std::exp(-r2 / (2 * sigma * sigma));
                dx += g * b.dx, dy += g * b.dy;
            }
            flow.set(x, y, float(dx), float(dy));
        }
    return flow;
}

// The member as the start pulls it (start(x) = member(x + d(x))), with moves from the start's
// points to where they lie on the member.
EditTask shapeTask(const Image& member, const Flow& flow, EditTaskKind kind, std::string label,
                   const EditTaskParams& p, Rng& rng) {
    EditTask t;
    t.kind = kind;
    t.label = std::move(label);
    t.target = member;
    t.start = warpRgbaByFlow(member.view(), flow);
    const int radius =
        std::max(1, int(std::lround(p.strokeRadius * std::max(member.width(), member.height()))));
    for (const auto& [x, y] : spreadPoints(t.start, p.moves, radius, rng)) {
        PointMove m;
        m.fromX = x + 0.5, m.fromY = y + 0.5;
        m.toX = m.fromX + flow.dx(x, y), m.toY = m.fromY + flow.dy(x, y);
        t.moves.push_back(m);
    }
    return t;
}

}  // namespace

Image paddedMember(ConstImageView member, double padding) {
    const int m = int(std::lround(padding * std::max(member.width, member.height)));
    Image out(member.width + 2 * m, member.height + 2 * m, 4, 0.0f);
    pasteRgba(out.view(), member, m, m);
    return out;
}

Flow classShapeWarp(const Flow& toMember, int width, int height, double share, int nthreads) {
    const int N = toMember.width();
    Flow h(N, toMember.height());
    for (int y = 0; y < h.height(); ++y)
        for (int x = 0; x < N; ++x)
            h.set(x, y, float((1 - share) * toMember.dx(x, y)),
                  float((1 - share) * toMember.dy(x, y)));
    const Flow onCanvas = composeFlows(invertFlow(h, 30, nthreads), toMember, nthreads);
    const CanvasRegion r = canvasRegion(width, height, N);
    Flow cropped;
    cropped.field = Image::copyOf(onCanvas.field.view().region(r.x, r.y, r.width, r.height));
    return resizeFlow(cropped, width, height, nthreads);
}

std::vector<EditTask> makeEditTasks(ConstImageView member, const EditTaskParams& params,
                                    uint64_t memberIndex, const Image* palette,
                                    const Flow* classShape) {
    params.validate();
    if (member.channels < 4) throw InputError("edit tasks: the member needs an alpha channel");
    const Image m = paddedMember(member, params.padding);
    if (classShape && (classShape->width() != m.width() || classShape->height() != m.height()))
        throw InputError("edit tasks: the class shape warp is " +
                         std::to_string(classShape->width()) + "x" +
                         std::to_string(classShape->height()) + " but the padded member is " +
                         std::to_string(m.width()) + "x" + std::to_string(m.height()));
    bool any = false;
    for (int y = 0; y < m.height() && !any; ++y)
        for (int x = 0; x < m.width() && !any; ++x) any = opaque(m, x, y);
    if (!any) throw InputError("edit tasks: the member has no opaque pixels");
    Rng rng(params.seed, 2 * memberIndex + 1);
    std::vector<EditTask> tasks;
    for (double degrees : params.hueRotations)
        tasks.push_back(
            colourTask(m, hueRotated(m, degrees),
                       "hue " + std::string(degrees >= 0 ? "+" : "") + std::to_string(int(degrees)),
                       params, rng));
    if (params.paletteTask && palette != nullptr) {
        if (palette->channels() < 4)
            throw InputError("edit tasks: the palette member needs an alpha channel");
        tasks.push_back(colourTask(m, paletteTransferred(m, *palette), "palette", params, rng));
    }
    // The warp first, so its draws are the same with and without the class shape task.
    tasks.push_back(shapeTask(m, bumpWarp(m.width(), m.height(), params, rng), EditTaskKind::Warp,
                              "warp", params, rng));
    if (classShape)
        tasks.push_back(shapeTask(m, *classShape, EditTaskKind::Shape, "class shape", params, rng));
    return tasks;
}

}  // namespace appear
