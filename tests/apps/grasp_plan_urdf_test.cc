// End-to-end tests of `grasp plan` with URDF grippers: the real binary on a jaw and a hand
// written here and on the shipped Robotiq 2F-85, Franka hand and Allegro hand (../shared), an
// independent check of every reported grasp (points on the links' collision surfaces against
// the object by naive loops; contacts on the object and on their links), determinism, grasp
// eval on the contacts, the outputs (JSON, CSV, database, report) and every bad input.

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "apps/cli_test.h"
#include "geometry/mesh_io.h"
#include "gripper/forward_kinematics.h"
#include "gripper/kinematic_gripper.h"
#include "io/gripper_yaml.h"
#include "io/urdf_fixtures.h"
#include "test_common.h"

namespace {

using Vec3 = Eigen::Vector3d;

/// m: the naive checks' rounding allowance.
constexpr double kEps = 1e-7;

/// ---- the object, by naive loops over its triangles

/// The object's triangles.
struct Triangles {
  std::vector<Vec3> a, b, c;
  Eigen::AlignedBox3d box;
};

Triangles TrianglesOf(const std::string& path) {
  const grasp::geometry::TriangleMesh mesh = grasp::geometry::LoadMesh(path).mesh;
  Triangles t;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    t.a.push_back(mesh.vertices.row(mesh.triangles(f, 0)).transpose());
    t.b.push_back(mesh.vertices.row(mesh.triangles(f, 1)).transpose());
    t.c.push_back(mesh.vertices.row(mesh.triangles(f, 2)).transpose());
    t.box.extend(t.a.back());
    t.box.extend(t.b.back());
    t.box.extend(t.c.back());
  }
  return t;
}

/// The nearest point of triangle abc to p: the projection when inside (barycentric signs),
/// else the nearest of the edges.
Vec3 NearestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 > 0.0) {
    const Vec3 q = p - n.dot(p - a) / n2 * n;
    if ((b - q).cross(c - q).dot(n) >= 0 && (c - q).cross(a - q).dot(n) >= 0 &&
        (a - q).cross(b - q).dot(n) >= 0) {
      return q;
    }
  }
  auto segment = [&](const Vec3& x, const Vec3& y) {
    const Vec3 d = y - x;
    const double t =
        d.squaredNorm() > 0 ? std::clamp((p - x).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    return Vec3(x + t * d);
  };
  Vec3 best = segment(a, b);
  for (const Vec3& q : {segment(b, c), segment(c, a)}) {
    if ((q - p).norm() < (best - p).norm()) best = q;
  }
  return best;
}

double DistanceToObject(const Triangles& t, const Vec3& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < t.a.size(); ++i) {
    d = std::min(d, (NearestOnTriangle(p, t.a[i], t.b[i], t.c[i]) - p).norm());
  }
  return d;
}

/// Inside by the parity of ray crossings (Moller-Trumbore), a majority of three directions.
bool InsideObject(const Triangles& t, const Vec3& p) {
  if (!t.box.contains(p)) return false;
  const Vec3 directions[3] = {Vec3(0.5773, 0.5774, 0.5775).normalized(),
                              Vec3(-0.8017, 0.2673, 0.5345).normalized(),
                              Vec3(0.3015, -0.9045, -0.3015).normalized()};
  int inside = 0;
  for (const Vec3& d : directions) {
    int crossings = 0;
    for (std::size_t i = 0; i < t.a.size(); ++i) {
      const Vec3 e1 = t.b[i] - t.a[i], e2 = t.c[i] - t.a[i], h = d.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-18) continue;
      const Vec3 s = p - t.a[i];
      const double u = s.dot(h) / det;
      if (u < 0 || u > 1) continue;
      const Vec3 q = s.cross(e1);
      const double v = d.dot(q) / det;
      if (v < 0 || u + v > 1) continue;
      if (e2.dot(q) / det > 0) ++crossings;
    }
    inside += crossings % 2;
  }
  return inside >= 2;
}

/// ---- the gripper, by its URDF geometry at the grasp's joints

