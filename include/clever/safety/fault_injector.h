#pragma once
/// Faults injected into a run (issue 18): what a reading, a bridge tick, a joint drive or the
/// gripper does wrong, and when. MuJoCo-free: the runner asks at every tick what is wrong now
/// and applies it where the fault acts (the F/T reading after the sensor model, the wheel
/// encoders before odometry, the arm bridge's goal delivery, a joint's servo setpoint, the
/// gripper's hold).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "clever/core/rng.h"
#include "clever/core/types.h"

namespace clever::safety {

enum class FaultKind {
  kFtDrift,       ///< the F/T bias grows at force_N / torque_Nm per second (gauge drift)
  kFtNoiseBurst,  ///< extra Gaussian noise of noise_force_N / noise_torque_Nm per axis
  kFtOverload,    ///< force_N / torque_Nm added before the sensor's range: it saturates
  kFtStale,       ///< the reading stops updating: the last good sample repeats (dropout)
  kOdometrySlip,  ///< a wheel's encoder counts slip_fraction more than its ground travel
  kBridgeLate,    ///< each 4 Hz goal reaches the arm delay_s late
  kBridgeMissed,  ///< the 4 Hz goals of the window never reach the arm
  kJointStuck,    ///< joint `joint`'s drive stops following its setpoint (holds where it is)
  kGripperSlip,   ///< the gripper's hold gives way: the object is left to the pads' friction
};

struct Fault {
  FaultKind kind = FaultKind::kFtDrift;
  double start_s = 0.0;
  double duration_s = 1.0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();    ///< drift rate (N/s) or overload (N), S
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();  ///< ... (N m/s or N m), S
  double noise_force_N = 0.0;                           ///< burst: standard deviation per axis
  double noise_torque_Nm = 0.0;
  double slip_fraction = 0.2;  ///< slip: extra encoder travel per unit of ground travel
  int wheel = 0;               ///< slip: 0 left, 1 right
  double delay_s = 0.1;        ///< late bridge ticks
  int joint = 1;               ///< stuck joint, 1..7
  [[nodiscard]] bool ActiveAt(double t_s) const {
    return t_s >= start_s && t_s < start_s + duration_s;
  }
};

/// The faults' names as the scenario spells them (ft_drift, ...).
const char* FaultName(FaultKind kind);

class FaultInjector {
 public:
  struct Params {
    std::vector<Fault> faults;
    /// Throws clever::InputError naming the fault (its index) and the bound.
    void Validate() const;
  };

  /// Burst noise drawn from `rng` (pass Rng(seed, "fault_noise")).
  FaultInjector(Params params, Rng rng);

  [[nodiscard]] bool empty() const { return params_.faults.empty(); }

  /// The wrench the F/T sensor's gauges see at t_s, in S, from the ideal one: drift, burst noise
  /// and overload added (the sensor model then adds its bias and noise, clips at its range and
  /// filters, so an overload saturates as a real one does). Call once per F/T sample, in order.
  Wrench BeforeFtSensor(double t_s, const Wrench& ideal_S);

  /// Whether the F/T reading of t_s is stale: the interface repeats the last sample it had.
  [[nodiscard]] bool FtStale(double t_s) const;

  /// The wheel encoders (left, right, rad) as odometry reads them at t_s: a slipping wheel's
  /// increments grow by its slip fraction. Call once per physics tick, in time order.
  std::array<double, 2> ApplyEncoders(double t_s, const std::array<double, 2>& true_rad);

  /// What becomes of a 4 Hz goal sent at t_s: dropped, or delivered this much later (0: now).
  struct Delivery {
    bool dropped = false;
    double delay_s = 0.0;
  };
  [[nodiscard]] Delivery BridgeDelivery(double t_s) const;

  /// The joint (0-based) whose drive stops following at t_s, or -1.
  [[nodiscard]] int StuckJoint(double t_s) const;

  /// Whether the gripper's hold gives way at t_s.
  [[nodiscard]] bool GripperSlipping(double t_s) const;

  /// The faults active at t_s, by name, comma-separated ("" when none).
  [[nodiscard]] std::string ActiveNames(double t_s) const;

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  Rng rng_;
  std::array<double, 2> last_true_rad_{};
  std::array<double, 2> out_rad_{};
  bool has_encoders_ = false;
};

}  // namespace clever::safety
