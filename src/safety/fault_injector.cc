#include "clever/safety/fault_injector.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "clever/core/error.h"

namespace clever::safety {

const char* FaultName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kFtDrift:
      return "ft_drift";
    case FaultKind::kFtNoiseBurst:
      return "ft_noise_burst";
    case FaultKind::kFtOverload:
      return "ft_overload";
    case FaultKind::kFtStale:
      return "ft_stale";
    case FaultKind::kOdometrySlip:
      return "odometry_slip";
    case FaultKind::kBridgeLate:
      return "bridge_late";
    case FaultKind::kBridgeMissed:
      return "bridge_missed";
    case FaultKind::kJointStuck:
      return "joint_stuck";
    case FaultKind::kGripperSlip:
      return "gripper_slip";
  }
  return "?";
}

void FaultInjector::Params::Validate() const {
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const Fault& f = faults[i];
    const std::string key = "faults[" + std::to_string(i) + "]";
    auto bad = [&key](const std::string& what) { throw InputError("", 0, key, what); };
    if (!(std::isfinite(f.start_s) && f.start_s >= 0.0)) bad("start_s must be finite and >= 0");
    if (!(std::isfinite(f.duration_s) && f.duration_s > 0.0))
      bad("duration_s must be finite and > 0");
    if (!f.force_N.allFinite() || !f.torque_Nm.allFinite())
      bad("force_N and torque_Nm must be finite");
    if (!(f.noise_force_N >= 0.0 && std::isfinite(f.noise_force_N)) ||
        !(f.noise_torque_Nm >= 0.0 && std::isfinite(f.noise_torque_Nm)))
      bad("noise_force_N and noise_torque_Nm must be finite and >= 0");
    if (!(f.slip_fraction > -1.0 && f.slip_fraction <= 10.0))
      bad("slip_fraction must lie in (-1, 10]");
    if (f.wheel != 0 && f.wheel != 1) bad("wheel must be 0 (left) or 1 (right)");
    if (!(f.delay_s >= 0.0 && f.delay_s <= 10.0)) bad("delay_s must lie in [0, 10] s");
    if (f.joint < 1 || f.joint > 7) bad("joint must be 1..7");
  }
}

FaultInjector::FaultInjector(Params params, Rng rng) : params_(std::move(params)), rng_(rng) {
  params_.Validate();
}

Wrench FaultInjector::BeforeFtSensor(double t_s, const Wrench& ideal_S) {
  Wrench w = ideal_S;
  for (const Fault& f : params_.faults) {
    switch (f.kind) {
      case FaultKind::kFtDrift: {
        // The drift goes on for the window and the bias it built stays (gauges do not un-drift).
        if (t_s < f.start_s) break;
        const double dt = std::min(t_s - f.start_s, f.duration_s);
        w.force_N += dt * f.force_N;
        w.torque_Nm += dt * f.torque_Nm;
        break;
      }
      case FaultKind::kFtNoiseBurst:
        if (!f.ActiveAt(t_s)) break;
        for (int a = 0; a < 3; ++a) {
          w.force_N[a] += rng_.Normal(0.0, f.noise_force_N);
          w.torque_Nm[a] += rng_.Normal(0.0, f.noise_torque_Nm);
        }
        break;
      case FaultKind::kFtOverload:
        if (!f.ActiveAt(t_s)) break;
        w.force_N += f.force_N;
        w.torque_Nm += f.torque_Nm;
        break;
      default:
        break;
    }
  }
  return w;
}

bool FaultInjector::FtStale(double t_s) const {
  return std::any_of(params_.faults.begin(), params_.faults.end(), [t_s](const Fault& f) {
    return f.kind == FaultKind::kFtStale && f.ActiveAt(t_s);
  });
}

std::array<double, 2> FaultInjector::ApplyEncoders(double t_s,
                                                   const std::array<double, 2>& true_rad) {
  if (!has_encoders_) {
    has_encoders_ = true;
    last_true_rad_ = true_rad;
    out_rad_ = true_rad;
    return out_rad_;
  }
  for (int wheel = 0; wheel < 2; ++wheel) {
    double gain = 1.0;
    for (const Fault& f : params_.faults) {
      if (f.kind == FaultKind::kOdometrySlip && f.wheel == wheel && f.ActiveAt(t_s))
        gain += f.slip_fraction;
    }
    out_rad_[wheel] += gain * (true_rad[wheel] - last_true_rad_[wheel]);
  }
  last_true_rad_ = true_rad;
  return out_rad_;
}

FaultInjector::Delivery FaultInjector::BridgeDelivery(double t_s) const {
  Delivery d;
  for (const Fault& f : params_.faults) {
    if (!f.ActiveAt(t_s)) continue;
    if (f.kind == FaultKind::kBridgeMissed) d.dropped = true;
    if (f.kind == FaultKind::kBridgeLate) d.delay_s = std::max(d.delay_s, f.delay_s);
  }
  return d;
}

int FaultInjector::StuckJoint(double t_s) const {
  for (const Fault& f : params_.faults) {
    if (f.kind == FaultKind::kJointStuck && f.ActiveAt(t_s)) return f.joint - 1;
  }
  return -1;
}

bool FaultInjector::GripperSlipping(double t_s) const {
  return std::any_of(params_.faults.begin(), params_.faults.end(), [t_s](const Fault& f) {
    return f.kind == FaultKind::kGripperSlip && f.ActiveAt(t_s);
  });
}

std::string FaultInjector::ActiveNames(double t_s) const {
  std::string names;
  for (const Fault& f : params_.faults) {
    const bool active = f.kind == FaultKind::kFtDrift ? t_s >= f.start_s : f.ActiveAt(t_s);
    if (!active) continue;
    if (!names.empty()) names += ", ";
    names += FaultName(f.kind);
  }
  return names;
}

}  // namespace clever::safety