/// Points on a collision geometry's surface, in its link frame: a 7 x 7 grid per box face, 150
/// points on a sphere, about 300 vertices and triangle centroids of a mesh.
std::vector<Vec3> SurfacePoints(const grasp::gripper::LinkGeometry& g) {
  using grasp::gripper::GeometryKind;
  std::vector<Vec3> points;
  if (g.kind == GeometryKind::kBox) {
    const Vec3 h = 0.5 * g.size;
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = -1; side <= 1; side += 2) {
        for (int i = 0; i <= 6; ++i) {
          for (int j = 0; j <= 6; ++j) {
            Vec3 p;
            p(axis) = side * h(axis);
            p((axis + 1) % 3) = h((axis + 1) % 3) * (i / 3.0 - 1.0);
            p((axis + 2) % 3) = h((axis + 2) % 3) * (j / 3.0 - 1.0);
            points.push_back(g.X_LS * p);
          }
        }
      }
    }
  } else if (g.kind == GeometryKind::kSphere) {
    for (int i = 0; i < 150; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / 150, r = std::sqrt(1.0 - z * z), t = 2.399963 * i;
      points.push_back(g.X_LS * (g.size.x() * Vec3(r * std::cos(t), r * std::sin(t), z)));
    }
  } else if (g.kind == GeometryKind::kMesh && g.mesh) {
    const grasp::geometry::TriangleMesh& m = *g.mesh;
    const int vstep = std::max(1, m.num_vertices() / 150),
              fstep = std::max(1, m.num_triangles() / 150);
    for (int v = 0; v < m.num_vertices(); v += vstep)
      points.push_back(g.X_LS * Vec3(m.vertices.row(v).transpose()));
    for (int f = 0; f < m.num_triangles(); f += fstep) {
      Vec3 c = Vec3::Zero();
      for (int k = 0; k < 3; ++k) c += m.vertices.row(m.triangles(f, k)).transpose() / 3.0;
      points.push_back(g.X_LS * c);
    }
  }
  return points;
}

/// Distance from p (in the link frame) to the surface of a link's boxes, spheres and meshes.
double DistanceToLink(const grasp::gripper::Link& link, const Vec3& p_L) {
  using grasp::gripper::GeometryKind;
  double best = std::numeric_limits<double>::infinity();
  for (const grasp::gripper::LinkGeometry& g : link.collisions) {
    const Vec3 p = g.X_LS.inverse() * p_L;
    if (g.kind == GeometryKind::kBox) {
      const Vec3 h = 0.5 * g.size, outside = (p.cwiseAbs() - h).cwiseMax(0.0);
      best = std::min(best, outside.norm() > 0 ? outside.norm() : (h - p.cwiseAbs()).minCoeff());
    } else if (g.kind == GeometryKind::kSphere) {
      best = std::min(best, std::abs(p.norm() - g.size.x()));
    } else if (g.kind == GeometryKind::kMesh && g.mesh) {
      const grasp::geometry::TriangleMesh& m = *g.mesh;
      for (int f = 0; f < m.num_triangles(); ++f) {
        best = std::min(best, (NearestOnTriangle(p, m.vertices.row(m.triangles(f, 0)).transpose(),
                                                 m.vertices.row(m.triangles(f, 1)).transpose(),
                                                 m.vertices.row(m.triangles(f, 2)).transpose()) -
                               p)
                                  .norm());
      }
    }
  }
  return best;
}

Eigen::Isometry3d PoseOf(const json& rows) {
  Eigen::Matrix4d M;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) M(i, j) = rows[i][j].get<double>();
  }
  Eigen::Isometry3d X;
  X.matrix() = M;
  return X;
}

