#include "database/shard.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "database/sha256.h"

namespace grasp::database {
namespace {

TEST_CASE("shard: every hash is in exactly one shard, the shards share the work") {
  constexpr int kShards = 4;
  std::vector<int> counts(kShards, 0);
  for (int i = 0; i < 400; ++i) {
    const std::string hash = Sha256Hex("object " + std::to_string(i));
    int in = 0;
    for (int s = 0; s < kShards; ++s) {
      if (InShard(hash, {s, kShards})) {
        ++in;
        ++counts[s];
      }
    }
    REQUIRE(in == 1);
    CHECK(InShard(hash, {0, 1}));
  }
  for (int count : counts) CHECK(count > 60);  // 100 expected each
}

TEST_CASE("shard: the shard is the hash's first 16 hex digits modulo the count") {
  const std::string hash = "000000000000000a" + std::string(48, 'f');
  CHECK(InShard(hash, {10 % 3, 3}));
  CHECK(InShard(hash, {0, 2}));
  CHECK_FALSE(InShard(hash, {1, 2}));
}

}  // namespace
}  // namespace grasp::database
