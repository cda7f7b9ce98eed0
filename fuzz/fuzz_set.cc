// libFuzzer target: `--set` overrides on a valid scenario. The input is split at newlines into up
// to 8 assignments (key.path=value), applied as the CLI applies them.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "clever/scenario/scenario_loader.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base = [] {
    const std::string p = clever::fuzz::WriteInput(nullptr, 0, "_base.yaml");
    std::ofstream(p)
        << "model: " << CLEVER_SOURCE_DIR << "/models/clever.xml\nduration_s: 1\n"
        << "operator:\n  segments:\n    - {start_s: 0.1, duration_s: 0.5, frame: tool, "
           "shape: constant, force_N: [1, 0, 0]}\n";
    return p;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  std::size_t from = 0;
  while (from <= text.size() && sets.size() < 8) {
    const std::size_t nl = text.find('\n', from);
    sets.push_back(text.substr(from, nl == std::string::npos ? std::string::npos : nl - from));
    if (nl == std::string::npos) break;
    from = nl + 1;
  }
  try {
    (void)clever::scenario::LoadScenario(base, sets);
  } catch (const clever::InputError&) {
  }
  return 0;
}
