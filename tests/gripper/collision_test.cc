#include "gripper/collision.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::gripper {
namespace {

constexpr double kTol = 1e-12;
/// Distances from the exact nearest-point search, in meters.
constexpr double kDistanceTol = 1e-12;
/// Clearance or penetration of "clearly" apart or overlapping shapes in the analytic cases, m.
constexpr double kGap = 1e-4;

/// Half extents of the object box, m.
const Eigen::Vector3d kHalf(0.1, 0.05, 0.15);

geometry::TriangleMesh ObjectBox() { return geometry::MakeBox(2.0 * kHalf); }

/// A random rotation and translation (up to 0.5 m).
Eigen::Isometry3d RandomPose(std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  return X;
}

/// `mesh` with every vertex moved by X.
geometry::TriangleMesh Transformed(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& X) {
  geometry::TriangleMesh moved = mesh;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    moved.vertices.row(v) = (X * Eigen::Vector3d(mesh.vertices.row(v).transpose())).transpose();
  }
  return moved;
}

/// Distance from p to the solid box of half extents h centred at the origin (0 inside), and the
/// nearest point of the box.
double PointBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& h, Eigen::Vector3d* q) {
  *q = p.cwiseMax(-h).cwiseMin(h);
  return (p - *q).norm();
}

/// Whether triangle f of `mesh` contains p (on its plane, barycentric coordinates >= -tol).
bool TriangleContains(const geometry::TriangleMesh& mesh, int f, const Eigen::Vector3d& p,
                      double tol) {
  if (f < 0 || f >= mesh.num_triangles()) return false;
  const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
  const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
  const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  if (std::abs(n.dot(p - a)) > tol * std::sqrt(area2)) return false;
  const double u = (b - p).cross(c - p).dot(n) / area2;
  const double v = (c - p).cross(a - p).dot(n) / area2;
  return u >= -tol && v >= -tol && 1.0 - u - v >= -tol;
}

/// The point of segment ab nearest to p.
Eigen::Vector3d ClosestOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  return a + std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) * ab;
}

/// The point of triangle abc nearest to p, another way than the library's Voronoi regions:
/// the projection onto the plane when it falls inside, else the nearest point of an edge.
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d q = p - n.dot(p - a) * n;
  const bool inside = (b - a).cross(q - a).dot(n) >= 0.0 && (c - b).cross(q - b).dot(n) >= 0.0 &&
                      (a - c).cross(q - c).dot(n) >= 0.0;
  if (inside) return q;
  Eigen::Vector3d best = ClosestOnSegment(p, a, b);
  for (const Eigen::Vector3d& e : {ClosestOnSegment(p, b, c), ClosestOnSegment(p, c, a)}) {
    if ((e - p).squaredNorm() < (best - p).squaredNorm()) best = e;
  }
  return best;
}

/// Distance from p to the nearest triangle of `mesh`, by a loop over all of them.
double NaiveSurfaceDistance(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d q =
        ClosestOnTriangle(p, mesh.vertices.row(mesh.triangles(f, 0)).transpose(),
                          mesh.vertices.row(mesh.triangles(f, 1)).transpose(),
                          mesh.vertices.row(mesh.triangles(f, 2)).transpose());
    best = std::min(best, (p - q).norm());
  }
  return best;
}

/// Whether the single shape collides with the object.
bool Collides(const ObjectCollider& object, const CollisionShape& shape,
              const Eigen::Isometry3d& X_OG = Eigen::Isometry3d::Identity()) {
  return object.FirstCollision({shape}, X_OG) == 0;
}

TEST_CASE("box shapes collide with a box object iff they overlap along every axis", "[collision]") {
  const ObjectCollider object(ObjectBox());
  const Eigen::Vector3d size(0.02, 0.03, 0.04);
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      // separation along the axis: the gap between the faces is +-kGap
      for (double gap : {kGap, -kGap}) {
        Eigen::Vector3d p = 0.3 * kHalf;  // offset along the other axes, well inside the face
        p[axis] = side * (kHalf[axis] + 0.5 * size[axis] + gap);
        INFO("axis " << axis << ", side " << side << ", gap " << gap);
        CHECK(Collides(object, BoxShape(size, p)) == (gap < 0.0));
      }
    }
  }

  // off an edge: apart along x and y, then along y only, then overlapping along every axis
  const Eigen::Vector3d beyond_edge(kHalf.x() + 0.01 + kGap, kHalf.y() + 0.015 + kGap, 0.0);
  CHECK_FALSE(Collides(object, BoxShape(size, beyond_edge)));
  CHECK_FALSE(Collides(object, BoxShape(size, beyond_edge - Eigen::Vector3d(2.0 * kGap, 0, 0))));
  CHECK(Collides(object, BoxShape(size, beyond_edge - Eigen::Vector3d(2.0 * kGap, 2.0 * kGap, 0))));

  // the same boxes posed by X_OG: rotated a quarter turn about z, so G's x is O's y
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  X_OG.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_OG.translation() = Eigen::Vector3d(0.0, 0.0, 0.01);
  for (double gap : {kGap, -kGap}) {
    const Eigen::Vector3d p_G(kHalf.y() + 0.5 * size.x() + gap, 0.0, 0.0);
    CHECK(Collides(object, BoxShape(size, p_G), X_OG) == (gap < 0.0));
  }
}

TEST_CASE("FirstCollision returns the index of the first colliding shape", "[collision]") {
  const ObjectCollider object(ObjectBox());
  const Eigen::Vector3d size = Eigen::Vector3d::Constant(0.02);
  const CollisionShape apart = BoxShape(size, Eigen::Vector3d(0.2, 0.0, 0.0), 7);
  const CollisionShape overlapping = BoxShape(size, Eigen::Vector3d(0.1, 0.0, 0.0), 8);
  CHECK(object.FirstCollision({}, Eigen::Isometry3d::Identity()) == -1);
  CHECK(object.FirstCollision({apart, apart}, Eigen::Isometry3d::Identity()) == -1);
  CHECK(object.FirstCollision({apart, apart, overlapping, overlapping},
                              Eigen::Isometry3d::Identity()) == 2);
  CHECK(object.FirstCollision({overlapping, apart}, Eigen::Isometry3d::Identity()) == 0);
}

