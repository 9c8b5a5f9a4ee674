#include "gripper/collision.h"

#include <fcl/fcl.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <utility>

#include "geometry/mesh_edges.h"

namespace grasp::gripper {
namespace {

/// Drops the line FCL prints on std::cerr when its Jacobi eigen solver gives up on a
/// degenerate bounding-volume fit (the fit is still made; nothing to act on), passing
/// everything else through unchanged. Thread-safe.
class FclNoiseFilter : public std::streambuf {
 public:
  explicit FclNoiseFilter(std::streambuf* target) : target_(target) {}

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = static_cast<char>(c);
    xsputn(&ch, 1);
    return c;
  }
  std::streamsize xsputn(const char* text, std::streamsize n) override {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::streamsize i = 0; i < n; ++i) {
      line_ += text[i];
      if (text[i] == '\n') Forward();
    }
    return n;
  }
  int sync() override {
    std::lock_guard<std::mutex> lock(mutex_);
    // a partial line that may still become the noise waits for its end
    if (!line_.empty() && std::string(kNoise).compare(0, line_.size(), line_) != 0) Forward();
    return target_->pubsync();
  }

 private:
  static constexpr const char* kNoise = "eigen: too many iterations in Jacobi transform.";
  void Forward() {
    if (line_.rfind(kNoise, 0) != 0)
      target_->sputn(line_.data(), static_cast<std::streamsize>(line_.size()));
    line_.clear();
  }
  std::streambuf* target_;
  std::string line_;
  std::mutex mutex_;
};

/// Installs FclNoiseFilter on std::cerr, once per process (it stays for the process's life).
void SilenceFclNoise() {
  static std::once_flag once;
  std::call_once(once, [] { std::cerr.rdbuf(new FclNoiseFilter(std::cerr.rdbuf())); });
}

/// GJK for box and capsule against triangle: libccd's measured 10-15% faster than FCL's own on
/// a scanned object (spheres use FCL's exact sphere-triangle test either way).
constexpr fcl::GJKSolverType kSolver = fcl::GST_LIBCCD;
/// GJK for distances: FCL's own measured 40% faster than libccd for boxes against a scanned
/// object in a URDF hand's closing.
constexpr fcl::GJKSolverType kDistanceSolver = fcl::GST_INDEP;
/// m: GJK's distance tolerance; FCL's default (1e-6) leaves its own solver 5e-6 m off on a
/// capsule.
constexpr double kDistanceTolerance = 1e-8;
/// m: how far GJK's distances of primitives stay from the truth (measured: 3e-7).
constexpr double kGjkMargin = 1e-6;

/// A sphere centre closer to the surface than this, relative to the mesh's bounding-box
/// diagonal, is on it: the rest is rounding in the nearest-point computation.
constexpr double kTouchTolerance = 1e-12;

/// Throws std::invalid_argument unless `mesh` has triangles whose indices are in range and whose
/// corners are finite; `who` names the caller.
void ValidateMesh(const geometry::TriangleMesh& mesh, const char* who) {
  const int num_vertices = mesh.num_vertices();
  if (mesh.num_triangles() == 0) {
    throw std::invalid_argument(std::string(who) + ": the mesh has no triangles");
  }
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles(f, k);
      if (v < 0 || v >= num_vertices) {
        throw std::invalid_argument(std::string(who) + ": triangle " + std::to_string(f) +
                                    " has vertex index " + std::to_string(v) + ", outside [0, " +
                                    std::to_string(num_vertices) + ")");
      }
      if (!mesh.vertices.row(v).allFinite()) {
        throw std::invalid_argument(std::string(who) + ": vertex " + std::to_string(v) +
                                    " of triangle " + std::to_string(f) + " is not finite");
      }
    }
  }
}

/// Throws std::invalid_argument for a kMesh shape without a mesh.
void RequireMesh(const CollisionShape& shape, size_t index, const char* who) {
  if (shape.kind == ShapeKind::kMesh && shape.mesh == nullptr) {
    throw std::invalid_argument(std::string(who) + ": shape " + std::to_string(index) +
                                " is a kMesh shape with no mesh");
  }
}

