#include <appear/manifold/look.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <appear/color/delta_e.h>
#include <appear/color/lab.h>
#include <appear/util/check.h>
#include <appear/util/error.h>
#include <appear/util/parallel.h>

namespace appear {

const char* toString(LookStyle s) {
    switch (s) {
        case LookStyle::Project:
            return "project";
        case LookStyle::Encode:
            return "encode";
        case LookStyle::Decode:
            return "decode";
        case LookStyle::Shift:
            return "shift";
    }
    return "?";
}

LookStyle parseLookStyle(const std::string& text) {
    for (LookStyle s : {LookStyle::Project, LookStyle::Encode, LookStyle::Decode, LookStyle::Shift})
        if (text == toString(s)) return s;
    throw InputError("unknown manifold look style '" + text +
                     "' (expected project, encode, decode or shift)");
}

void LookParams::validate(int manifoldDim) const {
    if (!(strength >= 0 && strength <= 1))
        throw InputError("look: strength must be in [0, 1], got " + std::to_string(strength));
    if (!(softness >= 0 && softness <= 100))
        throw InputError("look: the softness must be in [0, 100] CIEDE2000, got " +
                         std::to_string(softness));
    if (!(radius >= 0 && std::isfinite(radius)))
        throw InputError(
            "look: the radius must be a finite CIEDE2000 distance >= 0 (0 = no limit), got " +
            std::to_string(radius));
    for (double s : shift)
        if (!std::isfinite(s) || std::abs(s) > 1)
            throw InputError("look: a shift must be in [-1, 1], got " + std::to_string(s));
    if (manifoldDim == 1 && shift[1] != 0)
        throw InputError("look: a curve has one coordinate; the second shift must be 0");
}

std::string LookParams::toString() const {
    std::ostringstream os;
    os << appear::toString(style);
    if (style == LookStyle::Project)
        os << " strength " << strength << (keepLightness ? " keep-lightness" : "");
    if (style == LookStyle::Shift)
        os << " dt " << shift[0] << (shift[1] != 0 ? " " + std::to_string(shift[1]) : "");
    if ((style == LookStyle::Project || style == LookStyle::Shift) && radius > 0)
        os << " radius " << radius;
    return os.str();
}

Rgb sanitizeColour(const Rgb& c) {
    auto fix = [](double v) {
        if (std::isnan(v)) return 0.0;
        return std::clamp(v, -65504.0, 65504.0);
    };
    return {fix(c.r), fix(c.g), fix(c.b)};
}

ManifoldLook::ManifoldLook(const Manifold& manifold, const LookParams& params,
                           const ProjectionParams& projection)
    : m_params(params), m_projector(manifold, projection), m_chart(manifold) {
    params.validate(manifold.dim());
}

double ManifoldLook::weight(double distance) const {
    if (m_params.radius <= 0) return 1.0;
    const double x = distance / m_params.radius;
    if (!(x > 0.5)) return 1.0;  // also a NaN distance (cannot happen for sanitised input)
    if (x >= 1) return 0.0;
    const double y = (x - 0.5) / 0.5;
    return 1 - y * y * (3 - 2 * y);
}

Lab ManifoldLook::project(const Lab& c) const {
    Lab target;
    double nearest = 0;
    if (m_params.softness > 0) {
        // Colours beyond the radius are left alone: their weighted mean is not needed.
        const double beyond = m_params.radius > 0 ? m_params.radius : INFINITY;
        target = m_projector.softNearest(c, m_params.softness, nearest, beyond);
    } else {
        const Projection p = m_projector.project(c);
        target = p.lab, nearest = p.deltaE;
    }
    const double w = m_params.strength * weight(nearest);
    Lab out{c.L + w * (target.L - c.L), c.a + w * (target.a - c.a), c.b + w * (target.b - c.b)};
    if (m_params.keepLightness) out.L = c.L;
    return out;
}

Lab ManifoldLook::shift(const Lab& c) const {
    ChartCoords x = m_chart.encode(c);
    const double w = weight(deltaE2000(c, m_chart.pointAt(x.t[0], x.t[1])));
    if (w == 0) return c;
    const int dims = manifold().dim();
    for (int k = 0; k < dims; ++k) {
        // Inside the manifold the shifted coordinate stays inside it (clamped at the ends); a
        // colour beyond an end keeps its distance past the end.
        const double inside = std::clamp(x.t[k], 0.0, 1.0);
        x.t[k] = std::clamp(inside + m_params.shift[k], 0.0, 1.0) + (x.t[k] - inside);
    }
    const Lab moved = m_chart.decode(x);
    return {c.L + w * (moved.L - c.L), c.a + w * (moved.a - c.a), c.b + w * (moved.b - c.b)};
}

Rgb ManifoldLook::apply(const Rgb& input) const {
    const Rgb c = sanitizeColour(input);
    switch (m_params.style) {
        case LookStyle::Project:
            return sanitizeColour(labToLinearRgb(project(linearRgbToLab(c))));
        case LookStyle::Shift:
            return sanitizeColour(labToLinearRgb(shift(linearRgbToLab(c))));
        case LookStyle::Encode: {
            const ChartCoords x = m_chart.encode(linearRgbToLab(c));
            if (manifold().dim() == 1)
                return sanitizeColour(
                    {x.t[0], x.offset[0] / kChartOffsetScale, x.offset[1] / kChartOffsetScale});
            return sanitizeColour({x.t[0], x.t[1], x.offset[0] / kChartOffsetScale});
        }
        case LookStyle::Decode: {
            ChartCoords x;
            x.t[0] = c.r;
            if (manifold().dim() == 1) {
                x.offset[0] = c.g * kChartOffsetScale, x.offset[1] = c.b * kChartOffsetScale;
            } else {
                x.t[1] = c.g, x.offset[0] = c.b * kChartOffsetScale;
            }
            return sanitizeColour(labToLinearRgb(m_chart.decode(x)));
        }
    }
    return c;
}

void ManifoldLook::apply(float* data, size_t pixels, int channels, int nthreads) const {
    APPEAR_CHECK(channels == 3 || channels == 4);  // packed RGB or RGBA, as OCIO hands them
    parallelForRange(
        0, int64_t(pixels),
        [&](int64_t b, int64_t e) {
            for (int64_t i = b; i < e; ++i) {
                float* p = data + size_t(i) * size_t(channels);
                const Rgb out = apply(Rgb{p[0], p[1], p[2]});
                p[0] = float(out.r), p[1] = float(out.g), p[2] = float(out.b);
            }
        },
        nthreads, 256);
}

}  // namespace appear
