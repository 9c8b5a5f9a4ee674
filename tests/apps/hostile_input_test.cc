// Regression cases of hostile and surprising input, end to end: each once crashed, hung, lost
// data or gave a wrong result with exit code 0 (issue 13). Every one must now be a clear one-line
// error with exit code 2 and nothing written, or a correct result with a warning.

#include <sys/stat.h>
#include <sys/types.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli_test.h"
#include "geometry/shapes.h"
#include "io/urdf_fixtures.h"
#include "test_common.h"

namespace {

std::string Source(const std::string& path) { return Quote(grasp::testing::SourceFile(path)); }

/// An OBJ file of `mesh`, vertices scaled by `scale`, triangles reversed when `inside_out`.
std::string Obj(const grasp::geometry::TriangleMesh& mesh, double scale = 1.0,
                bool inside_out = false) {
  std::ostringstream obj;
  obj.precision(17);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    obj << "v " << scale * mesh.vertices(v, 0) << " " << scale * mesh.vertices(v, 1) << " "
        << scale * mesh.vertices(v, 2) << "\n";
  }
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const int a = mesh.triangles(f, 0) + 1, b = mesh.triangles(f, 1) + 1,
              c = mesh.triangles(f, 2) + 1;
    obj << "f " << a << " " << (inside_out ? c : b) << " " << (inside_out ? b : c) << "\n";
  }
  return obj.str();
}

/// A dyadic box (62.5 x 46.875 x 93.75 mm): millimetre coordinates divide back exactly.
grasp::geometry::TriangleMesh DyadicBox() {
  return grasp::geometry::MakeBox(Eigen::Vector3d(0.0625, 0.046875, 0.09375));
}

/// `grasp ARGS` is refused: one line naming `expected`, exit code 2, nothing in out/.
void CheckRefused(const Scratch& scratch, const std::string& command, const std::string& args,
                  const std::string& expected) {
  const Run run = RunGrasp(scratch, command + " " + args);
  INFO("args: " << args);
  CheckErrorLine(run, "grasp " + command.substr(0, command.find(' ')), expected);
  CHECK(scratch.OutFiles().empty());
}

}  // namespace

TEST_CASE("hostile: direction sets too fine to build are refused before any work",
          "[apps][hostile]") {
  Scratch scratch;
  const std::string box = "--mesh " + Source("data/box_2x2x5.obj") + " --contacts " +
                          Source("data/box_4contacts.json") + " --json " +
                          Quote(scratch.out("r.json"));
  // grid:0.0001 crashed (SIGSEGV), grid:1e-300 divided by zero (SIGFPE), grid:0.1 took 4.3 GB
  CheckRefused(scratch, "eval", box + " --directions grid:0.0001", "more than 700000");
  CheckRefused(scratch, "eval", box + " --directions grid:1e-300", "dividing 180");
  CheckRefused(scratch, "eval", box + " --directions grid:0.1", "more than 700000");
  CheckRefused(scratch, "plan", "--mesh " + Source("data/can.obj") + " --directions grid:0.05",
               "more than 700000");
  const std::string config = scratch.Write("fine.yaml", "directions: grid:0.0001\n");
  CheckRefused(scratch, "plan", "--mesh " + Source("data/can.obj") + " --config " + Quote(config),
               "fine.yaml");
}

TEST_CASE("hostile: absurd sizes, counts and values are refused", "[apps][hostile]") {
  Scratch scratch;
  const std::string can =
      "--mesh " + Source("data/can.obj") + " --out " + Quote(scratch.out("plan.json"));
  // a 1e20 span aborted inside Embree
  const std::string span = scratch.Write("span.yaml",
                                         "name: huge\ntype: multi_finger\n"
                                         "fingers: {count: 3, span: 1e20}\n");
  CheckRefused(scratch, "plan", can + " --gripper " + Quote(span), "outside 1 mm .. 1 m");
  const std::string span_m = scratch.Write("span_m.yaml",
                                           "name: huge\ntype: multi_finger\nunits: m\n"
                                           "fingers: {count: 3, span: 1e20}\n");
  CheckRefused(scratch, "plan", can + " --gripper " + Quote(span_m), "at most 10 m");
  const std::string pad =
      scratch.Write("pad.yaml", "name: wide\ntype: parallel_jaw\npad_width: 1e20\n");
  CheckRefused(scratch, "plan", can + " --gripper " + Quote(pad), "pad_width");
  CheckRefused(scratch, "plan", can + " --threads 10000", "--threads 10000: must be between 0");
  CheckRefused(scratch, "plan", can + " --mu 1e308", "--mu 1e+308: must be a finite number");
  CheckRefused(scratch, "plan", can + " --seed -1", "--seed '-1': expected an integer >= 0");
  CheckRefused(scratch, "plan", can + " --samples 10000000", "candidates");
  const std::string seed = scratch.Write("seed.yaml", "seed: -1\n");
  CheckRefused(scratch, "plan", can + " --config " + Quote(seed), "seed");
  const std::string twice = scratch.Write("twice.yaml", "samples: 10\nsamples: 20\n");
  CheckRefused(scratch, "plan", can + " --config " + Quote(twice), "key repeated");
}

