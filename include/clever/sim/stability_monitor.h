#pragma once
/// Physics stability watch: NaN/Inf in the state, any MuJoCo warning, an energy blow-up or an
/// exploding contact ends the run as failed, with the simulated time and the cause.
#include <string>
#include <vector>

#include "clever/sim/mujoco_handles.h"

namespace clever::sim {

struct StabilityParams {
  double max_kinetic_energy_J = 2000.0;  ///< the robot at full speed has about 100 J
  double max_penetration_m = 0.05;       ///< deeper contact penetration means exploding contacts
  int energy_check_every_steps = 10;
};

struct StabilityStatus {
  bool ok = true;
  double time_s = 0.0;
  std::string cause;  ///< empty while ok
};

class StabilityMonitor {
 public:
  StabilityMonitor(const mjModel* m, StabilityParams params);
  /// Call after every mj_step with the simulated time of the instant the step reached (the
  /// caller's clock: after a bad number MuJoCo resets the data, d->time included, so d->time
  /// would date a blow-up at 0.101 s to 0.001 s). Returns the first failure; once failed it stays
  /// failed.
  [[nodiscard]] const StabilityStatus& Check(const mjData* d, double t_s);
  [[nodiscard]] const StabilityStatus& status() const { return status_; }

 private:
  void Fail(std::string cause);

  const mjModel* m_;
  StabilityParams params_;
  StabilityStatus status_;
  long steps_ = 0;
  int warning_counts_[mjNWARNING] = {};
  std::vector<mjtNum> scratch_;
};

}  // namespace clever::sim
