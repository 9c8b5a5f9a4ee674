#include "geometry/mesh_io.h"

#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/collada_fixtures.h"
#include "geometry/mass_properties.h"
#include "geometry/mesh_check.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::geometry {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;

constexpr double kTol = 1e-12;

/// Loads `path` and requires that nothing is printed; returns the mesh or the error message.
struct Attempt {
  std::optional<LoadedMesh> loaded;
  std::string error;
};
Attempt LoadQuietly(const std::string& path, const MeshLoadParams& params = {}) {
  Attempt attempt;
  const std::string printed = testing::CaptureOutput([&] {
    try {
      attempt.loaded = LoadMesh(path, params);
    } catch (const MeshError& e) {
      attempt.error = e.what();
    }
  });
  INFO(path);
  CHECK(printed.empty());
  return attempt;
}

/// A temporary directory removed with the object.
class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/grasp_mesh_io_XXXXXX";
    path_ = mkdtemp(pattern);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  /// Writes `text` to `name` in the directory and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = (fs::path(path_) / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// The report's counts add up: every input vertex is kept, merged away or unused.
void CheckReportBalance(const LoadedMesh& loaded) {
  const MeshLoadReport& r = loaded.report;
  CHECK(r.input_vertices - r.merged_vertices - r.unused_vertices == loaded.mesh.num_vertices());
  CHECK(r.merged_vertices >= 0);
  CHECK(r.unused_vertices >= 0);
}

/// Counts the lines of a text file that start with `prefix` after leading blanks.
int CountLines(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  int count = 0;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, prefix.size(), prefix) == 0) ++count;
  }
  return count;
}

TEST_CASE("the unit cubes of every format load as closed 8-vertex meshes", "[mesh_io][shared]") {
  for (const char* name :
       {"Cube.off", "cube.ply", "cube_binary.ply", "box_without_lineending.obj"}) {
    GRASP_REQUIRE_SHARED(path, std::string("meshes/formats/") + name);
    INFO(name);
    const Attempt attempt = LoadQuietly(path);
    REQUIRE(attempt.loaded);
    const TriangleMesh& mesh = attempt.loaded->mesh;
    // six quads become twelve triangles over the eight corners
    CHECK(mesh.num_vertices() == 8);
    CHECK(mesh.num_triangles() == 12);
    CHECK(AnalyzeTopology(mesh).closed());
    const Eigen::RowVector3d extent =
        mesh.vertices.colwise().maxCoeff() - mesh.vertices.colwise().minCoeff();
    CHECK_ALL_CLOSE(extent, Eigen::RowVector3d(1, 1, 1), kTol);
    CHECK(ComputeMassProperties(mesh, true).volume == Approx(1.0).epsilon(1e-6));
    CheckReportBalance(*attempt.loaded);
    CHECK(attempt.loaded->report.dropped_degenerate == 0);
  }
}

TEST_CASE("single-triangle STL files load, including the one with an empty solid",
          "[mesh_io][shared]") {
  for (const char* name : {"triangle.stl", "triangle_with_empty_solid.stl"}) {
    GRASP_REQUIRE_SHARED(path, std::string("meshes/formats/") + name);
    INFO(name);
    const Attempt attempt = LoadQuietly(path);
    REQUIRE(attempt.loaded);
    CHECK(attempt.loaded->mesh.num_vertices() == 3);
    CHECK(attempt.loaded->mesh.num_triangles() == 1);
    // (1, 1, 0), (-1, 1, 0), (0, -1, 0)
    CHECK(ComputeMassProperties(attempt.loaded->mesh, false).area == Approx(2.0));
  }
}

