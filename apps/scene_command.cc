#include "apps/scene_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include "apps/command_runner.h"
#include "io/input_error.h"
#include "io/mesh_list.h"
#include "io/object_loader.h"
#include "io/scene_file.h"
#include "io/staged_outputs.h"
#include "io/text_values.h"
#include "validate/tabletop.h"

namespace grasp::apps {
namespace {

namespace fs = std::filesystem;

/// A file name made of an object's name: '/' and other characters than letters, digits, '-',
/// '_' and '.' become '_'.
std::string FileStem(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    if (!keep) c = '_';
  }
  return out;
}

void Generate(SceneCommandOptions& o, std::vector<std::string>* warnings) {
  validate::TabletopParams params;
  o.tabletop.Apply(&params);
  ValidateFields(params);
  if (params.min_objects > params.max_objects) {
    throw io::InputError("--min-objects " + std::to_string(params.min_objects) +
                         " is more than --max-objects " + std::to_string(params.max_objects));
  }
  io::LengthUnit units = io::LengthUnit::kAuto;
  io::ParseText(o.units, "--units", FieldInfo("units", ""), &units);
  if (o.out.empty()) throw io::InputError("--out '': give the folder for the scene files");
  std::error_code error;
  if (fs::exists(o.out, error) && !fs::is_directory(o.out, error)) {
    throw io::InputError("--out '" + o.out + "': not a directory");
  }

  // the objects, in meters
  const std::vector<io::MeshEntry> entries =
      io::ListMeshes(o.objects, io::ParseExtensions(o.ext, "--ext"), "--objects");
  std::vector<io::LoadedObject> objects;
  for (const io::MeshEntry& entry : entries) {
    io::ObjectLoadParams load;
    load.meters = true;
    load.units = units;
    try {
      objects.push_back(io::LoadObject(entry.path, load));
    } catch (const std::exception& e) {
      throw io::InputError("--objects: '" + entry.path + "': " + e.what());
    }
    if (!objects.back().model.closed()) {
      warnings->push_back(entry.name + ": not a closed mesh: it falls and collides as its convex "
                                       "hull");
    }
  }
  std::vector<const geometry::TriangleMesh*> meshes;
  for (const io::LoadedObject& object : objects) meshes.push_back(&object.model.mesh);
  std::vector<validate::TabletopArrangement> arrangements;
  try {
    arrangements = validate::GenerateTabletops(meshes, params);
  } catch (const std::invalid_argument& e) {
    throw io::InputError(e.what());
  }

  // a scene file per object of each arrangement, the others its obstacles, all written or none
  io::StagedOutputs outputs;
  fs::create_directories(o.out, error);
  if (error) throw io::InputError("--out '" + o.out + "': " + error.message());
  int files = 0;
  const std::optional<io::LengthUnit> file_units =
      units == io::LengthUnit::kAuto ? std::nullopt : std::optional<io::LengthUnit>(units);
  for (std::size_t k = 0; k < arrangements.size(); ++k) {
    const validate::TabletopArrangement& a = arrangements[k];
    for (std::size_t t = 0; t < a.objects.size(); ++t) {
      io::SceneFile scene;
      scene.object_mesh = entries[a.objects[t]].path;
      scene.object_units = file_units;
      scene.X_WO = a.X_WO[t];
      for (std::size_t i = 0; i < a.objects.size(); ++i) {
        if (i == t) continue;
        io::SceneObstacle obstacle;
        obstacle.kind = io::SceneObstacle::Kind::kMesh;
        obstacle.mesh = entries[a.objects[i]].path;
        obstacle.units = units == io::LengthUnit::kAuto ? io::LengthUnit::kMeters : units;
        obstacle.X_WB = a.X_WO[i];
        scene.obstacles.push_back(obstacle);
      }
      scene.support_W = Eigen::Vector4d(0.0, 0.0, 1.0, 0.0);
      char prefix[32];
      std::snprintf(prefix, sizeof(prefix), "scene_%04zu_", k);
      const std::string name = prefix + FileStem(entries[a.objects[t]].name);
      const std::string comment = "grasp scene generate --seed " + std::to_string(params.seed) +
                                  ": arrangement " + std::to_string(k) + ", target " +
                                  entries[a.objects[t]].name;
      outputs.Stage((fs::path(o.out) / (name + ".yaml")).string(),
                    io::SceneToYaml(scene, o.out, comment));
      ++files;
    }
  }
  outputs.Commit();
  if (!o.quiet) {
    std::cout << "wrote " << files << " scene files (" << arrangements.size()
              << " arrangements of " << objects.size() << " objects) to " << o.out << std::endl;
  }
}

}  // namespace

CLI::App* AddSceneCommand(CLI::App& app, SceneCommandOptions* o) {
  CLI::App* scene = app.add_subcommand("scene", "Scenes: generate tabletop arrangements.");
  scene->require_subcommand(1);
  CLI::App* generate = scene->add_subcommand(
      "generate",
      "Drop random sets of objects onto a table in MuJoCo until they rest, and write one scene "
      "file per object of each arrangement (the others its obstacles, the table its support).");
  generate
      ->add_option("--objects", o->objects,
                   "A directory searched recursively for meshes by --ext, or a list file with "
                   "one mesh path per line (as 'grasp db build --meshes').")
      ->type_name("DIR|LIST")
      ->required();
  generate->add_option("--ext", o->ext, "Mesh extensions searched in a directory.")
      ->type_name("LIST")
      ->capture_default_str();
  generate
      ->add_option("--units", o->units,
                   "Length unit of the mesh files: auto (meters), m, cm or mm; written into the "
                   "scene files.")
      ->type_name("auto|m|cm|mm")
      ->capture_default_str();
  generate
      ->add_option("--out", o->out,
                   "The folder the scene files go to (created if missing): "
                   "scene_KKKK_OBJECT.yaml per arrangement K and object, mesh paths relative to "
                   "it.")
      ->type_name("DIR")
      ->required();
  o->tabletop.Add(generate, validate::TabletopParams{});
  generate->add_flag("--quiet", o->quiet, "No summary line.");
  generate->footer(
      "The same --seed and objects give the same files on every machine. Objects fall from "
      "above the --area square at random orientations (condim 6: rolling ones stop) until every "
      "one moves slower than 0.5 mm/s and 0.01 rad/s for 0.25 s; a drop that does not rest in "
      "10 s is tried again, 5 times at most. The files are written only when every arrangement "
      "succeeded.\n"
      "Exit codes: 0 success, 2 bad input (no objects, a mesh that does not load or has no "
      "volume, --min-objects over --max-objects, an arrangement that never rests), 1 internal "
      "error.\n"
      "Example: grasp scene generate --objects ../shared/meshes/ycb --ext obj --count 20 "
      "--seed 1 --out scenes");
  return generate;
}

int RunSceneGenerate(SceneCommandOptions& options) {
  return RunCommand("grasp scene generate", options.quiet,
                    [&](std::vector<std::string>* warnings) { Generate(options, warnings); });
}

}  // namespace grasp::apps
