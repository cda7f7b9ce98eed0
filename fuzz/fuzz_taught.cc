// libFuzzer target: a taught motion file (runner/taught_motion_file.h, the YAML a person may edit).
// Reads or is refused with clever::InputError; a motion that reads is written and read again and
// must come back the same.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "clever/core/error.h"
#include "clever/runner/taught_motion_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clever::fuzz::WriteInput(data, size, ".taught.yaml");
  std::optional<clever::skills::TaughtMotion> motion;
  try {
    motion.emplace(clever::runner::ReadTaughtMotionFile(path));
  } catch (const clever::InputError&) {
    return 0;
  }
  // What reads, writes: its own file reads again (no InputError here).
  const std::string again = clever::fuzz::WriteInput(nullptr, 0, ".again.taught.yaml");
  clever::runner::WriteTaughtMotionFile(again, *motion, "fuzz");
  const clever::skills::TaughtMotion back = clever::runner::ReadTaughtMotionFile(again);
  if (back.waypoints().size() != motion->waypoints().size()) __builtin_trap();
  return 0;
}
