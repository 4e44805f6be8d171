#include <appear/radiance/cache_densify.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <glm/geometric.hpp>

#include <appear/util/error.h>
#include <appear/util/text.h>

#include "point_hash_grid.h"

namespace appear {
namespace {

struct Candidate {
    double turn = 0;  // 1 − cos of the largest turn to a neighbour
    size_t gbuffer = 0, sample = 0;
};

}  // namespace

void CacheDensifyParams::validate() const {
    if (extra < 0 || extra > 1000000)
        throw InputError(
            concat("cache densification: ", extra, " extra caches, must be in [0, 10^6]"));
    if (!(angleDegrees > 0 && angleDegrees < 90))
        throw InputError(concat("cache densification: the angle must be in (0, 90) degrees, not ",
                                angleDegrees));
    if (!(spacing > 0 && spacing <= 4))
        throw InputError(
            concat("cache densification: the spacing must be in (0, 4] radii, not ", spacing));
}

std::vector<CachePoint> densifyCaches(const Scene& scene, const std::vector<GBuffer>& gbuffers,
                                      const CachePlacement& placement,
                                      const CacheDensifyParams& params) {
    params.validate();
    std::vector<CachePoint> out;
    if (params.extra == 0 || !(placement.radius > 0)) return out;
    const double threshold = 1 - std::cos(params.angleDegrees * std::numbers::pi / 180);
    std::vector<Candidate> candidates;
    for (size_t k = 0; k < gbuffers.size(); ++k) {
        const GBuffer& gb = gbuffers[k];
        for (int y = 0; y < gb.height; ++y)
            for (int x = 0; x < gb.width; ++x) {
                const size_t p = gb.index(x, y);
                if (gb.object[p] < 0) continue;
                double turn = 0;
                for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    const int u = x + dx, v = y + dy;
                    if (u < 0 || v < 0 || u >= gb.width || v >= gb.height) continue;
                    const size_t q = gb.index(u, v);
                    if (gb.object[q] < 0) continue;
                    turn = std::max(turn, 1 - double(glm::dot(gb.normal[p], gb.normal[q])));
                }
                if (turn > threshold) candidates.push_back({turn, k, p});
            }
    }
    // The sharpest turns first; ties by image and sample, so the order is deterministic.
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        if (a.turn != b.turn) return a.turn > b.turn;
        if (a.gbuffer != b.gbuffer) return a.gbuffer < b.gbuffer;
        return a.sample < b.sample;
    });
    // Every cache so far, for the spacing test.
    const double spacing = params.spacing * placement.radius;
    detail::PointHashGrid grid(spacing);
    std::vector<glm::dvec3> taken;
    const auto add = [&](const glm::dvec3& p) {
        grid.add(p, uint32_t(taken.size()));
        taken.push_back(p);
    };
    const auto anyWithin = [&](const glm::dvec3& p) {
        bool found = false;
        grid.forEachNear(p,
                         [&](uint32_t i) { found = found || glm::length(taken[i] - p) < spacing; });
        return found;
    };
    for (const CachePoint& c : placement.points) add(c.position);
    const TriangleMesh& mesh = scene.mesh;
    for (const Candidate& c : candidates) {
        if (int(out.size()) >= params.extra) break;
        const GBuffer& gb = gbuffers[c.gbuffer];
        const glm::dvec3 position(gb.position[c.sample]);
        if (anyWithin(position)) continue;
        const uint32_t tri = gb.triangle[c.sample];
        const glm::uvec3 v = mesh.triangles[tri];
        const glm::dvec3 a(mesh.positions[v.x]), b(mesh.positions[v.y]), d(mesh.positions[v.z]);
        const glm::dvec3 winding = glm::cross(b - a, d - a);
        const glm::dvec3 n(gb.normal[c.sample]);
        if (glm::dot(winding, n) <= 0) continue;  // the camera sees the back: no cache there
        CachePoint point;
        point.position = position, point.normal = glm::normalize(n);
        point.triangle = tri, point.object = gb.object[c.sample];
        out.push_back(point);
        add(position);
    }
    return out;
}

}  // namespace appear