/// A rotation whose z column is the unit vector `axis` (x, y: any right-handed completion).
Eigen::Matrix3d RotationFromZ(const Eigen::Vector3d& axis) {
  // x from the coordinate axis least aligned with `axis`
  Eigen::Index least = 0;
  axis.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d x = axis.cross(Eigen::Vector3d::Unit(least)).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = axis.cross(x);
  R.col(2) = axis;
  return R;
}

/// Lower bound of the distance from p to anything inside `rss` (0 inside): FCL's rectangle
/// [0, l0] x [0, l1] in the z = 0 plane of its frame, swept by a sphere of radius r.
double RssDistance(const fcl::RSSd& rss, const Eigen::Vector3d& p) {
  const Eigen::Vector3d p_T = rss.axis.transpose() * (p - rss.To);
  const double dx = p_T.x() - std::clamp(p_T.x(), 0.0, rss.l[0]);
  const double dy = p_T.y() - std::clamp(p_T.y(), 0.0, rss.l[1]);
  return std::max(std::sqrt(dx * dx + dy * dy + p_T.z() * p_T.z()) - rss.r, 0.0);
}

/// The point of segment ab nearest to p.
Eigen::Vector3d ClosestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0.0)) return a;
  return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

/// The point of triangle abc nearest to p, by Voronoi regions (Ericson, Real-Time Collision
/// Detection, 5.1.5); degenerate triangles by their edges.
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  // vertex and edge regions
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  // the face, unless the triangle has no area
  const double sum = va + vb + vc;
  if (sum > 0.0) return a + (vb / sum) * ab + (vc / sum) * ac;
  Eigen::Vector3d best = ClosestOnSegment(p, a, b);
  for (const Eigen::Vector3d& q : {ClosestOnSegment(p, b, c), ClosestOnSegment(p, c, a)}) {
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return best;
}

/// The nearest mesh point to a query point found so far.
struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int triangle = -1;
};

/// Depth-first search of the BVH below `node`, nearer child first, skipping subtrees whose
/// bounding volume is no nearer than the best triangle so far.
void NearestBelow(const fcl::BVHModel<fcl::OBBRSSd>& bvh, const geometry::TriangleMesh& mesh,
                  int node, const Eigen::Vector3d& p, Nearest* best) {
  const fcl::BVNode<fcl::OBBRSSd>& bv = bvh.getBV(node);
  if (bv.isLeaf()) {
    const int f = bv.primitiveId();
    const Eigen::Vector3d q =
        ClosestOnTriangle(p, mesh.vertices.row(mesh.triangles(f, 0)).transpose(),
                          mesh.vertices.row(mesh.triangles(f, 1)).transpose(),
                          mesh.vertices.row(mesh.triangles(f, 2)).transpose());
    const double distance = (q - p).norm();
    if (distance < best->distance) *best = {distance, q, f};
    return;
  }
  int near = bv.leftChild(), far = bv.rightChild();
  double near_bound = RssDistance(bvh.getBV(near).bv.rss, p);
  double far_bound = RssDistance(bvh.getBV(far).bv.rss, p);
  if (far_bound < near_bound) {
    std::swap(near, far);
    std::swap(near_bound, far_bound);
  }
  if (near_bound < best->distance) NearestBelow(bvh, mesh, near, p, best);
  if (far_bound < best->distance) NearestBelow(bvh, mesh, far, p, best);
}

}  // namespace

struct CollisionMesh::Impl {
  geometry::TriangleMesh mesh;
  fcl::BVHModel<fcl::OBBRSSd> bvh;
  double touch_distance = 0.0;   // m: centre distances up to this are rounding, i.e. touching
  double bounding_radius = 0.0;  // m: the farthest vertex from the origin
  // what inside/outside needs (Contains): set when the mesh is closed
  bool closed = false;   // every edge shared by two triangles, consistently oriented
  double outward = 1.0;  // +1 when the normals point out (positive volume), -1 when in
  Eigen::Vector3d lower = Eigen::Vector3d::Zero(), upper = Eigen::Vector3d::Zero();  // box
  // angle-weighted pseudo-normals (Baerentzen and Aanaes 2005): per face, per vertex, and per
  // edge of each face (k: from corner k to corner k + 1)
  std::vector<Eigen::Vector3d> face_normals, vertex_normals;
  std::vector<std::array<Eigen::Vector3d, 3>> edge_normals;
  std::vector<int> component_vertices;  // one vertex of each connected piece
};

