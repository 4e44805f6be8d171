#include <appear/render/ray_tracer.h>

#include <atomic>
#include <cmath>
#include <string>

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <appear/util/check.h>
#include <appear/util/error.h>

namespace appear {

struct RayTracer::State {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    size_t triangles = 0;
    std::atomic<int64_t> bytes{0};
    std::string error;

    ~State() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {

bool finiteRay(const Ray& r) {
    return std::isfinite(r.origin.x) && std::isfinite(r.origin.y) && std::isfinite(r.origin.z) &&
           std::isfinite(r.direction.x) && std::isfinite(r.direction.y) &&
           std::isfinite(r.direction.z) && !std::isnan(r.tnear) && !std::isnan(r.tfar);
}

void toEmbree(const Ray& r, RTCRay& e) {
    e.org_x = r.origin.x, e.org_y = r.origin.y, e.org_z = r.origin.z;
    e.dir_x = r.direction.x, e.dir_y = r.direction.y, e.dir_z = r.direction.z;
    e.tnear = r.tnear, e.tfar = r.tfar;
    e.time = 0, e.mask = 0xffffffffu, e.id = 0, e.flags = 0;
}

thread_local uint64_t t_raysCast = 0;

}  // namespace

uint64_t raysCastOnThisThread() {
    return t_raysCast;
}

void prepareThreadForTracing() {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

RayTracer::RayTracer(const TriangleMesh& mesh) : m_state(std::make_unique<State>()) {
    if (mesh.triangles.empty()) throw InputError("ray tracer: the mesh has no triangles");
    for (const glm::vec3& p : mesh.positions)
        if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
            throw InputError("ray tracer: a vertex position is not finite");
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) APPEAR_CHECK_LT(size_t(t[k]), mesh.positions.size());
    State& s = *m_state;
    s.device = rtcNewDevice(nullptr);
    APPEAR_CHECK(s.device != nullptr);
    rtcSetDeviceErrorFunction(
        s.device,
        [](void* user, RTCError, const char* message) {
            static_cast<State*>(user)->error = message ? message : "unknown Embree error";
        },
        &s);
    rtcSetDeviceMemoryMonitorFunction(
        s.device,
        [](void* user, ssize_t bytes, bool) {
            static_cast<State*>(user)->bytes += int64_t(bytes);
            return true;
        },
        &s);
    s.scene = rtcNewScene(s.device);
    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree's own buffers: it reads 16 bytes past a vertex's 12, which a copy pads for it.
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size()));
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    APPEAR_CHECK(vertices != nullptr && indices != nullptr);
    for (size_t i = 0; i < mesh.positions.size(); ++i)
        for (int c = 0; c < 3; ++c) vertices[3 * i + size_t(c)] = mesh.positions[i][c];
    for (size_t i = 0; i < mesh.triangles.size(); ++i)
        for (int c = 0; c < 3; ++c) indices[3 * i + size_t(c)] = mesh.triangles[i][c];
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(s.scene, geometry, 0);
    rtcReleaseGeometry(geometry);
    rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);
    rtcCommitScene(s.scene);
    if (!s.error.empty()) throw InputError("ray tracer: Embree: " + s.error);
    s.triangles = mesh.triangles.size();
}

RayTracer::~RayTracer() = default;
RayTracer::RayTracer(RayTracer&&) noexcept = default;
RayTracer& RayTracer::operator=(RayTracer&&) noexcept = default;

size_t RayTracer::triangleCount() const {
    return m_state->triangles;
}
size_t RayTracer::memoryBytes() const {
    return size_t(std::max<int64_t>(0, m_state->bytes.load()));
}

Hit RayTracer::intersect(const Ray& ray) const {
    ++t_raysCast;
    Hit h;
    if (!finiteRay(ray)) return h;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    toEmbree(ray, rh.ray);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_state->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
    h.triangle = rh.hit.primID, h.t = rh.ray.tfar, h.u = rh.hit.u, h.v = rh.hit.v;
    return h;
}

bool RayTracer::occluded(const Ray& ray) const {
    ++t_raysCast;
    if (!finiteRay(ray)) return false;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    toEmbree(ray, r);
    rtcOccluded1(m_state->scene, &context, &r);
    return r.tfar == -std::numeric_limits<float>::infinity();
}

void RayTracer::intersect8(std::span<const Ray> rays, std::span<Hit> hits) const {
    APPEAR_CHECK_EQ(rays.size(), hits.size());
    APPEAR_CHECK_LE(rays.size(), size_t(8));
    t_raysCast += rays.size();
    alignas(32) int valid[8];
    alignas(32) RTCRayHit8 rh;
    for (int i = 0; i < 8; ++i) {
        const bool use = size_t(i) < rays.size() && finiteRay(rays[size_t(i)]);
        valid[i] = use ? -1 : 0;
        const Ray r = use ? rays[size_t(i)] : Ray{};
        rh.ray.org_x[i] = r.origin.x, rh.ray.org_y[i] = r.origin.y, rh.ray.org_z[i] = r.origin.z;
        rh.ray.dir_x[i] = r.direction.x, rh.ray.dir_y[i] = r.direction.y;
        rh.ray.dir_z[i] = r.direction.z;
        rh.ray.tnear[i] = r.tnear, rh.ray.tfar[i] = r.tfar, rh.ray.time[i] = 0;
        rh.ray.mask[i] = 0xffffffffu, rh.ray.id[i] = unsigned(i), rh.ray.flags[i] = 0;
        rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcIntersect8(valid, m_state->scene, &context, &rh);
    for (size_t i = 0; i < rays.size(); ++i) {
        Hit h;
        if (valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID)
            h.triangle = rh.hit.primID[i], h.t = rh.ray.tfar[i], h.u = rh.hit.u[i],
            h.v = rh.hit.v[i];
        hits[i] = h;
    }
}

}  // namespace appear