TEST_CASE("solids meet: a shape inside the closed object, or around it, collides (issue 25)",
          "[collision]") {
  const ObjectCollider object(ObjectBox());
  // every kind, strictly inside the closed box: no surface meets, the solids do
  CHECK(Collides(object, BoxShape(Eigen::Vector3d::Constant(0.05), Eigen::Vector3d::Zero())));
  CHECK(Collides(object, SphereShape(0.04, Eigen::Vector3d(0.0, 0.0, 0.05))));
  CHECK(Collides(object, CapsuleShape(0.03, Eigen::Vector3d(-0.05, 0.0, -0.1),
                                      Eigen::Vector3d(0.05, 0.0, 0.1))));
  CHECK(Collides(object, CylinderShape(0.02, 0.1, Eigen::Isometry3d::Identity())));
  const CollisionMesh small(geometry::MakeBox(Eigen::Vector3d::Constant(0.05)));
  CollisionShape mesh_shape;
  mesh_shape.kind = ShapeKind::kMesh;
  mesh_shape.mesh = &small;
  CHECK(Collides(object, mesh_shape));
  // the same shapes beside the box are apart
  const Eigen::Vector3d beside(0.3, 0.0, 0.0);
  CHECK_FALSE(Collides(object, BoxShape(Eigen::Vector3d::Constant(0.05), beside)));
  mesh_shape.X_GS.translation() = beside;
  CHECK_FALSE(Collides(object, mesh_shape));
  // a solid primitive that encloses the whole object contains its triangles
  CHECK(Collides(object, BoxShape(Eigen::Vector3d::Constant(1.0), Eigen::Vector3d::Zero())));
  CHECK(Collides(object, SphereShape(1.0, Eigen::Vector3d::Zero())));
  // and so does a closed mesh around it (a palm mesh 1000 times too large), either orientation
  geometry::TriangleMesh big = geometry::MakeBox(Eigen::Vector3d::Constant(1.0));
  const CollisionMesh outward(big);
  big.triangles.col(1).swap(big.triangles.col(2));
  const CollisionMesh inward(big);
  REQUIRE(outward.closed());
  REQUIRE(inward.closed());
  for (const CollisionMesh* around : {&outward, &inward}) {
    CollisionShape palm;
    palm.kind = ShapeKind::kMesh;
    palm.mesh = around;
    CHECK(Collides(object, palm));
    palm.X_GS.translation() = Eigen::Vector3d(2.0, 0.0, 0.0);
    CHECK_FALSE(Collides(object, palm));
  }
  // an open mesh bounds nothing: only its surface collides
  geometry::TriangleMesh open = geometry::MakeBox(Eigen::Vector3d::Constant(1.0));
  open.triangles.conservativeResize(open.num_triangles() - 1, 3);
  const CollisionMesh shell(open);
  CHECK_FALSE(shell.closed());
  CollisionShape shell_shape;
  shell_shape.kind = ShapeKind::kMesh;
  shell_shape.mesh = &shell;
  CHECK_FALSE(Collides(object, shell_shape));
}

TEST_CASE("CollisionMesh::closed: every edge twice, once each way") {
  const geometry::TriangleMesh box = geometry::MakeBox(Eigen::Vector3d::Constant(1.0));
  CHECK(CollisionMesh(box).closed());
  // one triangle turned: its three edges now run the same way as their neighbours'
  geometry::TriangleMesh turned = box;
  std::swap(turned.triangles(0, 1), turned.triangles(0, 2));
  CHECK_FALSE(CollisionMesh(turned).closed());
  // a triangle doubled: its edges are used three times
  geometry::TriangleMesh doubled = box;
  doubled.triangles.conservativeResize(box.num_triangles() + 1, 3);
  doubled.triangles.row(box.num_triangles()) = box.triangles.row(0);
  CHECK_FALSE(CollisionMesh(doubled).closed());
  // a needle (a triangle with a repeated corner) on a closed box: its edge from the vertex to
  // itself is its own reverse, and the pair of edges it adds runs both ways
  geometry::TriangleMesh needle = box;
  needle.triangles.conservativeResize(box.num_triangles() + 1, 3);
  const int a = box.triangles(0, 0), b = box.triangles(0, 1);
  needle.triangles.row(box.num_triangles()) << a, a, b;
  // (a, b) is now used by the box's two triangles and the needle's b -> a: three times
  CHECK_FALSE(CollisionMesh(needle).closed());
  // a needle between two vertices that share no edge adds an edge both ways: still closed
  int c = -1;
  for (int v = 0; v < box.num_vertices() && c < 0; ++v) {
    bool shares = v == a;
    for (int f = 0; f < box.num_triangles(); ++f) {
      const auto t = box.triangles.row(f);
      const bool has_a = t(0) == a || t(1) == a || t(2) == a;
      const bool has_v = t(0) == v || t(1) == v || t(2) == v;
      shares = shares || (has_a && has_v);
    }
    if (!shares) c = v;
  }
  REQUIRE(c >= 0);
  needle.triangles.row(box.num_triangles()) << a, a, c;
  CHECK(CollisionMesh(needle).closed());
  // a triangle that is one vertex: its edge from a to itself, three times
  needle.triangles.row(box.num_triangles()) << a, a, a;
  CHECK_FALSE(CollisionMesh(needle).closed());
}

