#include "common/param_field.h"

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/assert.h"
#include "test_common.h"

namespace grasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST_CASE("Range accepts its interval, infinity only when allowed", "[common][fields]") {
  const Range between = Range::Between(1, 360);
  CHECK(between.Accepts(1));
  CHECK(between.Accepts(360));
  CHECK_FALSE(between.Accepts(0.999));
  CHECK_FALSE(between.Accepts(361));
  CHECK_FALSE(between.Accepts(kNaN));
  const Range above = Range::Above(0.0);
  CHECK_FALSE(above.Accepts(0.0));
  CHECK(above.Accepts(1e-300));
  CHECK_FALSE(above.Accepts(kInf));
  CHECK(above.OrInfinity().Accepts(kInf));
  CHECK_FALSE(above.OrInfinity().Accepts(-kInf));
  CHECK_FALSE(above.OrInfinity().Accepts(kNaN));
  CHECK(Range::Any().Accepts(-1e300));
  CHECK_FALSE(Range::Any().Accepts(kInf));
}

TEST_CASE("Range describes itself and names the problem", "[common][fields]") {
  CHECK(Range::Between(1, 100000000).Describe() == "between 1 and 100000000");
  CHECK(Range::AtLeast(0.0).Describe() == ">= 0");
  CHECK(Range::Above(0.0).Describe() == "> 0");
  CHECK(Range::AtLeast(0.0).OrInfinity().Describe() == ">= 0 or inf");
  CHECK(Range::Between(0.0, 0.5).Describe() == "between 0 and 0.5");
  CHECK(Range::Any().Describe().empty());
  CHECK(Range::Between(3, 64).Check(2, true) == "must be between 3 and 64");
  CHECK(Range::AtLeast(0.0).Check(-1) == "must be a finite number >= 0");
  CHECK(Range::AtLeast(0.0).Check(kNaN) == "must be a finite number >= 0");
  CHECK(Range::AtLeast(0.0).OrInfinity().Check(kNaN) == "must be a number >= 0 or inf");
  CHECK(Range::AtLeast(0.0).Check(0.0).empty());
}

/// A params struct with nested fields, as the libraries declare them.
struct Inner {
  double length = 0.5;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("length", "a length").In(Range::Above(0.0)).Unit("m"), &length);
  }
};

struct Outer {
  int count = 3;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Inner inner;
  int derived = 7;
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("count", "a count").In(Range::Between(1, 5)), &count);
    a->Visit(FieldInfo("force", "a force"), &force);
    inner.Serialize(a);
    a->Derived("twice", 2 * count);
    a->Visit(FieldInfo("derived", "").Use(FieldUse::kOutput).In(Range::AtLeast(1)), &derived);
  }
};

/// Records the keys visited, in order.
struct KeyRecorder {
  std::vector<std::string> keys, derived;
  template <typename T>
  void Visit(const FieldInfo& info, T*) {
    keys.push_back(info.key);
  }
  template <typename T>
  void Derived(const char* key, const T&) {
    derived.push_back(key);
  }
};

TEST_CASE("Serialize visits fields in order, nested ones included", "[common][fields]") {
  Outer outer;
  KeyRecorder recorder;
  outer.Serialize(&recorder);
  CHECK(recorder.keys == std::vector<std::string>{"count", "force", "length", "derived"});
  CHECK(recorder.derived == std::vector<std::string>{"twice"});
}

TEST_CASE("ValidateFields names the first field out of range", "[common][fields]") {
  Outer outer;
  CHECK_NOTHROW(ValidateFields(outer));
  outer.count = 9;
  CHECK_THROWS_WITH(ValidateFields(outer), "count 9: must be between 1 and 5");
  outer.count = 2;
  outer.inner.length = 0.0;
  CHECK_THROWS_WITH(ValidateFields(outer), "length 0: must be a finite number > 0");
  outer.inner.length = 1.0;
  outer.force.y() = kNaN;
  CHECK_THROWS_WITH(ValidateFields(outer), "force: must hold finite numbers");
  outer.force.setZero();
  outer.derived = 0;
  CHECK_THROWS_WITH(ValidateFields(outer), "derived 0: must be >= 1");
}

TEST_CASE("GRASP_ASSERT evaluates its condition only when active", "[common][assert]") {
  int evaluations = 0;
  GRASP_ASSERT(++evaluations > 0);
  CHECK(evaluations == (GRASP_ASSERTS_ACTIVE ? 1 : 0));
}

}  // namespace
}  // namespace grasp
