#pragma once
/// @file
/// Collision checks of gripper geometry against the object mesh (FCL, with libccd).

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/mesh.h"

namespace grasp::gripper {

/// A triangle mesh prepared once for collision queries (its BVH); shared by shapes. FCL prints
/// a line on std::cerr when its eigen solver gives up on a degenerate bounding volume: the
/// first CollisionMesh puts a filter on std::cerr that drops that line (and passes the rest).
class CollisionMesh {
 public:
  /// Builds the BVH of `mesh` (copied), in its own frame.
  /// @throws std::invalid_argument if the mesh has no triangles, a triangle index is out of
  ///         range or a triangle corner is not finite.
  explicit CollisionMesh(const geometry::TriangleMesh& mesh);
  ~CollisionMesh();
  CollisionMesh(const CollisionMesh&) = delete;
  CollisionMesh& operator=(const CollisionMesh&) = delete;

  const geometry::TriangleMesh& mesh() const;

  /// The largest distance of a vertex from the mesh frame's origin, m (a bounding sphere).
  double bounding_radius() const;

  /// True when the mesh bounds a solid: every edge is shared by two triangles, each running it
  /// once either way (consistently oriented), with non-zero volume. Inward normals are fine.
  bool closed() const;
  /// True when p (in the mesh's frame) is strictly inside the closed mesh: the sign of p's
  /// offset from its nearest surface point along that point's angle-weighted pseudo-normal
  /// (exact for a closed manifold). False for a mesh that is not closed and for points on
  /// the surface (within its touching tolerance).
  bool Contains(const Eigen::Vector3d& p) const;

  struct Impl;
  /// Internal: the FCL geometry (defined in collision.cc).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// The kinds of collision shape.
enum class ShapeKind { kBox, kSphere, kCapsule, kCylinder, kMesh };

/// One piece of gripper geometry, posed in G.
struct CollisionShape {
  ShapeKind kind = ShapeKind::kBox;
  /// kBox: full extents along the shape's x, y, z; kSphere: radius in x; kCapsule: radius in x
  /// and the length of its axis segment (along the shape's z, centred) in y; kCylinder: radius
  /// in x and length (along the shape's z, centred) in y. Meters.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_GS = Eigen::Isometry3d::Identity();  ///< shape frame in G
  const CollisionMesh* mesh = nullptr;                     ///< kMesh only; not owned
  int label = 0;  ///< caller's tag, reported back for the first colliding shape
};

/// A box shape of extents `size` centred at `p_GC` with axes along G's.
CollisionShape BoxShape(const Eigen::Vector3d& size, const Eigen::Vector3d& p_GC, int label = 0);
/// A sphere of `radius` centred at `p_GC`.
CollisionShape SphereShape(double radius, const Eigen::Vector3d& p_GC, int label = 0);
/// A capsule of `radius` around the segment from `p_GA` to `p_GB` (a sphere if they coincide).
CollisionShape CapsuleShape(double radius, const Eigen::Vector3d& p_GA, const Eigen::Vector3d& p_GB,
                            int label = 0);

/// A cylinder of `radius` and `length` whose axis is the z axis of `X_GS`, centred on its origin.
CollisionShape CylinderShape(double radius, double length, const Eigen::Isometry3d& X_GS,
                             int label = 0);

/// A support plane {p : normal . p = offset} in O; the half-space normal . p < offset (below
/// the table) is solid.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, pointing away from the table
  double offset = 0.0;                                ///< m
};

/// The object prepared for collision queries: its BVH, built once; queries are const and
/// thread-safe.
class ObjectCollider {
 public:
  /// @throws std::invalid_argument as CollisionMesh does.
  explicit ObjectCollider(const geometry::TriangleMesh& mesh_O);
  ~ObjectCollider();
  ObjectCollider(const ObjectCollider&) = delete;
  ObjectCollider& operator=(const ObjectCollider&) = delete;