/// Whether p is inside the closed `mesh`, by the parity of the crossings of a ray from p in a
/// fixed irrational direction (Moeller-Trumbore for each triangle): independent of the
/// library's pseudo-normals.
bool NaiveInside(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.5772156649, 0.3183098862, 0.7071067812).normalized();
  int crossings = 0;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d e1 = mesh.vertices.row(mesh.triangles(f, 1)).transpose() - a;
    const Eigen::Vector3d e2 = mesh.vertices.row(mesh.triangles(f, 2)).transpose() - a;
    const Eigen::Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    const double t = e2.dot(q) / det;
    if (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

TEST_CASE("CollisionMesh::Contains agrees with ray parity, near corners and edges too",
          "[collision]") {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 1 << 30);
  // a non-convex L (sharp concave and convex edges), a cylinder, and a YCB scan when present
  std::vector<std::pair<std::string, geometry::TriangleMesh>> meshes = {
      {"lshape", geometry::LoadMesh(grasp::testing::SourceFile("data/lshape.obj")).mesh},
      {"can", geometry::LoadMesh(grasp::testing::SourceFile("data/can.obj")).mesh},
      // a triangular prism: 60 degree edges, where the nearest face's normal alone misjudges
      // points beyond the edge
      {"prism", geometry::MakeCylinder(0.05, 0.1, 3)}};
  for (auto& [name, mesh] : meshes) {
    INFO(name);
    const CollisionMesh collision(mesh);
    REQUIRE(collision.closed());
    const Eigen::Vector3d lower = mesh.vertices.colwise().minCoeff().transpose();
    const Eigen::Vector3d upper = mesh.vertices.colwise().maxCoeff().transpose();
    const double size = (upper - lower).norm();
    int inside = 0, checked = 0;
    for (int i = 0; i < 3000; ++i) {
      // points near a random vertex, near a random edge's midpoint, and anywhere in the box
      const int f = pick(rng) % mesh.num_triangles(), k = pick(rng) % 3;
      const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, k)).transpose();
      const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, (k + 1) % 3)).transpose();
      const Eigen::Vector3d jitter =
          Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * 0.01 * size;
      Eigen::Vector3d p;
      if (i % 3 == 0) p = a + jitter;
      if (i % 3 == 1) p = 0.5 * (a + b) + jitter;
      if (i % 3 == 2) {
        for (int c = 0; c < 3; ++c) {
          p[c] = lower[c] + (upper[c] - lower[c]) * (pick(rng) / double(1 << 30));
        }
      }
      if (NaiveSurfaceDistance(mesh, p) < 1e-9 * size) continue;  // on the surface: either
      const bool expected = NaiveInside(mesh, p);
      INFO("point " << p.transpose());
      CHECK(collision.Contains(p) == expected);
      inside += expected ? 1 : 0;
      ++checked;
    }
    if (name == "prism") {
      // just beyond its edge at (r, 0): the nearest point is on the edge, shared by faces whose
      // normals are at +-60 degrees; at +-50 degrees one face's normal alone says "inside"
      for (const double degrees : {-50.0, -30.0, 30.0, 50.0}) {
        const double a = degrees * M_PI / 180.0;
        const Eigen::Vector3d p(0.05 + 0.005 * std::cos(a), 0.005 * std::sin(a), 0.01);
        INFO("beyond the edge at " << degrees << " degrees");
        CHECK_FALSE(NaiveInside(mesh, p));
        CHECK_FALSE(collision.Contains(p));
      }
    }
    CHECK(checked > 2900);
    CHECK(inside > 300);  // both answers are exercised
    CHECK(checked - inside > 300);
  }
}

TEST_CASE("spheres collide with a box object by their distance to it", "[collision]") {
  const ObjectCollider object(ObjectBox());
  const double r = 0.02;
  // off each face, off an edge and off a corner: the centre at r +- kGap from the box
  const std::vector<Eigen::Vector3d> directions = {
      Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
      Eigen::Vector3d(1.0, 1.0, 0.0).normalized(), Eigen::Vector3d(-1.0, 1.0, -1.0).normalized()};
  for (const Eigen::Vector3d& u : directions) {
    // the box point that u leaves from: on the face centre, edge midpoint or corner
    const Eigen::Vector3d q = kHalf.cwiseProduct(u.array().sign().matrix());
    for (double gap : {kGap, -kGap}) {
      INFO("direction " << u.transpose() << ", gap " << gap);
      CHECK(Collides(object, SphereShape(r, q + (r + gap) * u)) == (gap < 0.0));
    }
  }
  // near a corner along the diagonal, the bounding boxes overlap but the sphere is apart
  const Eigen::Vector3d corner = kHalf;
  const Eigen::Vector3d diagonal = Eigen::Vector3d::Ones().normalized();
  CHECK_FALSE(Collides(object, SphereShape(r, corner + (r + 0.005) * diagonal)));
}

TEST_CASE("capsules collide with a box object by their segment's distance", "[collision]") {
  const ObjectCollider object(ObjectBox());
  const double r = 0.01;
  for (double gap : {kGap, -kGap}) {
    INFO("gap " << gap);
    // parallel to the +x face, longer than the box along y
    const double x = kHalf.x() + r + gap;
    CHECK(Collides(object, CapsuleShape(r, Eigen::Vector3d(x, -0.2, 0.0),
                                        Eigen::Vector3d(x, 0.2, 0.0))) == (gap < 0.0));
    // pointing at the +z face: only the end cap of A reaches it
    const double z = kHalf.z() + r + gap;
    CHECK(Collides(object, CapsuleShape(r, Eigen::Vector3d(0.0, 0.0, z),
                                        Eigen::Vector3d(0.02, 0.01, z + 0.2))) == (gap < 0.0));
    // the same from B's end
    CHECK(Collides(object, CapsuleShape(r, Eigen::Vector3d(0.02, 0.01, z + 0.2),
                                        Eigen::Vector3d(0.0, 0.0, z))) == (gap < 0.0));
    // tilted over the +y face's far edge: the segment passes r + gap from the edge
    const Eigen::Vector3d edge(kHalf.x(), kHalf.y(), 0.0);
    const Eigen::Vector3d out = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
    const Eigen::Vector3d c = edge + (r + gap) * out;
    CHECK(Collides(object, CapsuleShape(r, c - 0.1 * Eigen::Vector3d::UnitZ(),
                                        c + 0.1 * Eigen::Vector3d::UnitZ())) == (gap < 0.0));
    // zero length: the sphere
    const Eigen::Vector3d p(0.0, -(kHalf.y() + r + gap), 0.0);
    CHECK(Collides(object, CapsuleShape(r, p, p)) == (gap < 0.0));
  }
}

