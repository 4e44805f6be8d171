#include <appear/radiance/cache_placement.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>

#include <glm/geometric.hpp>

#include <appear/util/error.h>
#include <appear/util/rng.h>

#include "point_hash_grid.h"

namespace appear {

void CachePlacementParams::validate() const {
    if (count < 1 || count > 1000000)
        throw InputError("cache placement: " + std::to_string(count) +
                         " caches, must be in [1, 1000000]");
    if (candidateFactor < 2 || candidateFactor > 64)
        throw InputError("cache placement: candidate factor " + std::to_string(candidateFactor) +
                         ", must be in [2, 64]");
}

namespace {

struct Candidate {
    CachePoint point;
    std::vector<uint32_t> neighbours;  // within 2r, facing the same way
};

// Candidates on the triangles in proportion to their area (an inverse CDF over the areas, then
// a uniform point on the triangle).
std::vector<Candidate> drawCandidates(const TriangleMesh& mesh, size_t count, uint64_t seed,
                                      double& area) {
    std::vector<double> cdf(mesh.triangleCount());
    std::vector<glm::dvec3> winding(mesh.triangleCount());
    double total = 0;  // long sums: double
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::uvec3 v = mesh.triangles[t];
        const glm::dvec3 a(mesh.positions[v.x]), b(mesh.positions[v.y]), c(mesh.positions[v.z]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const double twice = glm::length(n);
        total += std::isfinite(twice) ? 0.5 * twice : 0.0;
        cdf[t] = total;
        winding[t] = twice > 0 ? n / twice : glm::dvec3(0, 0, 1);
    }
    area = total;
    std::vector<Candidate> out;
    if (!(total > 0)) return out;
    out.reserve(count);
    Rng rng(seed, 0x5eed);
    for (size_t k = 0; k < count; ++k) {
        const double u = rng.uniformDouble() * total;
        const size_t t = size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
        const size_t tri = std::min(t, cdf.size() - 1);
        // Uniform on the triangle: the square's lower half, the upper folded onto it.
        double s = rng.uniformDouble(), r = rng.uniformDouble();
        if (s + r > 1) s = 1 - s, r = 1 - r;
        const glm::uvec3 v = mesh.triangles[tri];
        const glm::dvec3 a(mesh.positions[v.x]), b(mesh.positions[v.y]), c(mesh.positions[v.z]);
        Candidate cand;
        cand.point.position = a + s * (b - a) + r * (c - a);
        glm::dvec3 n = winding[tri];
        if (!mesh.normals.empty()) {
            const glm::dvec3 shading = (1 - s - r) * glm::dvec3(mesh.normals[v.x]) +
                                       s * glm::dvec3(mesh.normals[v.y]) +
                                       r * glm::dvec3(mesh.normals[v.z]);
            const double length = glm::length(shading);
            if (length > 0)
                n = glm::dot(shading, winding[tri]) < 0 ? -shading / length : shading / length;
        }
        cand.point.normal = n;
        cand.point.triangle = uint32_t(tri);
        cand.point.object = mesh.objectIds[tri];
        out.push_back(std::move(cand));
    }
    return out;
}

// Each candidate's neighbours within `reach` whose normals do not face apart, by a hash grid of
// cells `reach` wide (a neighbour lies in one of the 27 cells round a point's own).
void linkNeighbours(std::vector<Candidate>& cands, double reach) {
    detail::PointHashGrid grid(reach);
    for (size_t i = 0; i < cands.size(); ++i) grid.add(cands[i].point.position, uint32_t(i));
    const double reach2 = reach * reach;
    for (size_t i = 0; i < cands.size(); ++i) {
        grid.forEachNear(cands[i].point.position, [&](uint32_t j) {
            if (j == i) return;
            const glm::dvec3 d = cands[j].point.position - cands[i].point.position;
            if (glm::dot(d, d) >= reach2) return;
            if (glm::dot(cands[i].point.normal, cands[j].point.normal) < 0) return;
            cands[i].neighbours.push_back(j);
        });
        std::sort(cands[i].neighbours.begin(), cands[i].neighbours.end());  // a fixed order
    }
}

}  // namespace

CachePlacement placeCaches(const Scene& scene, const CachePlacementParams& params) {
    params.validate();
    CachePlacement result;
    const size_t n = size_t(params.count), m = n * size_t(params.candidateFactor);
    std::vector<Candidate> cands = drawCandidates(scene.mesh, m, params.seed, result.surfaceArea);
    if (cands.empty()) return result;
    const double r = std::sqrt(result.surfaceArea / (2 * std::sqrt(3.0) * double(n)));
    result.radius = r;
    const double reach = 2 * r;
    const double rMin = 0.65 * r * (1 - std::pow(double(n) / double(m), 1.5));
    linkNeighbours(cands, reach);
    const auto weight = [&](size_t i, size_t j) {
        const double d =
            std::max(glm::length(cands[i].point.position - cands[j].point.position), rMin);
        return std::pow(1 - d / reach, 8);
    };
    std::vector<double> w(cands.size(), 0.0);
    for (size_t i = 0; i < cands.size(); ++i)
        for (uint32_t j : cands[i].neighbours) w[i] += weight(i, j);
    // The heaviest first; ties by index, so the order is fixed. Stale entries are skipped.
    using Entry = std::pair<double, uint32_t>;
    const auto lighter = [](const Entry& a, const Entry& b) {
        return a.first < b.first || (a.first == b.first && a.second > b.second);
    };
    std::priority_queue<Entry, std::vector<Entry>, decltype(lighter)> heap(lighter);
    for (size_t i = 0; i < cands.size(); ++i) heap.push({w[i], uint32_t(i)});
    std::vector<bool> removed(cands.size(), false);
    size_t left = cands.size();
    while (left > n && !heap.empty()) {
        const auto [weightThen, i] = heap.top();
        heap.pop();
        if (removed[i] || weightThen != w[i]) continue;
        removed[i] = true, --left;
        for (uint32_t j : cands[i].neighbours) {
            if (removed[j]) continue;
            w[j] -= weight(j, i);
            heap.push({w[j], j});
        }
    }
    result.points.reserve(n);
    for (size_t i = 0; i < cands.size(); ++i)
        if (!removed[i]) result.points.push_back(cands[i].point);
    return result;
}

}  // namespace appear
