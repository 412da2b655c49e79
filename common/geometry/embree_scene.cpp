// Embree 3 scene over a TargetMesh (see the header for the ownership of device and scene).
#include "geometry/embree_scene.hpp"

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace despin::geometry {

namespace {

std::mutex g_error_mutex;
std::string g_last_error;  // last message from the Embree error callback

void embree_error_callback(void* /*user*/, RTCError code, const char* message) {
  std::lock_guard<std::mutex> lock(g_error_mutex);
  g_last_error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                 (message != nullptr ? message : "(no message)");
}

// Throws if the device recorded an error since the last check (per thread, Embree semantics).
void throw_on_device_error(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code == RTC_ERROR_NONE) return;
  std::lock_guard<std::mutex> lock(g_error_mutex);
  throw std::runtime_error(std::string("EmbreeScene: ") + what + " failed: " +
                           (g_last_error.empty() ? "error code " + std::to_string(code)
                                                 : g_last_error));
}

// The process-wide device. The holder owns one reference and releases it at exit; scenes
// retain their own reference, so the device lives as long as its last user.
class DeviceHolder {
 public:
  DeviceHolder() {
    device_ = rtcNewDevice(nullptr);  // owned by this holder: released in ~DeviceHolder
    if (device_ == nullptr)
      throw std::runtime_error("EmbreeScene: rtcNewDevice failed: " +
                               std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))));
    rtcSetDeviceErrorFunction(device_, embree_error_callback, nullptr);
  }
  ~DeviceHolder() { rtcReleaseDevice(device_); }  // drops the holder's reference only
  DeviceHolder(const DeviceHolder&) = delete;
  DeviceHolder& operator=(const DeviceHolder&) = delete;
  RTCDevice get() const { return device_; }

 private:
  RTCDevice device_ = nullptr;
};

RTCDevice shared_device() {
  static DeviceHolder holder;  // created once, thread-safe (magic static)
  return holder.get();
}

}  // namespace

EmbreeScene::EmbreeScene(const TargetMesh& mesh) : mesh_(mesh) {
  const std::string who = "EmbreeScene for '" + mesh.source_path + "'";
  if (mesh.triangles.empty() || mesh.vertices_m.empty())
    throw std::invalid_argument(who + ": the mesh has no triangles");

  // Float copies of the mesh for Embree; one float of padding because Embree may read
  // 16 bytes at the last vertex. Owned by this object, released after the scene.
  vertex_buffer_.resize(3 * mesh.vertices_m.size() + 1, 0.0f);
  for (size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Vec3& v = mesh.vertices_m[i];
    if (!v.allFinite()) throw std::invalid_argument(who + ": vertex " + std::to_string(i) +
                                                    " is not finite");
    for (int k = 0; k < 3; ++k) vertex_buffer_[3 * i + static_cast<size_t>(k)] = static_cast<float>(v[k]);
    bounding_radius_m_ = std::max(bounding_radius_m_, v.norm());
  }
  index_buffer_.resize(3 * mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int vi = mesh.triangles[f][k];
      if (vi < 0 || static_cast<size_t>(vi) >= mesh.vertices_m.size())
        throw std::invalid_argument(who + ": triangle " + std::to_string(f) +
                                    " refers to vertex " + std::to_string(vi) +
                                    " which does not exist");
      index_buffer_[3 * f + static_cast<size_t>(k)] = static_cast<unsigned>(vi);
    }
  }

  device_ = shared_device();
  rtcRetainDevice(device_);  // this object's reference: released in ~EmbreeScene
  try {
    scene_ = rtcNewScene(device_);  // owned by this object: released in ~EmbreeScene
    throw_on_device_error(device_, "rtcNewScene");
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);  // watertight: no leaks along edges
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);  // static mesh, many queries

    // Geometry: owned by us until attached; the scene then holds its own reference.
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    throw_on_device_error(device_, "rtcNewGeometry");
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               vertex_buffer_.data(), 0, 3 * sizeof(float),
                               mesh.vertices_m.size());
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               index_buffer_.data(), 0, 3 * sizeof(unsigned),
                               mesh.triangles.size());
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene_, geom, 0);  // the scene now holds a reference to geom
    rtcReleaseGeometry(geom);                // drop ours: the scene releases geom with itself
    throw_on_device_error(device_, "building the triangle geometry");
    rtcCommitScene(scene_);  // once: the scene is immutable from here on
    throw_on_device_error(device_, "rtcCommitScene");
  } catch (...) {
    if (scene_ != nullptr) rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
    throw;
  }
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);    // releases the scene and, with it, its geometry
  rtcReleaseDevice(device_);  // drops this object's device reference
}  // vertex_buffer_/index_buffer_ are freed after this, when Embree no longer uses them

RayHit EmbreeScene::intersect(const Vec3& origin_B_m, const Vec3& dir_B) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin_B_m.x());
  rh.ray.org_y = static_cast<float>(origin_B_m.y());
  rh.ray.org_z = static_cast<float>(origin_B_m.z());
  rh.ray.dir_x = static_cast<float>(dir_B.x());
  rh.ray.dir_y = static_cast<float>(dir_B.y());
  rh.ray.dir_z = static_cast<float>(dir_B.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.flags = 0;
  rh.ray.time = 0.0f;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);

  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.face = static_cast<int>(rh.hit.primID);
  out.t_m = rh.ray.tfar;
  // Double-precision refinement on the hit face's plane (keeps float rounding out of t).
  const Eigen::Vector3i& tri = mesh_.triangles[static_cast<size_t>(out.face)];
  const Vec3& a = mesh_.vertices_m[static_cast<size_t>(tri[0])];
  const Vec3 n = (mesh_.vertices_m[static_cast<size_t>(tri[1])] - a)
                     .cross(mesh_.vertices_m[static_cast<size_t>(tri[2])] - a);
  const double denom = n.dot(dir_B);
  if (std::abs(denom) > 1e-12 * n.norm() * dir_B.norm()) {
    const double t = n.dot(a - origin_B_m) / denom;
    if (t > 0.0 && std::isfinite(t)) out.t_m = t;
  }
  return out;
}

}  // namespace despin::geometry
