#pragma once
/// @file
/// Splitting a database build over processes by content hash.

#include <string>

namespace grasp::database {

/// A shard: a process plans the objects whose content hash is `index` modulo `count`.
struct Shard {
  int index = 0;
  int count = 1;
};

/// True when the object with this content hash (64 hex digits, Sha256Hex) belongs to `shard`:
/// its first 16 hex digits, as a number, are `index` modulo `count`.
bool InShard(const std::string& content_hash, const Shard& shard);

}  // namespace grasp::database
