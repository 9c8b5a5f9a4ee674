#include "geometry/shapes.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp::geometry {
namespace {

/// Throws std::invalid_argument unless `value` is finite and positive.
void RequirePositive(double value, const std::string& what) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(what + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

/// Extrudes a simple counter-clockwise polygon (xy, seen from +z) from z = z0 to z = z1 into a
/// closed mesh: bottom ring, then top ring; side walls as quads; caps triangulated as a fan
/// from polygon vertex `apex`, which must see every other polygon vertex.
TriangleMesh ExtrudePolygon(const std::vector<Eigen::Vector2d>& polygon, double z0, double z1,
                            int apex) {
  const int n = static_cast<int>(polygon.size());
  TriangleMesh mesh;
  mesh.vertices.resize(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    mesh.vertices.row(i) << polygon[i].x(), polygon[i].y(), z0;
    mesh.vertices.row(n + i) << polygon[i].x(), polygon[i].y(), z1;
  }
  mesh.triangles.resize(2 * n + 2 * (n - 2), 3);
  int row = 0;

  // side walls: the polygon runs counter-clockwise, so (i, j, top j) faces outward
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.row(row++) << i, j, n + j;
    mesh.triangles.row(row++) << i, n + j, n + i;
  }

  // caps: counter-clockwise seen from +z on top, reversed on the bottom
  for (int k = 1; k < n - 1; ++k) {
    const int b = (apex + k) % n;
    const int c = (apex + k + 1) % n;
    mesh.triangles.row(row++) << n + apex, n + b, n + c;
    mesh.triangles.row(row++) << apex, c, b;
  }
  return mesh;
}

}  // namespace

TriangleMesh MakeBox(const Eigen::Vector3d& size) {
  for (int k = 0; k < 3; ++k) RequirePositive(size[k], "MakeBox: size[" + std::to_string(k) + "]");
  const Eigen::Vector3d h = 0.5 * size;
  TriangleMesh mesh;
  // vertex i has coordinate k at +h[k] when bit k of i is set
  mesh.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 3; ++k) mesh.vertices(i, k) = (i >> k & 1) ? h[k] : -h[k];
  }
  // two counter-clockwise triangles per face, seen from outside
  mesh.triangles.resize(12, 3);
  mesh.triangles << 0, 2, 3, 0, 3, 1,  // -z
      4, 5, 7, 4, 7, 6,                // +z
      0, 1, 5, 0, 5, 4,                // -y
      2, 6, 7, 2, 7, 3,                // +y
      0, 4, 6, 0, 6, 2,                // -x
      1, 3, 7, 1, 7, 5;                // +x
  return mesh;
}

TriangleMesh MakeLShape(const Eigen::Vector3d& size) {
  for (int k = 0; k < 3; ++k) {
    RequirePositive(size[k], "MakeLShape: size[" + std::to_string(k) + "]");
  }
  const double x = 0.5 * size.x(), y = 0.5 * size.y(), z = 0.5 * size.z();
  // the first box spans [-x, x] x [-y, y]; the second, rotated, spans
  // [x, x + size.y] x [-y, -y + size.x]; the L outline runs counter-clockwise
  const std::vector<Eigen::Vector2d> outline = {
      {-x, -y}, {x + size.y(), -y}, {x + size.y(), -y + size.x()}, {x, -y + size.x()}, {x, y},
      {-x, y}};
  // the inner corner (index 3) sees every other corner of the L
  return ExtrudePolygon(outline, -z, z, 3);
}

TriangleMesh MakeCylinder(double radius, double height, int segments) {
  RequirePositive(radius, "MakeCylinder: radius");
  RequirePositive(height, "MakeCylinder: height");
  if (segments < 3) {
    throw std::invalid_argument("MakeCylinder: segments must be >= 3, got " +
                                std::to_string(segments));
  }
  // rings at -h/2 (0 .. n-1) and +h/2 (n .. 2n-1), then the bottom and top cap centres
  const int n = segments;
  const double h = 0.5 * height;
  TriangleMesh mesh;
  mesh.vertices.resize(2 * n + 2, 3);
  for (int i = 0; i < n; ++i) {
    const double phi = 2.0 * M_PI * i / n;
    const double c = radius * std::cos(phi), s = radius * std::sin(phi);
    mesh.vertices.row(i) << c, s, -h;
    mesh.vertices.row(n + i) << c, s, h;
  }
  const int bottom = 2 * n, top = 2 * n + 1;
  mesh.vertices.row(bottom) << 0.0, 0.0, -h;
  mesh.vertices.row(top) << 0.0, 0.0, h;

  // sides as quads, caps as fans about the centres, all counter-clockwise from outside
  mesh.triangles.resize(4 * n, 3);
  int row = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.row(row++) << i, j, n + j;
    mesh.triangles.row(row++) << i, n + j, n + i;
    mesh.triangles.row(row++) << top, n + i, n + j;
    mesh.triangles.row(row++) << bottom, j, i;
  }
  return mesh;
}

}  // namespace grasp::geometry
