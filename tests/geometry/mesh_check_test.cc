#include "geometry/mesh_check.h"

#include <cmath>
#include <limits>
#include <string>

#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::geometry {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

/// A single triangle in the z = 0 plane.
TriangleMesh OneTriangle() {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  mesh.triangles.resize(1, 3);
  mesh.triangles << 0, 1, 2;
  return mesh;
}

/// `mesh` without its last triangle.
TriangleMesh WithoutLastTriangle(const TriangleMesh& mesh) {
  TriangleMesh out = mesh;
  out.triangles.conservativeResize(mesh.num_triangles() - 1, 3);
  return out;
}

TEST_CASE("a box is a closed manifold", "[mesh_check]") {
  const MeshTopology topology = AnalyzeTopology(MakeBox(Eigen::Vector3d(1, 2, 3)));
  CHECK(topology.num_edges == 18);
  CHECK(topology.boundary_edges == 0);
  CHECK(topology.non_manifold_edges == 0);
  CHECK(topology.inconsistent_edges == 0);
  CHECK(topology.closed());
  CHECK(TopologyWarning(topology).empty());
}

TEST_CASE("open, non-manifold and inconsistent edges are counted", "[mesh_check]") {
  SECTION("one triangle has three boundary edges") {
    const MeshTopology topology = AnalyzeTopology(OneTriangle());
    CHECK(topology.num_edges == 3);
    CHECK(topology.boundary_edges == 3);
    CHECK_FALSE(topology.closed());
  }
  SECTION("a box without a triangle has a hole of three edges") {
    const MeshTopology topology =
        AnalyzeTopology(WithoutLastTriangle(MakeBox(Eigen::Vector3d(1, 1, 1))));
    CHECK(topology.num_edges == 18);
    CHECK(topology.boundary_edges == 3);
    CHECK(topology.non_manifold_edges == 0);
    CHECK_FALSE(topology.closed());
  }
  SECTION("a flipped triangle makes its three edges inconsistent") {
    TriangleMesh box = MakeBox(Eigen::Vector3d(1, 1, 1));
    std::swap(box.triangles(0, 1), box.triangles(0, 2));
    const MeshTopology topology = AnalyzeTopology(box);
    CHECK(topology.boundary_edges == 0);
    CHECK(topology.inconsistent_edges == 3);
    CHECK_FALSE(topology.closed());
  }
  SECTION("three triangles on one edge make it non-manifold") {
    TriangleMesh fins;
    fins.vertices.resize(5, 3);
    fins.vertices << 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, -1, -1, 0;
    fins.triangles.resize(3, 3);
    fins.triangles << 0, 1, 2, 1, 0, 3, 0, 1, 4;
    const MeshTopology topology = AnalyzeTopology(fins);
    CHECK(topology.num_edges == 7);
    CHECK(topology.non_manifold_edges == 1);
    CHECK(topology.boundary_edges == 6);
  }
}

TEST_CASE("TopologyWarning names the problem in one line", "[mesh_check]") {
  MeshTopology open;
  open.boundary_edges = 12;
  CHECK(TopologyWarning(open).rfind(
            "open mesh: 12 boundary edges, 0 non-manifold edges; centroid is the area centroid; "
            "S then counts pushes at the vertices of the surface as it is",
            0) == 0);
  MeshTopology pinched;
  pinched.non_manifold_edges = 3;
  CHECK_THAT(TopologyWarning(pinched), StartsWith("non-manifold mesh: 0 boundary edges, 3 "));
  MeshTopology flipped;
  flipped.inconsistent_edges = 2;
  CHECK_THAT(TopologyWarning(flipped), Contains("2 inconsistently oriented edges"));
  CHECK(TopologyWarning(flipped).find('\n') == std::string::npos);
}

TEST_CASE("the open teapot has boundary edges, the bunny none", "[mesh_check][shared]") {
  GRASP_REQUIRE_SHARED(teapot, "meshes/classic/teapot_open.obj");
  const MeshTopology open = AnalyzeTopology(LoadMesh(teapot).mesh);
  CHECK(open.boundary_edges > 0);
  CHECK_FALSE(open.closed());
  CHECK_THAT(TopologyWarning(open), StartsWith("open mesh: "));

  GRASP_REQUIRE_SHARED(bunny, "meshes/classic/bunny.obj");
  CHECK(AnalyzeTopology(LoadMesh(bunny).mesh).closed());
}