namespace {

/// Fills the inside test's data of `impl` (closedness, orientation, pseudo-normals, pieces).
void PrepareContainment(CollisionMesh::Impl* impl) {
  const geometry::TriangleMesh& mesh = impl->mesh;
  const int nf = mesh.num_triangles(), nv = mesh.num_vertices();
  impl->lower = mesh.vertices.colwise().minCoeff().transpose();
  impl->upper = mesh.vertices.colwise().maxCoeff().transpose();

  // pieces: vertices joined by triangles (union-find)
  std::vector<int> parent(nv);
  for (int v = 0; v < nv; ++v) parent[v] = v;
  const auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (int f = 0; f < nf; ++f) {
    for (int k = 1; k < 3; ++k) parent[find(mesh.triangles(f, k))] = find(mesh.triangles(f, 0));
  }
  std::vector<char> used(nv, 0), seen(nv, 0);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) used[mesh.triangles(f, k)] = 1;
  }
  for (int v = 0; v < nv; ++v) {
    if (used[v] && !seen[find(v)]) {
      seen[find(v)] = 1;
      impl->component_vertices.push_back(v);
    }
  }

  // closed and consistently oriented: each edge in two triangles, once in each direction
  const geometry::MeshEdges edges = geometry::BuildMeshEdges(mesh.triangles);
  const auto from = [&](int corner) { return mesh.triangles(corner / 3, corner % 3); };
  for (int e = 0; e < edges.num_edges(); ++e) {
    const int* c = &edges.corners[edges.starts[e]];
    if (edges.uses(e) != 2 || from(c[0]) == from(c[1])) return;
  }
  // a corner whose edge starts and ends at one vertex is its own reverse, once in the mesh
  std::vector<int> loops;
  for (int corner = 0; corner < 3 * nf; ++corner) {
    if (edges.edge_of[corner] < 0) loops.push_back(from(corner));
  }
  std::sort(loops.begin(), loops.end());
  if (std::adjacent_find(loops.begin(), loops.end()) != loops.end()) return;

  // normals and the signed volume
  impl->face_normals.resize(nf);
  impl->vertex_normals.assign(nv, Eigen::Vector3d::Zero());
  double volume = 0.0;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    volume += a.dot(b.cross(c)) / 6.0;
    impl->face_normals[f] = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : n;
    const std::array<Eigen::Vector3d, 3> corner = {a, b, c};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d u = corner[(k + 1) % 3] - corner[k];
      const Eigen::Vector3d w = corner[(k + 2) % 3] - corner[k];
      const double nu = u.norm(), nw = w.norm();
      if (!(nu > 0.0) || !(nw > 0.0)) continue;
      const double angle = std::acos(std::clamp(u.dot(w) / (nu * nw), -1.0, 1.0));
      impl->vertex_normals[mesh.triangles(f, k)] += angle * impl->face_normals[f];
    }
  }
  if (!(std::abs(volume) > 0.0)) return;
  impl->edge_normals.resize(nf);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int e = edges.edge_of[3 * f + k];
      int other = f;  // an edge from a vertex to itself
      if (e >= 0) {
        const int* c = &edges.corners[edges.starts[e]];
        other = (c[0] == 3 * f + k ? c[1] : c[0]) / 3;
      }
      impl->edge_normals[f][k] = impl->face_normals[f] + impl->face_normals[other];
    }
  }
  impl->outward = volume > 0.0 ? 1.0 : -1.0;
  impl->closed = true;
}

}  // namespace

