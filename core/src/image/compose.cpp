#include <appear/image/compose.h>

#include <algorithm>

namespace appear {

void fillRect(ImageView image, int x, int y, int w, int h, const float* values) {
    const int x0 = std::max(0, x), y0 = std::max(0, y);
    const int x1 = std::min(image.width, x + w), y1 = std::min(image.height, y + h);
    for (int yy = y0; yy < y1; ++yy)
        for (int xx = x0; xx < x1; ++xx)
            std::copy(values, values + image.channels, image.pixel(xx, yy));
}

void pasteRgba(ImageView dst, ConstImageView src, int x, int y) {
    requireChannels(dst, 4, "paste");
    const int x0 = std::max(0, -x), y0 = std::max(0, -y);
    const int x1 = std::min(src.width, dst.width - x), y1 = std::min(src.height, dst.height - y);
    for (int sy = y0; sy < y1; ++sy)
        for (int sx = x0; sx < x1; ++sx) {
            const float* s = src.pixel(sx, sy);
            float* d = dst.pixel(x + sx, y + sy);
            for (int c = 0; c < 3; ++c) d[c] = s[src.channels >= 3 ? c : 0];
            d[3] = src.channels >= 4 ? s[3] : 1.0f;
        }
}

Image flattenOver(ConstImageView rgba, const float background[3], float alpha) {
    requireChannels(rgba, 4, "flatten");
    Image out(rgba.width, rgba.height, 4);
    for (int y = 0; y < rgba.height; ++y)
        for (int x = 0; x < rgba.width; ++x) {
            const float* s = rgba.pixel(x, y);
            float* d = out.pixel(x, y);
            for (int c = 0; c < 3; ++c) d[c] = s[c] * s[3] + background[c] * (1 - s[3]);
            d[3] = alpha;
        }
    return out;
}

}  // namespace appear