TEST_CASE("hostile: command-line mistakes are one line with a suggestion", "[apps][hostile]") {
  Scratch scratch;
  const std::string can = "--mesh " + Source("data/can.obj");
  CheckRefused(scratch, "plan", can + " --threads 2 --threads 2",
               "--threads is given more than once");
  CheckRefused(scratch, "plan", can + " --sampels 10", "did you mean '--samples'?");
  CheckRefused(scratch, "db", "stat --db x", "did you mean 'stats'?");
  const Run run = RunGrasp(scratch, "'pl\nan'");
  CheckErrorLine(run, "grasp: error: ", "unknown command 'pl an'");
}

TEST_CASE("hostile: special files are refused instead of read forever", "[apps][hostile]") {
  Scratch scratch;
  const std::string fifo = scratch.in("fifo");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const std::string out = " --json " + Quote(scratch.out("r.json"));
  CheckRefused(scratch, "eval",
               "--mesh " + Quote(fifo) + " --contacts " + Source("data/box_4contacts.json") + out,
               "not a regular file");
  CheckRefused(scratch, "eval",
               "--mesh " + Source("data/box_2x2x5.obj") + " --contacts " + Quote(fifo) + out,
               "not a regular file");
  CheckRefused(scratch, "eval",
               "--mesh " + Source("data/box_2x2x5.obj") + " --contacts /dev/zero" + out,
               "not a regular file");
  CheckRefused(scratch, "plan",
               "--mesh " + Source("data/can.obj") + " --gripper " + Quote(fifo) + " --out " +
                   Quote(scratch.out("p.json")),
               "not a regular file");
  CheckRefused(scratch, "plan",
               "--mesh " + Source("data/can.obj") + " --config /dev/zero --out " +
                   Quote(scratch.out("p.json")),
               "not a regular file");
  // a FIFO as the database blocked SQLite's first read forever
  const std::string fifo_db = "database '" + fifo + "': is not a regular file";
  CheckRefused(scratch, "db query", "--db " + Quote(fifo), fifo_db);
  CheckRefused(scratch, "db build",
               "--meshes " + Source("data/can.obj") + " --samples 10 --db " + Quote(fifo), fifo_db);
  // an empty --db was an internal error (std::filesystem's)
  CheckRefused(scratch, "db build", "--meshes " + Source("data/can.obj") + " --db ''",
               "--db '': an empty path (give the database file)");
}

TEST_CASE("hostile: a polygon of 100,000 corners and a grasp of 1,000 contacts are refused",
          "[apps][hostile]") {
  Scratch scratch;
  // one OBJ face of 100,000 corners took over 600 s in assimp's triangulation
  std::ostringstream obj;
  constexpr int kCorners = 100000;
  for (int i = 0; i < kCorners; ++i) {
    obj << "v " << std::cos(2 * M_PI * i / kCorners) << " " << std::sin(2 * M_PI * i / kCorners)
        << " 0\n";
  }
  obj << "f";
  for (int i = 1; i <= kCorners; ++i) obj << " " << i;
  obj << "\n";
  const std::string polygon = scratch.Write("polygon.obj", obj.str());
  CheckRefused(scratch, "eval",
               "--mesh " + Quote(polygon) + " --contacts " + Source("data/box_4contacts.json") +
                   " --json " + Quote(scratch.out("r.json")),
               "100000 corners");
  // 1,000 contacts took over 60 s
  json contacts;
  for (int i = 0; i < 1000; ++i) {
    const double t = 2 * M_PI * i / 1000;
    contacts["contacts"].push_back({{"position", {std::cos(t), std::sin(t), 0.0}},
                                    {"normal", {-std::cos(t), -std::sin(t), 0.0}}});
  }
  const std::string many = scratch.Write("many.json", contacts.dump());
  CheckRefused(scratch, "eval",
               "--mesh " + Source("data/box_2x2x5.obj") + " --contacts " + Quote(many) +
                   " --json " + Quote(scratch.out("r.json")),
               "at most 1024 friction-cone edges");
}