TEST_CASE("ascii and binary STL of the spider agree", "[mesh_io][shared]") {
  GRASP_REQUIRE_SHARED(ascii_path, "meshes/formats/Spider_ascii.stl");
  GRASP_REQUIRE_SHARED(binary_path, "meshes/formats/Spider_binary.stl");
  const Attempt ascii = LoadQuietly(ascii_path);
  const Attempt binary = LoadQuietly(binary_path);
  REQUIRE(ascii.loaded);
  REQUIRE(binary.loaded);
  const int facets = CountLines(ascii_path, "endfacet");
  CHECK(ascii.loaded->report.input_faces == facets);
  CHECK(binary.loaded->report.input_faces == facets);
  CHECK(ascii.loaded->mesh.num_triangles() + ascii.loaded->report.dropped_degenerate == facets);
  CHECK(ascii.loaded->mesh.num_vertices() == binary.loaded->mesh.num_vertices());
  CHECK(ascii.loaded->mesh.num_triangles() == binary.loaded->mesh.num_triangles());
  CHECK(ascii.loaded->mesh.triangles == binary.loaded->mesh.triangles);
  CHECK_ALL_CLOSE(ascii.loaded->mesh.vertices, binary.loaded->mesh.vertices, 1e-6);
  CHECK(ascii.loaded->report.merged_vertices == binary.loaded->report.merged_vertices);
  CHECK(ascii.loaded->report.dropped_degenerate == binary.loaded->report.dropped_degenerate);
  CheckReportBalance(*ascii.loaded);
}

TEST_CASE("the sphere with a hole loads as an open mesh", "[mesh_io][shared]") {
  GRASP_REQUIRE_SHARED(path, "meshes/formats/sphereWithHole.stl");
  const Attempt attempt = LoadQuietly(path);
  REQUIRE(attempt.loaded);
  CHECK(attempt.loaded->mesh.num_triangles() == CountLines(path, "endfacet"));
  // an STL repeats every vertex per facet: merging makes it a connected surface
  CHECK(attempt.loaded->report.merged_vertices > 0);
  const MeshTopology topology = AnalyzeTopology(attempt.loaded->mesh);
  CHECK(topology.boundary_edges > 0);
  CHECK(topology.non_manifold_edges == 0);
  CheckReportBalance(*attempt.loaded);
}

TEST_CASE("point-only and zero-area files are refused", "[mesh_io][shared]") {
  SECTION("point clouds") {
    GRASP_REQUIRE_SHARED(obj, "meshes/formats/point_cloud.obj");
    CHECK(LoadQuietly(obj).error == obj + ": no triangles (3 points, 0 lines dropped)");
    GRASP_REQUIRE_SHARED(ply, "meshes/formats/points.ply");
    CHECK(LoadQuietly(ply).error == ply + ": no triangles (4 points, 0 lines dropped)");
  }
  SECTION("invalid.off: three vertices, garbage faces") {
    GRASP_REQUIRE_SHARED(path, "meshes/formats/invalid.off");
    CHECK_THAT(LoadQuietly(path).error, StartsWith(path + ": "));
  }
  SECTION("number_formats.obj: its one face (0,0,0) (1,2,3) (-1,-2,-3) is collinear") {
    GRASP_REQUIRE_SHARED(path, "meshes/formats/number_formats.obj");
    CHECK_THAT(LoadQuietly(path).error,
               StartsWith(path + ": no triangles") && Contains("zero area"));
  }
}

TEST_CASE("every malformed fixture fails with one line and prints nothing", "[mesh_io][shared]") {
  GRASP_REQUIRE_SHARED(readme, "meshes/malformed/invalid/readme.txt");
  const fs::path dir = fs::path(readme).parent_path();
  int refused = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string path = entry.path().string();
    INFO(path);
    const Attempt attempt = LoadQuietly(path);
    if (entry.path().filename() == "malformed2.obj") {
      // a box with an empty "f" line and a missing material: five good quads, one hole
      REQUIRE(attempt.loaded);
      CHECK(attempt.loaded->mesh.num_triangles() == 10);
      CHECK(AnalyzeTopology(attempt.loaded->mesh).boundary_edges == 4);
      continue;
    }
    CHECK_FALSE(attempt.loaded);
    CHECK_THAT(attempt.error, StartsWith(path + ": "));
    CHECK(attempt.error.find('\n') == std::string::npos);
    ++refused;
  }
  CHECK(refused >= 14);
}

