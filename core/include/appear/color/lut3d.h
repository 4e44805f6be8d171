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
    // applyFloat at a cell found by cellOf.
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

}  // namespace appear
