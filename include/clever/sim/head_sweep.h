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

/// Steps `sim` through `plan` (made with the model's timestep) and returns the lines, noise drawn
/// from Rng(seed, "laser:scanner3d"). Throws clever::InputError when the model lacks the head's
/// names or the plan's timestep differs from the model's.
HeadSweep TakeHeadSweep(CleverSim* sim, const sensors::HeadSweepPlan& plan,
                        const sensors::LaserRangeModel::Params& scanner, std::uint64_t seed);

}  // namespace clever::sim
