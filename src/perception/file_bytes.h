#pragma once
// Private to the perception layer: bounded reads of regular files, writes under a temporary name
// renamed when complete.
#include <cstddef>
#include <string>

namespace clever::perception::detail {

/// The whole file; clever::InputError when it is not a regular file, cannot be read or is larger
/// than max_bytes.
std::string ReadFileBounded(const std::string& path, std::size_t max_bytes);

/// Writes to `path + ".tmp"`, flushes, renames onto `path`; clever::InputError on failure (the
/// temporary file is removed).
void WriteFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace clever::perception::detail