TEST_CASE("OutOfMemory.off is refused before assimp allocates its vertices", "[mesh_io][shared]") {
  // its header declares 353535235358 vertices in 309 bytes
  GRASP_REQUIRE_SHARED(path, "meshes/malformed/invalid/OutOfMemory.off");
  CHECK_THAT(LoadQuietly(path).error,
             StartsWith(path + ": cannot read: ") && Contains("declares 353535235358 vertices"));
}

TEST_CASE("a header count larger than the file is refused before allocating", "[mesh_io]") {
  TempDir dir;
  const std::string ply = dir.Write("huge.ply",
                                    "ply\nformat binary_little_endian 1.0\n"
                                    "element vertex 1000000000\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n");
  CHECK_THAT(LoadQuietly(ply).error, Contains("declares 1000000000 vertex"));
  const std::string off = dir.Write("huge.off", "OFF\n3 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n");
  CHECK_THAT(LoadQuietly(off).error, Contains("declares 3 vertices and 4000000000 faces"));
  // assimp reads a count's leading digits: so does the check (fuzz_mesh_off)
  const std::string junk = dir.Write("junk.off",
                                     "OFF\n999999999 999\xff"
                                     "99999 0\n0.5 0\n");
  CHECK_THAT(LoadQuietly(junk).error, Contains("declares 999999999 vertices"));
  // a header-less OFF is recognised by its extension
  const std::string bare = dir.Write("bare.off", "3000000000 1 0\n0 0 0\n");
  CHECK_THAT(LoadQuietly(bare).error, Contains("declares 3000000000 vertices"));
}

TEST_CASE("a PLY header without end_header is refused before assimp", "[mesh_io]") {
  // assimp 5.2's PLY reader never returns from such a header (fuzz_mesh_ply found it)
  TempDir dir;
  const std::string open = dir.Write("open.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                     "property float y\nproperty float z\n0 0 0\n1 0 0\n0 1 0\n");
  CHECK(LoadQuietly(open).error ==
        open + ": cannot read: PLY header line 7: '0 0 0' is not a header line");
  const std::string cut = dir.Write("cut.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  CHECK(LoadQuietly(cut).error == cut + ": cannot read: PLY header has no end_header line");
  // the same header with its end line reaches assimp (and is refused there: no faces)
  const std::string closed = dir.Write("closed.ply",
                                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                       "property float y\nproperty float z\nend_header\n"
                                       "0 0 0\n1 0 0\n0 1 0\n");
  CHECK_THAT(LoadQuietly(closed).error, !Contains("end_header"));
  // an end_header beyond the first 64 KiB is not looked for
  std::string comments = "ply\nformat ascii 1.0\n";
  while (comments.size() < 70 * 1024) comments += "comment padding padding padding padding\n";
  const std::string late = dir.Write("late.ply", comments + "end_header\n");
  CHECK_THAT(LoadQuietly(late).error, EndsWith("no end_header line in its first 64 KiB"));
}

TEST_CASE("a PLY header holds only the format's lines", "[mesh_io]") {
  TempDir dir;
  const std::string body = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string good =
      "ply\nformat ascii 1.0\ncomment made by hand\nobj_info test\nelement vertex 3\n"
      "property float x\nproperty float32 y\nproperty double z\nelement face 1\n"
      "property list uchar int vertex_indices\n";
  const Attempt read = LoadQuietly(dir.Write("good.ply", good + body));
  REQUIRE(read.loaded);
  CHECK(read.loaded->mesh.num_triangles() == 1);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"plx\n", "line 1: does not start with 'ply'"},
      {"ply\nformat text 1.0\n", "line 2: unknown format"},
      {"ply\nformat ascii 1.0\nproperty float x\n", "line 3: 'property float x' is not a property"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\n", "is not a property"},
      {"ply\nformat ascii 1.0\nelement vertex 3x\n", "is not 'element NAME COUNT'"},
      {"ply\nformat ascii 1.0\nelement vertex\n", "is not 'element NAME COUNT'"},
      {"ply\nformat ascii 1.0\nvertex 3\n", "line 3: 'vertex 3' is not a header line"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\v0 0 0\n",
       "line 5: holds a control character"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    INFO(bad[i].first);
    const std::string path = dir.Write("bad" + std::to_string(i) + ".ply", bad[i].first + body);
    CHECK_THAT(LoadQuietly(path).error,
               StartsWith(path + ": cannot read: PLY header") && Contains(bad[i].second));
  }
}

/// A tetrahedron as a binary PLY: float x y z and a uchar per vertex, a face list of uchar
/// count and int indices, and an element no reader knows; `little` picks the byte order.
std::string BinaryTetrahedron(bool little, const std::string& count_type = "uchar") {
  std::string out = std::string("ply\nformat binary_") + (little ? "little" : "big") +
                    "_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                    "property float z\nproperty uchar red\nelement face 4\nproperty list " +
                    count_type +
                    " int vertex_indices\nelement note 1\nproperty double t\n"
                    "end_header\n";
  auto put = [&](const void* p, int n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (int k = 0; k < n; ++k) out.push_back(static_cast<char>(b[little ? k : n - 1 - k]));
  };
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& p : v) {
    for (float c : p) put(&c, 4);
    out.push_back(static_cast<char>(200));
  }
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& t : f) {
    if (count_type == "uchar") {
      out.push_back(3);
    } else {
      const std::int32_t three = 3;
      put(&three, 4);
    }
    for (int i : t) put(&i, 4);
  }
  const double t = 1.5;
  put(&t, 8);
  return out;
}

