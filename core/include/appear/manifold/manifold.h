#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <appear/color/types.h>
#include <appear/manifold/histogram.h>

namespace appear {

// How a manifold was made (thesis §7.2.3).
enum class ReductionMethod { Pca, Mds, Som };
const char* toString(ReductionMethod m);
// Parses "pca" | "mds" | "som"; throws InputError otherwise.
ReductionMethod parseReductionMethod(const std::string& text);

// What a manifold file carries besides its grid: who made it from what, and how.
struct ManifoldInfo {
    std::string className;  // "banana", "skin", ...
    ReductionMethod method = ReductionMethod::Som;
    std::vector<std::pair<std::string, std::string>> parameters;  // name -> value, in order
    std::vector<std::string> provenance;                          // inputs, tool version, date
};

// A 1D (curve) or 2D (patch) colour manifold: a regular grid of nodes in the source space, with
// a smooth reconstruction f(t) between them (Catmull-Rom, C1, interpolating the nodes; the ends
// are clamped), and a density per node.
//
// Storage precision: node coordinates are snapped to 16 bits of the source space's box (Lab:
// 0.0015 in L, 0.004 in a and b; far below 0.01 CIEDE2000) and densities to 16 bits of their
// maximum, on construction. That is exactly what a .cmf file stores, so a manifold survives a
// save/load round trip bit for bit. Coordinates outside the box are clamped to it.
class Manifold {
  public:
    Manifold() = default;
    // width nodes along t1, height along t2 (1 for a curve); nodes and density row-major (t1
    // fastest). Throws InputError for a bad grid (width < 2, 2D with height < 2, sizes that do
    // not match, non-finite values, negative density).
    Manifold(SourceSpace space, int dim, int width, int height, std::vector<Rgb> nodes,
             std::vector<double> density, ManifoldInfo info = {});

    SourceSpace space() const { return m_space; }
    int dim() const { return m_dim; }
    int width() const { return m_width; }
    int height() const { return m_height; }
    const std::vector<Rgb>& nodes() const { return m_nodes; }
    const std::vector<double>& density() const { return m_density; }
    const ManifoldInfo& info() const { return m_info; }
    ManifoldInfo& info() { return m_info; }
    const Rgb& node(int i, int j = 0) const {
        return m_nodes[size_t(j) * size_t(m_width) + size_t(i)];
    }
    bool empty() const { return m_nodes.empty(); }

    // f(t) in source-space coordinates; t outside [0, 1] is clamped.
    Rgb evaluate(double t1, double t2 = 0) const;
    // f(t) as CIELAB, and as linear Rec.709.
    Lab evaluateLab(double t1, double t2 = 0) const;
    Rgb evaluateLinear(double t1, double t2 = 0) const;
    // Density at t (bilinear between nodes), relative to the densest node (1).
    double densityAt(double t1, double t2 = 0) const;

    // Quantisation used by the constructor and the file format (see above).
    static uint16_t quantizeCoord(SourceSpace space, int axis, double v);
    static double dequantizeCoord(SourceSpace space, int axis, uint16_t q);

    friend bool operator==(const Manifold& a, const Manifold& b);

  private:
    SourceSpace m_space = SourceSpace::Lab;
    int m_dim = 0, m_width = 0, m_height = 0;
    std::vector<Rgb> m_nodes;
    std::vector<double> m_density;
    ManifoldInfo m_info;
};

bool operator==(const ManifoldInfo& a, const ManifoldInfo& b);

// The manifold's luminance-like axis in its source space (L for Lab, Rec.709 Y otherwise).
double sourceLuminance(SourceSpace space, const Rgb& coords);

}  // namespace appear
