// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/ray_caster.h"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>

namespace rugbot_driver {
namespace sim {

namespace {

// Facets of curved shapes: chord error r (1 - cos(pi / n)) stays under 0.8 mm for r <= 1 m.
constexpr int kCylinderSegments = 80;
constexpr int kSphereRings = 40;
constexpr double kPlaneHalfExtent = 500.0;  // [m] an SDF plane is infinite; arenas are not

void addQuad(int a, int b, int c, int d, std::vector<Eigen::Vector3i>* t) {
  t->emplace_back(a, b, c);
  t->emplace_back(a, c, d);
}

}  // namespace

void triangulate(const Shape& shape, const Eigen::Isometry3d& pose, std::vector<Eigen::Vector3f>* vertices,
                 std::vector<Eigen::Vector3i>* triangles) {
  const int base = static_cast<int>(vertices->size());
  auto add = [&](const Eigen::Vector3d& p) { vertices->push_back((pose * p).cast<float>()); };
  switch (shape.type) {
    case Shape::Type::Box: {
      const Eigen::Vector3d h = 0.5 * shape.size;
      for (int i = 0; i < 8; ++i)
        add(Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
      const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
      for (const auto& q : f) addQuad(base + q[0], base + q[1], base + q[2], base + q[3], triangles);
      break;
    }
    case Shape::Type::Cylinder: {
      const int n = kCylinderSegments;
      const double hl = 0.5 * shape.length;
      // The facets' mid-chords lie on the true surface's secant; push the vertices out so the
      // mean radius is right (error halves).
      const double r = shape.radius * 2.0 / (1.0 + std::cos(M_PI / n));
      for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n;
        add(Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -hl));
        add(Eigen::Vector3d(r * std::cos(a), r * std::sin(a), hl));
      }
      add(Eigen::Vector3d(0, 0, -hl));
      add(Eigen::Vector3d(0, 0, hl));
      const int bottom = base + 2 * n, top = bottom + 1;
      for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        addQuad(base + 2 * i, base + 2 * j, base + 2 * j + 1, base + 2 * i + 1, triangles);
        triangles->emplace_back(bottom, base + 2 * j, base + 2 * i);
        triangles->emplace_back(top, base + 2 * i + 1, base + 2 * j + 1);
      }
      break;
    }
    case Shape::Type::Sphere: {
      const int rings = kSphereRings, segs = 2 * kSphereRings;
      const double r = shape.radius * 2.0 / (1.0 + std::cos(M_PI / segs));
      for (int i = 0; i <= rings; ++i) {
        const double th = M_PI * i / rings;
        for (int j = 0; j < segs; ++j) {
          const double ph = 2.0 * M_PI * j / segs;
          add(r * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
        }
      }
      for (int i = 0; i < rings; ++i)
        for (int j = 0; j < segs; ++j) {
          const int jn = (j + 1) % segs;
          addQuad(base + i * segs + j, base + (i + 1) * segs + j, base + (i + 1) * segs + jn, base + i * segs + jn,
                  triangles);
        }
      break;
    }
    case Shape::Type::Plane: {
      const Eigen::Vector3d n = shape.normal.normalized();
      const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
      const double e = kPlaneHalfExtent;
      add(-e * u - e * v);
      add(e * u - e * v);
      add(e * u + e * v);
      add(-e * u + e * v);
      addQuad(base, base + 1, base + 2, base + 3, triangles);
      break;
    }
    case Shape::Type::Mesh:
      for (const auto& p : shape.vertices) add(p.cast<double>());
      for (const auto& t : shape.triangles) triangles->emplace_back(t + Eigen::Vector3i::Constant(base));
      break;
  }
}

namespace {
// Another Rugbot as cameras see it: dark grey, and at ambient temperature so that no heat
// detector takes it for a victim.
const Surface kRobotSurface{Eigen::Vector3f(0.25f, 0.25f, 0.22f), 20.0, 1.0};
}  // namespace

const Surface& surfaceOf(const World& world, const RayHit& hit) {
  return hit.body >= 0 ? world.bodies[hit.body].surface : kRobotSurface;
}

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  // tops[0] sees every part; tops[1 + k] all but robot k's box.
  std::vector<RTCScene> tops;
  int viewer = -1;
  struct Part {
    RTCScene scene = nullptr;
    std::vector<unsigned> instance;  // geometry id in each top scene (RTC_INVALID_GEOMETRY_ID: absent)
    std::vector<int> body_of_triangle;
    int robot = -1;
    Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // of the instance, for the normals
  };
  std::vector<Part> parts;              // parts[0]: everything that never moves
  std::map<int, size_t> part_of_victim;  // moving victims only
  std::vector<size_t> part_of_robot;
  std::vector<std::vector<size_t>> part_of_instance;  // per top scene: geometry id -> part
  size_t triangles = 0;