/// Checks the first `count` grasps of a plan document independently of the planner: the
/// links at the grasp's joints (by name) and root pose; no point of their collision surfaces
/// deeper inside the object than the clearance; every contact on the object's surface and
/// within pad_tolerance (pad patch elements: the pad layer's thickness) (+ the touch tolerance)
/// of the surface of the link it names.
void CheckGraspsIndependently(const json& doc, int count) {
  using namespace grasp;
  const gripper::Gripper gripper =
      io::ParseGripperYaml(doc["gripper"]["yaml"].get<std::string>(), "gripper.yaml", "");
  REQUIRE(gripper.kinematic);
  const gripper::KinematicTree& tree = gripper.kinematic->tree();
  const Triangles object = TrianglesOf(doc["object"]["mesh"]["path"].get<std::string>());
  const double clearance = doc["params"]["clearance"].get<double>();
  const double pad_tolerance = doc["params"]["pad_tolerance"].get<double>();
  const double pad_thickness = doc["params"]["pad_thickness"].get<double>();
  const int root = gripper.kinematic->params.root_link;
  for (int i = 0; i < std::min<int>(count, doc["grasps"].size()); ++i) {
    const json& g = doc["grasps"][i];
    INFO("grasp " << i);
    // the joints by name: every non-fixed joint, mimics as their mimic says
    Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.num_joints());
    for (int j = 0; j < tree.num_joints(); ++j) {
      if (tree.joints[j].type == gripper::JointType::kFixed) continue;
      REQUIRE(g["joints"].contains(tree.joints[j].name));
      q(j) = g["joints"][tree.joints[j].name].get<double>();
    }
    for (int j = 0; j < tree.num_joints(); ++j) {
      if (tree.joints[j].mimic) {
        const auto& m = *tree.joints[j].mimic;
        CHECK(
            q(j) ==
            Approx(m.multiplier * q(gripper::JointIndex(tree, m.joint)) + m.offset).margin(1e-12));
      }
    }
    const std::vector<Eigen::Isometry3d> X_RL = gripper::ComputeLinkPoses(tree, q);
    const Eigen::Isometry3d X_OR = PoseOf(g["root_pose"]) * X_RL[root].inverse();
    // no penetration beyond the clearance
    double deepest = 0.0;
    std::string where;
    for (int l = 0; l < tree.num_links(); ++l) {
      for (const gripper::LinkGeometry& geometry : tree.links[l].collisions) {
        for (const Vec3& p_L : SurfacePoints(geometry)) {
          const Vec3 p_O = X_OR * X_RL[l] * p_L;
          if (!InsideObject(object, p_O)) continue;
          const double depth = DistanceToObject(object, p_O);
          if (depth > deepest) {
            deepest = depth;
            where = tree.links[l].name;
          }
        }
      }
    }
    INFO("deepest point inside the object: " << deepest << " m, link " << where);
    CHECK(deepest <= clearance);
    // the contacts: on the object, on their links
    REQUIRE(g["contacts"].size() >= 2);
    std::set<std::string> links;
    for (const json& c : g["contacts"]) {
      const Vec3 p(c["position"][0].get<double>(), c["position"][1].get<double>(),
                   c["position"][2].get<double>());
      CHECK(DistanceToObject(object, p) < kEps);
      REQUIRE(c.contains("link"));
      const int link = gripper::LinkIndex(tree, c["link"].get<std::string>());
      CHECK(gripper.kinematic->is_contact_link[link]);
      const double off = DistanceToLink(tree.links[link], (X_OR * X_RL[link]).inverse() * p);
      INFO("contact on " << c["link"] << ": " << off << " m from the link");
      // a pad patch's elements reach as far behind the touch as the layer compresses
      const double reach =
          c.contains("patch") ? std::max(pad_tolerance, pad_thickness) : pad_tolerance;
      CHECK(off <= reach + 2e-5);
      links.insert(c["link"].get<std::string>());
    }
    // the pre-grasp pose: the standoff back along the approach
    const Eigen::Isometry3d X_OG = PoseOf(g["pose"]["matrix"]),
                            X_OGPre = PoseOf(g["pregrasp_pose"]);
    CHECK_ALL_CLOSE(
        X_OGPre.translation(),
        X_OG.translation() - doc["params"]["standoff"].get<double>() * X_OG.linear().col(2), 1e-12);
    CHECK_ALL_CLOSE(X_OGPre.linear(), X_OG.linear(), 1e-15);
  }
}

