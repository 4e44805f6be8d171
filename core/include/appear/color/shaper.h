#pragma once

#include <string>
#include <vector>

namespace appear {

// A 1D shaper that lets a 3D lookup table over [0, 1]^3 cover scene-linear HDR values.
//
// e(x) = f * L*(x) / 100                               for 0 <= x <= 1
//        f + (1 - f) * log2(x) / stops                  for 1 < x <= 2^stops
// with f = sdrFraction and L* the CIE 1976 lightness of x taken as a luminance. The display range
// keeps most of the table's nodes (f = 0.85 gives a 65^3 table 55 intervals over [0, 1]) spaced
// evenly in lightness, so a table cell spans about as many CIEDE2000 units in the shadows as in
// the highlights (an sRGB-curve shaper had cells twice as wide in lightness near black: the max
// error of a baked fruit look over the photographs was 1.66 with it and 1.30 with L*, at 65^3);
// `stops` stops of highlights above 1 share the rest, so HDR input does not clamp at the cube's
// edge. Below 0 and above 2^stops the shaper clamps (a baked table cannot extrapolate; the direct
// transform does). NaN encodes as 0. decode() is the exact inverse on [0, 1].
struct HdrShaper {
    int stops = 4;              // 2^4 = 16: highlights up to 16 x diffuse white
    double sdrFraction = 0.85;  // share of the encoded range given to [0, 1]

    void validate() const;  // throws InputError: stops in [0, 16], fraction in (0, 1]
    double maxLinear() const;
    double encode(double linear) const;
    double decode(double encoded) const;
    std::string toString() const;
};

// One direction of a shaper as a float 1D table with linear interpolation, as a host's Lut1D
// applies it: encode over [0, maxLinear], or decode (inverse) over [0, 1]. NaN and values below
// the range read the first entry, values above it the last, so every output is finite.
class ShaperTable {
  public:
    ShaperTable(const HdrShaper& shaper, bool inverse,
                int entries = 4096);  // entries in [16, 65536]
    // Inline: hosts' inner loops call it three times a pixel.
    float operator()(float x) const {
        float u = x * m_scale;
        const float last = float(m_values.size() - 1);
        u = u > 0.0f ? (u < last ? u : last) : 0.0f;  // NaN fails the first test
        size_t i = size_t(u);
        if (i >= m_values.size() - 1) i = m_values.size() - 2;
        const float f = u - float(i);
        return m_values[i] + f * (m_values[i + 1] - m_values[i]);
    }
    const std::vector<float>& values() const { return m_values; }

  private:
    std::vector<float> m_values;
    float m_scale = 0;  // input -> table index
};

}  // namespace appear