TEST_CASE("hostile: an output that is an input is refused, the input left alone",
          "[apps][hostile]") {
  Scratch scratch;
  const std::string mesh =
      scratch.Write("box.obj", ReadFile(grasp::testing::SourceFile("data/box_2x2x5.obj")));
  const std::string before = ReadFile(mesh);
  const Run eval =
      RunGrasp(scratch, "eval --mesh " + Quote(mesh) + " --contacts " +
                            Source("data/box_4contacts.json") + " --json " + Quote(mesh));
  CheckErrorLine(eval, "grasp eval: error: ", "is also an input (--mesh)");
  CHECK(ReadFile(mesh) == before);
  const Run plan =
      RunGrasp(scratch, "plan --mesh " + Quote(mesh) + " --out " + Quote(scratch.in("./box.obj")));
  CHECK(plan.code == 2);
  CHECK(ReadFile(mesh) == before);
}

TEST_CASE("hostile: contacts far off the surface or facing out are warned about",
          "[apps][hostile]") {
  Scratch scratch;
  // the paper's box contacts, 1000 times too far out
  json contacts = json::parse(ReadFile(grasp::testing::SourceFile("data/box_4contacts.json")));
  for (json& c : contacts["contacts"]) {
    for (json& x : c["position"]) x = 1000.0 * x.get<double>();
  }
  const std::string far = scratch.Write("far.json", contacts.dump());
  const std::string box = "--mesh " + Source("data/box_2x2x5.obj");
  const Run warned = RunGrasp(scratch, "eval " + box + " --contacts " + Quote(far) + " --json " +
                                           Quote(scratch.out("r.json")));
  CHECK(warned.code == 0);
  CHECK(warned.err.find("grasp eval: warning: contact 0 is") != std::string::npos);
  CHECK(warned.err.find("are the contacts in the mesh's units?") != std::string::npos);
  fs::remove(scratch.out("r.json"));
  CheckRefused(
      scratch, "eval",
      box + " --contacts " + Quote(far) + " --strict --json " + Quote(scratch.out("r.json")),
      "(--strict)");
  // a normal pointing out of the object
  json out = json::parse(ReadFile(grasp::testing::SourceFile("data/box_4contacts.json")));
  for (json& x : out["contacts"][2]["normal"]) x = -x.get<double>();
  const Run outward = RunGrasp(scratch, "eval " + box + " --contacts " +
                                            Quote(scratch.Write("out.json", out.dump())) +
                                            " --json " + Quote(scratch.out("r.json")));
  CHECK(outward.code == 0);
  CHECK(outward.err.find("contact 2's normal points out of the object") != std::string::npos);
}

TEST_CASE("hostile: normals of any finite length, not just unit ones, give the same result",
          "[apps][hostile]") {
  Scratch scratch;
  json contacts = json::parse(ReadFile(grasp::testing::SourceFile("data/box_4contacts.json")));
  const std::string box = "--mesh " + Source("data/box_2x2x5.obj") + " --quiet";
  const Run unit = RunGrasp(
      scratch, "eval " + box + " --contacts " + Quote(scratch.Write("unit.json", contacts.dump())));
  REQUIRE(unit.code == 0);
  for (double scale : {1e-200, 1e300}) {
    json scaled = contacts;
    for (json& c : scaled["contacts"]) {
      for (json& x : c["normal"]) x = scale * x.get<double>();
    }
    const Run run = RunGrasp(scratch, "eval " + box + " --contacts " +
                                          Quote(scratch.Write("scaled.json", scaled.dump())));
    INFO("scale " << scale << ": " << run.err);
    REQUIRE(run.code == 0);
    const json a = json::parse(unit.out), b = json::parse(run.out);
    CHECK(b["status"] == "ok");
    CHECK(b["min_radius_exact"] == a["min_radius_exact"]);
    CHECK(b["num_hyperplanes"] == a["num_hyperplanes"]);
  }
}

