#pragma once

#include <functional>
#include <vector>

#include <appear/color/types.h>
#include <appear/image/image.h>

namespace appear {

enum class LutInterpolation {
    Trilinear,    // 8 corners of the cell; C0-continuous, slightly blurs sharp features
    Tetrahedral,  // 4 corners of one of the cell's 6 tetrahedra; exact on the grey axis
};

// A 3D lookup table: size^3 RGB entries on a regular grid over [domainMin, domainMax] per axis.
// Entry (r, g, b) holds f(domainMin + (r, g, b) / (size - 1) * (domainMax - domainMin)).
// Inputs outside the domain are clamped to the cube's faces (as OpenColorIO does); NaN inputs are
// treated as the domain minimum, so every output is finite when the table is.
class Lut3D {
  public:
    // An identity table of size^3 entries; size in [2, 256].
    explicit Lut3D(int size, const Rgb& domainMin = {0, 0, 0}, const Rgb& domainMax = {1, 1, 1});
    // A table sampling f at the grid nodes (evaluated in parallel; f must be thread-safe).
    static Lut3D fromFunction(int size, const std::function<Rgb(const Rgb&)>& f,
                              const Rgb& domainMin = {0, 0, 0}, const Rgb& domainMax = {1, 1, 1},
                              int nthreads = 0);

    int size() const { return m_size; }
    const Rgb& domainMin() const { return m_min; }
    const Rgb& domainMax() const { return m_max; }
    // The input colour of grid node (r, g, b).
    Rgb nodeInput(int r, int g, int b) const;
    // Entry access; red varies fastest in memory.
    Rgb entry(int r, int g, int b) const;
    void setEntry(int r, int g, int b, const Rgb& value);
    const std::vector<float>& table() const { return m_table; }

    Rgb apply(const Rgb& c, LutInterpolation interpolation) const;
    // The float inner loop: one colour (in and out may alias).
    void applyFloat(const float in[3], float out[3], LutInterpolation interpolation) const;
    // Where applyFloat interpolates for `in` (the same clamping and NaN rule): the cell's lower
    // corner, its node index r + size (g + size b), and the fractions within it. A lazily filled
    // table checks that cell's corners before interpolating there.
    struct Cell {
        int i0[3];
        float f[3];
        size_t node;
    };
    Cell cellOf(const float in[3]) const {
        Cell c;
        locate(in, c.i0, c.f);
        c.node =
            (size_t(c.i0[2]) * size_t(m_size) + size_t(c.i0[1])) * size_t(m_size) + size_t(c.i0[0]);
        return c;
    }
    // applyFloat at a cell found by cellOf (inline, below: the per-pixel kernel of every table).
    void interpolate(const Cell& cell, float out[3], LutInterpolation interpolation) const;
    // Applies the table to the first three channels of every pixel, in place.
    void apply(ImageView image, LutInterpolation interpolation, int nthreads = 0) const;

  private:
    // The cell's lower corner and the fractions within it, per axis (inline: per pixel).
    void locate(const float in[3], int i0[3], float f[3]) const {
        const float last = float(m_size - 1);
        for (int k = 0; k < 3; ++k) {
            float t = float((double(in[k]) - m_lo[k]) * m_scale[k]);
            // NaN fails the first test and lands on 0; documented in the header.
            t = t > 0.0f ? (t < last ? t : last) : 0.0f;
            int i = int(t);
            if (i > m_size - 2) i = m_size - 2;
            i0[k] = i;
            f[k] = t - float(i);
        }
    }
    size_t index(int r, int g, int b) const {
        return 3 * ((size_t(b) * size_t(m_size) + size_t(g)) * size_t(m_size) + size_t(r));
    }

    int m_size;
    Rgb m_min, m_max;
    double m_lo[3];     // domain minimum per axis
    double m_scale[3];  // (size - 1) / (max - min) per axis: input -> grid coordinate
    std::vector<float> m_table;
};

inline void Lut3D::interpolate(const Cell& cell, float out[3],
                               LutInterpolation interpolation) const {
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

}  // namespace appear