TEST_CASE("PLY files are read by our own reader, ascii and binary", "[mesh_io]") {
  TempDir dir;
  for (const bool little : {true, false}) {
    INFO((little ? "little" : "big") << " endian");
    const Attempt attempt = LoadQuietly(dir.Write("tet.ply", BinaryTetrahedron(little)));
    REQUIRE(attempt.loaded);
    CHECK(attempt.loaded->mesh.num_vertices() == 4);
    CHECK(attempt.loaded->mesh.num_triangles() == 4);
    CHECK(AnalyzeTopology(attempt.loaded->mesh).boundary_edges == 0);
    CHECK(attempt.loaded->mesh.vertices.colwise().maxCoeff().sum() == Approx(3.0));
  }
  // an int list count too
  CHECK(LoadQuietly(dir.Write("int.ply", BinaryTetrahedron(true, "int"))).loaded);
  // cut short, or a list longer than the file: one line, no allocation
  const std::string whole = BinaryTetrahedron(true);
  const std::string cut = dir.Write("cut.ply", whole.substr(0, whole.size() - 20));
  CHECK_THAT(LoadQuietly(cut).error, StartsWith(cut + ": cannot read: PLY "));
  std::string huge = BinaryTetrahedron(true, "int");
  const std::size_t first_face = huge.find("end_header\n") + 11 + 4 * 13;
  huge[first_face + 3] = 0x7f;  // the first face's count becomes about 2^31
  const std::string long_list = dir.Write("long_list.ply", huge);
  CHECK_THAT(LoadQuietly(long_list).error, Contains("corners (at most 1000 are read)"));
  // ascii: an index out of range, a missing coordinate
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string range = dir.Write("range.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  CHECK_THAT(LoadQuietly(range).error,
             Contains("PLY face 0: vertex index 3 out of range for 3 vertices"));
  const std::string few = dir.Write("few.ply", head + "0 0 0\n1 0 0\n0 1\n");
  CHECK_THAT(LoadQuietly(few).error, EndsWith("PLY vertex 2: cannot read z"));
}

TEST_CASE("a PLY element name that starts with digits is refused before assimp", "[mesh_io]") {
  // assimp 5.2 takes the digits for the element count and allocates for it
  TempDir dir;
  const std::string digits = dir.Write("digits.ply",
                                       "ply\nformat ascii 1.0\nelement 88888888888vertex 3\n"
                                       "property float x\nproperty float y\nproperty float z\n"
                                       "end_header\n0 0 0\n1 0 0\n0 1 0\n");
  CHECK(LoadQuietly(digits).error ==
        digits +
            ": cannot read: PLY header: element name '88888888888vertex' does not start "
            "with a letter");
}

