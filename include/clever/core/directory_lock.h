#pragma once
/// An exclusive lock on an output directory for as long as the object lives, so that two runs (or
/// sweeps) given the same output directory cannot mix their files: the second is refused at once,
/// before it removes or writes anything. An advisory flock(2) on DIR/.clever.lock: released by the
/// kernel when the process ends, however it ends, so a killed run leaves no stale lock. The file
/// holds the owner's pid, for the message the second run prints.
#include <string>

namespace clever {

class DirectoryLock {
 public:
  /// Creates `dir/.clever.lock` if needed and locks it. clever::InputError (naming `what`, e.g.
  /// "--out", and the directory) when another process holds it or the file cannot be made.
  DirectoryLock(const std::string& dir, const std::string& what);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace clever
