#include <appear/balance/ground_truth.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <appear/util/error.h>
#include <appear/util/rng.h>

namespace appear {

CameraRenderer::CameraRenderer(const SpectralSet& refl, const SpectralSet& illum,
                               const SpectralSet& camera)
    : m_count(refl.spectra.size()) {
    if (refl.spectra.empty()) throw InputError("ground truth: no reflectances");
    if (illum.spectra.empty()) throw InputError("ground truth: no illuminants");
    if (camera.spectra.size() != 3)
        throw InputError("ground truth: the camera needs three sensitivity curves");
    // The perfect reflector, sampled like the reflectances.
    SpectralSet white;
    white.start = refl.start, white.step = refl.step, white.count = refl.count;
    white.spectra = {std::vector<double>(size_t(refl.count), 1.0)};
    m_rgb.resize(m_count * illum.spectra.size());
    m_white.resize(illum.spectra.size());
    for (size_t i = 0; i < illum.spectra.size(); ++i) {
        m_white[i] = renderReflectance(white, 0, illum, i, camera);
        for (size_t r = 0; r < m_count; ++r)
            m_rgb[i * m_count + r] = renderReflectance(refl, r, illum, i, camera);
    }
}

Rgb CameraRenderer::balanced(size_t r, size_t i) const {
    const Rgb c = reflectance(r, i), w = m_white[i];
    auto safe = [](double a, double b) { return b > 1e-12 ? a / b : 0.0; };
    return {safe(c.r, w.r), safe(c.g, w.g), safe(c.b, w.b)};
}

GroundTruthScene composeScene(const CameraRenderer& classes, const std::vector<size_t>& classIdx,
                              const CameraRenderer& background,
                              const std::vector<size_t>& backgroundIdx, size_t illuminant,
                              const SceneParams& p) {
    if (classIdx.empty() || backgroundIdx.empty())
        throw InputError("ground truth: need class and background reflectances");
    if (p.width < 8 || p.height < 8)
        throw InputError("ground truth: the image must be at least 8 x 8");
    if (illuminant >= classes.illuminants() || illuminant >= background.illuminants())
        throw InputError("ground truth: illuminant " + std::to_string(illuminant) +
                         " out of range");
    Rng rng(p.seed);
    const int w = p.width, h = p.height;
    // Cell sites (Voronoi texture) and their reflectances.
    struct Site {
        double x, y;
        Rgb rgb;
    };
    auto sites = [&](int n, const CameraRenderer& r, const std::vector<size_t>& idx) {
        std::vector<Site> s(size_t(std::max(1, n)));
        for (Site& c : s) {
            c.x = rng.uniformDouble() * w, c.y = rng.uniformDouble() * h;
            c.rgb = r.reflectance(idx[rng.uniformInt(uint32_t(idx.size()))], illuminant);
        }
        return s;
    };
    const std::vector<Site> inside = sites(p.objectCells, classes, classIdx);
    const std::vector<Site> outside = sites(p.backgroundCells, background, backgroundIdx);
    auto nearest = [](const std::vector<Site>& s, double x, double y) {
        size_t best = 0;
        double bd = 1e300;
        for (size_t i = 0; i < s.size(); ++i) {
            const double d = (s[i].x - x) * (s[i].x - x) + (s[i].y - y) * (s[i].y - y);
            if (d < bd) bd = d, best = i;
        }
        return s[best].rgb;
    };
    // The object: an ellipse of the requested area, centred with a random offset.
    const double area = std::clamp(p.objectFraction, 0.01, 0.9) * w * h;
    const double aspect = 0.7 + 0.6 * rng.uniformDouble();
    const double ra = std::sqrt(area * aspect / M_PI), rb = std::sqrt(area / (aspect * M_PI));
    const double cx = w * (0.4 + 0.2 * rng.uniformDouble()),
                 cy = h * (0.4 + 0.2 * rng.uniformDouble());
    // A light direction across the object (diffuse falloff) and a gentle background gradient.
    const double lx = rng.uniformDouble() - 0.5, ly = rng.uniformDouble() - 0.5;
    const double gx = 0.3 * (rng.uniformDouble() - 0.5), gy = 0.3 * (rng.uniformDouble() - 0.5);
    GroundTruthScene out;
    out.image = Image(w, h, 3);
    out.mask.assign(size_t(w) * size_t(h), 0);
    out.illuminant = classes.illuminant(illuminant);
    const double scaleG = out.illuminant.g;  // 1 by construction; kept for clarity
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double u = (x - cx) / ra, v = (y - cy) / rb, r2 = u * u + v * v;
            const bool in = r2 < 1;
            double shade;
            Rgb c;
            if (in) {
                // A sphere-like normal; Lambert with a light tilted by (lx, ly).
                const double nz = std::sqrt(std::max(0.0, 1 - r2));
                const double lam = std::clamp(nz + lx * u + ly * v, 0.0, 1.0);
                shade = p.shadingMin + (1 - p.shadingMin) * lam;
                c = nearest(inside, x, y);
            } else {
                shade = std::clamp(0.8 + gx * (x - w / 2.0) / w + gy * (y - h / 2.0) / h, 0.2, 1.0);
                c = nearest(outside, x, y);
            }
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            out.mask[i] = in ? 1 : 0;
            const double n0 = p.noise * scaleG, vals[3] = {c.r, c.g, c.b};
            for (int k = 0; k < 3; ++k) {
                // Box-Muller from two uniforms: Gaussian noise.
                const double a = std::max(rng.uniformDouble(), 1e-12), b = rng.uniformDouble();
                const double g = std::sqrt(-2 * std::log(a)) * std::cos(2 * M_PI * b);
                out.image.values()[3 * i + size_t(k)] =
                    float(std::max(0.0, shade * vals[k] + n0 * g));
            }
        }
    return out;
}

}  // namespace appear
