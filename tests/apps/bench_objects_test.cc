// Tests of the `grasp bench` object list: directory search and list files.

#include "apps/bench_objects.h"

#include <filesystem>

#include "apps/apps_test_common.h"

namespace grasp::apps {
namespace {

using testing::CheckMessage;
using testing::InputErrorOf;
using testing::ScratchDir;
namespace fs = std::filesystem;

std::vector<std::string> Names(const std::vector<BenchObject>& objects) {
  std::vector<std::string> names;
  for (const BenchObject& o : objects) names.push_back(o.name);
  return names;
}

TEST_CASE("ParseExtensions: dots and case ignored, empty items rejected", "[apps][bench]") {
  CHECK(ParseExtensions(".OBJ, stl", "--ext") == std::vector<std::string>{"obj", "stl"});
  CheckMessage(InputErrorOf([] { ParseExtensions("obj,,stl", "--ext"); }), {"--ext", "obj,,stl"});
  CheckMessage(InputErrorOf([] { ParseExtensions("", "--ext"); }), {"--ext"});
}

TEST_CASE("ListBenchObjects: a directory, recursively, by extension, sorted", "[apps][bench]") {
  ScratchDir dir;
  fs::create_directories(dir.path("a/b"));
  dir.Write("a/x.obj", "");
  dir.Write("a/b/y.STL", "");
  dir.Write("c.ply", "");
  dir.Write("notes.txt", "");
  const std::vector<BenchObject> objects =
      ListBenchObjects(dir.root(), {"obj", "stl"}, "--objects");
  CHECK(Names(objects) == std::vector<std::string>{"a/b/y", "a/x"});
  CHECK(fs::equivalent(objects[1].path, dir.path("a/x.obj")));
  CHECK(Names(ListBenchObjects(dir.root(), {"ply", "obj", "stl"}, "--objects")) ==
        std::vector<std::string>{"a/b/y", "a/x", "c"});
  // one mesh file is one object
  const std::vector<BenchObject> one = ListBenchObjects(dir.path("a/x.obj"), {"obj"}, "--objects");
  REQUIRE(one.size() == 1);
  CHECK(one[0].name == "x");
  CHECK(one[0].path == dir.path("a/x.obj"));
  CheckMessage(InputErrorOf([&] { ListBenchObjects(dir.root(), {"off"}, "--objects"); }),
               {"--objects", "no mesh file", "off"});
}

TEST_CASE("ListBenchObjects: a list file, comments, paths relative to it", "[apps][bench]") {
  ScratchDir dir;
  fs::create_directories(dir.path("lists"));
  const std::string list = dir.Write(
      "lists/objects.txt", "# the objects\nmeshes/one.obj\n\n   two.stl   # trailing comment\n");
  const std::vector<BenchObject> objects = ListBenchObjects(list, {"obj"}, "--objects");
  REQUIRE(objects.size() == 2);
  CHECK(Names(objects) == std::vector<std::string>{"meshes/one", "two"});
  CHECK(fs::path(objects[0].path) == fs::path(dir.path("lists")) / "meshes/one.obj");
  CHECK(fs::path(objects[1].path) == fs::path(dir.path("lists")) / "two.stl");
  const std::string empty = dir.Write("empty.txt", "# nothing\n\n");
  CheckMessage(InputErrorOf([&] { ListBenchObjects(empty, {"obj"}, "--objects"); }),
               {"--objects", "empty.txt", "names no mesh"});
}

TEST_CASE("ListBenchObjects: a missing source is an error", "[apps][bench]") {
  ScratchDir dir;
  CheckMessage(InputErrorOf([&] { ListBenchObjects(dir.path("nosuch"), {"obj"}, "--objects"); }),
               {"--objects", "nosuch", "does not exist"});
}

}  // namespace
}  // namespace grasp::apps
