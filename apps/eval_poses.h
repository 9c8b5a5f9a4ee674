#pragma once
/// @file
/// `grasp eval --poses`: gripper poses from a file (another planner's, a dataset's) closed,
/// collision-checked and scored as the planner does its own, written as a plan document.

#include <string>
#include <vector>

#include "apps/eval_command.h"

namespace grasp::apps {

/// The run of `grasp eval --poses` (RunEval calls it); errors propagate as exceptions,
/// warnings are collected.
/// `threads`: the --threads value when given, else -1 (the config's).
void RunEvalPoses(const EvalOptions& options, int threads, std::vector<std::string>* warnings);

}  // namespace grasp::apps
