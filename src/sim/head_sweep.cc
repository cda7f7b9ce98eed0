#include "clever/sim/head_sweep.h"

#include <cmath>
#include <utility>

#include "clever/core/error.h"
#include "clever/sim/mujoco_handles.h"

namespace clever::sim {
namespace {

const sensors::HeadSweepPlan& CheckPlan(const mjModel* m, const sensors::HeadSweepPlan& plan) {
  if (std::abs(plan.dt_s() - m->opt.timestep) > 1e-12) {
    throw InputError("head sweep: the plan's timestep " + std::to_string(plan.dt_s()) +
                     " s is not the model's " + std::to_string(m->opt.timestep) + " s");
  }
  return plan;
}

}  // namespace

HeadSweepRecorder::HeadSweepRecorder(const CleverSim& sim, const sensors::HeadSweepPlan& plan,
                                     const sensors::LaserRangeModel::Params& scanner,
                                     std::uint64_t seed)
    : plan_(CheckPlan(sim.model(), plan)),
      head_(sim.model(), "scanner3d", scanner, seed),
      tilt_act_(RequireId(sim.model(), mjOBJ_ACTUATOR, "tilt_act", "")),
      tilt_jnt_(RequireId(sim.model(), mjOBJ_JOINT, "tilt", "")) {
  sweep_.lines.resize(plan_.lines().size());
}

void HeadSweepRecorder::BeforeStep(CleverSim* sim) const {
  if (done()) return;
  sim->mutable_data()->ctrl[tilt_act_] = plan_.GoalAtTick_rad(tick_);
}

void HeadSweepRecorder::AfterStep(const CleverSim& sim) {
  if (done()) return;
  const int k = plan_.LineAtTick(tick_++);
  if (k < 0) return;
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  head_.Scan(d, &sweep_.lines[static_cast<std::size_t>(k)]);
  sweep_.tilt_rad.push_back(d->qpos[m->jnt_qposadr[tilt_jnt_]]);
  sweep_.tilt_radps.push_back(d->qvel[m->jnt_dofadr[tilt_jnt_]]);
}

HeadSweep TakeHeadSweep(CleverSim* sim, const sensors::HeadSweepPlan& plan,
                        const sensors::LaserRangeModel::Params& scanner, std::uint64_t seed) {
  HeadSweepRecorder recorder(*sim, plan, scanner, seed);
  while (!recorder.done()) {
    recorder.BeforeStep(sim);
    sim->Step();
    recorder.AfterStep(*sim);
  }
  return recorder.sweep();
}

}  // namespace clever::sim
