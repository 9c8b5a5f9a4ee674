#pragma once
/// @file
/// What every end-to-end test of the `grasp` binary starts with: the runner (cli_runner.h),
/// JSON, std::filesystem, and their names.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/cli_runner.h"

namespace fs = std::filesystem;
using grasp::apps::testing::CheckErrorLine;
using grasp::apps::testing::Quote;
using grasp::apps::testing::ReadFile;
using grasp::apps::testing::Run;
using grasp::apps::testing::RunGrasp;
using grasp::apps::testing::Scratch;
using grasp::apps::testing::Spawn;
using grasp::apps::testing::WaitFor;
using nlohmann::json;
