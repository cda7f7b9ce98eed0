#include "clever/sensors/head_sweep_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "clever/core/error.h"

namespace clever::sensors {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void Require(bool ok, const char* key, const std::string& what, double v) {
  if (!ok) throw InputError("", 0, std::string("sweep.") + key, what + ", got " + Num(v));
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

void HeadSweepPlan::Params::Validate() const {
  Require(Finite(joint_min_rad) && Finite(joint_max_rad) && joint_min_rad < joint_max_rad,
          "joint_min_rad", "must be finite and below joint_max_rad (" + Num(joint_max_rad) + ")",
          joint_min_rad);
  Require(Finite(start_rad) && start_rad >= joint_min_rad && start_rad <= joint_max_rad,
          "start_rad",
          "must lie in the joint range [" + Num(joint_min_rad) + ", " + Num(joint_max_rad) + "]",
          start_rad);
  Require(Finite(end_rad) && end_rad >= joint_min_rad && end_rad <= joint_max_rad, "end_rad",
          "must lie in the joint range [" + Num(joint_min_rad) + ", " + Num(joint_max_rad) + "]",
          end_rad);
  Require(step_per_line_rad > 0.0 && Finite(step_per_line_rad), "step_per_line_rad",
          "must be finite and > 0", step_per_line_rad);
  Require(line_period_s > 0.0 && Finite(line_period_s), "line_period_s", "must be finite and > 0",
          line_period_s);
  Require(max_rate_radps > 0.0 && Finite(max_rate_radps), "max_rate_radps",
          "must be finite and > 0", max_rate_radps);
  Require(settle_s >= 0.0 && Finite(settle_s), "settle_s", "must be finite and >= 0", settle_s);
  const double rate_radps = step_per_line_rad / line_period_s;
  Require(rate_radps <= max_rate_radps, "step_per_line_rad",
          "needs " + Num(rate_radps) + " rad/s at one line per " + Num(line_period_s) +
              " s, above the pan/tilt unit's max_rate_radps " + Num(max_rate_radps),
          step_per_line_rad);
}

HeadSweepPlan HeadSweepPlan::Create(const Params& params, double dt_s) {
  params.Validate();
  Require(dt_s > 0.0 && Finite(dt_s), "dt_s", "must be finite and > 0", dt_s);
  Require(params.line_period_s >= dt_s, "line_period_s",
          "must be at least one physics tick (" + Num(dt_s) + " s)", params.line_period_s);
  Require(params.settle_s >= dt_s, "settle_s",
          "must be at least one physics tick (" + Num(dt_s) + " s)", params.settle_s);

  HeadSweepPlan plan;
  plan.params_ = params;
  plan.dt_s_ = dt_s;
  const double span_rad = params.end_rad - params.start_rad;
  const double direction = span_rad >= 0.0 ? 1.0 : -1.0;
  plan.rate_radps_ = direction * params.step_per_line_rad / params.line_period_s;

  // Lines every step_per_line_rad from start_rad up to (not beyond) end_rad.
  const int n_lines =
      static_cast<int>(std::floor(std::abs(span_rad) / params.step_per_line_rad + 1e-9)) + 1;
  plan.lines_.reserve(static_cast<std::size_t>(n_lines));
  for (int k = 0; k < n_lines; ++k) {
    const double t_nominal_s = params.settle_s + k * params.line_period_s;
    Line line;
    // The state after the step of tick i is at (i + 1) dt; round the nominal time to a tick.
    line.tick = static_cast<int>(std::lround(t_nominal_s / dt_s)) - 1;
    line.t_s = (line.tick + 1) * dt_s;
    line.goal_rad = plan.GoalAt_rad(line.t_s);
    plan.lines_.push_back(line);
  }
  plan.line_at_tick_.assign(static_cast<std::size_t>(plan.duration_ticks()), -1);
  for (int k = 0; k < n_lines; ++k)
    plan.line_at_tick_[static_cast<std::size_t>(plan.lines_[static_cast<std::size_t>(k)].tick)] = k;
  return plan;
}

double HeadSweepPlan::GoalAt_rad(double t_s) const {
  if (t_s <= params_.settle_s) return params_.start_rad;
  const double goal_rad = params_.start_rad + rate_radps_ * (t_s - params_.settle_s);
  return params_.end_rad >= params_.start_rad ? std::min(goal_rad, params_.end_rad)
                                              : std::max(goal_rad, params_.end_rad);
}

double HeadSweepPlan::GoalAtTick_rad(int tick) const { return GoalAt_rad((tick + 1) * dt_s_); }

int HeadSweepPlan::LineAtTick(int tick) const {
  if (tick < 0 || tick >= static_cast<int>(line_at_tick_.size())) return -1;
  return line_at_tick_[static_cast<std::size_t>(tick)];
}

}  // namespace clever::sensors