CollisionMesh::CollisionMesh(const geometry::TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  SilenceFclNoise();
  ValidateMesh(mesh, "CollisionMesh");
  impl_->mesh = mesh;
  impl_->touch_distance =
      kTouchTolerance *
      (mesh.vertices.colwise().maxCoeff() - mesh.vertices.colwise().minCoeff()).norm();

  impl_->bounding_radius = mesh.vertices.rowwise().norm().maxCoeff();

  // the BVH over all vertices and triangles, in the mesh's frame
  std::vector<fcl::Vector3d> vertices(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v) vertices[v] = mesh.vertices.row(v).transpose();
  std::vector<fcl::Triangle> triangles(mesh.num_triangles());
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    triangles[f] = fcl::Triangle(mesh.triangles(f, 0), mesh.triangles(f, 1), mesh.triangles(f, 2));
  }
  fcl::BVHModel<fcl::OBBRSSd>& bvh = impl_->bvh;
  if (bvh.beginModel(mesh.num_triangles(), mesh.num_vertices()) != fcl::BVH_OK ||
      bvh.addSubModel(vertices, triangles) != fcl::BVH_OK || bvh.endModel() != fcl::BVH_OK) {
    throw std::runtime_error("CollisionMesh: FCL failed to build the BVH");
  }
  PrepareContainment(impl_.get());
}

CollisionMesh::~CollisionMesh() = default;

const geometry::TriangleMesh& CollisionMesh::mesh() const { return impl_->mesh; }

double CollisionMesh::bounding_radius() const { return impl_->bounding_radius; }

bool CollisionMesh::closed() const { return impl_->closed; }

bool CollisionMesh::Contains(const Eigen::Vector3d& p) const {
  const Impl& m = *impl_;
  if (!m.closed || (p.array() < m.lower.array()).any() || (p.array() > m.upper.array()).any()) {
    return false;
  }
  Nearest nearest;
  NearestBelow(m.bvh, m.mesh, 0, p, &nearest);
  if (nearest.triangle < 0 || !(nearest.distance > m.touch_distance)) return false;
  // the pseudo-normal of the feature the nearest point lies on: a corner, an edge or the face
  const int f = nearest.triangle;
  const Eigen::Vector3d a = m.mesh.vertices.row(m.mesh.triangles(f, 0)).transpose();
  const Eigen::Vector3d b = m.mesh.vertices.row(m.mesh.triangles(f, 1)).transpose();
  const Eigen::Vector3d c = m.mesh.vertices.row(m.mesh.triangles(f, 2)).transpose();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  Eigen::Vector3d normal = m.face_normals[f];
  if (area2 > 0.0) {
    // barycentric weights of the nearest point; a weight near 0 puts it on the opposite edge
    const Eigen::Vector3d q = nearest.point;
    const std::array<double, 3> w = {n.dot((b - q).cross(c - q)) / area2,
                                     n.dot((c - q).cross(a - q)) / area2,
                                     n.dot((a - q).cross(b - q)) / area2};
    constexpr double kOnFeature = 1e-9;
    int zeros = 0;
    for (double x : w) zeros += x <= kOnFeature ? 1 : 0;
    if (zeros >= 2) {
      int corner = 0;  // the corner whose weight is not near 0
      for (int k = 0; k < 3; ++k) {
        if (w[k] > w[corner]) corner = k;
      }
      normal = m.vertex_normals[m.mesh.triangles(f, corner)];
    } else if (zeros == 1) {
      int opposite = 0;  // the corner facing the edge: edge k runs from k + 1 to k + 2
      for (int k = 0; k < 3; ++k) {
        if (w[k] <= kOnFeature) opposite = k;
      }
      normal = m.edge_normals[f][(opposite + 1) % 3];
    }
  }
  return m.outward * (p - nearest.point).dot(normal) < 0.0;
}

CollisionShape BoxShape(const Eigen::Vector3d& size, const Eigen::Vector3d& p_GC, int label) {
  CollisionShape shape;
  shape.kind = ShapeKind::kBox;
  shape.size = size;
  shape.X_GS.translation() = p_GC;
  shape.label = label;
  return shape;
}

CollisionShape SphereShape(double radius, const Eigen::Vector3d& p_GC, int label) {
  CollisionShape shape;
  shape.kind = ShapeKind::kSphere;
  shape.size = Eigen::Vector3d(radius, 0.0, 0.0);
  shape.X_GS.translation() = p_GC;
  shape.label = label;
  return shape;
}

