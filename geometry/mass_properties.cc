#include "geometry/mass_properties.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace grasp::geometry {
namespace {

/// Corner `k` of triangle `f` as a column vector.
Eigen::Vector3d Corner(const TriangleMesh& mesh, int f, int k) {
  return mesh.vertices.row(mesh.triangles(f, k)).transpose();
}

/// Twice the area times the outward unit normal of triangle `f`.
Eigen::Vector3d AreaVector(const TriangleMesh& mesh, int f) {
  const Eigen::Vector3d a = Corner(mesh, f, 0);
  return (Corner(mesh, f, 1) - a).cross(Corner(mesh, f, 2) - a);
}

}  // namespace

Points3 ComputeFaceNormals(const TriangleMesh& mesh) {
  Points3 normals = Points3::Zero(mesh.num_triangles(), 3);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d n = AreaVector(mesh, f);
    const double length = n.norm();
    if (length > 0.0) normals.row(f) = (n / length).transpose();
  }
  return normals;
}

Points3 ComputeVertexNormals(const TriangleMesh& mesh) {
  // the cross product already weights a face normal by twice the face area
  Points3 normals = Points3::Zero(mesh.num_vertices(), 3);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::RowVector3d n = AreaVector(mesh, f).transpose();
    for (int k = 0; k < 3; ++k) normals.row(mesh.triangles(f, k)) += n;
  }
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const double length = normals.row(v).norm();
    if (length > 0.0) {
      normals.row(v) /= length;
    } else {
      normals.row(v).setZero();
    }
  }
  return normals;
}

MassProperties ComputeMassProperties(const TriangleMesh& mesh, bool closed) {
  MassProperties result;
  result.centroid.setZero();
  if (mesh.num_vertices() == 0) return result;

  // a reference point inside the bounding box keeps the tetrahedra small for precision
  const Eigen::Vector3d reference =
      0.5 * (mesh.vertices.colwise().minCoeff() + mesh.vertices.colwise().maxCoeff()).transpose();

  // sum areas and signed tetrahedron volumes with their centroids, relative to the reference
  double twice_area = 0.0;
  double six_volume = 0.0;
  Eigen::Vector3d area_moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d volume_moment = Eigen::Vector3d::Zero();
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = Corner(mesh, f, 0) - reference;
    const Eigen::Vector3d b = Corner(mesh, f, 1) - reference;
    const Eigen::Vector3d c = Corner(mesh, f, 2) - reference;
    const double da = (b - a).cross(c - a).norm();
    const double dv = a.dot(b.cross(c));
    twice_area += da;
    six_volume += dv;
    area_moment += da * (a + b + c) / 3.0;
    volume_moment += dv * (a + b + c) / 4.0;
  }
  result.area = 0.5 * twice_area;
  result.volume = six_volume / 6.0;

  // volume centroid of a closed solid, else the area centroid
  if (closed && result.volume > 0.0) {
    result.centroid = reference + volume_moment / six_volume;
    result.volume_centroid = true;
  } else if (twice_area > 0.0) {
    result.centroid = reference + area_moment / twice_area;
  } else {
    result.centroid = mesh.vertices.colwise().mean().transpose();
  }
  return result;
}

double ComputeMaxDistance(const Eigen::Ref<const Points3>& points, const Eigen::Vector3d& p_O) {
  if (points.rows() == 0) return 0.0;
  return (points.rowwise() - p_O.transpose()).rowwise().norm().maxCoeff();
}

}  // namespace grasp::geometry