TEST_CASE("hostile: inside-out meshes are turned outward and plan like the originals",
          "[apps][hostile]") {
  Scratch scratch;
  const grasp::geometry::TriangleMesh can = grasp::geometry::MakeCylinder(0.03, 0.1, 32);
  const std::string normal = scratch.Write("can.obj", Obj(can));
  const std::string flipped = scratch.Write("can_inside_out.obj", Obj(can, 1.0, true));
  const std::string args = " --samples 80 --top 5 --seed 1 --threads 1";
  const Run a = RunGrasp(scratch, "plan --mesh " + Quote(normal) + args);
  const Run b = RunGrasp(scratch, "plan --mesh " + Quote(flipped) + args);
  INFO(b.err);
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(b.err.find("inward-facing triangles flipped") != std::string::npos);
  const json pa = json::parse(a.out), pb = json::parse(b.out);
  REQUIRE(pb["grasps"].size() == pa["grasps"].size());
  CHECK(!pb["grasps"].empty());
  CHECK(pb["object"]["mesh"]["inverted_components"] == 1);
  for (std::size_t i = 0; i < pa["grasps"].size(); ++i) {
    CHECK(pb["grasps"][i]["pose"] == pa["grasps"][i]["pose"]);
    CHECK(pb["grasps"][i]["score"] == pa["grasps"][i]["score"]);
  }
}

TEST_CASE("hostile: a millimetre mesh is refused without --units, and plans in meters with it",
          "[apps][hostile]") {
  Scratch scratch;
  const std::string m = scratch.Write("box_m.obj", Obj(DyadicBox()));
  const std::string mm = scratch.Write("box_mm.obj", Obj(DyadicBox(), 1000.0));
  CheckRefused(scratch, "plan", "--mesh " + Quote(mm) + " --out " + Quote(scratch.out("p.json")),
               "--units mm");
  const std::string args = " --samples 80 --top 5 --seed 2 --threads 2";
  const Run meters = RunGrasp(scratch, "plan --mesh " + Quote(m) + args);
  const Run millimetres = RunGrasp(scratch, "plan --mesh " + Quote(mm) + " --units mm" + args);
  INFO(millimetres.err);
  REQUIRE(meters.code == 0);
  REQUIRE(millimetres.code == 0);
  const json a = json::parse(meters.out), b = json::parse(millimetres.out);
  CHECK(b["object"]["mesh"]["units"] == "mm");
  CHECK(b["params"]["units"] == "mm");
  REQUIRE(!a["grasps"].empty());
  CHECK(b["grasps"] == a["grasps"]);
}

TEST_CASE("hostile: CSV cells that a spreadsheet would run are kept as text", "[apps][hostile]") {
  Scratch scratch;
  fs::create_directories(scratch.in("objects"));
  std::ofstream(scratch.in("objects/=cmd.obj"))
      << Obj(grasp::geometry::MakeCylinder(0.03, 0.1, 24));
  const std::string db = Quote(scratch.out("g.sqlite"));
  const Run build = RunGrasp(scratch, "db build --quiet --samples 60 --top 3 --meshes " +
                                          Quote(scratch.in("objects")) + " --db " + db);
  REQUIRE(build.code == 0);
  const Run csv = RunGrasp(scratch, "db query --format csv --db " + db);
  REQUIRE(csv.code == 0);
  CHECK(csv.out.find("\n'=cmd,") != std::string::npos);
  CHECK(csv.out.find("\n=cmd,") == std::string::npos);
  const Run nan = RunGrasp(scratch, "db query --min-score nan --db " + db);
  CheckErrorLine(nan, "grasp db query: error: ", "--min-score nan: must be a finite number");
}

namespace {

/// A gripper YAML of the slide jaw whose URDF is `urdf` (in in/).
std::string SlideYaml(const Scratch& scratch, const std::string& name, const std::string& urdf) {
  return scratch.Write(name, grasp::testing::SlideJawYaml(urdf));
}

}  // namespace

TEST_CASE("hostile: URDFs nested 50,000 deep, numbers near 1e20, FIFOs are one line (issue 25)",
          "[apps][hostile]") {
  Scratch scratch;
  const std::string jaw = grasp::testing::SlideJawUrdf();
  auto replaced = [&jaw](const std::string& from, const std::string& to) {
    std::string text = jaw;
    return text.replace(text.find(from), from.size(), to);
  };
  // 50,000 nested elements: SIGSEGV in gripper check and plan --gripper
  std::string nest;
  for (int i = 0; i < 50000; ++i) nest += "<g>";
  for (int i = 0; i < 50000; ++i) nest += "</g>";
  scratch.Write("deep.urdf", replaced("</robot>", nest + "</robot>"));
  // 1e20 aborted in Embree (plan) and passed gripper check with a warning
  scratch.Write("far.urdf",
                replaced("<origin xyz=\"0 0 0.01\"/>", "<origin xyz=\"1e20 0 0.0584\"/>"));
  scratch.Write("mimic.urdf", replaced("<mimic joint=\"left_slide\"/>",
                                       "<mimic joint=\"left_slide\" multiplier=\"1e40\"/>"));
  const std::string fifo = scratch.in("fifo.urdf");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const std::string can =
      "--mesh " + Source("data/can.obj") + " --out " + Quote(scratch.out("plan.json"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"deep.urdf", "XML elements nest deeper than 100 levels"},
      {"far.urdf", "its origin 1e+20 0 0.0584 is too far (at most 1000 m in magnitude)"},
      {"mimic.urdf", "its mimic multiplier 1e+40 or offset 0 is too large"},
      {"fifo.urdf", "is not a regular file"},
  };
  for (const auto& [urdf, expected] : cases) {
    const std::string yaml = SlideYaml(scratch, urdf + ".yaml", urdf);
    CheckRefused(scratch, "gripper check", Quote(yaml), expected);
    CheckRefused(scratch, "plan", can + " --gripper " + Quote(yaml), expected);
  }
}