TEST_CASE("OFF files are read by our own reader, in their variants", "[mesh_io]") {
  TempDir dir;
  const std::string square = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n";
  const std::string pyramid_faces = "4 0 3 2 1\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";
  struct Variant {
    const char* name;
    std::string text;
  };
  const std::vector<Variant> variants = {
      {"plain.off", "OFF\n5 5 0\n" + square + pyramid_faces},
      {"counts_on_keyword_line.off", "OFF 5 5 8\n" + square + pyramid_faces},
      {"comments.off", "# a pyramid\nOFF\n# counts\n5 5 0\n" + square + pyramid_faces},
      {"no_keyword.off", "5 5 0\n" + square + pyramid_faces},
      {"colours.off",
       "COFF\n5 5 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n1 1 0 1 0 0 1\n0 1 0 1 0 0 1\n"
       "0 0 1 1 0 0 1\n4 0 3 2 1 255 0 0\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4 0 0 255\n"},
      {"homogeneous.off",
       "4OFF\n5 5 0\n0 0 0 2\n2 0 0 2\n2 2 0 2\n0 2 0 2\n0 0 2 2\n" + pyramid_faces},
      {"dimension.off", "nOFF 3\n5 5 0\n" + square + pyramid_faces},
  };
  for (const Variant& v : variants) {
    INFO(v.name);
    const Attempt attempt = LoadQuietly(dir.Write(v.name, v.text));
    REQUIRE(attempt.loaded);
    CHECK(attempt.loaded->mesh.num_vertices() == 5);
    CHECK(attempt.loaded->mesh.num_triangles() == 6);  // the square fanned into two
    CHECK(attempt.loaded->report.input_faces == 5);
    CHECK(AnalyzeTopology(attempt.loaded->mesh).boundary_edges == 0);
  }
  // what it refuses, in one line naming the place
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"OFF\n5 5 0\n" + square.substr(0, 12), "the file ends after 2 of 5 vertices"},
      {"OFF\n5 1 0\n" + square + "3 0 1 5\n", "face 0 has vertex index 5, out of range"},
      {"OFF\n5 1 0\n" + square + "4 0 1 2\n", "face 0 lists fewer than its 4 corners"},
      {"OFF\n5 1 0\n" + square + "0\n", "face 0 has 0 corners"},
      {"OFF\n5 1 0\n0 0 x\n", "OFF line 3: vertex 0 needs 3 numbers"},
      {"OFF BINARY\n", "binary OFF is not supported"},
      {"XOFF\n5 5 0\n", "unknown keyword 'XOFF'"},
      {"nOFF 4\n5 5 0\n", "dimension 4, not 3"},
      {"OFF\nfive five\n", "expected the vertex and face counts"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    INFO(bad[i].first);
    const std::string path = dir.Write("bad" + std::to_string(i) + ".off", bad[i].first);
    const Attempt attempt = LoadQuietly(path);
    CHECK_FALSE(attempt.loaded);
    CHECK_THAT(attempt.error, StartsWith(path + ": cannot read: ") && Contains(bad[i].second));
    CHECK(attempt.error.find('\n') == std::string::npos);
  }
}

TEST_CASE("missing files and directories are refused before assimp", "[mesh_io]") {
  TempDir dir;
  const std::string missing = dir.path() + "/mesh.obj";
  CHECK(LoadQuietly(missing).error == missing + ": file not found");
  CHECK_THAT(LoadQuietly(dir.path()).error, StartsWith(dir.path() + ": ") && Contains("directory"));
  const std::string text = dir.Write("notes.txt", "hello\n");
  CHECK_THAT(LoadQuietly(text).error, StartsWith(text + ": cannot read: "));
  const std::string empty = dir.Write("empty.stl", "");
  CHECK_THAT(LoadQuietly(empty).error, StartsWith(empty + ": cannot read: "));
}

