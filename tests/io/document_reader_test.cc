#include "io/document_reader.h"

#include <limits>
#include <string>

#include "io/input_error.h"
#include "io/io_test_common.h"
#include "io/yaml.h"
#include "test_common.h"

namespace grasp::io {
namespace {

using testing::CheckMessage;
using testing::InputErrorOf;

const Json kDoc = Json::parse(R"({"a": {"b": [1, 2.5, "x", true, null], "n": -3,
  "u": 18446744073709551615, "v": [1, 2, 3], "s": "text"}})");

TEST_CASE("document_reader: typed reads follow the paths") {
  const DocumentNode top(kDoc, "doc 'd.json'");
  const DocumentNode a = top.Get("a");
  CHECK(a.path() == "a");
  CHECK(a.Get("b").Size() == 5);
  CHECK(a.Get("b").At(1).Number() == 2.5);
  CHECK(a.Get("b").At(1).path() == "a.b[1]");
  CHECK(a.Get("b").At(3).Bool());
  CHECK(a.Get("b").At(4).IsNull());
  CHECK(a.Get("n").Int() == -3);
  CHECK(a.Get("u").Unsigned() == std::numeric_limits<std::uint64_t>::max());
  CHECK_ALL_CLOSE(a.Get("v").Vector3(), Eigen::Vector3d(1, 2, 3), 0.0);
  CHECK(a.Get("s").String() == "text");
  CHECK(a.Has("s"));
  CHECK_FALSE(a.Has("t"));
  CHECK_FALSE(a.Find("t"));
  CHECK(a.Keys() == std::vector<std::string>{"b", "n", "u", "v", "s"});
}

TEST_CASE("document_reader: a wrong type names the document, the path and the value") {
  const DocumentNode a = DocumentNode(kDoc, "doc 'd.json'").Get("a");
  CheckMessage(InputErrorOf([&] { a.Get("b").At(2).Number(); }),
               {"doc 'd.json': a.b[2]: must be a number, got string \"x\""});
  CheckMessage(InputErrorOf([&] { a.Get("b").At(1).Int(); }),
               {"doc 'd.json': a.b[1]: must be an integer, got number 2.5"});
  CheckMessage(InputErrorOf([&] { a.Get("n").Unsigned(); }), {"a.n: must be an integer >= 0"});
  CheckMessage(InputErrorOf([&] { a.Get("missing"); }), {"doc 'd.json': a.missing: is missing"});
  CheckMessage(InputErrorOf([&] { a.Get("v").Numbers(2); }),
               {"a.v: must be a list of 2 numbers, got a list of 3"});
  CheckMessage(InputErrorOf([&] { a.Get("s").Size(); }), {"a.s: must be a list"});
  CheckMessage(InputErrorOf([&] { a.Get("u").Int(); }), {"a.u: is too large"});
  CheckMessage(InputErrorOf([&] {
                 a.CheckKeys({"b", "n", "u", "v"});
               }),
               {"a.s: unknown key (allowed: b, n, u, v)"});
}

TEST_CASE("document_reader: YAML values carry their lines and their text") {
  const YamlDocument yaml = ParseYaml("name: 123\nsizes:\n  - 1\n  - abc\n", "g.yaml");
  const DocumentNode top = yaml.Top("g.yaml");
  CHECK(top.Get("name").String() == "123");  // a scalar as written
  CHECK(top.Get("name").Int() == 123);
  CheckMessage(InputErrorOf([&] { top.Get("sizes").At(1).Number(); }),
               {"g.yaml: sizes[1] (line 4): must be a number, got 'abc'"});
  CheckMessage(InputErrorOf([&] { top.Get("sizes").Get("x"); }), {"g.yaml: sizes (line 3)"});
}

}  // namespace
}  // namespace grasp::io
