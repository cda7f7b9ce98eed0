// libFuzzer target: localisation.yaml (runner/localisation_file.h, the pose a replay's ICP found,
// read back by `clever render --overlay model`). Reads or is refused with clever::InputError; a
// pose that reads is written and read again and must come back the same (the position bit for bit,
// the rotation to round-off: it goes through a quaternion).
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "clever/core/error.h"
#include "clever/runner/localisation_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clever::fuzz::WriteInput(data, size, ".localisation.yaml");
  std::optional<clever::runner::LocalisationRecord> record;
  try {
    record.emplace(clever::runner::ReadLocalisationFile(path));
  } catch (const clever::InputError&) {
    return 0;
  }
  // A rotation, whatever the quaternion's length was.
  const Eigen::Matrix3d& R = record->X_WO.R;
  if (!R.allFinite() ||
      !((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9)) {
    __builtin_trap();
  }
  // What reads, writes: its own file reads again (no InputError here).
  const std::string again = clever::fuzz::WriteInput(nullptr, 0, ".again.localisation.yaml");
  clever::runner::WriteLocalisationFile(again, *record);
  const clever::runner::LocalisationRecord back = clever::runner::ReadLocalisationFile(again);
  if (back.recognised != record->recognised || back.X_WO.p != record->X_WO.p ||
      !((back.X_WO.R - R).cwiseAbs().maxCoeff() < 1e-9)) {
    __builtin_trap();
  }
  return 0;
}
