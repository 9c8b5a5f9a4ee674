#include "planner/ray_caster.h"

#include <embree3/rtcore.h>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/assert.h"

namespace grasp::planner {
namespace {

/// Embree device options: build on the calling thread (no thread pool of its own), ignore
/// ~/.embree3 and the like, never print.
constexpr char kDeviceConfig[] = "threads=1,ignore_config_files=1,verbose=0";

/// A refined hit may leave its triangle by this much in barycentric coordinates (float noise).
constexpr double kBarycentricSlack = 1e-4;

constexpr float kInfinity = std::numeric_limits<float>::infinity();

/// Name of an Embree error code.
const char* ErrorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}

/// The smallest float strictly greater than `t` (t >= 0).
float FloatAbove(double t) {
  if (!(t < std::numeric_limits<float>::max())) return kInfinity;
  float f = static_cast<float>(t);
  if (static_cast<double>(f) <= t) f = std::nextafter(f, kInfinity);
  return f;
}

/// The largest float not greater than `t` (t >= 0), or infinity when every float is.
float FloatAtMost(double t) {
  if (!(t < std::numeric_limits<float>::max())) return kInfinity;
  float f = static_cast<float>(t);
  if (static_cast<double>(f) > t) f = std::nextafter(f, 0.0f);
  return f;
}

}  // namespace

struct RayCaster::Impl {
  geometry::TriangleMesh mesh;
  std::vector<float> vertices;        // xyz per vertex, plus one float of padding for SSE loads
  std::vector<unsigned int> indices;  // 3 per triangle
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;

  // errors reported by Embree through the device's callback, instead of printing them
  std::mutex error_mutex;
  std::string first_error;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  /// Records the first error (Embree's error callback).
  static void RecordError(void* user, RTCError code, const char* message) {
    auto* impl = static_cast<Impl*>(user);
    const std::lock_guard<std::mutex> lock(impl->error_mutex);
    if (impl->first_error.empty()) {
      impl->first_error =
          std::string(ErrorName(code)) + (message ? std::string(": ") + message : "");
    }
  }

  /// Throws std::runtime_error if `ok` is false or Embree reported an error so far.
  void ThrowIfFailed(const char* stage, bool ok = true) {
    const std::lock_guard<std::mutex> lock(error_mutex);
    if (!ok || !first_error.empty()) {
      throw std::runtime_error(std::string("RayCaster: Embree failed while ") + stage + ": " +
                               (first_error.empty() ? "no result" : first_error));
    }
  }
};

