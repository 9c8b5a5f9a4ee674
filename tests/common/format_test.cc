#include "common/format.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "test_common.h"

namespace grasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST_CASE("FormatNumber writes the shortest exact text", "[common]") {
  CHECK(FormatNumber(10.0) == "10");
  CHECK(FormatNumber(0.3) == "0.3");
  CHECK(FormatNumber(-2.5) == "-2.5");
  CHECK(FormatNumber(0.1 + 0.2) == "0.30000000000000004");
  CHECK(FormatNumber(kInf) == "inf");
  CHECK(FormatNumber(-kInf) == "-inf");
  CHECK(FormatNumber(std::nan("")) == "nan");
  // it reads back exactly
  for (double value : {1.0 / 3.0, 2.0 / 3.0, 1e-300, 6.02214076e23, -0.1, M_PI}) {
    INFO(FormatNumber(value));
    CHECK(std::strtod(FormatNumber(value).c_str(), nullptr) == value);
  }
}

}  // namespace
}  // namespace grasp
