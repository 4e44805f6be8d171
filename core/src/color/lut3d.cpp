#include <appear/color/lut3d.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

Lut3D::Lut3D(int size, const Rgb& domainMin, const Rgb& domainMax)
    : m_size(size), m_min(domainMin), m_max(domainMax) {
    if (size < 2 || size > 256)
        throw InputError("3D LUT size must be in [2, 256], got " + std::to_string(size));
    if (!(domainMax.r > domainMin.r && domainMax.g > domainMin.g && domainMax.b > domainMin.b))
        throw InputError("3D LUT domain must have max > min on every axis");
    const double lo[3] = {domainMin.r, domainMin.g, domainMin.b};
    const double hi[3] = {domainMax.r, domainMax.g, domainMax.b};
    for (int k = 0; k < 3; ++k) {
        m_lo[k] = lo[k];
        m_scale[k] = double(size - 1) / (hi[k] - lo[k]);
    }
    m_table.resize(3 * size_t(size) * size_t(size) * size_t(size));
    for (int b = 0; b < size; ++b)
        for (int g = 0; g < size; ++g)
            for (int r = 0; r < size; ++r) setEntry(r, g, b, nodeInput(r, g, b));
}

Lut3D Lut3D::fromFunction(int size, const std::function<Rgb(const Rgb&)>& f, const Rgb& domainMin,
                          const Rgb& domainMax, int nthreads) {
    Lut3D lut(size, domainMin, domainMax);
    parallelFor(
        0, int64_t(size) * size,
        [&](int64_t bg) {
            const int b = int(bg / size), g = int(bg % size);
            for (int r = 0; r < size; ++r) lut.setEntry(r, g, b, f(lut.nodeInput(r, g, b)));
        },
        nthreads);
    return lut;
}

Rgb Lut3D::nodeInput(int r, int g, int b) const {
    const double s = 1.0 / double(m_size - 1);
    return {m_min.r + (m_max.r - m_min.r) * r * s, m_min.g + (m_max.g - m_min.g) * g * s,
            m_min.b + (m_max.b - m_min.b) * b * s};
}

Rgb Lut3D::entry(int r, int g, int b) const {
    const float* e = &m_table[index(r, g, b)];
    return {e[0], e[1], e[2]};
}

void Lut3D::setEntry(int r, int g, int b, const Rgb& v) {
    float* e = &m_table[index(r, g, b)];
    e[0] = float(v.r);
    e[1] = float(v.g);
    e[2] = float(v.b);
}

void Lut3D::applyFloat(const float in[3], float out[3], LutInterpolation interpolation) const {
    interpolate(cellOf(in), out, interpolation);
}

Rgb Lut3D::apply(const Rgb& c, LutInterpolation interpolation) const {
    const float in[3] = {float(c.r), float(c.g), float(c.b)};
    float out[3];
    applyFloat(in, out, interpolation);
    return {out[0], out[1], out[2]};
}

void Lut3D::apply(ImageView image, LutInterpolation interpolation, int nthreads) const {
    if (image.channels < 3) throw InputError("3D LUT: the image needs 3 or more channels");
    parallelFor(
        0, image.height,
        [&](int64_t y) {
            for (int x = 0; x < image.width; ++x) {
                float* px = image.pixel(x, int(y));
                const float in[3] = {px[0], px[1], px[2]};
                applyFloat(in, px, interpolation);
            }
        },
        nthreads);
}

}  // namespace appear
