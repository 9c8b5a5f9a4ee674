#pragma once
/// @file
/// Running the real `grasp` binary from the end-to-end tests.

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace grasp::apps::testing {

namespace fs = std::filesystem;

/// A fresh directory with `in/` for inputs and `out/` for outputs, removed at the end.
class Scratch {
 public:
  Scratch() {
    static std::atomic<int> counter{0};
    root_ = fs::temp_directory_path() /
            ("grasp_cli_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(root_ / "in");
    fs::create_directories(root_ / "out");
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  std::string in(const std::string& name) const { return (root_ / "in" / name).string(); }
  std::string out(const std::string& name) const { return (root_ / "out" / name).string(); }
  std::string root(const std::string& name) const { return (root_ / name).string(); }
  /// Names in out/, including hidden temporaries.
  std::vector<std::string> OutFiles() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(root_ / "out")) {
      names.push_back(entry.path().filename().string());
    }
    return names;
  }
  /// Writes an input file and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(in(name), std::ios::binary) << text;
    return in(name);
  }

 private:
  fs::path root_;
};

/// What a run of the binary produced.
struct Run {
  int code = -1;
  std::string out;
  std::string err;
  /// Non-empty lines of stderr.
  std::vector<std::string> ErrLines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty()) lines.push_back(line);
    }
    return lines;
  }
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string Quote(const std::string& s) { return "'" + s + "'"; }

/// Runs `grasp ARGS`, capturing stdout and stderr into files beside (not inside) out/.
inline Run RunGrasp(const Scratch& scratch, const std::string& args) {
  const std::string out = scratch.root("stdout.txt"), err = scratch.root("stderr.txt");
  const std::string command =
      Quote(GRASP_BINARY) + " " + args + " > " + Quote(out) + " 2> " + Quote(err) + " < /dev/null";
  const int status = std::system(command.c_str());
  Run run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadFile(out);
  run.err = ReadFile(err);
  return run;
}

/// Starts the `grasp` binary with `args` in the background, its stderr to the file `err` and
/// its stdout to /dev/null; returns its pid (for kill and waitpid).
inline pid_t Spawn(const std::vector<std::string>& args, const std::string& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    std::vector<char*> argv;
    std::string binary = GRASP_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

/// Waits until `file` contains `text` (or 120 s pass).
inline bool WaitFor(const std::string& file, const std::string& text) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
    if (ReadFile(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

/// Checks a rejected run: exit code 2 and exactly one stderr line, starting with `prefix`
/// (e.g. "grasp plan: error: ", or "grasp db" for any db subcommand), saying ": error: " and
/// naming `expected`.
inline void CheckErrorLine(const Run& run, const std::string& prefix, const std::string& expected) {
  INFO("stdout: " << run.out << "\nstderr: " << run.err);
  CHECK(run.code == 2);
  const std::vector<std::string> lines = run.ErrLines();
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].rfind(prefix, 0) == 0);
  CHECK(lines[0].find(": error: ") != std::string::npos);
  CHECK(lines[0].find(expected) != std::string::npos);
}

}  // namespace grasp::apps::testing
