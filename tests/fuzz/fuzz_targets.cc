#include "fuzz/fuzz_targets.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "database/grasp_database.h"
#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "io/contacts_file.h"
#include "io/document_reader.h"
#include "io/gripper_yaml.h"
#include "io/input_error.h"
#include "io/json.h"
#include "io/masses_file.h"
#include "io/object_loader.h"
#include "io/plan_checks.h"
#include "io/plan_config.h"
#include "io/plan_document.h"
#include "io/urdf.h"
#include "validate/validate.h"

namespace grasp::fuzz {
namespace {

namespace fs = std::filesystem;

/// A private scratch directory of this process (created once, empty of meshes).
const fs::path& ScratchDirectory() {
  static const fs::path directory = [] {
    const fs::path dir = fs::temp_directory_path() / ("grasp_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
  }();
  return directory;
}

/// Writes the bytes to the scratch file `name` and returns its path.
std::string WriteScratch(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const fs::path path = ScratchDirectory() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

/// Runs `f`; the project's errors for bad input are fine, anything else aborts.
template <typename F>
void Expect(const char* target, F&& f) {
  try {
    f();
  } catch (const io::InputError&) {
  } catch (const geometry::MeshError&) {
  } catch (const std::invalid_argument&) {
  } catch (const database::DatabaseError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: unexpected exception: %s\n", target, e.what());
    std::abort();
  }
}

}  // namespace

void FuzzMesh(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  const std::string path = WriteScratch(data, size, "mesh." + extension);
  Expect("mesh", [&] { io::LoadObject(path); });
}

void FuzzContacts(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Expect("contacts", [&] { io::ParseContacts(text, "fuzz.json"); });
}

void FuzzGripperYaml(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Expect("gripper_yaml",
         [&] { io::ParseGripperYaml(text, "fuzz.yaml", ScratchDirectory().string()); });
}

void FuzzUrdf(const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteScratch(data, size, "gripper.urdf");
  Expect("urdf", [&] { io::ReadUrdf(path); });
}

void FuzzPlanConfig(const std::uint8_t* data, std::size_t size) {
  const std::string path = WriteScratch(data, size, "config.yaml");
  Expect("plan_config", [&] {
    io::PlanSetup setup;
    io::ReadPlanConfig(path, &setup);
  });
}

void FuzzPlanDocument(const std::uint8_t* data, std::size_t size) {
  // as `grasp validate` reads a plan: its params, its gripper, then each grasp against that
  // gripper, checked and turned into a simulation of a box (the trials themselves are not run)
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const geometry::TriangleMesh box = geometry::MakeBox(Eigen::Vector3d(0.05, 0.05, 0.1));
  Expect("plan_document", [&] {
    const std::string where = "plan 'fuzz.json'";
    const io::Json doc = io::ParseJson(text, where);
    const io::DocumentNode top(doc, where);
    if (const auto params = top.Find("params")) {
      io::PlanSetupFromJson(params->json(), where + ": params");
    }
    std::optional<gripper::Gripper> hand;
    if (const auto gripper = top.Find("gripper")) {
      if (const auto yaml = gripper->Find("yaml")) {
        hand = io::ParseGripperYaml(yaml->String(), where + ": gripper.yaml", "");
      }
    }
    if (const auto grasps = top.Find("grasps")) {
      for (std::size_t i = 0; i < grasps->Size(); ++i) {
        const int rank = static_cast<int>(i);
        if (!hand) {
          io::PlannedGraspFromJson(grasps->At(i), rank);
          continue;
        }
        const planner::PlannedGrasp g = io::PlannedGraspFromJson(grasps->At(i), rank, &*hand);
        io::CheckPlannedGrasp(g, *hand, where + ": grasps[" + std::to_string(i) + "]");
        validate::SimGraspFromPlanned(g, box);
      }
    }
  });
}

void FuzzMasses(const std::uint8_t* data, std::size_t size) {
  // as `db build --masses` and `validate --masses` read it, then looked up as they look up
  const std::string path = WriteScratch(data, size, "masses.csv");
  Expect("masses", [&] {
    const io::MassTable table = io::ReadMassesFile(path);
    for (const auto& [name, kg] : table.masses) table.Find(name, "objects/" + name + "/x.obj");
    table.Find("absent", "objects/textured.obj");
  });
}

bool RunTarget(const std::string& target, const std::uint8_t* data, std::size_t size) {
  if (target.rfind("mesh_", 0) == 0) {
    FuzzMesh(data, size, target.substr(5));
  } else if (target == "contacts") {
    FuzzContacts(data, size);
  } else if (target == "gripper_yaml") {
    FuzzGripperYaml(data, size);
  } else if (target == "urdf") {
    FuzzUrdf(data, size);
  } else if (target == "plan_config") {
    FuzzPlanConfig(data, size);
  } else if (target == "plan_document") {
    FuzzPlanDocument(data, size);
  } else if (target == "masses") {
    FuzzMasses(data, size);
  } else {
    return false;
  }
  return true;
}

}  // namespace grasp::fuzz
