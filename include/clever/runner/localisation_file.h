#pragma once
/// localisation.yaml, written by a replay run beside its scan (runner/replay_coordinator.h): the
/// object's model frame as the replay's ICP found it in the scan (frame W), whether it was
/// recognised, and the recognition's figures, for example
///     recognised: true
///     status: recognised
///     p_WO_m: [1.6000000000000001, 0, 0.75]
///     quat_WO_wxyz: [1, 0, 0, 0]
///     mse_m2: 1.2e-06
///     surface_mse_m2: 9.9999999999999995e-07
///     inlier_fraction: 0.97999999999999998
///     hypotheses: 8
/// Numbers with 17 significant digits, so that the pose reads back as written. `clever render
/// --overlay model` (render/scan_overlay.h) reads the pose and `recognised` back; the figures are
/// for people and plots (tools/plot-localisation).
#include <string>

#include "clever/core/types.h"

namespace clever::runner {

struct LocalisationRecord {
  bool recognised = false;
  std::string status;  ///< perception::ToString of the recognition's status
  Transform X_WO;      ///< the model frame O in W
  double mse_m2 = 0.0;
  double surface_mse_m2 = 0.0;
  double inlier_fraction = 0.0;
  int hypotheses = 0;  ///< ICP runs made
};

/// The file's text for `record`.
std::string LocalisationYaml(const LocalisationRecord& record);
/// Writes LocalisationYaml to `path` atomically (clever::WriteFileAtomically).
void WriteLocalisationFile(const std::string& path, const LocalisationRecord& record);
/// Reads `recognised` and X_WO (p_WO_m, quat_WO_wxyz, the quaternion normalised) as every input is
/// read (a regular file, bounded, yaml-cpp's stall guarded: scenario::LoadYamlFile); the other
/// keys are not read (left at their defaults). clever::InputError naming the file, the line and
/// the key for a missing file (the message says that a replay run writes it), a pose that is not
/// three and four finite numbers, a quaternion of no length, a `recognised` that is not true or
/// false.
LocalisationRecord ReadLocalisationFile(const std::string& path);

}  // namespace clever::runner
