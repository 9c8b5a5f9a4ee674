#include "io/masses_file.h"

#include <sys/stat.h>

#include <catch2/catch.hpp>

#include "io/input_error.h"
#include "io/io_test_common.h"
#include "test_common.h"

namespace grasp::io {
namespace {

using testing::ScratchDir;

TEST_CASE("ReadMassesFile: name,kg lines with a header, comments and spaces, looked up by name "
          "or mesh") {
  ScratchDir dir;
  const std::string path = dir.Write("m.csv",
                                     "name,kg\n# YCB\n\n003_cracker_box, 0.411\n"
                                     "  011_banana ,0.066\r\nmug,2.5e-1\n");
  const MassTable table = ReadMassesFile(path);
  REQUIRE(table.masses.size() == 3);
  CHECK(table.masses[0].first == "003_cracker_box");
  CHECK(table.masses[0].second == 0.411);
  CHECK(table.Find("011_banana") == 0.066);
  CHECK(table.Find("mug") == 0.25);
  // by the mesh: its stem, or its folder for a generic stem
  CHECK(table.Find("other", "/x/ycb/011_banana/textured.obj") == 0.066);
  CHECK(table.Find("", "/x/003_cracker_box.obj") == 0.411);
  CHECK(!table.Find("004_sugar_box", "/x/004_sugar_box/textured.obj"));
}

TEST_CASE("ReadMassesFile: bad lines are rejected naming the file and line") {
  ScratchDir dir;
  auto error = [&](const std::string& text) {
    try {
      ReadMassesFile(dir.Write("bad.csv", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string f = dir.path("bad.csv");
  CHECK(error("a,1\nb\n") == f + ":2: expected 'name,kg', got 'b'");
  CHECK(error("a,1,2\n") == f + ":1: expected 'name,kg', got 'a,1,2'");
  CHECK(error("# c\n,1\n") == f + ":2: the object name is empty");
  CHECK(error("a,0\n") == f + ":1: mass '0' of 'a' is not a positive number of kg");
  CHECK(error("a,-1\n") == f + ":1: mass '-1' of 'a' is not a positive number of kg");
  CHECK(error("a,1kg\n") == f + ":1: mass '1kg' of 'a' is not a positive number of kg");
  CHECK(error("a,\n") == f + ":1: mass '' of 'a' is not a positive number of kg");
  CHECK(error("a,nan\n") == f + ":1: mass 'nan' of 'a' is not a positive number of kg");
  CHECK(error("a,1\na,2\n") == f + ":2: 'a' is listed twice");
  CHECK(error("name,kg\n# none\n") == "masses file '" + f + "': it lists no mass");
  CHECK(error("x,kg\n") == f + ":1: mass 'kg' of 'x' is not a positive number of kg");
  CHECK_THROWS_WITH(ReadMassesFile(dir.path("missing.csv")), Catch::Contains("does not exist"));
  // a FIFO blocked the read, /dev/zero read until memory ran out (issue 25)
  const std::string fifo = dir.path("fifo.csv");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(
      ReadMassesFile(fifo),
      "masses file '" + fifo + "' is not a regular file (a FIFO, a device or a socket)");
  CHECK_THROWS_WITH(ReadMassesFile("/dev/zero"), Catch::Contains("is not a regular file"));
}

TEST_CASE("data/ycb_masses.csv: every YCB mesh of ../shared has its published mass") {
  const MassTable table = ReadMassesFile(grasp::testing::SourceFile("data/ycb_masses.csv"));
  for (const char* name :
       {"003_cracker_box", "004_sugar_box", "005_tomato_soup_can", "006_mustard_bottle",
        "009_gelatin_box", "010_potted_meat_can", "011_banana", "021_bleach_cleanser", "025_mug",
        "035_power_drill", "037_scissors", "048_hammer"}) {
    INFO(name);
    CHECK(table.Find(name));
  }
  // Calli et al. 2015, the object table
  CHECK(table.Find("003_cracker_box") == 0.411);
  CHECK(table.Find("011_banana") == 0.066);
  CHECK(table.Find("048_hammer") == 0.665);
}

}  // namespace
}  // namespace grasp::io
