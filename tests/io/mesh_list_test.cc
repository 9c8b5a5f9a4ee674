#include "io/mesh_list.h"

#include <sys/stat.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "apps/cli_runner.h"
#include "io/input_error.h"

namespace grasp::io {
namespace {

namespace fs = std::filesystem;
using apps::testing::Scratch;

std::vector<std::string> Names(const std::vector<MeshEntry>& entries) {
  std::vector<std::string> out;
  for (const MeshEntry& e : entries) out.push_back(e.name);
  return out;
}

TEST_CASE("a directory is searched recursively by extension, sorted") {
  Scratch scratch;
  fs::create_directories(scratch.in("meshes/b/deep"));
  for (const char* name : {"meshes/z.obj", "meshes/a.STL", "meshes/b/deep/c.obj",
                           "meshes/b/readme.txt", "meshes/b/part.ply"}) {
    std::ofstream(scratch.in(name)) << "x";
  }
  const std::vector<MeshEntry> all =
      ListMeshes(scratch.in("meshes"), {"obj", "stl", "ply"}, "--meshes");
  CHECK(Names(all) == std::vector<std::string>{"a", "b/deep/c", "b/part", "z"});
  for (const MeshEntry& e : all) CHECK(fs::path(e.path).is_absolute());
  CHECK(fs::path(all[0].path).filename() == "a.STL");
  CHECK(Names(ListMeshes(scratch.in("meshes"), {"obj"}, "--meshes")) ==
        std::vector<std::string>{"b/deep/c", "z"});
  CHECK_THROWS_WITH(ListMeshes(scratch.in("meshes"), {"off"}, "--meshes"),
                    Catch::Contains("no mesh file found") && Catch::Contains(".off"));
}

TEST_CASE("a list file names meshes relative to itself, with comments") {
  Scratch scratch;
  fs::create_directories(scratch.in("lists"));
  fs::create_directories(scratch.root("elsewhere/mug"));
  std::ofstream(scratch.in("lists/box.obj")) << "x";
  std::ofstream(scratch.root("elsewhere/mug/textured.obj")) << "x";
  std::ofstream(scratch.in("lists/list.txt")) << "# objects\n\n  box.obj  \n"
                                              << scratch.root("elsewhere/mug/textured.obj") << "\n";
  const std::vector<MeshEntry> listed =
      ListMeshes(scratch.in("lists/list.txt"), {"obj"}, "--meshes");
  CHECK(Names(listed) == std::vector<std::string>{"box", "mug/textured"});
  CHECK(listed[0].path == fs::absolute(scratch.in("lists/box.obj")).lexically_normal().string());

  std::ofstream(scratch.in("lists/bad.txt")) << "box.obj\nmissing.obj\n";
  CHECK_THROWS_WITH(ListMeshes(scratch.in("lists/bad.txt"), {"obj"}, "--meshes"),
                    Catch::Contains("line 2") && Catch::Contains("missing.obj"));
  std::ofstream(scratch.in("lists/twice.txt")) << "box.obj\n./box.obj\n";
  CHECK_THROWS_WITH(ListMeshes(scratch.in("lists/twice.txt"), {"obj"}, "--meshes"),
                    Catch::Contains("two meshes are named 'box'"));
  std::ofstream(scratch.in("lists/empty.txt")) << "# nothing\n";
  CHECK_THROWS_AS(ListMeshes(scratch.in("lists/empty.txt"), {"obj"}, "--meshes"), InputError);
  CHECK_THROWS_WITH(ListMeshes(scratch.in("nothing here"), {"obj"}, "--meshes"),
                    Catch::Contains("nothing here"));
}

TEST_CASE("one mesh file is one object named by its stem") {
  Scratch scratch;
  std::ofstream(scratch.in("Mug.OBJ")) << "x";
  const std::vector<MeshEntry> one = ListMeshes(scratch.in("Mug.OBJ"), {"obj"}, "--meshes");
  REQUIRE(one.size() == 1);
  CHECK(one[0].name == "Mug");
  CHECK(one[0].path == fs::absolute(scratch.in("Mug.OBJ")).lexically_normal().string());
}

TEST_CASE("extensions are parsed case-insensitively, with or without dots") {
  CHECK(ParseExtensions("obj, .STL,ply", "--ext") == std::vector<std::string>{"obj", "stl", "ply"});
  CHECK_THROWS_WITH(ParseExtensions("obj,,stl", "--ext"), Catch::Contains("--ext"));
  CHECK_THROWS_AS(ParseExtensions("", "--ext"), InputError);
}

}  // namespace
}  // namespace grasp::io

namespace grasp::io {
namespace {

TEST_CASE("a list that is a FIFO or a device is refused, not read forever", "[hostile]") {
  apps::testing::Scratch scratch;
  const std::string fifo = scratch.in("list.txt");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(
      ListMeshes(fifo, {"obj"}, "--meshes"),
      "mesh list '" + fifo + "' is not a regular file (a FIFO, a device or a socket)");
  CHECK_THROWS_WITH(ListMeshes("/dev/zero", {"obj"}, "--meshes"),
                    Catch::Contains("is not a regular file"));
}

}  // namespace
}  // namespace grasp::io
