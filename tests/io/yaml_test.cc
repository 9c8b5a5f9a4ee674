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

}  // namespace
}  // namespace grasp::io
