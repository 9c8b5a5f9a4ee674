#include "apps/help_formatter.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_common.h"

namespace grasp::apps {
namespace {

/// The lines of `text` (a trailing newline ends the last line, it does not start another).
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

/// The whitespace-separated words of `text`.
std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  std::string word;
  while (in >> word) words.push_back(word);
  return words;
}

/// `count` words of random lengths 1..`max_length`, from a fixed seed.
std::string RandomText(int count, int max_length, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> length(1, max_length);
  std::uniform_int_distribution<int> letter('a', 'z');
  std::string text;
  for (int w = 0; w < count; ++w) {
    if (w) text += ' ';
    const int n = length(rng);
    for (int i = 0; i < n; ++i) text += static_cast<char>(letter(rng));
  }
  return text;
}

TEST_CASE("WrapText breaks at spaces within the width", "[apps][help]") {
  CHECK(WrapText("a b c", 3) == "a b\nc");
  CHECK(WrapText("aaaa bbbb", 9) == "aaaa bbbb");  // exactly the width fits
  CHECK(WrapText("aaaa bbbb", 8) == "aaaa\nbbbb");
  CHECK(WrapText("one two three four", 100) == "one two three four");
  CHECK(WrapText("", 10).empty());
}

TEST_CASE("WrapText keeps a longer word whole", "[apps][help]") {
  CHECK(WrapText("abcdefgh ij", 4) == "abcdefgh\nij");
  CHECK(WrapText("ab abcdefgh ij", 4) == "ab\nabcdefgh\nij");
}

TEST_CASE("WrapText keeps existing line breaks", "[apps][help]") {
  CHECK(WrapText("one two\nthree", 100) == "one two\nthree");
  CHECK(WrapText("a\n\nb", 100) == "a\n\nb");
  CHECK(WrapText("aa bb\ncc dd", 5) == "aa bb\ncc dd");
  CHECK(WrapText("aa bb cc\ndd", 5) == "aa bb\ncc\ndd");
}

TEST_CASE("WrapText on random text: short lines, same words", "[apps][help]") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::string text = RandomText(200, 15, seed);
    for (std::size_t width : {10, 37, 70, 100}) {
      INFO("seed " << seed << " width " << width);
      const std::string wrapped = WrapText(text, width);
      CHECK(Words(wrapped) == Words(text));
      const std::vector<std::string> lines = Lines(wrapped);
      for (std::size_t i = 0; i < lines.size(); ++i) {
        // no line is too long (but for a single longer word), and none could have taken the
        // next line's first word
        CHECK((lines[i].size() <= width || Words(lines[i]).size() == 1));
        if (i + 1 < lines.size()) {
          CHECK(lines[i].size() + 1 + Words(lines[i + 1]).front().size() > width);
        }
      }
    }
  }
}

TEST_CASE("WrappingFormatter keeps help lines within 100 columns", "[apps][help]") {
  CLI::App app(RandomText(60, 10, 1), "tool");
  app.formatter(std::make_shared<WrappingFormatter>());
  app.footer(RandomText(50, 10, 2));
  std::string value;
  const std::string option_text = RandomText(80, 12, 3);
  app.add_option("--value", value, option_text);
  app.add_option("--a-rather-long-option-name-past-the-column", value, RandomText(40, 12, 4));
  const std::string sub_text = RandomText(40, 12, 5);
  app.add_subcommand("sub", sub_text);
  const std::string help = app.help();
  INFO(help);
  for (const std::string& line : Lines(help)) {
    INFO("line: " << line);
    CHECK(line.size() <= WrappingFormatter::kHelpWidth);
  }
  // nothing is lost: every word of the descriptions is there
  const std::vector<std::string> words = Words(help);
  for (const std::string& text : {option_text, sub_text}) {
    for (const std::string& word : Words(text)) {
      CHECK(std::find(words.begin(), words.end(), word) != words.end());
    }
  }
}

}  // namespace
}  // namespace grasp::apps
