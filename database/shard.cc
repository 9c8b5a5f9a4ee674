#include "database/shard.h"

#include <cstdint>

#include "database/sha256.h"

namespace grasp::database {

bool InShard(const std::string& content_hash, const Shard& shard) {
  return HexPrefix64(content_hash) % static_cast<std::uint64_t>(shard.count) ==
         static_cast<std::uint64_t>(shard.index);
}

}  // namespace grasp::database