TEST_CASE("cylinders collide by their caps, rims and sides and agree with a tessellation",
          "[collision]") {
  const ObjectCollider object(ObjectBox());
  const double r = 0.02, length = 0.08;
  // a fine tessellation (inscribed: at most r (1 - cos(pi / n)) = 1.5e-6 m inside, < kGap)
  const CollisionMesh tessellation(geometry::MakeCylinder(r, length, 256));
  for (double gap : {kGap, -kGap}) {
    INFO("gap " << gap);
    std::vector<Eigen::Isometry3d> poses;
    // standing on the +z face: the bottom cap
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0.01, 0.0, kHalf.z() + 0.5 * length + gap);
    poses.push_back(X);
    // lying on the +z face along x: the side
    X.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(0.0, 0.01, kHalf.z() + r + gap);
    poses.push_back(X);
    // tipped by 30 degrees about y over the +x face: the lowest rim point
    const double tilt = M_PI / 6;
    X.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const double reach = 0.5 * length * std::sin(tilt) + r * std::cos(tilt);
    X.translation() = Eigen::Vector3d(kHalf.x() + reach + gap, 0.0, 0.0);
    poses.push_back(X);
    for (const Eigen::Isometry3d& X_GS : poses) {
      const CollisionShape cylinder = CylinderShape(r, length, X_GS, 3);
      CollisionShape mesh_shape;
      mesh_shape.kind = ShapeKind::kMesh;
      mesh_shape.mesh = &tessellation;
      mesh_shape.X_GS = X_GS;
      CHECK(Collides(object, cylinder) == (gap < 0.0));
      CHECK(Collides(object, mesh_shape) == (gap < 0.0));
    }
  }
  const CollisionShape cylinder = CylinderShape(r, length, Eigen::Isometry3d::Identity(), 3);
  CHECK(cylinder.kind == ShapeKind::kCylinder);
  CHECK(cylinder.label == 3);
  CHECK_ALL_CLOSE(cylinder.size, Eigen::Vector3d(r, length, 0.0), kTol);
}

TEST_CASE("FirstBelowPlane: a cylinder's lowest rim point, against its tessellation",
          "[collision]") {
  const Plane table;  // z = 0, +z up
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  constexpr double kEps = 1e-9;
  const double r = 0.02, length = 0.1;
  // upright on its cap, lying on its side
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation().z() = 0.5 * length + kEps;
  CHECK(FirstBelowPlane({CylinderShape(r, length, X)}, I, table) == -1);
  X.translation().z() = 0.5 * length - kEps;
  CHECK(FirstBelowPlane({CylinderShape(r, length, X)}, I, table) == 0);
  X.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation().z() = r + kEps;
  CHECK(FirstBelowPlane({CylinderShape(r, length, X)}, I, table) == -1);
  X.translation().z() = r - kEps;
  CHECK(FirstBelowPlane({CylinderShape(r, length, X)}, I, table) == 0);

  // random tilts: the lowest point agrees with the tessellation's lowest vertex
  const geometry::TriangleMesh mesh = geometry::MakeCylinder(r, length, 4096);
  const CollisionMesh tessellation(mesh);
  std::mt19937_64 rng(23);
  // the tessellation is inscribed: at most r (1 - cos(pi / n)) above the true rim
  const double kInscribed = r * (1.0 - std::cos(M_PI / 4096)) + 1e-12;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Isometry3d X_GS = RandomPose(rng);
    double lowest = std::numeric_limits<double>::infinity();
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      lowest = std::min(lowest, (X_GS * Eigen::Vector3d(mesh.vertices.row(v).transpose())).z());
    }
    INFO("trial " << trial);
    // just above the true lowest point (below the tessellation's by at most kInscribed)
    X_GS.translation().z() += -lowest + kInscribed + kEps;
    CHECK(FirstBelowPlane({CylinderShape(r, length, X_GS)}, I, table) == -1);
    X_GS.translation().z() -= kInscribed + 2.0 * kEps;
    CHECK(FirstBelowPlane({CylinderShape(r, length, X_GS)}, I, table) == 0);
  }
}

