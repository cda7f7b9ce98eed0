// libFuzzer target: a golden trajectory (CSV). Reads or is refused with clever::InputError; a table
// that reads is compared with itself, as `clever check` compares a run with its golden file.
#include <cstddef>
#include <cstdint>

#include "clever/core/error.h"
#include "clever/runner/golden.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clever::fuzz::WriteInput(data, size, ".csv");
  try {
    const clever::runner::CsvTable t = clever::runner::ReadCsv(path);
    (void)clever::runner::CompareTrajectories(t, t, clever::runner::Tolerances{});
  } catch (const clever::InputError&) {
  }
  return 0;
}
