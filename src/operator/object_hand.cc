#include "clever/operator/object_hand.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "check.h"

namespace clever::op {
namespace {

std::int64_t Ticks(double t_s, double dt_s) {
  return static_cast<std::int64_t>(std::llround(t_s / dt_s));
}

// 0 -> 1 over [0, 1], smooth at both ends.
double Blend(double x) {
  const double c = std::clamp(x, 0.0, 1.0);
  return 0.5 - 0.5 * std::cos(kPi * c);
}

void RequireIn(double v, double lo, double hi, const std::string& key) {
  if (!(v >= lo && v <= hi)) {
    throw InputError("", 0, key,
                     "must be in [" + internal::Num(lo) + ", " + internal::Num(hi) + "], got " +
                         internal::Num(v));
  }
}

// The rotation vector (axis times angle) of R.
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

}  // namespace

const char* ToString(HandPhase phase) {
  switch (phase) {
    case HandPhase::kAway:
      return "away";
    case HandPhase::kLifting:
      return "lifting";
    case HandPhase::kCarrying:
      return "carrying";
    case HandPhase::kLetGo:
      return "let go";
    case HandPhase::kSlipped:
      return "slipped";
  }
  return "?";
}

void ObjectHand::Params::Validate() const {
  internal::RequirePositive(dt_s, "dt_s");
  RequireIn(object_mass_kg, 0.01, 100.0, "object_mass_kg");
  internal::RequireAtLeastZero(grip_at_s, "grip_at_s");
  RequireIn(reaction_delay_s, 0.0, 1.0, "reaction_delay_s");
  RequireIn(ramp_s, 0.01, 60.0, "ramp_s");
  RequireIn(target_fraction, 0.0, 2.0, "target_fraction");
  internal::RequireFinite(hesitate_at_s, "hesitate_at_s");
  RequireIn(hesitate_drop_s, 0.01, 10.0, "hesitate_drop_s");
  RequireIn(hesitate_s, 0.0, 60.0, "hesitate_s");
  RequireIn(hesitate_fraction, 0.0, 2.0, "hesitate_fraction");
  internal::RequireFinite(let_go_at_s, "let_go_at_s");
  RequireIn(shake_amplitude_N, 0.0, 200.0, "shake_amplitude_N");
  if (!(shake_frequency_hz > 0.0 && shake_frequency_hz < 0.5 / dt_s))
    throw InputError(
        "", 0, "shake_frequency_hz",
        "must be in (0, half the tick rate), got " + internal::Num(shake_frequency_hz));
  RequireIn(stiffness_N_per_m, 0.0, 5000.0, "stiffness_N_per_m");
  RequireIn(damping_Ns_per_m, 0.0, 500.0, "damping_Ns_per_m");
  RequireIn(rot_stiffness_Nm_per_rad, 0.0, 500.0, "rot_stiffness_Nm_per_rad");
  RequireIn(rot_damping_Nms_per_rad, 0.0, 50.0, "rot_damping_Nms_per_rad");
  RequireIn(correction_rate_per_s, 0.0, 20.0, "correction_rate_per_s");
  RequireIn(grip_strength_N, 1.0, 2000.0, "grip_strength_N");
  RequireIn(slip_s, 0.001, 1.0, "slip_s");
  if (!carry_W_m.allFinite() || carry_W_m.norm() > 2.0)
    throw InputError("", 0, "carry_W_m", "must be finite and at most 2 m long");
  RequireIn(carry_s, 0.01, 60.0, "carry_s");
  tremor.Validate(dt_s);
}

ObjectHand::ObjectHand(const Params& params, std::uint64_t seed)
    : params_(params),
      seen_(std::max<std::int64_t>(0, Ticks(params.reaction_delay_s, params.dt_s))),
      tremor_(params.tremor, params.dt_s, Rng(seed, "object_hand_tremor")) {
  params_.Validate();
  grip_tick_ = Ticks(params_.grip_at_s, params_.dt_s);
  delay_ticks_ = Ticks(params_.reaction_delay_s, params_.dt_s);
  slip_ticks_ = std::max<std::int64_t>(1, Ticks(params_.slip_s, params_.dt_s));
  carry_ticks_ = std::max<std::int64_t>(1, Ticks(params_.carry_s, params_.dt_s));
}

double ObjectHand::ProfileFraction(double u) const {
  const Params& p = params_;
  if (p.let_go_at_s >= 0.0 && u >= p.let_go_at_s) return 0.0;
  double f = p.target_fraction * Blend(u / p.ramp_s);
  if (p.hesitate_at_s >= 0.0 && u >= p.hesitate_at_s) {
    const double at = p.hesitate_at_s;
    const double down_end = at + p.hesitate_drop_s;
    const double up_begin = down_end + p.hesitate_s;
    const double before = p.target_fraction * Blend(at / p.ramp_s);
    if (u < down_end) {
      f = before + (p.hesitate_fraction - before) * Blend((u - at) / p.hesitate_drop_s);
    } else if (u < up_begin) {
      f = p.hesitate_fraction;
    } else {
      f = p.hesitate_fraction +
          (p.target_fraction - p.hesitate_fraction) * Blend((u - up_begin) / p.ramp_s);
    }
  }
  return f;
}

Wrench ObjectHand::Step(std::int64_t tick, const Seen& seen) {
  const Params& p = params_;
  Observation obs;
  obs.X_W_tcp = seen.X_W_com;
  obs.v_tcp_W = seen.v_W_mps;
  obs.w_tcp_W = seen.w_W_radps;
  seen_.Push(tick, obs);
  const Wrench tremor = tremor_.Step();  // drawn every tick: the sequence ignores the script
  if (seen.jaws_open && jaws_open_tick_ < 0) jaws_open_tick_ = tick;

  const double weight_N = p.object_mass_kg * kGravity_mps2;
  const double u = static_cast<double>(tick - grip_tick_) * p.dt_s;
  if (phase_ == HandPhase::kAway && tick >= grip_tick_) {
    phase_ = HandPhase::kLifting;
    X_set_ = seen.X_W_com;
  }
  // Walking away is a hand-over that did not happen: once carrying, the worker keeps the object.
  if (phase_ == HandPhase::kLifting && p.let_go_at_s >= 0.0 && u >= p.let_go_at_s)
    phase_ = HandPhase::kLetGo;
  if (phase_ == HandPhase::kLifting && jaws_open_tick_ >= 0 &&
      tick >= jaws_open_tick_ + delay_ticks_) {
    phase_ = HandPhase::kCarrying;
    release_seen_tick_ = tick;
    carry_from_W_ = seen_.Delayed(delay_ticks_).X_W_tcp.p;
  }

  Wrench w;
  switch (phase_) {
    case HandPhase::kAway:
    case HandPhase::kLetGo:
    case HandPhase::kSlipped:
      fraction_ = 0.0;
      last_ = w;
      return w;
    case HandPhase::kLifting:
      fraction_ = ProfileFraction(u);
      break;
    case HandPhase::kCarrying: {
      // The whole weight now, blended from the lift over the reaction time; the set-point moves on.
      fraction_ = 1.0;
      const double c =
          Blend(static_cast<double>(tick - release_seen_tick_) / static_cast<double>(carry_ticks_));
      const Observation& late = seen_.Delayed(delay_ticks_);
      z_correction_m_ += p.correction_rate_per_s *
                         ((carry_from_W_.z() + c * p.carry_W_m.z()) - late.X_W_tcp.p.z()) * p.dt_s;
      X_set_.p = carry_from_W_ + c * p.carry_W_m + Eigen::Vector3d(0, 0, z_correction_m_);
      break;
    }
  }
  const Eigen::Vector3d e_p = X_set_.p - seen.X_W_com.p;
  const Eigen::Vector3d e_r = RotationVector(X_set_.R * seen.X_W_com.R.transpose());
  w.force_N = Eigen::Vector3d(0, 0, fraction_ * weight_N) + p.stiffness_N_per_m * e_p -
              p.damping_Ns_per_m * seen.v_W_mps + tremor.force_N;
  w.force_N.y() += p.shake_amplitude_N * std::sin(2.0 * kPi * p.shake_frequency_hz * u);
  w.torque_Nm = p.rot_stiffness_Nm_per_rad * e_r - p.rot_damping_Nms_per_rad * seen.w_W_radps +
                tremor.torque_Nm;

  const double demand_N = w.force_N.norm();
  if (demand_N > p.grip_strength_N) {
    if (phase_ == HandPhase::kLifting) {
      w.force_N *= p.grip_strength_N / demand_N;  // pushes no harder than its grip holds
    } else if (++over_strength_ticks_ >= slip_ticks_) {
      phase_ = HandPhase::kSlipped;
      slip_tick_ = tick;
      fraction_ = 0.0;
      last_ = Wrench{};
      return last_;
    }
  } else {
    over_strength_ticks_ = 0;
  }
  last_ = w;
  return w;
}

}  // namespace clever::op