TEST_CASE("a non-finite coordinate is named", "[mesh_io]") {
  TempDir dir;
  const std::string path = dir.Write("nan.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 inf\n"
                                     "f 1 2 3\nf 1 2 4\n");
  CHECK_THAT(LoadQuietly(path).error,
             StartsWith(path + ": vertex ") && Contains("has a non-finite coordinate"));
}

TEST_CASE("vertices are merged by position, degenerate faces and lines dropped", "[mesh_io]") {
  TempDir dir;
  SECTION("a quad split into two triangles that share no vertex index") {
    const std::string path = dir.Write("split.obj",
                                       "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
                                       "v 0 0 0\nv 1 1 0\nv 0 1 0\n"
                                       "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 0.5\nvt 1 0.5\nvt 0 1\n"
                                       "f 1/1 2/2 3/3\nf 4/4 5/5 6/6\n");
    const Attempt attempt = LoadQuietly(path);
    REQUIRE(attempt.loaded);
    CHECK(attempt.loaded->mesh.num_vertices() == 4);
    CHECK(attempt.loaded->mesh.num_triangles() == 2);
    CHECK(attempt.loaded->report.input_vertices == 6);
    CHECK(attempt.loaded->report.merged_vertices == 2);
    CHECK(AnalyzeTopology(attempt.loaded->mesh).boundary_edges == 4);
  }
  SECTION("a distance above the default tolerance is kept unless merge_distance allows it") {
    const std::string path = dir.Write("near.obj",
                                       "v 0 0 0\nv 1 0 0\nv 1 1 0\n"
                                       "v 0.00001 0 0\nv 1 1 0\nv 0 1 0\n"
                                       "f 1 2 3\nf 4 5 6\n");
    const Attempt exact = LoadQuietly(path);
    REQUIRE(exact.loaded);
    CHECK(exact.loaded->mesh.num_vertices() == 5);
    MeshLoadParams params;
    params.merge_distance = 1e-4;
    const Attempt merged = LoadQuietly(path, params);
    REQUIRE(merged.loaded);
    CHECK(merged.loaded->mesh.num_vertices() == 4);
  }
  SECTION("a face collapsed by merging, a collinear face and a line") {
    const std::string path = dir.Write("degenerate.obj",
                                       "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 2 0 0\nv 5 5 5\n"
                                       "f 1 2 3\nf 1 2 4\nf 1 2 5\nl 3 6\n");
    const Attempt attempt = LoadQuietly(path);
    REQUIRE(attempt.loaded);
    CHECK(attempt.loaded->mesh.num_triangles() == 1);
    CHECK(attempt.loaded->mesh.num_vertices() == 3);
    CHECK(attempt.loaded->report.dropped_degenerate == 2);
    CHECK(attempt.loaded->report.dropped_lines_points == 1);
    // (2, 0, 0) and (5, 5, 5) are used by no kept triangle
    CHECK(attempt.loaded->report.unused_vertices == 2);
    CheckReportBalance(*attempt.loaded);
  }
  SECTION("only lines") {
    const std::string path = dir.Write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
    CHECK(LoadQuietly(path).error == path + ": no triangles (0 points, 2 lines dropped)");
  }
}

TEST_CASE("sub-meshes are combined with their node transforms", "[mesh_io]") {
  // one triangle instanced by two nodes, translated by +10 x and +20 y
  const std::string dae =
      testing::Collada("1", "", "0 0 0 1 0 0 0 1 0",
                       R"(<node id="a"><matrix>1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1</matrix>)"
                       R"(<instance_geometry url="#tri"/></node>)"
                       R"(<node id="b"><matrix>1 0 0 0 0 1 0 20 0 0 1 0 0 0 0 1</matrix>)"
                       R"(<instance_geometry url="#tri"/></node>)");
  TempDir dir;
  const Attempt attempt = LoadQuietly(dir.Write("two.dae", dae));
  REQUIRE(attempt.loaded);
  const TriangleMesh& mesh = attempt.loaded->mesh;
  REQUIRE(mesh.num_triangles() == 2);
  CHECK(attempt.loaded->report.input_vertices == 6);
  std::set<std::array<double, 3>> positions;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    positions.insert({mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2)});
  }
  const std::set<std::array<double, 3>> expected = {{10, 0, 0}, {11, 0, 0}, {10, 1, 0},
                                                    {0, 20, 0}, {1, 20, 0}, {0, 21, 0}};
  CHECK(positions == expected);
}

