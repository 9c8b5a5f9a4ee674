#include "apps/cli_errors.h"

#include <algorithm>

#include "apps/command_runner.h"

namespace grasp::apps {
namespace {

/// Every long option name of a command ("--samples") and its subcommands' names.
std::vector<std::string> Names(const CLI::App& command, std::vector<std::string>* subcommands) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
  }
  for (const CLI::App* sub : command.get_subcommands({})) subcommands->push_back(sub->get_name());
  return names;
}

/// The words after the first ": " of CLI11's message ("... not expected: 3 --sampels").
std::vector<std::string> Words(const std::string& message) {
  std::vector<std::string> words;
  const auto colon = message.find(": ");
  if (colon == std::string::npos) return words;
  std::string word;
  for (char c : message.substr(colon + 2)) {
    if (c == ' ') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

std::string JoinChoices(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  return text;
}

}  // namespace

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string Nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_distance = std::max(2, static_cast<int>(word.size()) / 3) + 1;
  for (const std::string& candidate : candidates) {
    const int distance = EditDistance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

std::string ParseErrorMessage(const CLI::App& command, const CLI::Error& error) {
  const std::string message = OneLine(error.what());
  std::vector<std::string> subcommands;
  const std::vector<std::string> options = Names(command, &subcommands);
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    // the first unknown option, or else the first unexpected word
    const std::vector<std::string> words = Words(message);
    const auto option = std::find_if(words.begin(), words.end(),
                                     [](const std::string& w) { return w.rfind("--", 0) == 0; });
    if (option != words.end()) {
      const std::string name = option->substr(0, option->find('='));
      const std::string nearest = Nearest(name, options);
      return "unknown option '" + name + "'" +
             (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)");
    }
    if (!words.empty()) {
      const std::string nearest = Nearest(words.front(), subcommands);
      return "unexpected argument '" + words.front() + "'" +
             (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)");
    }
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) != nullptr) {
    const std::string name = message.substr(0, message.find(':'));
    if (message.find("At Most") != std::string::npos) {
      return name + " is given more than once (give it once)";
    }
    if (message.find("required") != std::string::npos &&
        message.find("missing") != std::string::npos) {
      return name + " needs a value";
    }
  }
  if (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr &&
      message.find("subcommand") != std::string::npos && !subcommands.empty()) {
    const std::vector<std::string> rest = command.remaining();
    if (!rest.empty() && rest.front().rfind("-", 0) != 0) {
      const std::string nearest = Nearest(rest.front(), subcommands);
      return "unknown subcommand '" + rest.front() + "'" +
             (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)");
    }
    return "a subcommand is required: " + JoinChoices(subcommands);
  }
  return message;
}

}  // namespace grasp::apps
