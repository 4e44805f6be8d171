#include <appear/scene/texture_coverage.h>

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/vec2.hpp>

namespace appear {
namespace {

// Marks texels in a w x h mask, wrapping integer texel coordinates as repeat addressing does.
class CoverageMask {
  public:
    CoverageMask(int width, int height)
        : m_width(width), m_height(height), m_mask(size_t(width) * size_t(height), 0) {}

    void mark(int64_t x, int64_t y) { m_mask[index(wrap(y, m_height), wrap(x, m_width))] = 1; }
    // Texels x0..x1 (inclusive, unwrapped) of row y; a span as wide as the texture is all of it.
    // Returns whether it marked any.
    bool markSpan(int64_t x0, int64_t x1, int64_t y) {
        if (x1 < x0) return false;
        const int64_t row = wrap(y, m_height);
        if (x1 - x0 + 1 >= m_width) {
            std::fill_n(m_mask.begin() + std::ptrdiff_t(index(row, 0)), m_width, uint8_t(1));
            return true;
        }
        for (int64_t x = x0; x <= x1; ++x) m_mask[index(row, wrap(x, m_width))] = 1;
        return true;
    }
    void markAll() { std::fill(m_mask.begin(), m_mask.end(), uint8_t(1)); }
    std::vector<uint8_t> take() { return std::move(m_mask); }

  private:
    static int64_t wrap(int64_t v, int64_t n) { return ((v % n) + n) % n; }
    size_t index(int64_t row, int64_t x) const { return size_t(row) * size_t(m_width) + size_t(x); }

    int m_width, m_height;
    std::vector<uint8_t> m_mask;
};

// The triangle's texels in texel space (x = u w, y = (1 - v) h, texel (i, j) spans
// [i, i+1] x [j, j+1]): per row whose centre y = j + 1/2 crosses it, the texels whose centre
// lies between the row's crossings of the edges. A triangle that holds no texel centre (smaller
// than a texel, or a sliver between centres) marks the texel under its centroid.
void rasterise(glm::dvec2 p[3], CoverageMask& mask, int width, int height) {
    // Whole tiles moved to the first corner's, which repeat addressing cannot tell apart: texel
    // indices then stay near 0 however far the uvs roam (validate bounds them only as finite).
    const glm::dvec2 size(width, height), tile = glm::floor(p[0] / size) * size;
    for (int k = 0; k < 3; ++k) p[k] -= tile;
    const double yMin = std::min({p[0].y, p[1].y, p[2].y});
    const double yMax = std::max({p[0].y, p[1].y, p[2].y});
    if (yMax - yMin > kCoverageMaxRepeats * height) {
        mask.markAll();
        return;
    }
    const int64_t jFirst = int64_t(std::ceil(yMin - 0.5)), jLast = int64_t(std::floor(yMax - 0.5));
    bool any = false;
    for (int64_t j = jFirst; j <= jLast; ++j) {
        const double y = double(j) + 0.5;
        double xl = INFINITY, xr = -INFINITY;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec2 &a = p[k], &b = p[(k + 1) % 3];
            if (y < std::min(a.y, b.y) || y > std::max(a.y, b.y)) continue;
            if (a.y == b.y) {  // an edge along the row: both its ends
                xl = std::min({xl, a.x, b.x});
                xr = std::max({xr, a.x, b.x});
                continue;
            }
            const double x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
            xl = std::min(xl, x);
            xr = std::max(xr, x);
        }
        if (xl > xr) continue;
        if (xr - xl >= width) xr = xl + width;  // the whole row: the span's texels wrap onto it
        const double shift = std::floor(xl / width) * width;  // far along a sliver: wrap here
        xl -= shift, xr -= shift;
        any = mask.markSpan(int64_t(std::ceil(xl - 0.5)), int64_t(std::floor(xr - 0.5)), j) || any;
    }
    if (!any) {  // wrapped before the cast: a far sliver's centroid is far too
        glm::dvec2 centroid = (p[0] + p[1] + p[2]) / 3.0;
        centroid -= glm::floor(centroid / size) * size;
        mask.mark(int64_t(std::floor(centroid.x)), int64_t(std::floor(centroid.y)));
    }
}

}  // namespace

std::vector<uint8_t> kdTextureCoverage(const Scene& scene, int material) {
    const int t = scene.materials.at(size_t(material)).kdTexture;
    const TriangleMesh& mesh = scene.mesh;
    if (t == kNoTexture || mesh.uvs.empty()) return {};
    const Image& texture = scene.textures.at(size_t(t)).image;
    const int w = texture.width(), h = texture.height();
    CoverageMask mask(w, h);
    for (size_t i = 0; i < mesh.triangleCount(); ++i) {
        if (mesh.materialIds[i] != material) continue;
        glm::dvec2 p[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 uv = mesh.uvs[mesh.triangles[i][k]];
            p[k] = {double(uv.x) * w, (1.0 - double(uv.y)) * h};
        }
        rasterise(p, mask, w, h);
    }
    return mask.take();
}

ReflectanceAtlas reflectanceAtlas(const Scene& scene) {
    ReflectanceAtlas atlas;
    std::vector<bool> used(scene.materials.size(), false);
    for (int m : scene.mesh.materialIds) used[size_t(m)] = true;
    std::vector<size_t> partMaterial;
    int width = 0, height = 0;
    for (size_t m = 0; m < scene.materials.size(); ++m) {
        if (!used[m]) continue;
        const Material& material = scene.materials[m];
        if (material.kdTexture == kNoTexture || scene.mesh.uvs.empty()) {
            ++atlas.untexturedMaterials;
            continue;
        }
        const Image& t = scene.textures[size_t(material.kdTexture)].image;
        atlas.parts.push_back(
            {material.name, material.kdTexture, height, t.width(), t.height(), 0});
        partMaterial.push_back(m);
        width = std::max(width, t.width());
        height += t.height();
    }
    if (atlas.parts.empty()) return atlas;
    atlas.rgba = Image(width, height, 4, 0.0f);
    for (size_t i = 0; i < atlas.parts.size(); ++i) {
        ReflectanceAtlasPart& p = atlas.parts[i];
        const size_t m = partMaterial[i];
        const Material& material = scene.materials[m];
        const Image& t = scene.textures[size_t(p.texture)].image;
        const std::vector<uint8_t> covered = kdTextureCoverage(scene, int(m));
        const float kd[3] = {float(material.kd.r), float(material.kd.g), float(material.kd.b)};
        const bool grey = t.channels() < 3;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) {
                const float* in = t.view().pixel(x, y);
                float* out = atlas.rgba.view().pixel(x, p.top + y);
                for (int c = 0; c < 3; ++c) out[c] = kd[c] * in[grey ? 0 : c];
                const bool on = covered[size_t(y) * size_t(p.width) + size_t(x)] != 0;
                out[3] = on ? 1.0f : 0.0f;
                p.coveredTexels += on ? 1 : 0;
            }
    }
    return atlas;
}

}  // namespace appear
