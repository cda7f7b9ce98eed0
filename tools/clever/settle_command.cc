#include "settle_command.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "clever/core/error.h"
#include "clever/sim/clever_sim.h"

namespace clever::cli {
namespace {

// The largest joint speed at which the state counts as at rest: the keyframe tests
// (tests/sim/model_test.cc) bound a start from it by 0.1 (rad or m)/s over the first second.
constexpr double kRestSpeed = 1e-4;

void PrintValues(const char* attribute, const double* v, int n) {
  std::printf("         %s=\"", attribute);
  for (int i = 0; i < n; ++i) std::printf("%s%.10f", i == 0 ? "" : " ", v[i]);
  std::printf("\"");
}

}  // namespace

Command AddSettleCommand(CLI::App* app) {
  auto o = std::make_shared<SettleOptions>();
  auto* cmd = app->add_subcommand(
      "settle",
      "print the rest state of a model's home keyframe (the robot held by its servos for a while) "
      "as a <key> element to paste into the model");
  cmd->add_option("MODEL", o->model, "model (.xml) with a `home` keyframe")->required();
  cmd->add_option("--payload", o->payload_body,
                  "free body held in the gripper: the servos carry its load as in a run");
  cmd->add_option("--seconds", o->seconds, "physics time to settle, s (default 3)")
      ->check(CLI::Range(0.01, 600.0));
  return {cmd, [o] { return RunSettle(*o); }};
}

int RunSettle(const SettleOptions& o) {
  sim::CleverSim sim(o.model, 0.0);
  const mjModel* m = sim.model();
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  if (key < 0) throw InputError(o.model + ": no keyframe named `home` to settle");
  const double* key_qpos = m->key_qpos + static_cast<std::ptrdiff_t>(key) * m->nq;
  const sim::ArmVector q = sim.HomeArmQ();
  sim.Reset(Pose2{}, &q);
  // The keyframe's finger position is where the gripper servo holds the fingers.
  const int finger = mj_name2id(m, mjOBJ_JOINT, "finger_left_joint");
  sim.SetGripperOpening(key_qpos[m->jnt_qposadr[finger]]);
  if (!o.payload_body.empty()) {
    if (mj_name2id(m, mjOBJ_BODY, o.payload_body.c_str()) < 0) {
      throw InputError(o.model + ": --payload " + o.payload_body + ": no such body");
    }
    sim.SetCarriedLoad(sim::LoadBeyond(sim.DistalMass(o.payload_body), sim.DistalMass("")));
  }
  const auto steps = static_cast<long>(std::ceil(o.seconds / m->opt.timestep));
  for (long i = 0; i < steps; ++i) sim.Step();
  const mjData* d = sim.data();
  const double speed = mju_norm(d->qvel, m->nv);
  std::printf("<!-- %s settled for %.3f s: |qvel| %.3g, base z %.10f m -->\n", o.model.c_str(),
              d->time, speed, d->qpos[2]);
  std::printf("    <key name=\"home\"\n");
  PrintValues("qpos", d->qpos, m->nq);
  std::printf("\n");
  PrintValues("ctrl", m->key_ctrl + static_cast<std::ptrdiff_t>(key) * m->nu, m->nu);
  std::printf("/>\n");
  if (speed > kRestSpeed) {
    std::fprintf(stderr, "%s: not at rest after %.3f s (|qvel| %.3g > %.3g): settle longer\n",
                 o.model.c_str(), d->time, speed, kRestSpeed);
    return 1;
  }
  return 0;
}

}  // namespace clever::cli
