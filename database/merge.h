#pragma once
/// @file
/// Merging grasp databases (e.g. the shards of a run) into a new one.

#include <string>
#include <vector>

namespace grasp::database {

/// Copies every run, object and result of the databases `inputs` into a new database `out`
/// (written to a temporary beside it and renamed when complete). A result present in several
/// inputs (same config hash, object name and content hash) is taken from the first.
/// @returns the number of results copied.
/// @throws DatabaseError if no input is given, `out` exists or its directory does not, an input
///         is given twice or is also the output, or an input is not a grasp database.
int MergeDatabases(const std::string& out, const std::vector<std::string>& inputs);

}  // namespace grasp::database
