#pragma once
/// @file
/// Command-line parse errors in the project's words: one line, the option named, and a
/// suggestion for a misspelt option or command.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace grasp::apps {

/// Levenshtein distance between two strings (insertions, deletions and substitutions).
int EditDistance(const std::string& a, const std::string& b);

/// The candidate nearest `word` when it is near enough to be a likely misspelling (at most a
/// third of its length, and 2, away), else "".
std::string Nearest(const std::string& word, const std::vector<std::string>& candidates);

/// The one-line message of a parse error of `command` (the deepest subcommand being parsed):
/// "unknown option '--sampels' (did you mean '--samples'?)", "--threads is given more than
/// once", "--samples needs a value", "a subcommand is required: build, merge, ..." or CLI11's
/// own text for the rest.
std::string ParseErrorMessage(const CLI::App& command, const CLI::Error& error);

}  // namespace grasp::apps
