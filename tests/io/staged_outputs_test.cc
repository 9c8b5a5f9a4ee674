#include "io/staged_outputs.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/input_error.h"
#include "io/io_test_common.h"
#include "test_common.h"

namespace grasp::io {
namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using testing::InputErrorOf;
using testing::ReadFile;
using testing::ScratchDir;

/// Makes `directory` the working directory for the scope, then restores the previous one.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const std::string& directory) : previous_(fs::current_path()) {
    fs::current_path(directory);
  }
  ~WorkingDirectory() {
    std::error_code ignored;
    fs::current_path(previous_, ignored);
  }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

 private:
  fs::path previous_;
};

TEST_CASE("StagedOutputs writes nothing until Commit, then every file whole", "[apps][staged]") {
  ScratchDir dir;
  const std::string a = dir.path("a.json"), b = dir.path("b.ply");
  {
    StagedOutputs outputs;
    outputs.Stage(a, "{\"x\": 1}\n");
    outputs.Stage(b, "ply\n");
    // only hidden temporaries, in the targets' directory
    CHECK_FALSE(fs::exists(a));
    CHECK_FALSE(fs::exists(b));
    const std::vector<std::string> staged = dir.Names();
    REQUIRE(staged.size() == 2);
    for (const std::string& name : staged) {
      INFO(name);
      CHECK(name[0] == '.');
    }
    outputs.Commit();
    CHECK(dir.Names() == std::vector<std::string>{"a.json", "b.ply"});
    CHECK(ReadFile(a) == "{\"x\": 1}\n");
    CHECK(ReadFile(b) == "ply\n");
  }
  // destruction after Commit removes nothing
  CHECK(dir.Names() == std::vector<std::string>{"a.json", "b.ply"});
}

TEST_CASE("StagedOutputs removes its temporaries when not committed", "[apps][staged]") {
  ScratchDir dir;
  {
    StagedOutputs outputs;
    outputs.Stage(dir.path("a.json"), "a");
    outputs.Stage(dir.path("b.ply"), "b");
    CHECK(dir.Names().size() == 2);
  }
  CHECK(dir.Names().empty());
}

TEST_CASE("StagedOutputs replaces an existing file whole, or leaves it alone", "[apps][staged]") {
  ScratchDir dir;
  const std::string target = dir.Write("r.json", "old contents, longer than the new ones\n");
  SECTION("not committed: the old file is untouched") {
    {
      StagedOutputs outputs;
      outputs.Stage(target, "new\n");
      CHECK(ReadFile(target) == "old contents, longer than the new ones\n");
    }
    CHECK(ReadFile(target) == "old contents, longer than the new ones\n");
    CHECK(dir.Names() == std::vector<std::string>{"r.json"});
  }
  SECTION("committed: exactly the new contents") {
    StagedOutputs outputs;
    outputs.Stage(target, "new\n");
    outputs.Commit();
    CHECK(ReadFile(target) == "new\n");
    CHECK(dir.Names() == std::vector<std::string>{"r.json"});
  }
}

TEST_CASE("StagedOutputs keeps contents byte for byte", "[apps][staged]") {
  ScratchDir dir;
  const std::string contents = std::string("line\r\nnul\0byte\n", 15) + std::string(100000, 'x');
  StagedOutputs outputs;
  outputs.Stage(dir.path("big.bin"), contents);
  outputs.Stage(dir.path("empty.txt"), "");
  outputs.Commit();
  CHECK(ReadFile(dir.path("big.bin")) == contents);
  CHECK(fs::exists(dir.path("empty.txt")));
  CHECK(fs::file_size(dir.path("empty.txt")) == 0);
}

TEST_CASE("StagedOutputs can be used again after Commit", "[apps][staged]") {
  ScratchDir dir;
  StagedOutputs outputs;
  outputs.Stage(dir.path("a.txt"), "1");
  outputs.Commit();
  // a second Commit with nothing staged changes nothing
  outputs.Commit();
  outputs.Stage(dir.path("a.txt"), "2");
  outputs.Stage(dir.path("b.txt"), "3");
  outputs.Commit();
  CHECK(ReadFile(dir.path("a.txt")) == "2");
  CHECK(ReadFile(dir.path("b.txt")) == "3");
  CHECK(dir.Names() == std::vector<std::string>{"a.txt", "b.txt"});
}