/// Plans with `args` into out/NAME and returns the document.
json Plan(const Scratch& scratch, const std::string& name, const std::string& args) {
  const Run run = RunGrasp(scratch, "plan " + args + " --quiet --out " + Quote(scratch.out(name)));
  INFO("args: " << args << "\nstderr: " << run.err);
  REQUIRE(run.code == 0);
  return json::parse(ReadFile(scratch.out(name)));
}

int ForceClosure(const json& doc) {
  int n = 0;
  for (const json& g : doc["grasps"]) n += g["metrics"]["force_closure"].get<bool>() ? 1 : 0;
  return n;
}

/// The fixtures' URDFs and YAMLs in in/.
void WriteFixtures(const Scratch& scratch) {
  scratch.Write("slide_jaw.urdf", grasp::testing::SlideJawUrdf());
  scratch.Write("slide.yaml", grasp::testing::SlideJawYaml());
  scratch.Write("hand.urdf", grasp::testing::HandUrdf());
  scratch.Write("hand.yaml", grasp::testing::HandYaml());
}

std::string Can() { return Quote(grasp::testing::SourceFile("data/can.obj")); }

}  // namespace

TEST_CASE("URDF grippers: a jaw and a hand written here plan on the can, checked independently",
          "[apps][plan][urdf]") {
  Scratch scratch;
  WriteFixtures(scratch);
  for (const char* yaml : {"slide.yaml", "hand.yaml"}) {
    INFO(yaml);
    const json doc = Plan(
        scratch, std::string(yaml) + ".json",
        "--mesh " + Can() + " --gripper " + Quote(scratch.in(yaml)) + " --samples 150 --top 8");
    CHECK(doc["gripper"]["urdf"] ==
          fs::path(scratch.in(yaml)).parent_path().string() + "/" +
              (std::string(yaml) == "slide.yaml" ? "slide_jaw.urdf" : "hand.urdf"));
    REQUIRE(ForceClosure(doc) >= 3);
    for (const json& g : doc["grasps"]) {
      for (const char* key : {"joints", "open_joints", "root_pose", "pregrasp_pose"})
        CHECK(g.contains(key));
    }
    CheckGraspsIndependently(doc, 8);
  }
}

TEST_CASE("URDF grippers: the same seed gives the same grasps for 1 and 2 threads",
          "[apps][plan][urdf]") {
  Scratch scratch;
  WriteFixtures(scratch);
  for (const char* yaml : {"slide.yaml", "hand.yaml"}) {
    INFO(yaml);
    const std::string args =
        "--mesh " + Can() + " --gripper " + Quote(scratch.in(yaml)) + " --samples 80 --seed 4";
    const json one = Plan(scratch, "one.json", args + " --threads 1");
    const json two = Plan(scratch, "two.json", args + " --threads 2");
    CHECK(one["grasps"] == two["grasps"]);
    CHECK(one["stats"]["rejections"] == two["stats"]["rejections"]);
  }
}

TEST_CASE("URDF grippers: grasp eval on a grasp's contacts reproduces its metrics",
          "[apps][plan][urdf]") {
  Scratch scratch;
  WriteFixtures(scratch);
  const std::string options = "--mu 0.4 --gravity 0,0,-0.2";
  const json doc = Plan(scratch, "plan.json",
                        "--mesh " + Can() + " --gripper " + Quote(scratch.in("hand.yaml")) +
                            " --samples 80 --top 4 " + options);
  REQUIRE(!doc["grasps"].empty());
  json contacts;
  for (const json& g : doc["grasps"]) contacts["grasps"].push_back({{"contacts", g["contacts"]}});
  scratch.Write("contacts.json", contacts.dump());
  const Run run = RunGrasp(scratch, "eval --mesh " + Can() + " --contacts " +
                                        Quote(scratch.in("contacts.json")) + " " + options +
                                        " --quiet --json " + Quote(scratch.out("eval.json")));
  INFO("stderr: " << run.err);
  REQUIRE(run.code == 0);
  const json eval = json::parse(ReadFile(scratch.out("eval.json")));
  REQUIRE(eval["results"].size() == doc["grasps"].size());
  for (std::size_t i = 0; i < eval["results"].size(); ++i) {
    for (const auto& [key, value] : doc["grasps"][i]["metrics"].items()) {
      INFO("grasp " << i << " field " << key);
      CHECK(eval["results"][i][key] == value);
    }
  }
}

