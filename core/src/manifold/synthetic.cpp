#include <appear/manifold/synthetic.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {

const char* toString(SyntheticShape s) {
    switch (s) {
        case SyntheticShape::Helix:
            return "helix";
        case SyntheticShape::Sine:
            return "sine";
        case SyntheticShape::Spiral:
            return "spiral";
        case SyntheticShape::SwissRoll:
            return "swissroll";
        case SyntheticShape::Circle:
            return "circle";
    }
    return "?";
}

SyntheticShape parseSyntheticShape(const std::string& text) {
    for (SyntheticShape s : {SyntheticShape::Helix, SyntheticShape::Sine, SyntheticShape::Spiral,
                             SyntheticShape::SwissRoll, SyntheticShape::Circle})
        if (text == toString(s)) return s;
    throw InputError("unknown synthetic shape '" + text +
                     "' (expected helix, sine, spiral, swissroll or circle)");
}

namespace {

Rgb shapeAt(SyntheticShape shape, double u, double v) {
    constexpr double pi = std::numbers::pi;
    switch (shape) {
        case SyntheticShape::Helix: {
            const double a = 2 * pi * 1.0 * u;
            return {0.5 + 0.35 * std::cos(a), 0.5 + 0.35 * std::sin(a), 0.1 + 0.8 * u};
        }
        case SyntheticShape::Sine:
            return {0.1 + 0.8 * u, 0.5 + 0.35 * std::sin(2 * pi * u),
                    0.5 + 0.2 * std::cos(2 * pi * u)};
        case SyntheticShape::Spiral:
        case SyntheticShape::SwissRoll: {
            // Radius grows from 0.12 to 0.45 over one turn: successive layers 0.33 apart
            // (5 lattice bins at 16 per axis), so lattice neighbours never bridge layers.
            const double a = 2 * pi * (0.25 + 1.0 * u);
            const double r = 0.12 + 0.33 * u;
            const double z = shape == SyntheticShape::Spiral ? 0.5 : 0.2 + 0.6 * v;
            return {0.5 + r * std::cos(a), 0.5 + r * std::sin(a), z};
        }
        case SyntheticShape::Circle: {
            const double a = 2 * pi * u;
            return {0.5 + 0.38 * std::cos(a), 0.5 + 0.38 * std::sin(a), 0.5 + 0.1 * std::sin(a)};
        }
    }
    return {};
}

// Maps arc length fraction s in [0, 1] to the shape parameter u, so that "constant density"
// means constant density per unit length of the curve, as in the thesis's figures.
class ArcLength {
  public:
    explicit ArcLength(SyntheticShape shape) : m_cum(kSteps + 1, 0.0) {
        Rgb prev = shapeAt(shape, 0, 0);
        for (int i = 1; i <= kSteps; ++i) {
            const Rgb c = shapeAt(shape, double(i) / kSteps, 0);
            m_cum[size_t(i)] = m_cum[size_t(i - 1)] + std::sqrt((c.r - prev.r) * (c.r - prev.r) +
                                                                (c.g - prev.g) * (c.g - prev.g) +
                                                                (c.b - prev.b) * (c.b - prev.b));
            prev = c;
        }
    }
    double parameterAt(double s) const {
        const double target = s * m_cum.back();
        const auto it = std::lower_bound(m_cum.begin(), m_cum.end(), target);
        const size_t i = std::clamp<size_t>(size_t(it - m_cum.begin()), 1, m_cum.size() - 1);
        const double span = m_cum[i] - m_cum[i - 1];
        const double frac = span > 0 ? (target - m_cum[i - 1]) / span : 0.0;
        return (double(i - 1) + frac) / kSteps;
    }

  private:
    static constexpr int kSteps = 4096;
    std::vector<double> m_cum;
};

}  // namespace

std::vector<SyntheticColour> syntheticColours(SyntheticShape shape, int count, bool varyingDensity,
                                              uint64_t seed) {
    if (count < 1) throw InputError("synthetic colours: count must be >= 1");
    Rng rng(seed, 3);
    const ArcLength arc(shape);
    std::vector<SyntheticColour> out;
    out.reserve(size_t(count));
    for (int i = 0; i < count; ++i) {
        double u = rng.uniformDouble();
        // Four fifths of the points in the first half: four times the density there.
        if (varyingDensity) u = rng.uniformDouble() < 0.8 ? 0.5 * u : 0.5 + 0.5 * u;
        const double v = shape == SyntheticShape::SwissRoll ? rng.uniformDouble() : 0.0;
        // param is the arc length fraction; the shape is evaluated at the matching parameter.
        out.push_back({shapeAt(shape, arc.parameterAt(u), v), u, v});
    }
    return out;
}

}  // namespace appear