TEST_CASE("StagedOutputs writes a bare file name in the working directory", "[apps][staged]") {
  ScratchDir dir;
  {
    const WorkingDirectory cd(dir.root());
    StagedOutputs outputs;
    outputs.Stage("result.json", "{}\n");
    CHECK_FALSE(fs::exists("result.json"));
    outputs.Commit();
  }
  CHECK(ReadFile(dir.path("result.json")) == "{}\n");
  CHECK(dir.Names() == std::vector<std::string>{"result.json"});
}

TEST_CASE("StagedOutputs::Stage names the target it cannot write", "[apps][staged]") {
  ScratchDir dir;
  const std::string target = dir.path("missing/r.json");
  {
    StagedOutputs outputs;
    const std::string message = InputErrorOf([&] { outputs.Stage(target, "x"); });
    CHECK_THAT(message, Contains("cannot write output file '" + target + "'"));
  }
  CHECK(dir.Names().empty());
}

TEST_CASE("StagedOutputs::Stage refuses a directory and a target staged twice", "[apps][staged]") {
  ScratchDir dir;
  const std::string directory = dir.path("d.ply");
  fs::create_directories(directory);
  const std::string file = dir.path("a.json");
  {
    StagedOutputs outputs;
    CHECK_THAT(InputErrorOf([&] { outputs.Stage(directory, "x"); }),
               Contains("output file '" + directory + "' is a directory"));
    outputs.Stage(file, "a");
    // the same file under another spelling
    const std::string again = dir.path("./a.json");
    CHECK_THAT(InputErrorOf([&] { outputs.Stage(again, "b"); }),
               Contains("would be written twice"));
  }
  CHECK(dir.Names() == std::vector<std::string>{"d.ply"});
}

TEST_CASE("StagedOutputs::Commit renames nothing when a target became a directory",
          "[apps][staged]") {
  ScratchDir dir;
  const std::string good = dir.path("a.json");
  const std::string blocked = dir.path("b.ply");
  {
    StagedOutputs outputs;
    outputs.Stage(good, "a");
    outputs.Stage(blocked, "b");
    // a non-empty directory appears where the second file should go
    fs::create_directories(fs::path(blocked) / "inside");
    const std::string message = InputErrorOf([&] { outputs.Commit(); });
    CHECK_THAT(message, Contains("cannot create output file '" + blocked + "'"));
  }
  // nothing was renamed and every temporary is gone
  CHECK_FALSE(fs::exists(good));
  CHECK(fs::is_directory(blocked));
  CHECK(dir.Names() == std::vector<std::string>{"b.ply"});
}

TEST_CASE("CheckOutputPath accepts a file in an existing directory", "[apps][staged]") {
  ScratchDir dir;
  CheckOutputPath(dir.path("new.json"), "--json");
  CheckOutputPath(dir.Write("old.json", "x"), "--json");
  const WorkingDirectory cd(dir.root());
  CheckOutputPath("bare.json", "--json");
  // nothing is created
  CHECK(dir.Names() == std::vector<std::string>{"old.json"});
}

TEST_CASE("CheckOutputPath rejects unusable paths, naming the option and path", "[apps][staged]") {
  ScratchDir dir;
  SECTION("empty") {
    CHECK_THAT(InputErrorOf([] { CheckOutputPath("", "--json"); }),
               Contains("--json") && Contains("empty"));
  }
  SECTION("a directory") {
    CHECK_THAT(InputErrorOf([&] { CheckOutputPath(dir.root(), "--surface-out"); }),
               Contains("--surface-out '" + dir.root() + "'") && Contains("is a directory"));
  }
  SECTION("a directory that does not exist") {
    const std::string path = dir.path("no/such/r.json");
    CHECK_THAT(InputErrorOf([&] { CheckOutputPath(path, "--scene-out"); }),
               Contains("--scene-out '" + path + "'") &&
                   Contains("directory '" + dir.path("no/such") + "' does not exist"));
  }
  SECTION("below a regular file") {
    const std::string file = dir.Write("file", "x");
    CHECK_THAT(InputErrorOf([&] { CheckOutputPath(file + "/r.json", "--json"); }),
               Contains("--json '" + file + "/r.json'") && Contains("does not exist"));
  }
  SECTION("a directory nobody may write in, found before the work (issue 25, item 9)") {
    // /proc refuses new files even to root
    CHECK_THAT(InputErrorOf([] { CheckOutputPath("/proc/r.json", "--out"); }),
               Contains("--out '/proc/r.json': cannot write in directory '/proc' ("));
    if (::geteuid() != 0) {
      std::filesystem::permissions(dir.root(), std::filesystem::perms::owner_write,
                                   std::filesystem::perm_options::remove);
      CHECK_THAT(InputErrorOf([&] { CheckOutputPath(dir.path("r.json"), "--out"); }),
                 Contains("cannot write in directory") && Contains("Permission denied"));
      std::filesystem::permissions(dir.root(), std::filesystem::perms::owner_write,
                                   std::filesystem::perm_options::add);
    }
  }
  SECTION("a writable directory is left as it was") {
    dir.Write("old.json", "x");
    CheckOutputPath(dir.path("r.json"), "--out");
    CheckOutputPath(dir.path("old.json"), "--out");
    CHECK(dir.Names() == std::vector<std::string>{"old.json"});
  }
}

}  // namespace
}  // namespace grasp::io