  ~Impl() {
    for (auto& p : parts)
      if (p.scene) rtcReleaseScene(p.scene);
    for (RTCScene t : tops) rtcReleaseScene(t);
    if (device) rtcReleaseDevice(device);
  }

  void check(const char* what) const {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE) throw std::runtime_error(std::string("Embree: ") + what + " failed (" + std::to_string(e) + ")");
  }

  /** Builds a part from triangles; `hidden_from` is the top scene it is absent from (0: none). */
  void build(const std::vector<Eigen::Vector3f>& v, const std::vector<Eigen::Vector3i>& t, size_t hidden_from) {
    Part& part = parts.back();
    part.scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(part.scene, RTC_BUILD_QUALITY_HIGH);
    if (!t.empty()) {
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vb = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), v.size()));
      for (size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < 3; ++k) vb[3 * i + k] = v[i][k];
      auto* ib = static_cast<unsigned*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), t.size()));
      for (size_t i = 0; i < t.size(); ++i)
        for (int k = 0; k < 3; ++k) ib[3 * i + k] = static_cast<unsigned>(t[i][k]);
      rtcCommitGeometry(g);
      rtcAttachGeometry(part.scene, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(part.scene);
    triangles += t.size();
    part.instance.assign(tops.size(), RTC_INVALID_GEOMETRY_ID);
    for (size_t k = 0; k < tops.size(); ++k) {
      if (hidden_from != 0 && k == hidden_from) continue;
      RTCGeometry inst = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
      rtcSetGeometryInstancedScene(inst, part.scene);
      setTransform(inst, Eigen::Isometry3f::Identity());
      part.instance[k] = rtcAttachGeometry(tops[k], inst);
      rtcReleaseGeometry(inst);
      if (part_of_instance[k].size() <= part.instance[k]) part_of_instance[k].resize(part.instance[k] + 1);
      part_of_instance[k][part.instance[k]] = parts.size() - 1;
    }
    check("building the scene");
  }

  void buildBodies(const World& world, const std::vector<int>& bodies) {
    parts.emplace_back();
    std::vector<Eigen::Vector3f> v;
    std::vector<Eigen::Vector3i> t;
    for (int b : bodies) {
      const size_t before = t.size();
      triangulate(world.bodies[b].shape, world.bodies[b].pose, &v, &t);
      parts.back().body_of_triangle.insert(parts.back().body_of_triangle.end(), t.size() - before, b);
    }
    build(v, t, 0);
  }

  void setPartTransform(size_t part, const Eigen::Isometry3f& pose) {
    parts[part].rotation = pose.linear();
    for (size_t k = 0; k < tops.size(); ++k)
      if (parts[part].instance[k] != RTC_INVALID_GEOMETRY_ID)
        setTransform(rtcGetGeometry(tops[k], parts[part].instance[k]), pose);
  }

  static void setTransform(RTCGeometry inst, const Eigen::Isometry3f& pose) {
    const Eigen::Matrix3f r = pose.linear();
    const Eigen::Vector3f o = pose.translation();
    const float xfm[12] = {r(0, 0), r(1, 0), r(2, 0), r(0, 1), r(1, 1), r(2, 1), r(0, 2), r(1, 2), r(2, 2),
                           o.x(), o.y(), o.z()};
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(inst);
  }
};

