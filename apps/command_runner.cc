#include "apps/command_runner.h"

#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>

#include "database/grasp_database.h"
#include "geometry/mesh_io.h"
#include "io/input_error.h"

namespace grasp::apps {

std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

int RunCommand(const std::string& command, bool quiet,
               const std::function<void(std::vector<std::string>* warnings)>& body,
               const std::string& too_large_hint) {
  std::vector<std::string> warnings;
  std::string error;
  int code = 0;
  try {
    body(&warnings);
  } catch (const io::InputError& e) {
    error = e.what();
    code = 2;
  } catch (const geometry::MeshError& e) {
    error = e.what();
    code = 2;
  } catch (const database::DatabaseError& e) {
    error = e.what();
    code = 2;
  } catch (const std::invalid_argument& e) {
    error = e.what();
    code = 2;
  } catch (const std::bad_alloc&) {
    error = "out of memory: the problem is too large" +
            (too_large_hint.empty() ? std::string() : " (" + too_large_hint + ")");
    code = 2;
  } catch (const std::exception& e) {
    error = std::string("internal error: ") + e.what();
    code = 1;
  } catch (...) {
    error = "internal error: unknown exception";
    code = 1;
  }
  if (code != 0) {
    std::cerr << command << ": error: " << OneLine(error) << std::endl;
    return code;
  }
  if (!quiet) {
    for (const std::string& warning : warnings) {
      std::cerr << command << ": warning: " << OneLine(warning) << std::endl;
    }
  }
  return 0;
}

}  // namespace grasp::apps
