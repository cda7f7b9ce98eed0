#include "clever/sim/head_sweep.h"

#include <cmath>

#include "clever/core/error.h"
#include "clever/sim/mujoco_handles.h"

namespace clever::sim {

HeadSweep TakeHeadSweep(CleverSim* sim, const sensors::HeadSweepPlan& plan,
                        const sensors::LaserRangeModel::Params& scanner, std::uint64_t seed) {
  const mjModel* m = sim->model();
  if (std::abs(plan.dt_s() - m->opt.timestep) > 1e-12) {
    throw InputError("head sweep: the plan's timestep " + std::to_string(plan.dt_s()) +
                     " s is not the model's " + std::to_string(m->opt.timestep) + " s");
  }
  const int tilt_act = RequireId(m, mjOBJ_ACTUATOR, "tilt_act", "");
  const int tilt_jnt = RequireId(m, mjOBJ_JOINT, "tilt", "");
  LaserScanner head(m, "scanner3d", scanner, seed);
  HeadSweep sweep;
  sweep.lines.resize(plan.lines().size());
  for (int i = 0; i < plan.duration_ticks(); ++i) {
    sim->mutable_data()->ctrl[tilt_act] = plan.GoalAtTick_rad(i);
    sim->Step();
    const int k = plan.LineAtTick(i);
    if (k < 0) continue;
    head.Scan(sim->data(), &sweep.lines[static_cast<std::size_t>(k)]);
    sweep.tilt_rad.push_back(sim->data()->qpos[m->jnt_qposadr[tilt_jnt]]);
    sweep.tilt_radps.push_back(sim->data()->qvel[m->jnt_dofadr[tilt_jnt]]);
  }
  return sweep;
}

}  // namespace clever::sim
