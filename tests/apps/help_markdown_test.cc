#include "apps/help_markdown.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "apps/cli_runner.h"
#include "test_common.h"

namespace grasp::apps {
namespace {

using testing::Run;
using testing::RunGrasp;
using testing::Scratch;

/// The lines of `text`.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

/// What a markdown renderer shows for an escaped cell: "\X" is X, "&lt;" is "<".
std::string Unescape(const std::string& cell) {
  std::string text;
  for (std::size_t i = 0; i < cell.size(); ++i) {
    if (cell[i] == '\\' && i + 1 < cell.size()) {
      text += cell[++i];
    } else if (cell.compare(i, 4, "&lt;") == 0) {
      text += '<';
      i += 3;
    } else {
      text += cell[i];
    }
  }
  return text;
}

/// `cell` with its escape sequences removed: what markdown could still read as markup.
std::string Unescaped(const std::string& cell) {
  std::string rest;
  for (std::size_t i = 0; i < cell.size(); ++i) {
    if (cell[i] == '\\' && i + 1 < cell.size()) {
      ++i;
    } else {
      rest += cell[i];
    }
  }
  return rest;
}

/// The option names `--help` lists ("--mesh", "-h,--help"), and its positionals as
/// "NAME(positional)", in its order.
std::vector<std::string> HelpOptionNames(const std::string& help) {
  std::vector<std::string> names;
  const std::regex option(R"(^  ((-[A-Za-z],)?--[A-Za-z0-9-]+))");
  const std::regex positional(R"(^  ([A-Za-z][A-Za-z0-9_]*) )");
  bool in_positionals = false;
  for (const std::string& line : Lines(help)) {
    if (line.empty() || line[0] != ' ') in_positionals = line == "Positionals:";
    std::smatch match;
    if (std::regex_search(line, match, option)) {
      names.push_back(match[1]);
    } else if (in_positionals && std::regex_search(line, match, positional)) {
      names.push_back(std::string(match[1]) + "(positional)");
    }
  }
  return names;
}

/// The first cells of a table's rows past the header, backticks removed.
std::vector<std::string> RowNames(const std::string& table) {
  std::vector<std::string> names;
  const std::vector<std::string> lines = Lines(table);
  for (std::size_t i = 2; i < lines.size(); ++i) {
    std::string cell = lines[i].substr(2, lines[i].find(" | ") - 2);
    std::string name;
    for (const char c : cell) {
      if (c != '`' && c != ' ') name += c;
    }
    names.push_back(name);
  }
  return names;
}

TEST_CASE("MarkdownCell escapes markup and joins lines", "[apps][help]") {
  CHECK(MarkdownCell("plain text, 0.3 (m)") == "plain text, 0.3 (m)");
  CHECK(MarkdownCell("fast|paper|naive") == "fast\\|paper\\|naive");
  CHECK(MarkdownCell("mu_d and 10*4^L") == "mu\\_d and 10\\*4^L");
  CHECK(MarkdownCell("[x,y,z] `code`") == "\\[x,y,z\\] \\`code\\`");
  CHECK(MarkdownCell("a < b, c > d") == "a &lt; b, c > d");
  CHECK(MarkdownCell("back\\slash") == "back\\\\slash");
  CHECK(MarkdownCell("two\nlines\r") == "two lines ");
  CHECK(MarkdownCell("").empty());
}

TEST_CASE("MarkdownCell on random text: renders as the text, no markup left", "[apps][help]") {
  const std::string alphabet = "ab _*|`[]<>\\&lt;-.0";
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
    std::uniform_int_distribution<int> length(0, 40);
    std::string text;
    for (int i = length(rng); i > 0; --i) text += alphabet[pick(rng)];
    INFO("seed " << seed << " text '" << text << "'");
    const std::string cell = MarkdownCell(text);
    CHECK(Unescape(cell) == text);
    CHECK(Unescaped(cell).find_first_of("|*_`[]<") == std::string::npos);
  }
}

TEST_CASE("MarkdownOptionTable: one row per option, as --help defines them", "[apps][help]") {
  CLI::App app("A tool.", "tool");
  std::string mesh, format = "json", joints, name;
  std::vector<std::string> inputs;
  double mu = 0.0;
  bool quiet = false;
  app.add_option("NAME", name, "The object.")->required();
  app.add_option("--mesh", mesh, "Object mesh.")->type_name("FILE")->required();
  app.add_option("--mu", mu, "Friction (between 0 and 1000). Default 0.3.")->type_name("X");
  app.add_option("--format", format, "json or csv.")->capture_default_str();
  app.add_option("--joints", joints, "open|closed or V1,V2 (a_b*c). Default open.")
      ->type_name("open|closed");
  app.add_option("--in", inputs, "Inputs; the Default is none.")->type_name("FILE");
  app.add_flag("-q,--quiet", quiet, "No summary.");
  const std::string expected =
      "| option | value | default | meaning |\n"
      "|---|---|---|---|\n"
      "| `NAME` (positional) | TEXT | required | The object. |\n"
      "| `--mesh` | FILE | required | Object mesh. |\n"
      "| `--mu` | X | 0.3 | Friction (between 0 and 1000). |\n"
      "| `--format` | TEXT | json | json or csv. |\n"
      "| `--joints` | open\\|closed | open | open\\|closed or V1,V2 (a\\_b\\*c). |\n"
      "| `--in` | FILE ... |  | Inputs; the Default is none. |\n"
      "| `-q`, `--quiet` |  |  | No summary. |\n";
  CHECK(MarkdownOptionTable(app) == expected);
}

TEST_CASE("MarkdownOptionTable: a command without options is the header alone", "[apps][help]") {
  CLI::App app("Nothing.", "tool");
  CHECK(MarkdownOptionTable(app) == "| option | value | default | meaning |\n|---|---|---|---|\n");
}

TEST_CASE("grasp help COMMAND prints the command's --help", "[apps][help]") {
  Scratch scratch;
  for (const std::string command : {"", "eval", "plan", "db", "db build", "gripper show"}) {
    INFO("command '" << command << "'");
    const Run help = RunGrasp(scratch, "help " + command);
    const Run direct = RunGrasp(scratch, command + " --help");
    CHECK(help.code == 0);
    CHECK(direct.code == 0);
    CHECK(help.err.empty());
    CHECK(help.out == direct.out);
  }
}

TEST_CASE("grasp help --markdown lists exactly the options of --help, in its order",
          "[apps][help]") {
  Scratch scratch;
  for (const std::string command :
       {"eval", "plan", "db build", "db query", "bench", "report", "validate", "gripper show"}) {
    INFO("command '" << command << "'");
    const Run table = RunGrasp(scratch, "help --markdown " + command);
    const Run help = RunGrasp(scratch, command + " --help");
    REQUIRE(table.code == 0);
    CHECK(table.err.empty());
    std::vector<std::string> names = HelpOptionNames(help.out);
    REQUIRE(!names.empty());
    // the help flag is left out of the tables
    const auto help_flag = std::find(names.begin(), names.end(), "-h,--help");
    REQUIRE(help_flag != names.end());
    names.erase(help_flag);
    CHECK(RowNames(table.out) == names);
  }
  // a default and a required option, as the help text says them
  const std::string eval = RunGrasp(scratch, "help --markdown eval").out;
  CHECK(eval.find("\n| `--mu` | X | 0.3 | Coulomb friction coefficient") != std::string::npos);
  CHECK(eval.find("\n| `--mesh` | FILE | required | ") != std::string::npos);
}

TEST_CASE("grasp help --markdown without a command: every command's table", "[apps][help]") {
  Scratch scratch;
  const Run run = RunGrasp(scratch, "help --markdown");
  REQUIRE(run.code == 0);
  std::vector<std::string> headings;
  for (const std::string& line : Lines(run.out)) {
    if (line.rfind("## ", 0) == 0) headings.push_back(line.substr(3));
  }
  const std::vector<std::string> expected = {
      "grasp eval",     "grasp plan",      "grasp db build",      "grasp db merge",
      "grasp db query", "grasp db export", "grasp db stats",      "grasp bench",
      "grasp report",   "grasp validate",  "grasp gripper check", "grasp gripper show",
      "grasp scene generate", "grasp help"};
  CHECK(headings == expected);
  // a command with subcommands gives the tables of those below it
  const Run db = RunGrasp(scratch, "help --markdown db");
  CHECK(db.code == 0);
  CHECK(db.out.rfind("## grasp db build\n\n| option |", 0) == 0);
  CHECK(db.out.find("## grasp eval") == std::string::npos);
}

TEST_CASE("grasp help: an unknown command is one error line, exit code 2", "[apps][help]") {
  Scratch scratch;
  const Run run = RunGrasp(scratch, "help --markdown evl");
  testing::CheckErrorLine(run, "grasp help: error: ", "unknown command 'evl'");
  CHECK(run.ErrLines()[0].find("did you mean 'eval'") != std::string::npos);
  CHECK(run.out.empty());
  const Run nested = RunGrasp(scratch, "help db frob");
  testing::CheckErrorLine(nested, "grasp help: error: ", "'frob' of 'grasp db'");
}

/// Runs scripts/update_docs.sh --check on `docs` with the binary under test.
Run CheckDocs(const Scratch& scratch, const std::string& docs) {
  const std::string out = scratch.root("check.out"), err = scratch.root("check.err");
  const std::string command = "bash '" + std::string(GRASP_SOURCE_DIR) +
                              "/scripts/update_docs.sh' --check '" + GRASP_BINARY + "' '" + docs +
                              "' > '" + out + "' 2> '" + err + "'";
  const int status = std::system(command.c_str());
  Run run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = testing::ReadFile(out);
  run.err = testing::ReadFile(err);
  return run;
}

TEST_CASE("update_docs.sh --check names the page and the option of an edited table",
          "[apps][help][docs]") {
  Scratch scratch;
  const std::string docs = scratch.root("docs");
  std::filesystem::copy(std::string(GRASP_SOURCE_DIR) + "/docs", docs,
                        std::filesystem::copy_options::recursive);
  SECTION("the pages as they are agree with the binary") {
    const Run run = CheckDocs(scratch, docs);
    INFO(run.out << run.err);
    CHECK(run.code == 0);
  }
  SECTION("a changed default") {
    const std::string page = docs + "/commands/eval.md";
    std::string text = testing::ReadFile(page);
    const std::string row = "| `--mu` | X | 0.3 |";
    const std::size_t at = text.find(row);
    REQUIRE(at != std::string::npos);
    text.replace(at, row.size(), "| `--mu` | X | 0.4 |");
    std::ofstream(page, std::ios::binary) << text;
    const Run run = CheckDocs(scratch, docs);
    INFO(run.out << run.err);
    CHECK(run.code == 1);
    CHECK(run.out.find("commands/eval.md: grasp eval: option --mu: the page has: | `--mu` | X | "
                       "0.4 |") != std::string::npos);
    CHECK(run.out.find("option --edges") == std::string::npos);
  }
  SECTION("a row left out, and a command without a table") {
    const std::string page = docs + "/commands/report.md";
    std::string text = testing::ReadFile(page);
    const std::size_t at = text.find("| `--quiet` |");
    REQUIRE(at != std::string::npos);
    text.erase(at, text.find('\n', at) + 1 - at);
    std::ofstream(page, std::ios::binary) << text;
    std::filesystem::remove(docs + "/commands/gripper.md");
    const Run run = CheckDocs(scratch, docs);
    INFO(run.out << run.err);
    CHECK(run.code == 1);
    CHECK(run.out.find("commands/report.md: grasp report: option --quiet: missing from the page") !=
          std::string::npos);
    CHECK(run.out.find("grasp gripper show: no options table on any page") != std::string::npos);
  }
}

}  // namespace
}  // namespace grasp::apps