TEST_CASE("shape helpers pose the shape frame", "[collision]") {
  const CollisionShape box = BoxShape(Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(4, 5, 6), 9);
  CHECK(box.kind == ShapeKind::kBox);
  CHECK(box.label == 9);
  CHECK_ALL_CLOSE(box.size, Eigen::Vector3d(1.0, 2.0, 3.0), kTol);
  CHECK_ALL_CLOSE(box.X_GS.translation(), Eigen::Vector3d(4, 5, 6), kTol);
  CHECK_ALL_CLOSE(box.X_GS.linear(), Eigen::Matrix3d::Identity(), kTol);

  const CollisionShape sphere = SphereShape(0.5, Eigen::Vector3d(1, 2, 3), 4);
  CHECK(sphere.kind == ShapeKind::kSphere);
  CHECK(sphere.size.x() == 0.5);
  CHECK_ALL_CLOSE(sphere.X_GS.translation(), Eigen::Vector3d(1, 2, 3), kTol);

  const Eigen::Vector3d a(1.0, 2.0, 3.0), b(-1.0, 4.0, 2.0);
  for (const auto& [p, q] : {std::pair(a, b), std::pair(b, a),
                             std::pair(a, Eigen::Vector3d(a + Eigen::Vector3d(0, 0, -2))),
                             std::pair(a, Eigen::Vector3d(a + Eigen::Vector3d(0, 0, 2)))}) {
    const CollisionShape capsule = CapsuleShape(0.25, p, q, 5);
    CHECK(capsule.kind == ShapeKind::kCapsule);
    CHECK(capsule.size.x() == 0.25);
    CHECK(capsule.size.y() == Approx((q - p).norm()).epsilon(kTol));
    // a rotation whose z runs from A to B, centred at the midpoint
    const Eigen::Matrix3d R = capsule.X_GS.linear();
    CHECK_ALL_CLOSE(R.transpose() * R, Eigen::Matrix3d::Identity(), kTol);
    CHECK(R.determinant() == Approx(1.0).epsilon(kTol));
    CHECK_ALL_CLOSE(capsule.X_GS * Eigen::Vector3d(0, 0, -0.5 * capsule.size.y()), p, kTol);
    CHECK_ALL_CLOSE(capsule.X_GS * Eigen::Vector3d(0, 0, 0.5 * capsule.size.y()), q, kTol);
  }
  const CollisionShape point = CapsuleShape(0.25, a, a);
  CHECK(point.size.y() == 0.0);
  CHECK_ALL_CLOSE(point.X_GS.translation(), a, kTol);
}

TEST_CASE("mesh shapes collide with the object through both BVHs", "[collision]") {
  const ObjectCollider object(ObjectBox());
  const Eigen::Vector3d size(0.02, 0.03, 0.04);
  const CollisionMesh small(geometry::MakeBox(size));
  REQUIRE(small.mesh().num_triangles() == 12);
  for (int axis = 0; axis < 3; ++axis) {
    for (double gap : {kGap, -kGap}) {
      CollisionShape shape;
      shape.kind = ShapeKind::kMesh;
      shape.mesh = &small;
      Eigen::Vector3d p = -0.3 * kHalf;
      p[axis] = -(kHalf[axis] + 0.5 * size[axis] + gap);
      shape.X_GS.translation() = p;
      INFO("axis " << axis << ", gap " << gap);
      CHECK(Collides(object, shape) == (gap < 0.0));
      // the box primitive of the same size agrees
      CHECK(Collides(object, BoxShape(size, p)) == (gap < 0.0));
    }
  }
}

TEST_CASE("collision answers are invariant under a rigid motion of object and gripper",
          "[collision]") {
  const geometry::TriangleMesh cylinder = geometry::MakeCylinder(0.04, 0.12, 40);
  const ObjectCollider object(cylinder);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> length(0.005, 0.04);
  constexpr double kMargin = 2e-3;  // "clearly": the answer holds when grown or shrunk by this
  const Eigen::Vector3d finger_size(0.01, 0.02, 0.05);
  const CollisionMesh finger(geometry::MakeBox(finger_size));
  const CollisionMesh grown(
      geometry::MakeBox(finger_size + Eigen::Vector3d::Constant(2 * kMargin)));
  const CollisionMesh shrunk(
      geometry::MakeBox(finger_size - Eigen::Vector3d::Constant(2 * kMargin)));

  // random shapes of every kind about the cylinder, with grown and shrunk copies
  int colliding = 0, apart = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p(0.07 * unit(rng), 0.07 * unit(rng), 0.1 * unit(rng));
    std::vector<CollisionShape> variants;  // nominal, grown, shrunk
    switch (i % 4) {
      case 0: {
        const Eigen::Vector3d s(length(rng), length(rng), length(rng));
        for (double m : {0.0, kMargin, -kMargin})
          variants.push_back(BoxShape(s + 2.0 * m * Eigen::Vector3d::Ones(), p));
        break;
      }
      case 1: {
        const double r = length(rng);
        for (double m : {0.0, kMargin, -kMargin}) variants.push_back(SphereShape(r + m, p));
        break;
      }
      case 2: {
        const double r = length(rng);
        const Eigen::Vector3d q = p + Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 0.03;
        for (double m : {0.0, kMargin, -kMargin}) variants.push_back(CapsuleShape(r + m, p, q));
        break;
      }
      default: {
        CollisionShape shape;
        shape.kind = ShapeKind::kMesh;
        shape.X_GS = RandomPose(rng);
        shape.X_GS.translation() = p;
        for (const CollisionMesh* mesh : {&finger, &grown, &shrunk}) {
          shape.mesh = mesh;
          variants.push_back(shape);
        }
        break;
      }
    }
    // random orientation of the gripper frame too
    const Eigen::Isometry3d X_OG = RandomPose(rng);
    Eigen::Isometry3d X_OG_about_p = X_OG;  // keeps p's region of space
    X_OG_about_p.translation() = p - X_OG.linear() * p;
    const bool nominal = Collides(object, variants[0], X_OG_about_p);
    bool clear = true;
    for (size_t v = 1; v < variants.size(); ++v) {
      clear &= Collides(object, variants[v], X_OG_about_p) == nominal;
    }
    if (!clear) continue;
    nominal ? ++colliding : ++apart;

    // the same scene moved rigidly
    const Eigen::Isometry3d X_WO = RandomPose(rng);
    const ObjectCollider moved(Transformed(cylinder, X_WO));
    INFO("shape " << i << " (kind " << i % 4 << ")");
    CHECK(Collides(moved, variants[0], X_WO * X_OG_about_p) == nominal);
  }
  CHECK(colliding > 30);
  CHECK(apart > 30);
}

