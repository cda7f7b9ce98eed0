// libFuzzer target: a scenario file. Any input either loads or is refused with clever::InputError
// (file, line, key); anything else escaping (another exception, a crash, a leak, a hang) is a bug.
#include <cstddef>
#include <cstdint>

#include "clever/core/error.h"
#include "clever/scenario/scenario_loader.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clever::fuzz::WriteInput(data, size, ".yaml");
  try {
    const clever::scenario::Scenario s = clever::scenario::LoadScenario(path);
    (void)clever::scenario::ToResolvedYaml(s);  // what every run writes
  } catch (const clever::InputError&) {
  }
  return 0;
}
