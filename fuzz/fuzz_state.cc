// libFuzzer target: the state file reader (sim/state_file.h) for the model of clever.xml. The first
// byte chooses what the rest is: the whole file (the header as the input gives it), or the frames
// after a valid header for the model, so that the frame checks (finite, bounded, unit quaternions)
// are reached too. Each file opens and every frame reads or is refused with clever::InputError.
#include <mujoco/mujoco.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "clever/sim/state_file.h"
#include "fuzz_input.h"

namespace {

struct Model {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<char> header;  ///< a valid 64-byte header for m
  Model() {
    char error[512] = "";
    m = mj_loadXML(CLEVER_SOURCE_DIR "/models/clever.xml", nullptr, error, sizeof(error));
    if (!m) __builtin_trap();
    d = mj_makeData(m);
    // The header of a recording of one frame, as the writer makes it.
    const std::string path = clever::fuzz::WriteInput(nullptr, 0, ".bin");
    {
      clever::sim::StateFileWriter w(path, m);
      w.Append(d);
      w.Finish();
    }
    std::ifstream in(path, std::ios::binary);
    header.resize(64);
    in.read(header.data(), 64);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Model model;
  if (size == 0) return 0;
  std::vector<std::uint8_t> file;
  if (data[0] & 1) {
    file.assign(model.header.begin(), model.header.end());
    file.insert(file.end(), data + 1, data + size);
  } else {
    file.assign(data + 1, data + size);
  }
  const std::string path = clever::fuzz::WriteInput(file.data(), file.size(), ".bin");
  try {
    clever::sim::StateFileReader r(path, model.m);
    for (long i = 0; i < r.frame_count() && i < 64; ++i) {
      try {
        r.ReadFrame(i, model.d);
      } catch (const clever::InputError&) {
      }
    }
  } catch (const clever::InputError&) {
  }
  return 0;
}
