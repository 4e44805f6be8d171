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

void Lut3D::interpolate(const Cell& cell, float out[3], LutInterpolation interpolation) const {
    const int* i0 = cell.i0;
    const float* f = cell.f;
    const size_t dr = 3, dg = 3 * size_t(m_size), db = 3 * size_t(m_size) * size_t(m_size);
    const float* p = &m_table[index(i0[0], i0[1], i0[2])];
    if (interpolation == LutInterpolation::Trilinear) {
        for (int c = 0; c < 3; ++c) {
            const float c00 = p[c] + f[0] * (p[dr + c] - p[c]);
            const float c10 = p[dg + c] + f[0] * (p[dg + dr + c] - p[dg + c]);
            const float c01 = p[db + c] + f[0] * (p[db + dr + c] - p[db + c]);
            const float c11 = p[db + dg + c] + f[0] * (p[db + dg + dr + c] - p[db + dg + c]);
            const float c0 = c00 + f[1] * (c10 - c00);
            const float c1 = c01 + f[1] * (c11 - c01);
            out[c] = c0 + f[2] * (c1 - c0);
        }
        return;
    }
    // Tetrahedral: walk from corner 000 to 111 along the axes in order of decreasing fraction.
    const float fr = f[0], fg = f[1], fb = f[2];
    size_t s1, s2;  // offsets of the 2nd and 3rd vertices of the tetrahedron
    float w0, w1, w2, w3;
    if (fr >= fg) {
        if (fg >= fb) {
            s1 = dr;
            s2 = dr + dg;
            w0 = 1 - fr;
            w1 = fr - fg;
            w2 = fg - fb;
            w3 = fb;
        } else if (fr >= fb) {
            s1 = dr;
            s2 = dr + db;
            w0 = 1 - fr;
            w1 = fr - fb;
            w2 = fb - fg;
            w3 = fg;
        } else {
            s1 = db;
            s2 = dr + db;
            w0 = 1 - fb;
            w1 = fb - fr;
            w2 = fr - fg;
            w3 = fg;
        }
    } else {
        if (fb >= fg) {
            s1 = db;
            s2 = dg + db;
            w0 = 1 - fb;
            w1 = fb - fg;
            w2 = fg - fr;
            w3 = fr;
        } else if (fb >= fr) {
            s1 = dg;
            s2 = dg + db;
            w0 = 1 - fg;
            w1 = fg - fb;
            w2 = fb - fr;
            w3 = fr;
        } else {
            s1 = dg;
            s2 = dg + dr;
            w0 = 1 - fg;
            w1 = fg - fr;
            w2 = fr - fb;
            w3 = fb;
        }
    }
    const size_t s3 = dr + dg + db;
    for (int c = 0; c < 3; ++c)
        out[c] = w0 * p[c] + w1 * p[s1 + c] + w2 * p[s2 + c] + w3 * p[s3 + c];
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
