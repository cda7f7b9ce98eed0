// libFuzzer target: the point-cloud readers (perception/ply_io.h, pcd_io.h). The first byte chooses
// PLY or PCD, the rest is the file. Reads or is refused with clever::InputError.
#include <cstddef>
#include <cstdint>

#include "clever/core/error.h"
#include "clever/perception/cloud_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string path =
      clever::fuzz::WriteInput(data + 1, size - 1, (data[0] & 1) ? ".pcd" : ".ply");
  try {
    (void)clever::perception::ReadCloudFile(path);
  } catch (const clever::InputError&) {
  }
  return 0;
}