RayCaster::RayCaster(const World& world, size_t robots, const Eigen::Vector3d& robot_size)
    : impl_(std::make_unique<Impl>()) {
  // Sensor rays are not a render farm: the two-core robot runs other work beside the sim.
  impl_->device = rtcNewDevice("threads=1,set_affinity=0");
  if (!impl_->device) throw std::runtime_error("Embree: cannot create a device");
  // With one robot its own box is never seen: one scene does.
  const size_t scenes = robots > 1 ? robots + 1 : 1;
  for (size_t k = 0; k < scenes; ++k) impl_->tops.push_back(rtcNewScene(impl_->device));
  impl_->part_of_instance.resize(scenes);
  std::vector<int> still;
  std::map<int, std::vector<int>> moving;
  for (size_t b = 0; b < world.bodies.size(); ++b) {
    const int v = world.bodies[b].victim;
    if (v >= 0 && world.victims[v].motion > 0.0)
      moving[v].push_back(static_cast<int>(b));
    else
      still.push_back(static_cast<int>(b));
  }
  impl_->parts.reserve(1 + moving.size() + robots);
  impl_->buildBodies(world, still);
  for (const auto& [victim, bodies] : moving) {
    impl_->buildBodies(world, bodies);
    impl_->part_of_victim[victim] = impl_->parts.size() - 1;
  }
  if (robots > 1) {
    Shape box;
    box.type = Shape::Type::Box;
    box.size = robot_size;
    Eigen::Isometry3d centre = Eigen::Isometry3d::Identity();
    centre.translation().z() = 0.5 * robot_size.z();
    for (size_t r = 0; r < robots; ++r) {
      impl_->parts.emplace_back();
      impl_->parts.back().robot = static_cast<int>(r);
      std::vector<Eigen::Vector3f> v;
      std::vector<Eigen::Vector3i> t;
      triangulate(box, centre, &v, &t);
      impl_->build(v, t, 1 + r);
      impl_->part_of_robot.push_back(impl_->parts.size() - 1);
    }
  }
  commit();
  impl_->check("committing the scene");
}

RayCaster::~RayCaster() = default;

void RayCaster::setVictimOffset(int victim, const Eigen::Vector3f& offset) {
  const auto it = impl_->part_of_victim.find(victim);
  if (it == impl_->part_of_victim.end()) return;  // a still victim never moves
  impl_->setPartTransform(it->second, Eigen::Isometry3f(Eigen::Translation3f(offset)));
}

void RayCaster::setRobotPose(size_t robot, const Eigen::Isometry3d& pose) {
  if (robot >= impl_->part_of_robot.size()) return;  // a lone robot never sees itself
  impl_->setPartTransform(impl_->part_of_robot[robot], pose.cast<float>());
}

void RayCaster::lookFrom(int robot) {
  impl_->viewer = robot >= 0 && static_cast<size_t>(robot) < impl_->part_of_robot.size() ? robot : -1;
}

void RayCaster::commit() {
  for (RTCScene t : impl_->tops) rtcCommitScene(t);
}

size_t RayCaster::triangleCount() const { return impl_->triangles; }

void RayCaster::cast(const Ray* rays, RayHit* hits, size_t count) const {
  constexpr size_t kBatch = 256;
  RTCRayHit batch[kBatch];
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // sensor rays fan out from one origin
  for (size_t start = 0; start < count; start += kBatch) {
    const size_t n = std::min(kBatch, count - start);
    for (size_t i = 0; i < n; ++i) {
      const Ray& r = rays[start + i];
      RTCRayHit& rh = batch[i];
      rh.ray.org_x = r.origin.x();
      rh.ray.org_y = r.origin.y();
      rh.ray.org_z = r.origin.z();
      rh.ray.dir_x = r.direction.x();
      rh.ray.dir_y = r.direction.y();
      rh.ray.dir_z = r.direction.z();
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = r.max_range;
      rh.ray.time = 0.0f;
      rh.ray.mask = 0xFFFFFFFF;
      rh.ray.id = 0;
      rh.ray.flags = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    const size_t scene = impl_->viewer < 0 ? 0 : 1 + static_cast<size_t>(impl_->viewer);
    rtcIntersect1M(impl_->tops[scene], &context, batch, static_cast<unsigned>(n), sizeof(RTCRayHit));
    for (size_t i = 0; i < n; ++i) {
      const RTCRayHit& rh = batch[i];
      RayHit& out = hits[start + i];
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        out = RayHit();
        continue;
      }
      const Impl::Part& part = impl_->parts[impl_->part_of_instance[scene][rh.hit.instID[0]]];
      out.distance = rh.ray.tfar;
      out.robot = part.robot;
      out.body = part.robot >= 0 ? -1 : part.body_of_triangle[rh.hit.primID];
      // Embree reports the normal in the instanced scene's frame.
      Eigen::Vector3f n = part.rotation * Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
      n.normalize();
      if (n.dot(rays[start + i].direction) > 0.0f) n = -n;
      out.normal = n;
    }
  }
}

RayHit RayCaster::cast(const Ray& ray) const {
  RayHit hit;
  cast(&ray, &hit, 1);
  return hit;
}

}  // namespace sim
}  // namespace rugbot_driver
