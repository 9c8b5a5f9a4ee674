// Every input a fuzzer found a problem with, kept under tests/fuzz/regressions/<target>/, is
// read again through the same code as the fuzzer's (fuzz_targets.h): it must end in one of the
// project's errors (or be read), never in a crash or another exception.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/fuzz_targets.h"
#include "test_common.h"

namespace {

namespace fs = std::filesystem;

TEST_CASE("fuzz regressions: every kept input is read or refused cleanly", "[fuzz]") {
  const fs::path root = grasp::testing::SourceFile("tests/fuzz/regressions");
  int inputs = 0;
  for (const auto& target : fs::directory_iterator(root)) {
    if (!target.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(target.path())) {
      if (!file.is_regular_file()) continue;
      INFO(file.path().string());
      std::ifstream in(file.path(), std::ios::binary);
      std::stringstream bytes;
      bytes << in.rdbuf();
      const std::string data = bytes.str();
      CHECK(grasp::fuzz::RunTarget(target.path().filename().string(),
                                   reinterpret_cast<const std::uint8_t*>(data.data()),
                                   data.size()));
      ++inputs;
    }
  }
  CHECK(inputs > 0);
}

}  // namespace
