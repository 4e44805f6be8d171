#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace appear {

// A scalar quantiser trained on samples: the Lloyd–Max quantiser, 2^bits reconstruction levels
// placed where the samples are (each level the weighted mean of its cell, each threshold the
// midpoint of two levels), so that the weighted squared error over the training samples is a
// local minimum. Against a uniform quantiser over the samples' range it spends its levels on the
// dense part of the distribution instead of on the range's empty tails: the "data-driven" half
// of the thesis's compression (§7.4.2; the manifold's coordinates are the other half).
//
// Codes are indices of levels; values outside the training range code to the end levels (a
// clamp); NaN codes to 0. Levels ascend; a training set with fewer distinct values than levels
// leaves some levels repeated (those codes are never produced).
// What a codebook assumes beyond its training samples: uniformShare of the mass spread evenly over
// [lo, hi] (NaN: the samples' range). Without it Lloyd–Max fits the training set alone, and a
// colour of a new image that the training images lacked is clamped to a far level; on the
// samples' classes (tests/bench/sweep_compression.cpp) that cost more than the levels gained.
struct CodebookPrior {
    double uniformShare = kDefaultUniformShare;
    double lo = std::numeric_limits<double>::quiet_NaN(),
           hi = std::numeric_limits<double>::quiet_NaN();
    static constexpr double kDefaultUniformShare = 0.3;
};

class ScalarCodebook {
  public:
    ScalarCodebook() = default;  // no levels: codes nothing (0 bits)
    // From ascending finite levels, e.g. as read from a file; throws InputError otherwise (a
    // count that is not a power of two up to 2^16 included).
    explicit ScalarCodebook(std::vector<double> levels);
    // Lloyd–Max on (value, weight) samples; non-finite values and non-positive weights are left
    // out. No usable sample gives 2^bits levels at 0. bits in [1, 16].
    static ScalarCodebook fit(std::span<const float> values, std::span<const float> weights,
                              int bits, const CodebookPrior& prior = {});

    int bits() const { return m_bits; }
    bool empty() const { return m_levels.empty(); }
    const std::vector<double>& levels() const { return m_levels; }
    // The level whose cell holds v (a value on a threshold goes up). Inline: an encoder calls it
    // three times per pixel. A uniform grid over the thresholds' span gives each value a start
    // code (the cell's left edge's), and a short forward scan finishes: 1–2 comparisons where a
    // binary search over 2^bits thresholds would take bits mispredicted branches.
    uint16_t code(double v) const {
        const size_t n = m_thresholds.size();
        if (n == 0 || !(v >= m_thresholds.front())) return 0;  // also NaN
        if (v >= m_thresholds.back()) return uint16_t(n);
        size_t c =
            m_grid[std::min(size_t((v - m_thresholds.front()) * m_gridScale), m_grid.size() - 1)];
        while (v >= m_thresholds[c]) ++c;  // stops: v < thresholds.back()
        return uint16_t(c);
    }
    double value(uint16_t code) const {
        return m_levels[code < m_levels.size() ? code : m_levels.size() - 1];
    }

  private:
    std::vector<double> m_levels, m_thresholds;  // thresholds[i] between levels i and i + 1
    std::vector<uint16_t> m_grid;                // code at each grid cell's left edge
    double m_gridScale = 0;                      // grid cells per unit
    int m_bits = 0;
};

// A first coordinate quantised by one codebook and further coordinates each by a codebook chosen
// by the first's code: a tree-structured quantiser whose cells follow the data's shape (e.g. the
// residual across a colour manifold, whose spread changes along it). `given[k]` holds the
// codebooks of dependent coordinate k, one per level of `first`, or is empty when k has 0 bits.
struct ConditionalCodebooks {
    ScalarCodebook first;
    std::vector<ScalarCodebook> given[3];
    bool empty() const { return first.empty(); }
};

// Fits the dependent coordinates' codebooks given the first's codes (one per sample): for each
// first code, Lloyd–Max on that cell's samples when it has at least kMinSamplesPerLevel per
// level, and otherwise the codebook fitted on all samples (a sparse cell would give levels that
// fit its few samples and nothing else). The prior's uniform part spans either the cell's own
// samples' range or all samples' range (`cellRange`, when the prior gives none). Which is better
// depends on the coordinates and was measured (docs/balance.md): across a colour manifold the
// spread at a place along it is a property of the class, and the cell's own range wins; CIELAB's
// b given a varies from image to image, and a cell's own range clamps colours of new images.
constexpr int kMinSamplesPerLevel = 8;
enum class CellPrior { OwnRange, PooledRange };
std::vector<ScalarCodebook> fitGiven(std::span<const uint16_t> firstCodes, int firstLevels,
                                     std::span<const float> values, std::span<const float> weights,
                                     int bits, const CodebookPrior& prior = {},
                                     CellPrior cellRange = CellPrior::OwnRange);

}  // namespace appear