RayCaster::RayCaster(const geometry::TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  const int num_vertices = mesh.num_vertices();
  const int num_triangles = mesh.num_triangles();

  // validate indices: Embree would read out of bounds
  for (int f = 0; f < num_triangles; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(f, k);
      if (v < 0 || v >= num_vertices) {
        throw std::invalid_argument("RayCaster: triangle " + std::to_string(f) +
                                    " has vertex index " + std::to_string(v) + ", outside [0, " +
                                    std::to_string(num_vertices) + ")");
      }
    }
  }
  impl.mesh = mesh;

  // float copies of the buffers, shared with Embree (they outlive the scene)
  impl.vertices.resize(3 * static_cast<size_t>(num_vertices) + 1, 0.0f);
  for (int v = 0; v < num_vertices; ++v) {
    for (int k = 0; k < 3; ++k) impl.vertices[3 * v + k] = static_cast<float>(mesh.vertices(v, k));
  }
  impl.indices.resize(3 * static_cast<size_t>(num_triangles));
  for (int f = 0; f < num_triangles; ++f) {
    for (int k = 0; k < 3; ++k) {
      impl.indices[3 * f + k] = static_cast<unsigned int>(mesh.triangles(f, k));
    }
  }

  // device, with errors recorded rather than printed
  impl.device = rtcNewDevice(kDeviceConfig);
  if (!impl.device) {
    throw std::runtime_error(std::string("RayCaster: cannot create the Embree device: ") +
                             ErrorName(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(impl.device, &Impl::RecordError, &impl);

  // robust, high-quality BVH over one triangle geometry
  impl.scene = rtcNewScene(impl.device);
  impl.ThrowIfFailed("creating the scene", impl.scene != nullptr);
  rtcSetSceneFlags(impl.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl.scene, RTC_BUILD_QUALITY_HIGH);
  if (num_triangles > 0) {
    RTCGeometry geometry = rtcNewGeometry(impl.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (!geometry) impl.ThrowIfFailed("creating the geometry", false);
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               impl.vertices.data(), 0, 3 * sizeof(float), num_vertices);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               impl.indices.data(), 0, 3 * sizeof(unsigned int), num_triangles);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl.scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(impl.scene);
  impl.ThrowIfFailed("building the BVH");
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

std::optional<RayHit> RayCaster::Cast(const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction, double t_max,
                                      double t_min) const {
  GRASP_ASSERT(std::abs(direction.norm() - 1.0) < 1e-9);
  GRASP_ASSERT(t_min >= 0.0);
  // nothing to find on an empty or invalid interval, or along a non-finite ray
  t_min = std::max(t_min, 0.0);
  if (!(t_min < t_max) || !origin.allFinite() || !direction.allFinite()) return std::nullopt;

  // the float interval [tnear, tfar] lies inside (t_min, t_max]
  const float tfar = FloatAtMost(t_max);
  float tnear = FloatAbove(t_min);
  RTCIntersectContext context;  // local: concurrent queries stay independent
  rtcInitIntersectContext(&context);
  const geometry::TriangleMesh& mesh = impl_->mesh;
  while (tnear <= tfar) {
    RTCRayHit query;
    query.ray.org_x = static_cast<float>(origin.x());
    query.ray.org_y = static_cast<float>(origin.y());
    query.ray.org_z = static_cast<float>(origin.z());
    query.ray.dir_x = static_cast<float>(direction.x());
    query.ray.dir_y = static_cast<float>(direction.y());
    query.ray.dir_z = static_cast<float>(direction.z());
    query.ray.tnear = tnear;
    query.ray.tfar = tfar;
    query.ray.time = 0.0f;
    query.ray.mask = ~0u;
    query.ray.id = 0;
    query.ray.flags = 0;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.primID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

    // unit face normal in double, from the mesh's own vertices
    RayHit hit;
    hit.triangle = static_cast<int>(query.hit.primID);
    const Eigen::Vector3d v0 = mesh.vertices.row(mesh.triangles(hit.triangle, 0)).transpose();
    const Eigen::Vector3d v1 = mesh.vertices.row(mesh.triangles(hit.triangle, 1)).transpose();
    const Eigen::Vector3d v2 = mesh.vertices.row(mesh.triangles(hit.triangle, 2)).transpose();
    const Eigen::Vector3d cross = (v1 - v0).cross(v2 - v0);
    const double twice_area = cross.norm();
    const bool has_area = twice_area > 0.0 && std::isfinite(twice_area);
    hit.n_O = has_area
                  ? Eigen::Vector3d(cross / twice_area)
                  : Eigen::Vector3d(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z).normalized();
    hit.t = query.ray.tfar;

    // refine t in double on the triangle's plane, unless the point leaves the triangle
    const double cos_angle = hit.n_O.dot(direction);
    if (has_area && cos_angle != 0.0) {
      const double t = hit.n_O.dot(v0 - origin) / cos_angle;
      const Eigen::Vector3d p = origin + t * direction;
      // barycentric coordinates of p by signed sub-areas along the normal
      const double b0 = (v1 - p).cross(v2 - p).dot(hit.n_O) / twice_area;
      const double b1 = (v2 - p).cross(v0 - p).dot(hit.n_O) / twice_area;
      const double b2 = 1.0 - b0 - b1;
      if (b0 >= -kBarycentricSlack && b1 >= -kBarycentricSlack && b2 >= -kBarycentricSlack) {
        // the interval decides by the exact crossing: one at or before t_min (the surface the
        // ray starts on, in float) is skipped, and the search goes on past it
        if (t > t_max) return std::nullopt;
        if (!(t > t_min)) {
          tnear = std::nextafter(query.ray.tfar, kInfinity);
          continue;
        }
        hit.t = t;
      }
    }
    hit.p_OH = origin + hit.t * direction;
    return hit;
  }
  return std::nullopt;
}

const geometry::TriangleMesh& RayCaster::mesh() const { return impl_->mesh; }

}  // namespace grasp::planner
