#include "clever/safety/safety_monitor.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "clever/core/error.h"

namespace clever::safety {

namespace {
const char* kAxis[6] = {"fx", "fy", "fz", "mx", "my", "mz"};

int TicksOf(double s, double dt_s) { return std::max(1, static_cast<int>(std::lround(s / dt_s))); }
}  // namespace

SafetyMonitor::SafetyMonitor(const Params& params, double dt_s)
    : params_(params),
      window_ticks_(TicksOf(params.ft_window_s, dt_s)),
      tracking_ticks_(TicksOf(params.tracking_time_s, dt_s)),
      steps_sq_(static_cast<std::size_t>(window_ticks_), Vector6::Zero()) {}

SafetyMonitor::Peaks SafetyMonitor::peaks() const {
  Peaks p = peaks_;
  p.ft_step_rms_N = std::sqrt(std::max(0.0, peak_ms_N2_));
  p.ft_step_rms_Nm = std::sqrt(std::max(0.0, peak_ms_Nm2_));
  return p;
}

void SafetyMonitor::TripNow(double t_s, std::string cause) {
  if (tripped() || !params_.enabled) return;  // off: the peaks only
  trip_.t_s = t_s;
  trip_.cause = std::move(cause);
}

bool SafetyMonitor::Check(const Reading& r) {
  const bool was_tripped = tripped();

  // The F/T reading: finite, not clipped, changing as a noisy sensor does, not as noise bursts.
  const bool finite = r.ft_S.force_N.allFinite() && r.ft_S.torque_Nm.allFinite();
  if (!finite) TripNow(r.t_s, "the F/T reading is not a number");
  if (finite && r.ft_saturated && params_.trip_on_saturation)
    TripNow(r.t_s, "the F/T sensor saturated (an axis at its range)");
  if (finite && has_last_ft_) {
    Vector6 d;
    d << r.ft_S.force_N - last_ft_S_.force_N, r.ft_S.torque_Nm - last_ft_S_.torque_Nm;
    const Vector6 sq = d.cwiseProduct(d);
    steps_sq_sum_ += sq - steps_sq_[steps_next_];
    steps_sq_[steps_next_] = sq;
    steps_next_ = (steps_next_ + 1) % steps_sq_.size();
    steps_count_ = std::min(steps_count_ + 1, steps_sq_.size());
    if (steps_count_ == steps_sq_.size()) {
      // Mean squares against squared limits: a square root only for the peaks and a message.
      const double n = static_cast<double>(steps_count_);
      const double force_ms = steps_sq_sum_.head<3>().maxCoeff() / n;
      const double torque_ms = steps_sq_sum_.tail<3>().maxCoeff() / n;
      peak_ms_N2_ = std::max(peak_ms_N2_, force_ms);
      peak_ms_Nm2_ = std::max(peak_ms_Nm2_, torque_ms);
      const double lf = params_.ft_max_step_rms_N, lt = params_.ft_max_step_rms_Nm;
      if ((force_ms > lf * lf || torque_ms > lt * lt) && !tripped()) {
        int a = 0;
        const bool force = force_ms > lf * lf;
        if (force) {
          steps_sq_sum_.head<3>().maxCoeff(&a);
        } else {
          steps_sq_sum_.tail<3>().maxCoeff(&a);
          a += 3;
        }
        std::ostringstream why;
        why << "the F/T reading is noisier than a sensor and a hand give: " << kAxis[a]
            << " changes by " << std::sqrt(std::max(0.0, steps_sq_sum_[a]) / n)
            << (force ? " N" : " N m") << " RMS per sample over " << params_.ft_window_s
            << " s (limit " << (force ? lf : lt) << ")";
        TripNow(r.t_s, why.str());
      }
    }
    const bool same = d.isZero(0.0);
    identical_ = same ? identical_ + 1 : 0;
    peaks_.ft_identical_samples = std::max(peaks_.ft_identical_samples, identical_ + 1);
    if (r.ft_has_noise && identical_ + 1 >= params_.ft_stale_samples && !tripped()) {
      std::ostringstream why;
      why << "the F/T reading is stale: " << identical_ + 1 << " identical samples in a row";
      TripNow(r.t_s, why.str());
    }
  }
  if (finite) {
    last_ft_S_ = r.ft_S;
    has_last_ft_ = true;
  }
  peaks_.user_force_N = std::max(peaks_.user_force_N, r.user_force_N);
  if (r.user_force_N > params_.max_user_force_N && !tripped()) {
    std::ostringstream why;
    why << "the estimated user force, " << r.user_force_N << " N, is more than a hand gives ("
        << params_.max_user_force_N << " N): a drifted or overloaded F/T sensor";
    TripNow(r.t_s, why.str());
  }

  // The joints follow their setpoints.
  const Eigen::Matrix<double, 7, 1> err = (r.q_setpoint_rad - r.q_rad).cwiseAbs();
  int joint = 0;
  const double worst = err.maxCoeff(&joint);
  peaks_.tracking_error_rad = std::max(peaks_.tracking_error_rad, worst);
  tracking_over_ticks_ = worst > params_.max_tracking_error_rad ? tracking_over_ticks_ + 1 : 0;
  if (tracking_over_ticks_ >= tracking_ticks_ && !tripped()) {
    std::ostringstream why;
    why << "joint " << joint + 1 << " stopped tracking: " << worst << " rad from its setpoint for "
        << params_.tracking_time_s << " s (limit " << params_.max_tracking_error_rad << " rad)";
    TripNow(r.t_s, why.str());
  }

  // The 4 Hz link.
  const double gap = r.since_bridge_goal_s / r.control_period_s;
  peaks_.bridge_gap_periods = std::max(peaks_.bridge_gap_periods, gap);
  if (gap > params_.bridge_timeout_periods && !tripped()) {
    std::ostringstream why;
    why << "no goal reached the arm for " << r.since_bridge_goal_s << " s ("
        << params_.bridge_timeout_periods << " control periods allowed)";
    TripNow(r.t_s, why.str());
  }

  // The held object stays between the jaws.
  if (!r.jaws_commanded_closed) {
    grip_width_m_ = -1.0;
  } else if (r.holding) {
    grip_width_m_ =
        grip_width_m_ < 0.0 ? r.gripper_opening_m : std::min(grip_width_m_, r.gripper_opening_m);
  }
  if (grip_width_m_ >= 0.0 && r.gripper_opening_m < grip_width_m_ - params_.grip_loss_m &&
      !tripped()) {
    std::ostringstream why;
    why << "the gripper lost its object: the jaws closed to " << r.gripper_opening_m
        << " m per finger, " << grip_width_m_ - r.gripper_opening_m << " m past the grip";
    TripNow(r.t_s, why.str());
  }
  return !was_tripped && tripped();
}

}  // namespace clever::safety