TEST_CASE("COLLADA: the unit always applies, the up axis only when asked", "[mesh_io]") {
  // one triangle in centimetres; Z_UP, X_UP and Y_UP (assimp's own convention)
  auto collada = [](const std::string& up_axis) {
    return testing::Collada("0.01", up_axis, "1 2 3 4 5 6 7 8 10");
  };
  // assimp stores floats
  constexpr double kFloatTol = 1e-6;
  const std::vector<Eigen::Vector3d> raw = {{1, 2, 3}, {4, 5, 6}, {7, 8, 10}};
  TempDir dir;
  MeshLoadParams keep;
  keep.apply_collada_up_axis = false;
  for (const std::string up : {"Z_UP", "X_UP", "Y_UP"}) {
    INFO(up);
    const std::string path = dir.Write(up + ".dae", collada(up));
    const Attempt kept = LoadQuietly(path, keep);
    const Attempt rotated = LoadQuietly(path);
    REQUIRE(kept.loaded);
    REQUIRE(rotated.loaded);
    REQUIRE(kept.loaded->mesh.num_vertices() == 3);
    REQUIRE(rotated.loaded->mesh.num_vertices() == 3);
    for (int v = 0; v < 3; ++v) {
      const Eigen::Vector3d p = 0.01 * raw[v];
      // the file's coordinates in meters
      CHECK_ALL_CLOSE(kept.loaded->mesh.vertices.row(v).transpose(), p, kFloatTol);
      // assimp's default turns the up axis onto +y: Z_UP (x, y, z) -> (x, z, -y),
      // X_UP (x, y, z) -> (-y, x, z)
      const Eigen::Vector3d expected = up == "Z_UP"   ? Eigen::Vector3d(p.x(), p.z(), -p.y())
                                       : up == "X_UP" ? Eigen::Vector3d(-p.y(), p.x(), p.z())
                                                      : p;
      CHECK_ALL_CLOSE(rotated.loaded->mesh.vertices.row(v).transpose(), expected, kFloatTol);
    }
  }
}

TEST_CASE("the textured YCB mug is merged across its UV seams", "[mesh_io][shared]") {
  GRASP_REQUIRE_SHARED(path, "meshes/ycb/025_mug/textured.obj");
  // count independently: distinct positions referenced by faces, faces with 3 distinct ones
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;
  {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      std::string tag;
      words >> tag;
      if (tag == "v") {
        std::array<double, 3> p;
        words >> p[0] >> p[1] >> p[2];
        v.push_back(p);
      } else if (tag == "f") {
        std::array<int, 3> t;
        std::string corner;
        for (int k = 0; k < 3 && words >> corner; ++k) t[k] = std::stoi(corner) - 1;
        f.push_back(t);
      }
    }
  }
  std::map<std::array<double, 3>, int> distinct;
  std::vector<int> id(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    id[i] = distinct.emplace(v[i], static_cast<int>(distinct.size())).first->second;
  }
  std::set<int> used;
  int kept = 0;
  for (const auto& t : f) {
    if (id[t[0]] == id[t[1]] || id[t[1]] == id[t[2]] || id[t[2]] == id[t[0]]) continue;
    ++kept;
    for (int k : t) used.insert(id[k]);
  }
  REQUIRE(used.size() < v.size());

  const Attempt attempt = LoadQuietly(path);
  REQUIRE(attempt.loaded);
  const LoadedMesh& mug = *attempt.loaded;
  CHECK(mug.report.merged_vertices > 0);
  CHECK(mug.mesh.num_vertices() == static_cast<int>(used.size()));
  CHECK(mug.mesh.num_triangles() == kept);
  CHECK(mug.report.dropped_degenerate == static_cast<int>(f.size()) - kept);
  CheckReportBalance(mug);

  // watertight, but the collapsed slivers leave three non-manifold edges
  const MeshTopology topology = AnalyzeTopology(mug.mesh);
  CHECK(topology.boundary_edges == 0);
  CHECK(topology.inconsistent_edges == 0);
  CHECK(topology.non_manifold_edges == 3);
  CHECK_NOTHROW(ValidateMesh(mug.mesh, path));
}