CollisionShape CapsuleShape(double radius, const Eigen::Vector3d& p_GA, const Eigen::Vector3d& p_GB,
                            int label) {
  CollisionShape shape;
  shape.kind = ShapeKind::kCapsule;
  const Eigen::Vector3d axis = p_GB - p_GA;
  const double length = axis.norm();
  shape.size = Eigen::Vector3d(radius, length, 0.0);
  // z along A -> B, centred at the midpoint; any orientation when A and B coincide
  if (length > 0.0) shape.X_GS.linear() = RotationFromZ(axis / length);
  shape.X_GS.translation() = 0.5 * (p_GA + p_GB);
  shape.label = label;
  return shape;
}

CollisionShape CylinderShape(double radius, double length, const Eigen::Isometry3d& X_GS,
                             int label) {
  CollisionShape shape;
  shape.kind = ShapeKind::kCylinder;
  shape.size = Eigen::Vector3d(radius, length, 0.0);
  shape.X_GS = X_GS;
  shape.label = label;
  return shape;
}

ObjectCollider::ObjectCollider(const geometry::TriangleMesh& mesh_O) : mesh_(mesh_O) {}

ObjectCollider::~ObjectCollider() = default;

int ObjectCollider::FirstCollision(const std::vector<CollisionShape>& shapes,
                                   const Eigen::Isometry3d& X_OG) const {
  for (size_t i = 0; i < shapes.size(); ++i) {
    RequireMesh(shapes[i], i, "FirstCollision");
    const Eigen::Isometry3d X_OS = X_OG * shapes[i].X_GS;
    if (MeetsSurface(shapes[i], X_OS) || Encloses(shapes[i], X_OS)) return static_cast<int>(i);
  }
  return -1;
}

bool ObjectCollider::Encloses(const CollisionShape& shape, const Eigen::Isometry3d& X_OS) const {
  // the shape inside the object: one point of each of its pieces
  if (mesh_.closed()) {
    if (shape.kind != ShapeKind::kMesh) {
      if (mesh_.Contains(X_OS.translation())) return true;
    } else {
      const Points3& vertices = shape.mesh->mesh().vertices;
      for (int v : shape.mesh->impl().component_vertices) {
        if (mesh_.Contains(X_OS * Eigen::Vector3d(vertices.row(v).transpose()))) return true;
      }
    }
  }
  // the object inside a mesh shape (FCL's primitives are solid: it found those)
  if (shape.kind == ShapeKind::kMesh && shape.mesh->closed()) {
    const Eigen::Isometry3d X_SO = X_OS.inverse();
    const Points3& vertices = mesh_.mesh().vertices;
    for (int v : mesh_.impl().component_vertices) {
      if (shape.mesh->Contains(X_SO * Eigen::Vector3d(vertices.row(v).transpose()))) return true;
    }
  }
  return false;
}

bool ObjectCollider::MeetsSurface(const CollisionShape& shape,
                                  const Eigen::Isometry3d& X_OS) const {
  const fcl::BVHModel<fcl::OBBRSSd>& object = mesh_.impl().bvh;
  const fcl::Transform3d X_OO = fcl::Transform3d::Identity();
  // boolean query: stop at the first intersecting triangle pair
  fcl::CollisionRequestd request(1, false);
  request.gjk_solver_type = kSolver;
  fcl::CollisionResultd result;
  // primitives live on the stack; the object BVH is always the first geometry
  switch (shape.kind) {
    case ShapeKind::kBox: {
      const fcl::Boxd box(shape.size);
      fcl::collide(&object, X_OO, &box, X_OS, request, result);
      break;
    }
    case ShapeKind::kSphere: {
      const fcl::Sphered sphere(shape.size.x());
      fcl::collide(&object, X_OO, &sphere, X_OS, request, result);
      break;
    }
    case ShapeKind::kCapsule: {
      // a zero-length capsule is the sphere, which FCL tests exactly
      if (shape.size.y() > 0.0) {
        const fcl::Capsuled capsule(shape.size.x(), shape.size.y());
        fcl::collide(&object, X_OO, &capsule, X_OS, request, result);
      } else {
        const fcl::Sphered sphere(shape.size.x());
        fcl::collide(&object, X_OO, &sphere, X_OS, request, result);
      }
      break;
    }
    case ShapeKind::kCylinder: {
      const fcl::Cylinderd cylinder(shape.size.x(), shape.size.y());
      fcl::collide(&object, X_OO, &cylinder, X_OS, request, result);
      break;
    }
    case ShapeKind::kMesh:
      fcl::collide(&object, X_OO, &shape.mesh->impl().bvh, X_OS, request, result);
      break;
  }
  return result.isCollision();
}