TEST_CASE("URDF grippers: CSV joints, the database and the report carry the joints",
          "[apps][plan][urdf]") {
  Scratch scratch;
  WriteFixtures(scratch);
  const std::string args = "--gripper " + Quote(scratch.in("slide.yaml")) + " --samples 60 --top 4";
  const json doc = Plan(scratch, "plan.json", "--mesh " + Can() + " " + args);
  REQUIRE(!doc["grasps"].empty());
  // CSV: the scalars and a joints column
  const Run csv = RunGrasp(scratch, "plan --mesh " + Can() + " " + args + " --quiet --out " +
                                        Quote(scratch.out("plan.csv")));
  REQUIRE(csv.code == 0);
  const std::string text = ReadFile(scratch.out("plan.csv"));
  const std::string header = text.substr(0, text.find('\n'));
  CHECK(header.size() > 7);
  CHECK(header.substr(header.size() - 7) == ",joints");
  CHECK(text.find("left_slide=") != std::string::npos);
  CHECK(text.find(";right_slide=") != std::string::npos);
  // the database holds the same grasps, joints and links included
  fs::create_directories(scratch.in("objects"));
  fs::copy_file(grasp::testing::SourceFile("data/can.obj"), scratch.in("objects/can.obj"));
  const std::string db = Quote(scratch.out("grasps.sqlite"));
  REQUIRE(RunGrasp(scratch, "db build --quiet --meshes " + Quote(scratch.in("objects")) + " --db " +
                                db + " " + args)
              .code == 0);
  const Run query = RunGrasp(scratch, "db query --db " + db);
  REQUIRE(query.code == 0);
  const json stored = json::parse(query.out);
  REQUIRE(stored.size() == 1);
  CHECK(stored[0]["grasps"] == doc["grasps"]);
  // the report draws the gripper's geometry
  const Run report = RunGrasp(scratch, "report --quiet --plan " + Quote(scratch.out("plan.json")) +
                                           " --out " + Quote(scratch.out("report")));
  INFO("stderr: " << report.err);
  REQUIRE(report.code == 0);
  const std::string page = ReadFile(scratch.out("report/can.html"));
  CHECK(page.find("\"gripper_drawing\":\"urdf\"") != std::string::npos);
  CHECK(page.find("\"parts\":[[") != std::string::npos);
}

