#pragma once
/// @file
/// SHA-256 (FIPS 180-4) of bytes and files: the content hash that identifies an object mesh.

#include <cstdint>
#include <string>
#include <string_view>

namespace grasp::database {

/// The SHA-256 digest of `bytes` as 64 lower-case hex digits.
std::string Sha256Hex(std::string_view bytes);

/// The SHA-256 digest of a file's bytes as 64 lower-case hex digits.
/// @throws std::runtime_error naming the file if it cannot be read.
std::string Sha256FileHex(const std::string& path);

/// The first 16 hex digits of a digest as a number (for a stable shard assignment).
/// @pre `hex` holds at least 16 hex digits.
std::uint64_t HexPrefix64(const std::string& hex);

}  // namespace grasp::database
