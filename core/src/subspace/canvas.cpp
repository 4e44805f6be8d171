#include <appear/subspace/canvas.h>

#include <algorithm>
#include <cmath>

#include <appear/color/convert_image.h>
#include <appear/image/resize.h>
#include <appear/util/error.h>

namespace appear {

Image toCanvas(ConstImageView image, const CanvasParams& params, int nthreads) {
    if (image.empty() || image.channels < 3)
        throw InputError("canvas: the image is empty or has fewer than three channels");
    if (params.size < 8) throw InputError("canvas: the size must be at least 8 pixels");
    const int n = params.size;
    const CanvasRegion region = canvasRegion(image.width, image.height, n);
    const int w = region.width, h = region.height;
    // Premultiplied RGBA, so that resizing does not bleed hidden colours into the edge.
    Image pre(image.width, image.height, 4);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* p = image.pixel(x, y);
            const float a = image.channels >= 4
                                ? std::clamp(std::isfinite(p[3]) ? p[3] : 0.0f, 0.0f, 1.0f)
                                : 1.0f;
            float* o = pre.pixel(x, y);
            for (int c = 0; c < 3; ++c)
                o[c] = std::isfinite(p[c]) ? std::max(p[c], 0.0f) * a : 0.0f;
            o[3] = a;
        }
    const Image small = resize(pre.view(), w, h, nthreads);
    Image out(n, n, 4);
    const int ox = region.x, oy = region.y;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            float* o = out.pixel(x, y);
            const bool inside = x >= ox && x < ox + w && y >= oy && y < oy + h;
            const float* s = inside ? small.pixel(x - ox, y - oy) : nullptr;
            const float a = s ? std::clamp(s[3], 0.0f, 1.0f) : 0.0f;
            for (int c = 0; c < 3; ++c)
                o[c] = a > 1e-6f ? std::max(s[c], 0.0f) / a : params.background[c];
            o[3] = a;
        }
    return out;
}

CanvasRegion canvasRegion(int width, int height, int size) {
    const double scale = double(size) / std::max(std::max(width, height), 1);
    CanvasRegion r;
    r.width = std::clamp(int(std::lround(width * scale)), 1, size),
    r.height = std::clamp(int(std::lround(height * scale)), 1, size);
    r.x = (size - r.width) / 2, r.y = (size - r.height) / 2;
    return r;
}

Image canvasLab(ConstImageView canvas, const CanvasParams& params, int nthreads) {
    if (canvas.empty() || canvas.channels < 3)
        throw InputError("canvas: the canvas is empty or has fewer than three channels");
    Image rgb(canvas.width, canvas.height, 3);
    for (int y = 0; y < canvas.height; ++y)
        for (int x = 0; x < canvas.width; ++x) {
            const float* p = canvas.pixel(x, y);
            const float a = canvas.channels >= 4 ? std::clamp(p[3], 0.0f, 1.0f) : 1.0f;
            for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = a * p[c] + (1 - a) * params.background[c];
        }
    Image lab(canvas.width, canvas.height, 3);
    linearRgbToLabImage(rgb.view(), lab.view(), nthreads);
    return lab;
}

}  // namespace appear