TEST_CASE("DistanceToSphere matches the analytic distance to a box", "[collision]") {
  const geometry::TriangleMesh box = ObjectBox();
  const ObjectCollider object(box);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> radius(0.0, 0.03);
  for (int i = 0; i < 300; ++i) {
    // outside: apart when the distance beats the radius
    const Eigen::Vector3d p(0.3 * unit(rng), 0.2 * unit(rng), 0.4 * unit(rng));
    Eigen::Vector3d q;
    const double to_box = PointBoxDistance(p, kHalf, &q);
    if (to_box == 0.0) continue;
    const double r = radius(rng);
    const ObjectCollider::SphereDistance d = object.DistanceToSphere(p, r);
    INFO("centre " << p.transpose() << ", radius " << r);
    CHECK(d.distance == Approx(to_box - r).margin(kDistanceTol));
    CHECK((d.distance > 0.0) == (to_box > r));
    CHECK_ALL_CLOSE(d.p_ON, q, 1e-12);
    CHECK(TriangleContains(box, d.triangle, d.p_ON, 1e-9));
  }
}

TEST_CASE("DistanceToSphere is to the surface: inside, on and across it", "[collision]") {
  const geometry::TriangleMesh box = ObjectBox();
  const ObjectCollider object(box);
  // inside, nearest the +y face 0.01 away
  const Eigen::Vector3d inside(0.02, kHalf.y() - 0.01, 0.03);
  ObjectCollider::SphereDistance d = object.DistanceToSphere(inside, 0.004);
  CHECK(d.distance == Approx(0.006).margin(kDistanceTol));
  CHECK_ALL_CLOSE(d.p_ON, Eigen::Vector3d(0.02, kHalf.y(), 0.03), 1e-12);
  CHECK(TriangleContains(box, d.triangle, d.p_ON, 1e-9));
  // inside, crossing the face: the centre distance minus the radius
  d = object.DistanceToSphere(inside, 0.0101);
  CHECK(d.distance <= 0.0);
  CHECK(d.distance == Approx(-0.0001).margin(kDistanceTol));
  // centred on the surface, even with no radius: touching
  const Eigen::Vector3d on(kHalf.x(), 0.01, -0.02);
  CHECK(object.DistanceToSphere(on, 0.01).distance == Approx(-0.01).margin(kDistanceTol));
  CHECK(object.DistanceToSphere(on, 0.0).distance <= 0.0);
  d = object.DistanceToSphere(on, 0.0);
  CHECK_ALL_CLOSE(d.p_ON, on, 1e-12);
  CHECK(TriangleContains(box, d.triangle, on, 1e-9));
  // outside, touching up to rounding
  CHECK(object.DistanceToSphere(on + Eigen::Vector3d(0.01, 0.0, 0.0), 0.01).distance <= 0.0);
  CHECK(object.DistanceToSphere(on + Eigen::Vector3d(0.01, 0.0, 0.0), 0.01 - 1e-9).distance > 0.0);
}

/// Checks DistanceToSphere against the naive loop from random centres about `mesh`.
void CheckDistanceAgainstNaive(const geometry::TriangleMesh& mesh, int count, uint64_t seed) {
  const ObjectCollider object(mesh);
  std::mt19937_64 rng(seed);
  const Eigen::Vector3d lo = mesh.vertices.colwise().minCoeff().transpose();
  const Eigen::Vector3d hi = mesh.vertices.colwise().maxCoeff().transpose();
  std::uniform_real_distribution<double> unit(-0.2, 1.2);
  std::uniform_real_distribution<double> radius(0.0, 0.05 * (hi - lo).norm());
  int apart = 0, overlapping = 0;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p =
        lo + (hi - lo).cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    const double r = radius(rng);
    const double naive = NaiveSurfaceDistance(mesh, p);
    const ObjectCollider::SphereDistance d = object.DistanceToSphere(p, r);
    INFO("centre " << p.transpose() << ", radius " << r);
    CHECK(d.distance == Approx(naive - r).margin(kDistanceTol));
    CHECK((d.p_ON - p).norm() == Approx(naive).margin(kDistanceTol));
    CHECK(TriangleContains(mesh, d.triangle, d.p_ON, 1e-6));
    d.distance > 0.0 ? ++apart : ++overlapping;
  }
  CHECK(apart > count / 4);
  CHECK(overlapping > 0);
}

TEST_CASE("DistanceToSphere agrees with a naive loop on a cylinder and an L", "[collision]") {
  CheckDistanceAgainstNaive(geometry::MakeCylinder(0.04, 0.12, 64), 400, 16);
  CheckDistanceAgainstNaive(geometry::MakeLShape(Eigen::Vector3d(0.03, 0.1, 0.02)), 400, 17);
}

TEST_CASE("DistanceToSphere agrees with a naive loop on a scanned YCB object",
          "[collision][shared]") {
  GRASP_REQUIRE_SHARED(path, "meshes/ycb/025_mug/textured.obj");
  const geometry::TriangleMesh mesh = geometry::LoadMesh(path).mesh;
  REQUIRE(mesh.num_triangles() > 10000);
  CheckDistanceAgainstNaive(mesh, 100, 13);
}

