#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include <appear/color/types.h>
#include <appear/manifold/chart.h>
#include <appear/manifold/manifold.h>
#include <appear/manifold/projection.h>

namespace appear {

// What a manifold does to colours as a grading operation (the science behind ocio/'s
// ManifoldTransform).
enum class LookStyle {
    Project,  // pull each colour toward its nearest manifold colour (CIEDE2000)
    Encode,   // colour -> chart coordinates (t, offsets), see ManifoldChart
    Decode,   // chart coordinates -> colour
    Shift,    // move colours along the manifold by delta t, keeping their offset (detail)
};
const char* toString(LookStyle s);
// "project" | "encode" | "decode" | "shift"; throws InputError naming the valid styles.
LookStyle parseLookStyle(const std::string& text);

struct LookParams {
    LookStyle style = LookStyle::Project;
    // Project: the fraction of the way to the nearest manifold colour, in [0, 1].
    double strength = 1.0;
    // Project: keep each colour's CIELAB lightness (move chroma and hue only).
    bool keepLightness = false;
    // Project and Shift: only colours within this CIEDE2000 distance of the manifold change,
    // at full effect up to radius / 2 and fading smoothly (a cubic) to none at the radius, so
    // the look stays continuous. 0 = no limit.
    double radius = 0.0;
    // Project: the target is ManifoldProjector::softNearest with this softness (CIEDE2000): the
    // nearest manifold colour, except that where two parts of the manifold are almost equally
    // near (a fold, a wiggle) their colours are blended, so the look is smooth everywhere and a
    // baked table follows it. 0 = the exact nearest colour (jumps at ties).
    double softness = 1.0;
    // Shift: delta t along the manifold (t[1] only for a patch).
    double shift[2] = {0, 0};

    void validate(int manifoldDim) const;  // throws InputError with the offending value
    std::string toString() const;
};

// Encode's output as an RGB triple: (t1, offset / 100, offset / 100) for a curve and
// (t1, t2, offset / 100) for a patch, so every channel is of order one. Decode reads the same.
constexpr double kChartOffsetScale = 100.0;

// Finite-input policy (all styles): NaN channels become 0 and +-Inf become +-65504 (the largest
// half float) before the look runs, so every output is finite. OpenColorIO's own CPU ops are not
// consistent about non-finite values; a look must never write one.
Rgb sanitizeColour(const Rgb& c);

// The look on scene-linear Rec.709 colours. Thread-safe; construction precomputes the dense
// samples the projection and the chart search.
class ManifoldLook {
  public:
    ManifoldLook(const Manifold& manifold, const LookParams& params,
                 const ProjectionParams& projection = {});

    Rgb apply(const Rgb& linear) const;
    // Applies the look to `pixels` packed colours of `channels` (3 or 4; alpha is kept) floats
    // each, in place, in parallel (nthreads 0 = all cores).
    void apply(float* data, size_t pixels, int channels, int nthreads = 0) const;

    const LookParams& params() const { return m_params; }
    const Manifold& manifold() const { return m_projector.manifold(); }

  private:
    double weight(double distance) const;
    Lab project(const Lab& c) const;
    Lab shift(const Lab& c) const;

    LookParams m_params;
    ManifoldProjector m_projector;
    ManifoldChart m_chart;
};

}  // namespace appear