TEST_CASE("CleanMesh cleans arrays as LoadMesh cleans a file", "[mesh_io]") {
  // a triangle soup of the box (every corner its own vertex), one face inside out, plus a
  // degenerate face: merged back to 8 vertices, oriented outward, the degenerate face dropped
  const TriangleMesh box = MakeBox(Eigen::Vector3d(2, 2, 5));
  Points3 soup(3 * box.num_triangles(), 3);
  Triangles faces(box.num_triangles() + 1, 3);
  for (int f = 0; f < box.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      soup.row(3 * f + k) = box.vertices.row(box.triangles(f, k));
      faces(f, k) = 3 * f + (f == 0 ? 2 - k : k);
    }
  }
  faces.row(box.num_triangles()) << 0, 0, 1;
  const LoadedMesh cleaned = CleanMesh(soup, faces, "soup");
  CHECK(cleaned.mesh.num_vertices() == 8);
  CHECK(cleaned.mesh.num_triangles() == 12);
  CHECK(cleaned.report.input_vertices == 36);
  CHECK(cleaned.report.input_faces == 13);
  CHECK(cleaned.report.merged_vertices == 28);
  CHECK(cleaned.report.dropped_degenerate == 1);
  CHECK(cleaned.report.flipped_triangles == 1);
  CHECK(ComputeMassProperties(cleaned.mesh, true).volume == Approx(20.0).epsilon(kTol));
}

TEST_CASE("CleanMesh refuses bad arrays, naming the mesh", "[mesh_io]") {
  const TriangleMesh box = MakeBox(Eigen::Vector3d(1, 1, 1));
  Triangles out_of_range = box.triangles;
  out_of_range(3, 1) = 8;
  CHECK_THROWS_WITH(CleanMesh(box.vertices, out_of_range, "arrays"),
                    "arrays: face 3 has vertex index 8, out of range for 8 vertices");
  Triangles negative = box.triangles;
  negative(0, 0) = -1;
  CHECK_THROWS_WITH(CleanMesh(box.vertices, negative, "arrays"), Contains("vertex index -1"));
  CHECK_THROWS_WITH(CleanMesh(box.vertices, Triangles(0, 3), "arrays"),
                    "arrays: no triangles (no faces given)");
  Points3 not_finite = box.vertices;
  not_finite(2, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(CleanMesh(not_finite, box.triangles, "arrays"),
                    "arrays: vertex 2 has a non-finite coordinate");
  Triangles flat = box.triangles;
  flat.col(2) = flat.col(1);
  CHECK_THROWS_WITH(CleanMesh(box.vertices, flat, "arrays"), StartsWith("arrays: no triangles"));
  // 1e308 overflowed the area and was reported as "zero area" (issue 25)
  Points3 huge = box.vertices;
  huge(5, 0) = 1e308;
  CHECK_THROWS_WITH(CleanMesh(huge, box.triangles, "arrays"),
                    "arrays: vertex 5 has a coordinate of magnitude 1e+308, beyond 1e9 (areas and "
                    "volumes would overflow)");
  // 1e9 itself is fine
  CHECK(
      CleanMesh(box.vertices * kMaxMeshCoordinate, box.triangles, "arrays").mesh.num_triangles() ==
      12);
}

}  // namespace
}  // namespace grasp::geometry
