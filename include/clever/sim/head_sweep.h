#pragma once
/// A 3D scan as Clever took it: the head's tilt servo (actuator `tilt_act`) follows a
/// sensors::HeadSweepPlan while the scanner on the tilt link (site `scanner3d`) takes one line per
/// planned tick, at the state of that tick (the head's real, lagging pose). The simulation steps
/// through the whole plan; everything else in the model (arm, platform, objects) is left to the
/// simulation as it stands.
#include <cstdint>
#include <vector>

#include "clever/sensors/head_sweep_plan.h"
#include "clever/sensors/laser_range_model.h"
#include "clever/sim/clever_sim.h"
#include "clever/sim/laser_scanner.h"

namespace clever::sim {

struct HeadSweep {
  std::vector<ScanLine> lines;     ///< one per planned line, in order
  std::vector<double> tilt_rad;    ///< tilt joint angle at each line
  std::vector<double> tilt_radps;  ///< tilt joint rate at each line
};

/// A head sweep taken inside a run: the run loop steps the physics, the recorder commands the tilt
/// servo before each step and takes the planned line after it, at the state of that tick. What the
/// run does meanwhile (the arm held, the platform braked or not) is the run's.
class HeadSweepRecorder {
 public:
  /// Resolves the head's names in `sim`'s model (clever::InputError when missing, or when the
  /// plan's timestep differs from the model's). `sim` must outlive the recorder.
  HeadSweepRecorder(const CleverSim& sim, const sensors::HeadSweepPlan& plan,
                    const sensors::LaserRangeModel::Params& scanner, std::uint64_t seed);

  /// Before the physics step: the tilt servo's goal of this tick of the sweep.
  void BeforeStep(CleverSim* sim) const;
  /// After it: the line due at this tick, if any, then on to the next tick.
  void AfterStep(const CleverSim& sim);
  [[nodiscard]] bool done() const { return tick_ >= plan_.duration_ticks(); }
  [[nodiscard]] const HeadSweep& sweep() const { return sweep_; }
  [[nodiscard]] const sensors::HeadSweepPlan& plan() const { return plan_; }

 private:
  sensors::HeadSweepPlan plan_;
  LaserScanner head_;
  int tilt_act_ = -1;
  int tilt_jnt_ = -1;
  int tick_ = 0;
  HeadSweep sweep_;
};

/// Steps `sim` through `plan` (made with the model's timestep) and returns the lines, noise drawn
/// from Rng(seed, "laser:scanner3d"). Throws clever::InputError when the model lacks the head's
/// names or the plan's timestep differs from the model's.
HeadSweep TakeHeadSweep(CleverSim* sim, const sensors::HeadSweepPlan& plan,
                        const sensors::LaserRangeModel::Params& scanner, std::uint64_t seed);

}  // namespace clever::sim
