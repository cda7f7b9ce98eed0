#pragma once
/// Whole-file reads that are bounded and writes that are complete or absent: every input file the
/// testbed reads (scenarios, sweeps, goldens, clouds, taught motions) is read through
/// ReadFileBounded, every small output written through WriteFileAtomically.
#include <cstddef>
#include <string>

namespace clever {

/// The size limit of a text input (a scenario, a sweep, a taught motion): 16 MiB, far above any
/// real one, far below what an endless stream (/dev/zero) would grow to.
inline constexpr std::size_t kMaxTextInputBytes = std::size_t{16} << 20;

/// The whole file; clever::InputError (naming the file) when it does not exist, is not a regular
/// file (a directory, a device, a pipe), cannot be read or is larger than max_bytes.
std::string ReadFileBounded(const std::string& path, std::size_t max_bytes);

/// "" when `path` names an existing regular file (symbolic links followed); else why not, for a
/// message: "does not exist", "is not a regular file", or the system's reason (a name longer than
/// the file system allows: "File name too long"). Never throws for a hostile path.
std::string RegularFileProblem(const std::string& path);

/// Writes `bytes` to `path + ".tmp"`, flushes, renames it onto `path`; clever::RunError on failure
/// (the temporary file is removed, `path` left as it was).
void WriteFileAtomically(const std::string& path, const std::string& bytes);

/// The two halves of WriteFileAtomically, for outputs that must appear together: writes and
/// flushes `path + ".tmp"` (clever::RunError on failure, the temporary removed) ...
void WriteTemporary(const std::string& path, const std::string& bytes);
/// ... and later renames it onto `path` (clever::RunError on failure).
void CommitTemporary(const std::string& path);

/// Why `name` cannot name an output directory under runs/ (a scenario's or a sweep's `name`), or
/// "" when it can: it must be a single path component (no '/' or '\\', not "." or ".."), without
/// control characters (a newline would split an emitted job script's line), at most 128 bytes.
std::string OutputNameProblem(const std::string& name);

}  // namespace clever