TEST_CASE("FirstBelowPlane: lowest corner, sphere bottom, capsule end, mesh vertex",
          "[collision]") {
  const Plane table;  // z = 0, +z up
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  constexpr double kEps = 1e-9;
  // a box resting on the table is not below; lowered it is
  CHECK(FirstBelowPlane({BoxShape(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0, 0, 0.15))}, I,
                        table) == -1);
  CHECK(FirstBelowPlane(
            {BoxShape(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0, 0, 0.15 - kEps))}, I,
            table) == 0);
  // tipped 45 degrees about x, its lowest edge is (0.2 + 0.3) / 2 / sqrt(2) below the centre
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  X_OG.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double reach = 0.25 / std::sqrt(2.0);
  X_OG.translation() = Eigen::Vector3d(0, 0, reach + kEps);
  const CollisionShape tipped = BoxShape(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d::Zero());
  CHECK(FirstBelowPlane({tipped}, X_OG, table) == -1);
  X_OG.translation().z() = reach - kEps;
  CHECK(FirstBelowPlane({tipped}, X_OG, table) == 0);
  // within the tolerance it is not reported
  CHECK(FirstBelowPlane({tipped}, X_OG, table, 1e-6) == -1);

  // spheres and capsules by their radius below the lowest centre point
  CHECK(FirstBelowPlane({SphereShape(0.02, Eigen::Vector3d(1, 2, 0.02 + kEps))}, I, table) == -1);
  CHECK(FirstBelowPlane({SphereShape(0.02, Eigen::Vector3d(1, 2, 0.02 - kEps))}, I, table) == 0);
  const CollisionShape capsule =
      CapsuleShape(0.01, Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0.1, 0.3, 0.01 + kEps));
  CHECK(FirstBelowPlane({capsule}, I, table) == -1);
  CHECK(FirstBelowPlane({CapsuleShape(0.01, Eigen::Vector3d(0, 0, 0.5),
                                      Eigen::Vector3d(0.1, 0.3, 0.01 - kEps))},
                        I, table) == 0);
  CHECK(FirstBelowPlane({CapsuleShape(0.01, Eigen::Vector3d(0.1, 0.3, 0.01 - kEps),
                                      Eigen::Vector3d(0, 0, 0.5))},
                        I, table) == 0);
  const Eigen::Vector3d dot(0.2, 0.1, 0.01 - kEps);
  CHECK(FirstBelowPlane({CapsuleShape(0.01, dot, dot)}, I, table) == 0);

  // mesh shapes by their vertices, on a tilted plane through (0, 0, 1)
  const CollisionMesh cube(geometry::MakeBox(Eigen::Vector3d::Constant(0.2)));
  CollisionShape mesh_shape;
  mesh_shape.kind = ShapeKind::kMesh;
  mesh_shape.mesh = &cube;
  Plane tilted;
  tilted.normal = Eigen::Vector3d(0.0, 0.6, 0.8);
  tilted.offset = 0.8;
  // the lowest vertex along the normal is (., -0.1, -0.1): 0.14 below the centre
  mesh_shape.X_GS.translation() = Eigen::Vector3d(0.0, 0.0, 1.0) + (0.14 + kEps) * tilted.normal;
  CHECK(FirstBelowPlane({mesh_shape}, I, tilted) == -1);
  mesh_shape.X_GS.translation() = Eigen::Vector3d(0.0, 0.0, 1.0) + (0.14 - kEps) * tilted.normal;
  CHECK(FirstBelowPlane({mesh_shape}, I, tilted) == 0);

  // the first offending index
  CHECK(FirstBelowPlane({SphereShape(0.01, Eigen::Vector3d(0, 0, 2)), mesh_shape, capsule}, I,
                        tilted) == 1);
  CHECK(FirstBelowPlane({}, I, table) == -1);
}

TEST_CASE("FirstBelowPlane agrees with box corners, capsule ends and mesh vertices",
          "[collision]") {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(0.01, 0.2);
  std::normal_distribution<double> normal(0.0, 1.0);
  const geometry::TriangleMesh cylinder = geometry::MakeCylinder(0.03, 0.1, 12);
  const CollisionMesh cylinder_mesh(cylinder);
  int below = 0, above = 0;
  for (int i = 0; i < 600; ++i) {
    const Eigen::Isometry3d X_OG = RandomPose(rng);
    Plane table;
    table.normal = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    table.offset = 0.2 * normal(rng);
    const Eigen::Vector3d p_G(0.1 * normal(rng), 0.1 * normal(rng), 0.1 * normal(rng));
    auto height = [&](const Eigen::Vector3d& p_O) { return table.normal.dot(p_O); };

    // the lowest point by brute force over the defining points
    CollisionShape shape;
    double lowest = std::numeric_limits<double>::infinity();
    switch (i % 3) {
      case 0: {
        const Eigen::Vector3d size(unit(rng), unit(rng), unit(rng));
        shape = BoxShape(size, p_G);
        for (int c = 0; c < 8; ++c) {
          const Eigen::Vector3d corner_S(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5,
                                         c & 4 ? 0.5 : -0.5);
          lowest = std::min(lowest, height(X_OG * shape.X_GS * corner_S.cwiseProduct(size)));
        }
        break;
      }
      case 1: {
        const double r = 0.5 * unit(rng);
        const Eigen::Vector3d q_G =
            p_G + Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * 0.1;
        shape = CapsuleShape(r, p_G, q_G);
        lowest = std::min(height(X_OG * p_G), height(X_OG * q_G)) - r;
        break;
      }
      default: {
        shape.kind = ShapeKind::kMesh;
        shape.mesh = &cylinder_mesh;
        shape.X_GS = RandomPose(rng);
        for (int v = 0; v < cylinder.num_vertices(); ++v) {
          lowest = std::min(lowest, height(X_OG * shape.X_GS *
                                           Eigen::Vector3d(cylinder.vertices.row(v).transpose())));
        }
        break;
      }
    }
    if (std::abs(lowest - table.offset) < 1e-9) continue;
    INFO("case " << i);
    CHECK(FirstBelowPlane({shape}, X_OG, table) == (lowest < table.offset ? 0 : -1));
    lowest < table.offset ? ++below : ++above;
  }
  CHECK(below > 100);
  CHECK(above > 100);
}