TEST_CASE("URDF grippers: bad input is one line naming the file and the element, exit code 2",
          "[apps][plan][urdf]") {
  Scratch scratch;
  WriteFixtures(scratch);
  const std::string jaw = grasp::testing::SlideJawYaml();
  auto replace = [](std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
  };
  scratch.Write("broken.urdf", "<robot name=\"r\"><link name=\"a\">\n</robot>\n");
  scratch.Write("mesh.urdf",
                replace(grasp::testing::SlideJawUrdf(), "<box size=\"0.06 0.14 0.02\"/>",
                        "<mesh filename=\"meshes/palm.stl\"/>"));
  scratch.Write("ghost.urdf", replace(grasp::testing::SlideJawUrdf(),
                                      "<mimic joint=\"left_slide\"/>", "<mimic joint=\"ghost\"/>"));
  scratch.Write("loop.urdf", replace(grasp::testing::SlideJawUrdf(), "</robot>",
                                     "<joint name=\"extra\" type=\"fixed\"><parent link=\"right\"/>"
                                     "<child link=\"left\"/></joint></robot>"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replace(jaw, "slide_jaw.urdf", "absent.urdf"), "absent.urdf' does not exist"},
      {replace(jaw, "slide_jaw.urdf", "broken.urdf"), "XML error"},
      {replace(jaw, "slide_jaw.urdf", "mesh.urdf"),
       "link 'palm': collision mesh 'meshes/palm.stl': file not found"},
      {replace(jaw, "[left, right]", "[left, nope]"), "contact_links[1] (line 9): no link 'nope'"},
      {replace(jaw, "name: left_slide", "name: nope"), "joints[0].name (line 8): no joint 'nope'"},
      {replace(jaw, "slide_jaw.urdf", "ghost.urdf"),
       "it mimics joint 'ghost', which the tree lacks"},
      {replace(jaw, "slide_jaw.urdf", "loop.urdf"), "loop in the kinematic tree"},
      {replace(jaw, "closed: 0", "closed: -0.01"),
       "joints[0].closed (line 8): -0.01 is outside the limits"},
      {replace(jaw, "open: 0.04", "open: 0"), "cannot open to any width"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string path = scratch.Write("bad.yaml", yaml);
    const Run run = RunGrasp(scratch, "plan --mesh " + Can() + " --gripper " + Quote(path) +
                                          " --out " + Quote(scratch.out("plan.json")));
    INFO("yaml:\n" << yaml);
    grasp::apps::testing::CheckErrorLine(run, "grasp plan: error: ", expected);
    CHECK(run.err.find(path) != std::string::npos);
    CHECK(scratch.OutFiles().empty());
  }
}

TEST_CASE("Robotiq 2F-85 and Franka hand (URDF): force-closure grasps on YCB objects",
          "[apps][plan][urdf][shared]") {
  GRASP_REQUIRE_SHARED(can, "meshes/ycb/005_tomato_soup_can/textured.obj");
  GRASP_REQUIRE_SHARED(box, "meshes/ycb/009_gelatin_box/textured.obj");
  GRASP_REQUIRE_SHARED(urdf, "grippers/robotiq_2f85/robotiq_2f85.urdf");
  Scratch scratch;
  for (const char* gripper :
       {"configs/grippers/robotiq_2f85.yaml", "configs/grippers/franka_hand_urdf.yaml"}) {
    for (const std::string& mesh : {can, box}) {
      INFO(gripper << " on " << mesh);
      const json doc =
          Plan(scratch, "plan.json",
               "--mesh " + Quote(mesh) + " --gripper " +
                   Quote(grasp::testing::SourceFile(gripper)) + " --samples 150 --top 10");
      CHECK(ForceClosure(doc) >= 5);
      CheckGraspsIndependently(doc, 3);
    }
  }
}

TEST_CASE("Allegro hand (URDF): force closure on the shipped can and on YCB objects",
          "[apps][plan][urdf][shared]") {
  GRASP_REQUIRE_SHARED(meat, "meshes/ycb/010_potted_meat_can/textured.obj");
  GRASP_REQUIRE_SHARED(urdf, "grippers/allegro_hand/allegro_hand_right.urdf");
  Scratch scratch;
  const std::string allegro =
      Quote(grasp::testing::SourceFile("configs/grippers/allegro_right.yaml"));
  const json can = Plan(scratch, "can.json",
                        "--mesh " + Can() + " --gripper " + allegro + " --samples 120 --top 10");
  CHECK(ForceClosure(can) >= 5);
  CheckGraspsIndependently(can, 10);
  const json ycb =
      Plan(scratch, "meat.json",
           "--mesh " + Quote(meat) + " --gripper " + allegro + " --samples 120 --top 5");
  CHECK(ForceClosure(ycb) >= 1);
  CheckGraspsIndependently(ycb, 2);
  // four fingers, contacts from at least three of them
  for (const json& g : can["grasps"]) {
    std::set<char> fingers;
    for (const json& c : g["contacts"]) {
      const std::string link = c["link"];  // link_J.0 or link_J.0_tip: finger J / 4
      fingers.insert(static_cast<char>('0' + std::stoi(link.substr(5)) / 4));
    }
    CHECK(fingers.size() >= 3);
  }
}