ObjectCollider::SphereDistance ObjectCollider::DistanceToSphere(const Eigen::Vector3d& p_OC,
                                                                double radius) const {
  // the surface point nearest the centre, through FCL's BVH (its own distance query leaves the
  // distance of an overlapping sphere and triangle uninitialised, and bounds by RSS pairs)
  Nearest nearest;
  NearestBelow(mesh_.impl().bvh, mesh_.mesh(), 0, p_OC, &nearest);
  SphereDistance answer;
  const double centre_distance =
      nearest.distance > mesh_.impl().touch_distance ? nearest.distance : 0.0;
  answer.distance = centre_distance - radius;
  answer.p_ON = nearest.point;
  answer.triangle = nearest.triangle;
  return answer;
}
/// FCL's distance query of a box, capsule, cylinder or mesh shape at X_OS against the object
/// (spheres are answered without FCL: `result` is left as it is).
static void DistanceQuery(const fcl::BVHModel<fcl::OBBRSSd>& object, const CollisionShape& shape,
                          const Eigen::Isometry3d& X_OS, const fcl::DistanceRequestd& request,
                          fcl::DistanceResultd* result) {
  const fcl::Transform3d X_OO = fcl::Transform3d::Identity();
  switch (shape.kind) {
    case ShapeKind::kBox: {
      const fcl::Boxd box(shape.size);
      fcl::distance(&object, X_OO, &box, X_OS, request, *result);
      break;
    }
    case ShapeKind::kCapsule: {
      const fcl::Capsuled capsule(shape.size.x(), shape.size.y());
      fcl::distance(&object, X_OO, &capsule, X_OS, request, *result);
      break;
    }
    case ShapeKind::kCylinder: {
      const fcl::Cylinderd cylinder(shape.size.x(), shape.size.y());
      fcl::distance(&object, X_OO, &cylinder, X_OS, request, *result);
      break;
    }
    case ShapeKind::kMesh:
      fcl::distance(&object, X_OO, &shape.mesh->impl().bvh, X_OS, request, *result);
      break;
    case ShapeKind::kSphere:
      break;
  }
}

ObjectCollider::ShapeDistance ObjectCollider::DistanceToShape(const CollisionShape& shape,
                                                              const Eigen::Isometry3d& X_OG) const {
  RequireMesh(shape, 0, "DistanceToShape");
  const Eigen::Isometry3d X_OS = X_OG * shape.X_GS;
  ShapeDistance answer;
  answer.p_OA = answer.p_ON = X_OS.translation();

  // spheres exactly, by the nearest surface point
  if (shape.kind == ShapeKind::kSphere ||
      (shape.kind == ShapeKind::kCapsule && !(shape.size.y() > 0.0))) {
    const SphereDistance sphere = DistanceToSphere(X_OS.translation(), shape.size.x());
    if (sphere.distance <= 0.0) return answer;
    answer.distance = sphere.distance;
    answer.p_ON = sphere.p_ON;
    answer.triangle = sphere.triangle;
    const Eigen::Vector3d toward = sphere.p_ON - X_OS.translation();
    answer.p_OA = X_OS.translation() + shape.size.x() * toward.normalized();
    return answer;
  }

  // FCL leaves the distance of intersecting geometry undefined: a boolean query first
  if (MeetsSurface(shape, X_OS)) return answer;
  const fcl::BVHModel<fcl::OBBRSSd>& object = mesh_.impl().bvh;
  fcl::DistanceRequestd request(true);
  request.gjk_solver_type = kDistanceSolver;
  request.distance_tolerance = kDistanceTolerance;
  fcl::DistanceResultd result;
  DistanceQuery(object, shape, X_OS, request, &result);
  if (!(result.min_distance > 0.0) || !std::isfinite(result.min_distance)) return answer;
  answer.distance = result.min_distance;
  answer.p_ON = result.nearest_points[0];
  answer.p_OA = result.nearest_points[1];
  answer.triangle = result.b1;
  return answer;
}