TEST_CASE("collision queries reject bad input", "[collision]") {
  CHECK_THROWS_AS(CollisionMesh(geometry::TriangleMesh{}), std::invalid_argument);
  CHECK_THROWS_AS(ObjectCollider(geometry::TriangleMesh{}), std::invalid_argument);
  geometry::TriangleMesh vertices_only = ObjectBox();
  vertices_only.triangles.resize(0, 3);
  CHECK_THROWS_AS(ObjectCollider(vertices_only), std::invalid_argument);
  geometry::TriangleMesh bad_index = ObjectBox();
  bad_index.triangles(5, 2) = 8;
  CHECK_THROWS_AS(ObjectCollider(bad_index), std::invalid_argument);
  geometry::TriangleMesh not_finite = ObjectBox();
  not_finite.vertices(3, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(CollisionMesh(not_finite), std::invalid_argument);

  // a mesh shape needs its mesh
  const ObjectCollider object(ObjectBox());
  CollisionShape no_mesh;
  no_mesh.kind = ShapeKind::kMesh;
  CHECK_THROWS_AS(object.FirstCollision({no_mesh}, Eigen::Isometry3d::Identity()),
                  std::invalid_argument);
  CHECK_THROWS_AS(FirstBelowPlane({no_mesh}, Eigen::Isometry3d::Identity(), Plane{}),
                  std::invalid_argument);
}

TEST_CASE("collision queries print nothing and agree across threads", "[collision]") {
  const geometry::TriangleMesh cylinder = geometry::MakeCylinder(0.04, 0.12, 40);
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(-0.08, 0.08);
  std::vector<Eigen::Vector3d> centres(2000);
  for (Eigen::Vector3d& c : centres) c = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  const Eigen::Vector3d size(0.01, 0.02, 0.03);

  auto query = [&](const ObjectCollider& object, int first, int stride, std::vector<int>* hits,
                   std::vector<double>* distances) {
    for (size_t i = first; i < centres.size(); i += stride) {
      (*hits)[i] = object.FirstCollision(
          {BoxShape(size, centres[i]),
           CapsuleShape(0.005, centres[i], centres[i] + Eigen::Vector3d(0.05, 0.0, 0.0))},
          Eigen::Isometry3d::Identity());
      (*distances)[i] = object.DistanceToSphere(centres[i], 0.01).distance;
    }
  };
  std::vector<int> serial_hits(centres.size()), parallel_hits(centres.size());
  std::vector<double> serial_d(centres.size()), parallel_d(centres.size());
  const std::string output = testing::CaptureOutput([&] {
    const ObjectCollider object(cylinder);
    query(object, 0, 1, &serial_hits, &serial_d);
    constexpr int kThreads = 4;
    std::vector<std::thread> threads;
    for (int k = 0; k < kThreads; ++k) {
      threads.emplace_back(query, std::cref(object), k, kThreads, &parallel_hits, &parallel_d);
    }
    for (std::thread& thread : threads) thread.join();
  });
  CHECK(output.empty());
  CHECK(serial_hits == parallel_hits);
  CHECK(serial_d == parallel_d);
  for (int index : {-1, 0, 1}) {
    CHECK(std::count(serial_hits.begin(), serial_hits.end(), index) > 20);
  }
}

}  // namespace
}  // namespace grasp::gripper

namespace grasp::gripper {
namespace {

TEST_CASE("DistanceToShape and its lower bound match the gap between boxes", "[collision]") {
  // a 40 x 60 x 100 mm box object; shapes 10 mm cubes along +x at a known gap
  const ObjectCollider object(geometry::MakeBox({0.04, 0.06, 0.10}));
  const CollisionMesh cube_mesh(geometry::MakeBox({0.01, 0.01, 0.01}));
  for (const double gap : {0.03, 0.004, 1e-4}) {
    INFO("gap " << gap);
    const Eigen::Vector3d centre(0.02 + gap + 0.005, 0.003, -0.01);
    CollisionShape box = BoxShape({0.01, 0.01, 0.01}, centre);
    CollisionShape mesh;
    mesh.kind = ShapeKind::kMesh;
    mesh.mesh = &cube_mesh;
    mesh.X_GS.translation() = centre;
    const CollisionShape capsule = CapsuleShape(0.005, centre - Eigen::Vector3d(0, 0, 0.01),
                                                centre + Eigen::Vector3d(0, 0, 0.01));
    for (const CollisionShape& shape : {box, mesh, capsule}) {
      const ObjectCollider::ShapeDistance d =
          object.DistanceToShape(shape, Eigen::Isometry3d::Identity());
      // GJK's tolerance for the primitives
      const double tol = shape.kind == ShapeKind::kMesh ? 1e-12 : 1e-6;
      CHECK(d.distance == Approx(gap).margin(tol));
      CHECK(d.p_ON.x() == Approx(0.02).margin(tol));
      CHECK(d.p_OA.x() == Approx(0.02 + gap).margin(tol));
      CHECK(d.triangle >= 0);
      for (const double relative : {0.0, 0.3, 1.0}) {
        const double bound =
            object.DistanceLowerBound(shape, Eigen::Isometry3d::Identity(), relative);
        CHECK(bound <= gap + 1e-12);
        CHECK(bound >= gap / (1.0 + relative) - 2.0 * tol);
      }
    }
  }
  // overlapping: 0, and the sphere's distance as DistanceToSphere
  const CollisionShape overlapping = BoxShape({0.01, 0.01, 0.01}, Eigen::Vector3d(0.02, 0, 0));
  CHECK(object.DistanceToShape(overlapping, Eigen::Isometry3d::Identity()).distance == 0.0);
  CHECK(object.DistanceLowerBound(overlapping, Eigen::Isometry3d::Identity(), 0.3) == 0.0);
  const CollisionShape sphere = SphereShape(0.005, Eigen::Vector3d(0.04, 0, 0));
  CHECK(object.DistanceToShape(sphere, Eigen::Isometry3d::Identity()).distance ==
        Approx(0.015).margin(1e-12));
  CHECK(object.DistanceLowerBound(sphere, Eigen::Isometry3d::Identity(), 0.3) ==
        Approx(0.015).margin(1e-12));
}

}  // namespace
}  // namespace grasp::gripper
