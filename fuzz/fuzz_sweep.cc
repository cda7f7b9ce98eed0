// libFuzzer target: a sweep file. Loads or is refused with clever::InputError.
#include <cstddef>
#include <cstdint>

#include "clever/core/error.h"
#include "clever/sweep/sweep_spec.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clever::fuzz::WriteInput(data, size, ".sweep.yaml");
  try {
    (void)clever::sweep::LoadSweepSpec(path);
  } catch (const clever::InputError&) {
  }
  return 0;
}