double ObjectCollider::DistanceLowerBound(const CollisionShape& shape,
                                          const Eigen::Isometry3d& X_OG,
                                          double relative_error) const {
  RequireMesh(shape, 0, "DistanceLowerBound");
  const Eigen::Isometry3d X_OS = X_OG * shape.X_GS;
  if (shape.kind == ShapeKind::kSphere ||
      (shape.kind == ShapeKind::kCapsule && !(shape.size.y() > 0.0))) {
    return std::max(0.0, DistanceToSphere(X_OS.translation(), shape.size.x()).distance);
  }
  // FCL leaves the distance of intersecting primitives undefined: a boolean query first
  if (shape.kind != ShapeKind::kMesh && MeetsSurface(shape, X_OS)) return 0.0;
  const fcl::BVHModel<fcl::OBBRSSd>& object = mesh_.impl().bvh;
  // prune a pair of volumes at distance c when c (1 + rel_err) >= the best so far (the
  // absolute test, c >= best - abs_err, always passes)
  fcl::DistanceRequestd request(false, false, relative_error,
                                std::numeric_limits<double>::infinity());
  request.gjk_solver_type = kDistanceSolver;
  request.distance_tolerance = kDistanceTolerance;
  fcl::DistanceResultd result;
  DistanceQuery(object, shape, X_OS, request, &result);
  if (!(result.min_distance > 0.0) || !std::isfinite(result.min_distance)) return 0.0;
  // GJK (primitives against triangles) stops within its tolerance of the distance
  const double gjk = shape.kind == ShapeKind::kMesh ? 0.0 : kGjkMargin;
  return std::max(0.0, result.min_distance / (1.0 + relative_error) - gjk);
}

const geometry::TriangleMesh& ObjectCollider::mesh() const { return mesh_.mesh(); }

int FirstBelowPlane(const std::vector<CollisionShape>& shapes, const Eigen::Isometry3d& X_OG,
                    const Plane& table, double tolerance) {
  const double limit = table.offset - tolerance;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const CollisionShape& shape = shapes[i];
    RequireMesh(shape, i, "FirstBelowPlane");
    const Eigen::Isometry3d X_OS = X_OG * shape.X_GS;
    // the lowest point along the normal: a linear function is least at a corner or endpoint
    double lowest = 0.0;
    switch (shape.kind) {
      case ShapeKind::kBox: {
        const Eigen::Vector3d half = 0.5 * shape.size;
        const Eigen::Vector3d n_S = X_OS.linear().transpose() * table.normal;
        lowest = table.normal.dot(X_OS.translation()) - half.dot(n_S.cwiseAbs());
        break;
      }
      case ShapeKind::kSphere:
        lowest = table.normal.dot(X_OS.translation()) - shape.size.x();
        break;
      case ShapeKind::kCapsule: {
        const double reach =
            0.5 * shape.size.y() * std::abs(table.normal.dot(X_OS.linear().col(2)));
        lowest = table.normal.dot(X_OS.translation()) - reach - shape.size.x();
        break;
      }
      case ShapeKind::kCylinder: {
        // the rim point farthest down: half the length along the axis, the radius across it
        const double along = std::abs(table.normal.dot(X_OS.linear().col(2)));
        const double across = std::sqrt(std::max(0.0, 1.0 - along * along));
        lowest = table.normal.dot(X_OS.translation()) - 0.5 * shape.size.y() * along -
                 shape.size.x() * across;
        break;
      }
      case ShapeKind::kMesh: {
        const Points3& vertices = shape.mesh->mesh().vertices;
        const Eigen::Vector3d n_S = X_OS.linear().transpose() * table.normal;
        lowest = std::numeric_limits<double>::infinity();
        for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
          lowest = std::min(lowest, vertices.row(v).dot(n_S.transpose()));
        }
        lowest += table.normal.dot(X_OS.translation());
        break;
      }
    }
    if (lowest < limit) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace grasp::gripper
