#include "bench_images.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <appear/image/resize.h>
#include <appear/util/rng.h>

#ifdef APPEAR_BENCH_HAVE_OIIO
#include <appear/oiio/image_io.h>
#endif

namespace appear::bench {

std::string samplesRoot() {
    if (const char* s = std::getenv("APPEAR_SAMPLES"); s && *s) return s;
    if (const char* h = std::getenv("HOME")) return std::string(h) + "/.cache/appear/samples";
    return "";
}

std::string findSample(const std::string& name) {
    const std::string root = samplesRoot();
    std::error_code ec;
    if (root.empty() || !std::filesystem::is_directory(root, ec)) return "";
    for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
         it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
        if (it->path().filename() == name) return it->path().string();
    return "";
}

namespace {

Image synthetic(int size) {
    Image img(size, size, 3);
    Rng rng(12345);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const bool disc = std::hypot(x - size * 0.5, y - size * 0.5) < size * 0.3;
            for (int c = 0; c < 3; ++c)
                img.at(x, y, c) =
                    float((disc ? 0.6 : 0.15) + 0.2 * (double(x) / size) * (c + 1) / 3 +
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

Image benchPhoto12(const double gains[3]) {
    const Image tile = benchPhoto(1000);
    Image out(4000, 3000, 3);
    for (int y = 0; y < 3000; ++y)
        for (int x = 0; x < 4000; ++x) {
            const float* s = tile.data() +
                             (size_t(y % 1000) * 1000 + size_t(x % 1000)) * size_t(tile.channels());
            float* d = out.data() + 3 * (size_t(y) * 4000 + size_t(x));
            for (int c = 0; c < 3; ++c) d[c] = float(s[c] * gains[c]);
        }
    return out;
}

std::vector<Image> benchSampleImages(const std::string& suffix, int max, std::string* source) {
    std::vector<Image> out;
#ifdef APPEAR_BENCH_HAVE_OIIO
    const std::string root = samplesRoot();
    std::error_code ec;
    if (root.empty() || !std::filesystem::is_directory(root, ec)) return out;
    std::string folder;
    for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
         it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        const std::string p = it->path().generic_string();
        if (it->is_directory(ec) && p.size() >= suffix.size() &&
            p.compare(p.size() - suffix.size(), suffix.size(), suffix) == 0) {
            folder = p;
            break;
        }
    }
    if (folder.empty()) return out;
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(folder, ec))
        if (e.path().extension() == ".png") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
        if (int(out.size()) >= max) break;
        oiio::LoadedImage img = oiio::readImage(f);
        if (img.hasAlpha) out.push_back(std::move(img.image));
    }
    if (source) *source = folder + " (" + std::to_string(out.size()) + " images)";
#else
    (void)suffix, (void)max, (void)source;
#endif
    return out;
}

}  // namespace appear::bench