namespace grasp::io {
namespace {

using testing::CheckMessage;

TEST_CASE("StagedDirectory appears whole on Commit, or not at all", "[io][staged]") {
  ScratchDir dir;
  const std::string target = dir.path("pages");
  {
    StagedDirectory out(target);
    out.Write("a.html", "A");
    out.Write("sub/b.json", "B");
    CHECK_FALSE(fs::exists(target));
  }
  // not committed: nothing, not even the staging directory
  CHECK(dir.Names().empty());
  StagedDirectory out(target);
  out.Write("a.html", "A");
  out.Write("sub/b.json", "B");
  out.Commit();
  CHECK(ReadFile(target + "/a.html") == "A");
  CHECK(ReadFile(target + "/sub/b.json") == "B");
  CHECK(dir.Names() == std::vector<std::string>{"pages"});
}

TEST_CASE("StagedDirectory replaces only what it may", "[io][staged]") {
  ScratchDir dir;
  const std::string target = dir.path("out");
  fs::create_directory(target);
  dir.Write("out/mine.txt", "keep");
  // a directory holding other files is refused and left alone
  CheckMessage(InputErrorOf([&] { StagedDirectory out(target); }),
               {"--out '", "holds files", "choose an empty or new one"});
  StagedDirectoryParams report;
  report.replaceable = [](const std::string& directory) {
    return fs::exists(fs::path(directory) / "index.html");
  };
  report.holds_what = "report";
  CheckMessage(InputErrorOf([&] { StagedDirectory out(target, report); }), {"holds no report"});
  CHECK(ReadFile(target + "/mine.txt") == "keep");
  // an earlier report is replaced whole
  dir.Write("out/index.html", "old");
  StagedDirectory again(target, report);
  again.Write("index.html", "new");
  again.Commit();
  CHECK(ReadFile(target + "/index.html") == "new");
  CHECK_FALSE(fs::exists(target + "/mine.txt"));
  // a file in the way, a missing parent
  dir.Write("file", "x");
  CheckMessage(InputErrorOf([&] { StagedDirectory out(dir.path("file")); }),
               {"exists and is not a directory"});
  CheckMessage(InputErrorOf([&] { StagedDirectory out(dir.path("no/such")); }), {"does not exist"});
}

}  // namespace
}  // namespace grasp::io

namespace grasp::io {
namespace {

TEST_CASE("CheckNotAnInput refuses an output that is an input", "[io][staged]") {
  ScratchDir dir;
  const std::string mesh = dir.Write("mesh.obj", "v 0 0 0\n");
  testing::CheckMessage(InputErrorOf([&] {
                          CheckNotAnInput(mesh, "--json", {{"", "--contacts"}, {mesh, "--mesh"}});
                        }),
                        {"--json '", "mesh.obj' is also an input (--mesh)"});
  // another spelling of the same file
  const std::string other = dir.root() + "/./mesh.obj";
  CHECK_THROWS_AS(CheckNotAnInput(other, "--json", {{mesh, "--mesh"}}), InputError);
  CHECK_NOTHROW(CheckNotAnInput(dir.path("out.json"), "--json", {{mesh, "--mesh"}}));
}

}  // namespace
}  // namespace grasp::io
