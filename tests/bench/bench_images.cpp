#include "bench_images.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <appear/image/resize.h>
#include <appear/util/rng.h>

#ifdef APPEAR_BENCH_HAVE_OIIO
#include <appear/oiio/image_io.h>
#endif

namespace appear::bench {

namespace {

std::string findSample(const std::string& name) {
    std::string root;
    if (const char* s = std::getenv("APPEAR_SAMPLES"); s && *s) root = s;
    else if (const char* h = std::getenv("HOME")) root = std::string(h) + "/.cache/appear/samples";
    std::error_code ec;
    if (root.empty() || !std::filesystem::is_directory(root, ec)) return "";
    for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
         it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
        if (it->path().filename() == name) return it->path().string();
    return "";
}

Image synthetic(int size) {
    Image img(size, size, 3);
    Rng rng(12345);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const bool disc = std::hypot(x - size * 0.5, y - size * 0.5) < size * 0.3;
            for (int c = 0; c < 3; ++c)
                img.at(x, y, c) = float((disc ? 0.6 : 0.15) + 0.2 * (double(x) / size) * (c + 1) / 3 +
                                        0.03 * rng.normal());
        }
    return img;
}

}  // namespace

Image benchPhoto(int size, std::string* source) {
#ifdef APPEAR_BENCH_HAVE_OIIO
    const std::string path = findSample("baboon.jpg");
    if (!path.empty()) {
        if (source) *source = "opencv-doc baboon.jpg";
        const Image full = oiio::readImage(path).image;
        // Bicubic upsampling overshoots [0, 1] near edges; an 8-bit photo never does.
        Image img = resize(full, size, size);
        for (float& v : img.values()) v = v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v);
        return img;
    }
#endif
    if (source) *source = "synthetic texture (samples not fetched)";
    return synthetic(size);
}

}  // namespace appear::bench
