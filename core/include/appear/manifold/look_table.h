#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <appear/color/lut3d.h>
#include <appear/color/shaper.h>
#include <appear/manifold/look.h>
#include <appear/util/progress.h>

namespace appear {

// A manifold look tabulated for hosts that apply 3D lookup tables (OpenColorIO's Lut3D, .cube).
//
// Colour styles (project, shift): input and output both go through the HDR shaper, so the table
// spans scene-linear 0 .. shaper.maxLinear() and an identity stays an identity (colours the look
// leaves alone come back exactly, whatever the table's size). Encode: shaper in, coordinates out
// (unencoded). Decode: coordinates in over `domainMin .. domainMax`, linear colour out.
struct LookTable {
    bool shaperIn =
        true;  // the table's input is shaper.encode(linear); else it spans domainMin..Max
    bool shaperOut = true;  // the table's output is shaper-encoded; else it is the value itself
    HdrShaper shaper;
    Lut3D table{2};

    // Applies the tabulated look to one scene-linear colour (or coordinate triple), as a host
    // applying the same pieces does.
    Rgb apply(const Rgb& c, LutInterpolation interpolation) const;
};

// Nodes of a table evaluated so far, carried from one process to the next (a cache file): the
// table's size per axis, node indices (r + size * (g + size * b)) ascending and their entries,
// three floats per node, exactly as the table holds them.
struct LookTableNodes {
    int size = 0;
    std::vector<uint32_t> index;
    std::vector<float> value;
};

// A LookTable prepared for bulk float work, as a host applying the baked pieces does: the shaper
// and its inverse as 1D tables with linear interpolation (`shaperEntries`, like the baked
// Lut1D), the 3D table in float. Applies in place to packed RGB / RGBA floats, in parallel.
// Colour styles carry values beyond the table's range (negative, above shaper.maxLinear()): the
// output is the table at the nearest colour in range plus the value's distance from it, so HDR
// and negative values pass through a look as the exact look passes them, where baked pieces in
// a stock host clamp (docs/ocio.md). NaN reads as 0 and infinity as the range's end, so every
// output is finite. Coordinates (encode, decode) clamp to the table's range.
class PackedLookTable {
  public:
    explicit PackedLookTable(LookTable table,
                             LutInterpolation interpolation = LutInterpolation::Tetrahedral,
                             int shaperEntries = 4096);
    ~PackedLookTable();
    PackedLookTable(PackedLookTable&&) noexcept;
    PackedLookTable& operator=(PackedLookTable&&) noexcept;
    // A table of `look` (tabulateLook's nodes) whose nodes are evaluated on demand: an apply
    // takes the pixels whose cells are ready at once, and evaluates the missing corners of the
    // others' cells before finishing them, so one image costs what its colours need instead of
    // size^3 evaluations of the look, with exactly the whole table's result. `look` must outlive
    // the table. Thread-safe (applies may run concurrently).
    static PackedLookTable onDemand(const ManifoldLook& look, const HdrShaper& shaper, int size,
                                    LutInterpolation interpolation = LutInterpolation::Tetrahedral,
                                    int shaperEntries = 4096);
    void apply(float* data, size_t pixels, int channels, int nthreads = 0) const;
    // The table; on demand, only the nodes evaluated so far hold the look.
    const LookTable& table() const { return m_table; }
    // Nodes evaluated so far (size^3 for a table built whole).
    size_t nodesEvaluated() const;
    // On demand: the nodes evaluated so far (none for a table built whole).
    LookTableNodes evaluatedNodes() const;
    // On demand: takes nodes evaluated earlier for the same look and size (a cache), so applies
    // do not evaluate them again. Nothing is trusted: the set is refused whole (false, the table
    // unchanged) when its size differs, an index is out of range or repeated, a value is not
    // finite, or any of `spotChecks` nodes spread over the set, evaluated again, differs in a
    // bit (a cache from another build or look). Thread-safe, like the evaluation on demand.
    bool adoptNodes(const LookTableNodes& nodes, int spotChecks = 16) const;

  private:
    struct PixelRun {
        int64_t begin, end;
    };
    // The table's input for pixel p (the shaper's output, or the pixel itself for decode).
    void shape(const float* p, float in[3]) const;
    // p = the table at a cell (Lut3D::cellOf the table's input), through the inverse shaper
    // for colour looks.
    void interpolate(const Lut3D::Cell& cell, float* p) const;
    // Pixel p through the table, in place: shape, then interpolate at its cell (every node of
    // which must be evaluated).
    void applyPixel(float* p) const;
    // Evaluates the missing corners of the cells marked in `cells` (one byte per cell) and
    // marks those cells ready.
    void evaluateCells(const std::vector<uint8_t>& cells, int nthreads) const;

    mutable LookTable m_table;  // on demand: nodes are filled in by apply, under OnDemand::fill
    LutInterpolation m_interpolation;
    ShaperTable m_forward, m_inverse;
    bool m_colourRange;  // colour in and out: values beyond [0, m_maxLinear] are carried
    float m_maxLinear;
    struct OnDemand;
    std::unique_ptr<OnDemand> m_onDemand;  // null for a table built whole (so move-only)
};

// The coordinate box a decode table covers: t in [0, 1] and offsets of +-0.5 (+-50 CIELAB
// units, kChartOffsetScale) for a curve; t1, t2 in [0, 1] and the same offset for a patch.
void decodeDomain(int manifoldDim, Rgb& lo, Rgb& hi);

// Evaluates the look at every node (size in [3, 129], in parallel). The shaper's display-range
// fraction is rounded so that linear 1.0 falls on a node (table.shaper holds the one used).
LookTable tabulateLook(const ManifoldLook& look, const HdrShaper& shaper, int size,
                       int nthreads = 0, const ProgressCallback& progress = {});

// tabulateLook's table with no node evaluated yet (every entry the identity), and the value of
// one node: what tabulateLook computes node by node.
LookTable untabulatedLook(const ManifoldLook& look, const HdrShaper& shaper, int size);
Rgb lookTableNode(const ManifoldLook& look, const LookTable& table, const Rgb& nodeInput);

}  // namespace appear
