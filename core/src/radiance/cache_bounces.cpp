#include <appear/radiance/cache_bounces.h>

#include <appear/render/surface.h>

namespace appear {

TexelSurfaces texelSurfaces(const Scene& scene, const RadianceCaches& caches,
                            const ParaboloidGrid& grid, const std::vector<Hit>& hits) {
    TexelSurfaces out;
    GBuffer& g = out.points;
    const size_t texels = caches.texelsPerCache();
    for (size_t i = 0; i < caches.count(); ++i)
        for (size_t t = 0; t < texels; ++t) {
            const Hit& hit = hits[i * texels + t];
            if (!hit.hit() || !grid.inside(int(t))) continue;
            // The ray the texel cast: its hit's normals face the cache.
            const SurfacePoint s = surfaceAt(scene, hit, texelRay(caches, grid, i, t));
            g.position.push_back(glm::vec3(s.position));
            g.normal.push_back(glm::vec3(s.shadingNormal));
            g.kd.push_back(s.lobe.kd), g.ks.push_back(s.lobe.ks), g.g.push_back(float(s.lobe.g));
            g.depth.push_back(hit.t), g.object.push_back(s.object);
            g.material.push_back(s.material), g.triangle.push_back(s.triangle);
            out.viewers.push_back(glm::vec3(caches.points[i].position));
            out.texel.push_back(i * texels + t);
        }
    g.width = int(g.position.size()), g.height = 1;
    return out;
}

BulkVector<float> nextBounce(const BulkVector<float>& first, const TexelSurfaces& surfaces,
                             const IndirectLight& light, const ParaboloidGrid& grid,
                             size_t caches) {
    BulkVector<float> out(first.begin(), first.end());
    for (size_t k = 0; k < surfaces.texel.size(); ++k) {
        const Rgb add = light.diffuse[k] + light.glossy[k];
        float* L = out.data() + 3 * surfaces.texel[k];
        L[0] = storedRadiance(L[0] + add.r), L[1] = storedRadiance(L[1] + add.g),
        L[2] = storedRadiance(L[2] + add.b);
    }
    const size_t texels = size_t(grid.width) * size_t(grid.width);
    for (size_t i = 0; i < caches; ++i) copyFromSources(grid, out.data() + 3 * i * texels, 3);
    return out;
}

}  // namespace appear
