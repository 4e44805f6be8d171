#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <appear/color/types.h>

namespace appear {

// The colour space a manifold is learnt in (thesis §7.2.1: "source space").
enum class SourceSpace {
    LinearRgb,    // linear Rec.709 in [0, 1]^3
    SrgbEncoded,  // sRGB-encoded in [0, 1]^3
    Lab,          // CIELAB, L in [0, 100], a and b in [-128, 128]
};

const char* toString(SourceSpace s);
// Parses "linear" | "srgb" | "lab"; throws InputError otherwise.
SourceSpace parseSourceSpace(const std::string& text);
// The box of the space that the lattice covers: lo and hi per axis.
void sourceSpaceBounds(SourceSpace s, double lo[3], double hi[3]);
// A linear Rec.709 colour in the source space's coordinates.
Rgb toSourceSpace(SourceSpace s, const Rgb& linear);
// And back to linear Rec.709.
Rgb fromSourceSpace(SourceSpace s, const Rgb& coords);

// Density estimation on a regular lattice (thesis §7.2.2): a bins^3 histogram over the source
// space's box. Each bin keeps its sample count and the sum of its samples, so its point can be
// the samples' mean (less quantisation error than the bin centre) and histograms of shards of a
// collection can be merged by adding. Samples outside the box are not binned; they are counted.
class Histogram3 {
  public:
    // bins per axis in [8, 64] (thesis default 16).
    Histogram3(SourceSpace space, int bins = 16);

    // Adds one colour given in source-space coordinates, with a weight (> 0).
    void add(const Rgb& coords, double weight = 1.0);
    // Adds all of other's samples; throws InputError unless space and bins agree.
    void merge(const Histogram3& other);

    SourceSpace space() const { return m_space; }
    int bins() const { return m_bins; }
    double totalWeight() const { return m_total; }
    double outOfRangeWeight() const { return m_outOfRange; }
    // Weight and weighted sum of the bin at lattice index (i, j, k).
    double weight(int i, int j, int k) const { return m_weight[index(i, j, k)]; }
    Rgb binMean(int i, int j, int k) const;
    Rgb binCentre(int i, int j, int k) const;
    // Raw storage for serialisation: bins^3 weights and 3 * bins^3 sums, i fastest.
    const std::vector<double>& weights() const { return m_weight; }
    const std::vector<double>& sums() const { return m_sum; }
    // Rebuilds a histogram from raw storage (the inverse of weights()/sums()); validates sizes
    // and that every value is finite and weights are >= 0.
    static Histogram3 fromRaw(SourceSpace space, int bins, std::vector<double> weights,
                              std::vector<double> sums, double outOfRange);

  private:
    size_t index(int i, int j, int k) const {
        return (size_t(k) * size_t(m_bins) + size_t(j)) * size_t(m_bins) + size_t(i);
    }

    SourceSpace m_space;
    int m_bins;
    double m_lo[3], m_hi[3];
    std::vector<double> m_weight, m_sum;
    double m_total = 0, m_outOfRange = 0;
};

// Thresholding and clamping of the density (thesis §7.2.2).
struct DensityParams {
    double keepFraction = 0.15;  // α: the fraction of non-empty bins kept, densest first, (0, 1]
    double clampLow = 0.1;       // densities clamped to [clampLow, clampHigh] x mean density
    double clampHigh = 2.0;

    void validate() const;
    std::string toString() const;
};

// The compact colour point cloud b with density d (thesis Table 7.1): l points, l << samples.
struct CompactColors {
    SourceSpace space = SourceSpace::Lab;
    int bins = 16;
    std::vector<Rgb> points;                // source-space coordinates (bin means)
    std::vector<std::array<int, 3>> cells;  // lattice index of each point (for neighbours)
    std::vector<double> density;            // normalised: mean 1 before clamping
};

// Keeps the keepFraction densest non-empty bins (at least one; ties broken by lattice order, so
// the result is deterministic) and clamps their densities. Throws InputError for an empty
// histogram.
CompactColors compactColors(const Histogram3& histogram, const DensityParams& params = {});

}  // namespace appear
