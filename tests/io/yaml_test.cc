#include "io/yaml.h"

#include <cmath>
#include <limits>
#include <string>

#include "io/io_test_common.h"
#include "test_common.h"

namespace grasp::io {
namespace {

using testing::CheckMessage;
using testing::InputErrorOf;

TEST_CASE("yaml: plain scalars are typed, quoted ones are strings") {
  const YamlDocument doc = ParseYaml(
      "i: 42\nn: -7\nf: 0.1\ne: 1e-3\nplus: +2.5\nt: true\nno: False\nnull1: ~\nnull2:\n"
      "inf: .inf\nninf: -.inf\nnan: .nan\ns: grid:10\nq: \"42\"\nbig: 18446744073709551615\n"
      "list: [1, two, 3.5]\nmap: {a: 1}\n",
      "t.yaml");
  const Json& j = doc.root;
  CHECK(j["i"].is_number_unsigned());
  CHECK(j["i"] == 42);
  CHECK(j["n"].is_number_integer());
  CHECK(j["n"] == -7);
  CHECK(j["f"].get<double>() == 0.1);  // read exactly
  CHECK(j["e"].get<double>() == 1e-3);
  CHECK(j["plus"].get<double>() == 2.5);
  CHECK(j["t"] == true);
  CHECK(j["no"] == false);
  CHECK(j["null1"].is_null());
  CHECK(j["null2"].is_null());
  CHECK(j["inf"].get<double>() == std::numeric_limits<double>::infinity());
  CHECK(j["ninf"].get<double>() == -std::numeric_limits<double>::infinity());
  CHECK(std::isnan(j["nan"].get<double>()));
  CHECK(j["s"] == "grid:10");
  CHECK(j["q"] == "42");
  CHECK(j["big"].get<std::uint64_t>() == 18446744073709551615ull);
  CHECK(j["list"] == Json::parse("[1, \"two\", 3.5]"));
  CHECK(j["map"]["a"] == 1);
  CHECK(doc.source.lines.at("list") == 16);
  CHECK(doc.source.scalars.at("f") == "0.1");
}

TEST_CASE("yaml: repeated keys, odd keys and bad syntax are errors with their line") {
  CheckMessage(InputErrorOf([] { ParseYaml("a: 1\nb: 2\na: 3\n", "r.yaml"); }),
               {"r.yaml: a (line 3): key repeated"});
  CheckMessage(InputErrorOf([] { ParseYaml("m:\n  x: 1\n  x: 2\n", "r.yaml"); }),
               {"r.yaml: m.x (line 3): key repeated"});
  CheckMessage(InputErrorOf([] { ParseYaml("[1, 2]: 3\n", "r.yaml"); }),
               {"a key must be a plain name"});
  CheckMessage(InputErrorOf([] { ParseYaml("a: [1\n", "r.yaml"); }),
               {"r.yaml: YAML syntax error at line"});
  CHECK(ParseYaml("", "e.yaml").root.is_null());
}

/// A YAML of nested anchors: level i is a list of ten aliases of level i - 1, so the last
/// expands to 10^levels nodes in some 40 bytes a level.
std::string AliasBomb(int levels) {
  std::string text = "a0: &a0 [x]\n";
  for (int i = 1; i <= levels; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  return text;
}

TEST_CASE("yaml: alias bombs, deep nesting and huge texts are refused in bounded work",
          "[hostile]") {
  // 8 levels: 10^8 nodes (a 330-byte document of this kind ended in std::bad_alloc)
  const std::string bomb = AliasBomb(8);
  CHECK(bomb.size() < 600);
  CheckMessage(InputErrorOf([&] { ParseYaml(bomb, "bomb.yaml"); }),
               {"bomb.yaml: more than 100000 YAML nodes (aliases counted at each use), at a"});
  // aliases within the budget still expand: 10^4 nodes
  const YamlDocument small = ParseYaml(AliasBomb(4), "small.yaml");
  CHECK(small.root["a4"][9][9][9][9] == Json::array({"x"}));
  // nesting: 64 levels read, 65 do not
  const auto nest = [](int levels) {
    return std::string(levels, '[') + "1" + std::string(levels, ']') + "\n";
  };
  CHECK(ParseYaml(nest(kMaxYamlDepth), "deep.yaml").root.is_array());
  CheckMessage(InputErrorOf([&] { ParseYaml(nest(kMaxYamlDepth + 1), "deep.yaml"); }),
               {"deep.yaml: ", "YAML nested deeper than 64 levels"});
  // a text over 16 MiB, before the parser sees it
  CheckMessage(
      InputErrorOf([] { ParseYaml("a: 1\n" + std::string(kMaxYamlBytes, '#'), "big.yaml"); }),
      {"big.yaml: YAML text of", "more than 16 MiB"});
}

}  // namespace
}  // namespace grasp::io
