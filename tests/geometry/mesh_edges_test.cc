#include "geometry/mesh_edges.h"

#include <algorithm>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "geometry/shapes.h"

namespace grasp::geometry {
namespace {

/// The corners of each undirected edge, by a map: the reference for BuildMeshEdges.
std::map<std::pair<int, int>, std::vector<int>> EdgesByMap(const Triangles& triangles) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (int f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(f, k), b = triangles(f, (k + 1) % 3);
      if (a != b) edges[{std::min(a, b), std::max(a, b)}].push_back(3 * f + k);
    }
  }
  return edges;
}

void CheckAgainstMap(const Triangles& triangles) {
  const MeshEdges edges = BuildMeshEdges(triangles);
  const auto reference = EdgesByMap(triangles);
  REQUIRE(edges.num_edges() == static_cast<int>(reference.size()));
  REQUIRE(edges.edge_of.size() == 3 * static_cast<std::size_t>(triangles.rows()));
  int e = 0;
  for (const auto& [key, corners] : reference) {
    REQUIRE(edges.uses(e) == static_cast<int>(corners.size()));
    for (std::size_t i = 0; i < corners.size(); ++i) {
      CHECK(edges.corners[edges.starts[e] + i] == corners[i]);
      CHECK(edges.edge_of[corners[i]] == e);
    }
    ++e;
  }
  for (int c = 0; c < 3 * triangles.rows(); ++c) {
    const int a = triangles(c / 3, c % 3), b = triangles(c / 3, (c % 3 + 1) % 3);
    if (a == b) CHECK(edges.edge_of[c] == -1);
  }
}

TEST_CASE("BuildMeshEdges: a closed box has 18 edges of two corners each") {
  const TriangleMesh box = MakeBox(Eigen::Vector3d(1.0, 2.0, 3.0));
  const MeshEdges edges = BuildMeshEdges(box.triangles);
  CHECK(edges.num_edges() == 18);
  for (int e = 0; e < edges.num_edges(); ++e) CHECK(edges.uses(e) == 2);
  CheckAgainstMap(box.triangles);
}

TEST_CASE("BuildMeshEdges equals a map of the edges on random triangle soups") {
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    // few vertices, so that edges repeat (non-manifold) and corners coincide (no edge)
    std::uniform_int_distribution<int> vertex(0, 2 + trial);
    Triangles triangles(5 + 7 * trial, 3);
    for (int f = 0; f < triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) triangles(f, k) = vertex(random);
    }
    CheckAgainstMap(triangles);
  }
}

TEST_CASE("BuildMeshEdges: no triangles, and triangles that are all one vertex") {
  CHECK(BuildMeshEdges(Triangles(0, 3)).num_edges() == 0);
  Triangles points(2, 3);
  points << 4, 4, 4, 1, 1, 1;
  const MeshEdges edges = BuildMeshEdges(points);
  CHECK(edges.num_edges() == 0);
  CHECK(edges.corners.empty());
  CHECK(std::count(edges.edge_of.begin(), edges.edge_of.end(), -1) == 6);
}

}  // namespace
}  // namespace grasp::geometry
