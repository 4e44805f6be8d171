#pragma once

// Ray casting against a scene's triangles through Embree 3 (the BVH is built once, when the
// tracer is made). Single rays for incoherent work (bounces, shadow rays towards area lights,
// cache filling) and packets of 8 for coherent primary rays, where Embree's packet traversal was
// measured 2-3x faster than single rays on this machine class (tests/bench/bench_render.cpp;
// for incoherent rays packets do not pay). Every entry point is thread-safe: many threads trace
// one tracer at once. Embree stays behind this header (no Embree type in it).

#include <cstdint>
#include <limits>
#include <memory>
#include <span>

#include <glm/vec3.hpp>

#include <appear/scene/scene.h>

namespace appear {

struct Ray {
    glm::vec3 origin{0.0f}, direction{0.0f, 0.0f, 1.0f};  // the direction need not be unit
    float tnear = 0.0f, tfar = std::numeric_limits<float>::infinity();  // in direction lengths
};

inline constexpr uint32_t kNoHit = 0xffffffffu;

// The nearest hit along a ray: the triangle (kNoHit for none), the ray parameter t, and the
// barycentric coordinates (u, v) of the hit on the triangle (its vertices a, b, c: the point is
// (1 − u − v) a + u b + v c). A ray with a non-finite origin or direction misses.
struct Hit {
    uint32_t triangle = kNoHit;
    float t = std::numeric_limits<float>::infinity();
    float u = 0.0f, v = 0.0f;
    bool hit() const { return triangle != kNoHit; }
};

class RayTracer {
  public:
    // Builds the BVH over the mesh's triangles (zero-area ones never hit). Throws InputError
    // for a mesh that is empty or whose positions are not finite.
    explicit RayTracer(const TriangleMesh& mesh);
    ~RayTracer();
    RayTracer(RayTracer&&) noexcept;
    RayTracer& operator=(RayTracer&&) noexcept;

    Hit intersect(const Ray& ray) const;
    // Whether anything lies on the ray between tnear and tfar (a shadow ray): cheaper than
    // intersect, which must find the nearest hit.
    bool occluded(const Ray& ray) const;
    // Up to 8 rays at once, coherent ones (a pixel block's primary rays) for speed; the same hits
    // as intersect one by one. rays.size() == hits.size() <= 8.
    void intersect8(std::span<const Ray> rays, std::span<Hit> hits) const;

    size_t triangleCount() const;
    // The BVH's and the geometry copy's bytes (Embree's own account).
    size_t memoryBytes() const;

  private:
    struct State;
    std::unique_ptr<State> m_state;
};

// Rays every RayTracer has cast on the calling thread so far (intersect and occluded one each,
// intersect8 one per ray): a renderer reads it before and after its work on each thread to count
// its rays without a shared counter in the tracing loop.
uint64_t raysCastOnThisThread();

// Sets the flush-to-zero and denormals-are-zero modes of the calling thread's SSE unit, as
// Embree asks of every thread that traces (denormals slow its traversal many times over).
void prepareThreadForTracing();

}  // namespace appear