TEST_CASE("ValidateMesh accepts solids and open surfaces with volume", "[mesh_check]") {
  CHECK_NOTHROW(ValidateMesh(MakeBox(Eigen::Vector3d(1, 1, 1)), "box"));
  CHECK_NOTHROW(ValidateMesh(MakeLShape(), "l"));
  CHECK_NOTHROW(ValidateMesh(WithoutLastTriangle(MakeBox(Eigen::Vector3d(1, 1, 1))), "open"));
  // an inside-out box still has a non-zero volume
  TriangleMesh inverted = MakeBox(Eigen::Vector3d(1, 1, 1));
  inverted.triangles.col(1).swap(inverted.triangles.col(2));
  CHECK_NOTHROW(ValidateMesh(inverted, "inverted"));
  // a tiny box is not flat: the tolerances are relative
  CHECK_NOTHROW(ValidateMesh(MakeBox(Eigen::Vector3d(1e-6, 1e-6, 1e-6)), "tiny"));
}

TEST_CASE("ValidateMesh rejects unusable meshes with the name first", "[mesh_check]") {
  SECTION("no triangles") {
    TriangleMesh empty;
    empty.vertices = MakeBox(Eigen::Vector3d(1, 1, 1)).vertices;
    CHECK_THROWS_WITH(ValidateMesh(empty, "empty.obj"), "empty.obj: no triangles");
  }
  SECTION("index out of range") {
    TriangleMesh box = MakeBox(Eigen::Vector3d(1, 1, 1));
    box.triangles(5, 1) = 8;
    CHECK_THROWS_AS(ValidateMesh(box, "box.obj"), MeshError);
    CHECK_THROWS_WITH(ValidateMesh(box, "box.obj"),
                      StartsWith("box.obj: triangle 5") && Contains("out of range"));
    box.triangles(5, 1) = -1;
    CHECK_THROWS_WITH(ValidateMesh(box, "box.obj"), Contains("out of range"));
  }
  SECTION("non-finite coordinate") {
    TriangleMesh box = MakeBox(Eigen::Vector3d(1, 1, 1));
    box.vertices(3, 2) = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(ValidateMesh(box, "nan.obj"),
                      "nan.obj: vertex 3 has a non-finite coordinate");
    box.vertices(3, 2) = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(ValidateMesh(box, "inf.obj"), MeshError);
  }
  SECTION("closed with zero volume: a triangle glued back to back") {
    TriangleMesh sheet = OneTriangle();
    sheet.triangles.conservativeResize(2, 3);
    sheet.triangles.row(1) << 0, 2, 1;
    REQUIRE(AnalyzeTopology(sheet).closed());
    CHECK_THROWS_WITH(ValidateMesh(sheet, "sheet.stl"), StartsWith("sheet.stl: zero volume"));
  }
  SECTION("open and flat") {
    CHECK_THROWS_WITH(ValidateMesh(OneTriangle(), "flat.stl"), StartsWith("flat.stl: zero volume"));
    // a tilted, subdivided flat square
    TriangleMesh square;
    square.vertices.resize(5, 3);
    square.vertices << 0, 0, 0, 1, 0, 1, 1, 1, 1, 0, 1, 0, 0.5, 0.5, 0.5;
    square.triangles.resize(4, 3);
    square.triangles << 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
    CHECK_THROWS_WITH(ValidateMesh(square, "square.stl"), Contains("coplanar"));
  }
  SECTION("collinear") {
    TriangleMesh line;
    line.vertices.resize(3, 3);
    line.vertices << 0, 0, 0, 1, 1, 1, 2, 2, 2;
    line.triangles.resize(1, 3);
    line.triangles << 0, 1, 2;
    CHECK_THROWS_AS(ValidateMesh(line, "line.stl"), MeshError);
  }
}

}  // namespace
}  // namespace grasp::geometry