TEST_CASE("hostile: YAML alias bombs in configs and gripper files are refused (issue 25)",
          "[apps][hostile]") {
  Scratch scratch;
  // 10^8 nodes in some 400 bytes: std::bad_alloc, or all of the machine's memory
  std::string bomb = "a0: &a0 [x]\n";
  for (int i = 1; i <= 8; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(i - 1);
    bomb += "]\n";
  }
  const std::string config = scratch.Write("bomb.yaml", bomb);
  const std::string gripper = scratch.Write("bomb_gripper.yaml", "name: b\n" + bomb);
  const std::string can =
      "--mesh " + Source("data/can.obj") + " --out " + Quote(scratch.out("plan.json"));
  CheckRefused(scratch, "plan", can + " --config " + Quote(config), "more than 100000 YAML nodes");
  CheckRefused(scratch, "plan", can + " --gripper " + Quote(gripper),
               "more than 100000 YAML nodes");
  CheckRefused(scratch, "gripper check", Quote(gripper), "more than 100000 YAML nodes");
}

TEST_CASE("hostile: an --out nobody may write is refused before the work (issue 25, item 9)",
          "[apps][hostile]") {
  Scratch scratch;
  // /proc takes no new files, even from root; validate simulated for 5.5 s before failing
  const Run plan = RunGrasp(scratch, "plan --mesh " + Source("data/can.obj") +
                                         " --samples 40 --top 1 --threads 1 --quiet --out " +
                                         Quote(scratch.in("plan.json")));
  REQUIRE(plan.code == 0);
  CheckRefused(scratch, "plan", "--mesh " + Source("data/can.obj") + " --out /proc/plan.json",
               "--out '/proc/plan.json': cannot write in directory '/proc'");
  CheckRefused(scratch, "validate",
               "--plan " + Quote(scratch.in("plan.json")) + " --out /proc/v.json",
               "--out '/proc/v.json': cannot write in directory '/proc'");
}

TEST_CASE("hostile: a palm mesh 100 times too large encloses the object and collides "
          "(issue 25, item 6)",
          "[apps][hostile]") {
  Scratch scratch;
  // a palm mesh in centimetres (a 0.4 cm cube), with its scale, then without it: a 0.4 m cube
  // (inside the 10 m bound on gripper sizes)
  const grasp::geometry::TriangleMesh palm =
      grasp::geometry::MakeBox(Eigen::Vector3d(0.4, 0.4, 0.4));
  scratch.Write("palm.obj", Obj(palm));
  const auto gripper = [&](double scale) {
    std::ostringstream yaml;
    yaml << "name: scaled\ntype: parallel_jaw\nmeshes:\n  - part: palm\n    file: palm.obj\n"
         << "    scale: " << scale << "\n    xyz: [0, 0, -0.06]\n";
    return scratch.Write("scaled_" + std::to_string(static_cast<int>(100 * scale)) + ".yaml",
                         yaml.str());
  };
  const auto collision_free = [&](double scale) {
    const Run run = RunGrasp(scratch, "plan --mesh " + Source("data/can.obj") + " --gripper " +
                                          Quote(gripper(scale)) +
                                          " --samples 100 --top 5 --threads 1 --quiet");
    INFO("stderr: " << run.err);
    REQUIRE(run.code == 0);
    return json::parse(run.out)["stats"]["collision_free"].get<int>();
  };
  // a small palm behind the fingers leaves grasps free; one around the can leaves none (its
  // surface crosses no triangle of the can: it is the solid that collides)
  CHECK(collision_free(0.01) > 20);
  CHECK(collision_free(1.0) == 0);
}