  /// Index of the first shape of `shapes`, posed by X_OG, that meets the object (touching
  /// counts), or -1. Solids meet: a shape that intersects the object's surface, or that lies
  /// entirely inside a closed object (a point of each of its pieces inside), or a closed mesh
  /// shape with the object entirely inside it (a point of each object piece inside; primitives
  /// are solid to FCL already). An object that is not closed is a surface only.
  /// @throws std::invalid_argument for a kMesh shape without a mesh.
  int FirstCollision(const std::vector<CollisionShape>& shapes,
                     const Eigen::Isometry3d& X_OG) const;

  /// Distance from a sphere (centre p_OC, radius) to the mesh surface: > 0 when apart, <= 0
  /// when touching or overlapping. The value is the centre's distance to the surface minus the
  /// radius (so below 0 it is not a penetration depth); a centre within 1e-12 times the mesh's
  /// bounding-box diagonal of the surface is on it. `p_ON` is the surface point nearest the
  /// centre and `triangle` its triangle. A sphere inside a closed mesh is apart from it.
  struct SphereDistance {
    double distance = 0.0;
    Eigen::Vector3d p_ON = Eigen::Vector3d::Zero();
    int triangle = -1;
  };
  SphereDistance DistanceToSphere(const Eigen::Vector3d& p_OC, double radius) const;

  /// Distance from one shape, posed by X_OG, to the mesh surface (FCL), with the nearest
  /// points: > 0 when apart, 0 when touching or intersecting (then the points are the shape's
  /// origin and `triangle` is -1). Primitives other than spheres are within GJK's tolerance
  /// (1e-6 m) of the true distance; meshes exact. Spheres go through DistanceToSphere (clamped at
  /// 0). As for FirstCollision, a shape entirely inside a closed mesh is apart from its surface.
  /// @throws std::invalid_argument for a kMesh shape without a mesh.
  struct ShapeDistance {
    double distance = 0.0;                           ///< m, >= 0
    Eigen::Vector3d p_OA = Eigen::Vector3d::Zero();  ///< the shape's point nearest the mesh
    Eigen::Vector3d p_ON = Eigen::Vector3d::Zero();  ///< the mesh's point nearest the shape
    int triangle = -1;                               ///< the triangle of p_ON
  };
  ShapeDistance DistanceToShape(const CollisionShape& shape, const Eigen::Isometry3d& X_OG) const;

  /// A lower bound of DistanceToShape's distance, cheaper to get: FCL's search stops once no
  /// other pair of bounding volumes can be nearer than 1 / (1 + relative_error) of the best
  /// so far, so the true distance is at least the answer and at most (1 + relative_error)
  /// times it (primitives less GJK's tolerance, 1e-6 m). 0 when touching or intersecting;
  /// spheres exact.
  /// @pre relative_error >= 0.
  double DistanceLowerBound(const CollisionShape& shape, const Eigen::Isometry3d& X_OG,
                            double relative_error) const;

  const geometry::TriangleMesh& mesh() const;

  /// True when the object bounds a solid (CollisionMesh::closed).
  bool closed() const { return mesh_.closed(); }
  /// True when p_O is strictly inside the closed object (CollisionMesh::Contains).
  bool Contains(const Eigen::Vector3d& p_O) const { return mesh_.Contains(p_O); }

 private:
  /// True when `shape` at X_OS meets the object's surface (a shape inside the object, or
  /// around it, does not).
  bool MeetsSurface(const CollisionShape& shape, const Eigen::Isometry3d& X_OS) const;
  /// True when `shape` at X_OS lies inside the object or the object inside it (a closed mesh
  /// shape), given that their surfaces do not meet.
  bool Encloses(const CollisionShape& shape, const Eigen::Isometry3d& X_OS) const;

  CollisionMesh mesh_;
};

/// Index of the first shape of `shapes`, posed by X_OG, with a point strictly below `table`
/// (farther than `tolerance` m), or -1. Exact for boxes, spheres, capsules and cylinders; mesh
/// shapes are tested by their vertices.
/// @throws std::invalid_argument for a kMesh shape without a mesh.
int FirstBelowPlane(const std::vector<CollisionShape>& shapes, const Eigen::Isometry3d& X_OG,
                    const Plane& table, double tolerance = 0.0);

}  // namespace grasp::gripper
