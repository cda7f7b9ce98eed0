#pragma once
/// Model of the wrist force/torque sensor over the ideal MuJoCo reading.
///
/// Frame and sign: the input and the output are expressed in the sensor frame S, torque about the
/// origin of S. The sign is MuJoCo's: the wrench the parent (arm side) exerts on the child subtree
/// (gripper side). A hand pushing the gripper with +20 N along W y reads about -20 N along y (for S
/// aligned with W); the gripper's own weight reads +m g along S z when S z points up.
///
/// Signal chain, per sample, in the order of a real sensor (analog gauges, ADC, digital filter):
///   raw = ideal + bias + noise      (bias constant; noise Gaussian, independent per axis and
///   sample) adc = clamp(raw, -range, range) (per axis; saturated() reports whether any axis was
///   clipped) out = low-pass(adc)             (optional Butterworth, discretised at sample_rate_hz)
/// Clipping comes before the filter because the ADC clips what the gauges deliver; the filter then
/// smooths the clipped signal, so a saturated sample is flagged even if the filtered output is
/// below the range.
#include <array>
#include <cstdint>

#include "clever/core/rng.h"
#include "clever/core/types.h"
#include "clever/sensors/butterworth_low_pass.h"

namespace clever::sensors {

class FtSensorModel {
 public:
  struct Params {
    Eigen::Vector3d bias_force_N = Eigen::Vector3d::Zero();  ///< Offset added to the force, in S.
    Eigen::Vector3d bias_torque_Nm =
        Eigen::Vector3d::Zero();     ///< Offset added to the torque, in S.
    double noise_force_N = 0.0;      ///< Gaussian standard deviation per force axis (>= 0).
    double noise_torque_Nm = 0.0;    ///< Gaussian standard deviation per torque axis (>= 0).
    double range_force_N = 400.0;    ///< Full scale per force axis (> 0): |f_i| is clamped to it.
    double range_torque_Nm = 40.0;   ///< Full scale per torque axis (> 0).
    double lowpass_cutoff_hz = 0.0;  ///< 0 = no filter; else in (0, sample_rate_hz / 2).
    int lowpass_order = 2;           ///< Butterworth order, 1 or 2 (used when the filter is on).
    double sample_rate_hz = 1000.0;  ///< Rate at which Measure() is called (> 0).
    /// Throws clever::InputError naming the field and the bound.
    void Validate() const;
  };

  /// Noise drawn from `rng` (pass e.g. Rng(seed, "ft_noise")). Validates `params`.
  FtSensorModel(const Params& params, Rng rng);
  /// Noise drawn from Rng(seed, "ft_noise").
  FtSensorModel(const Params& params, std::uint64_t seed);

  /// One sample: the measured wrench in S from the ideal one in S. Call once per sample period.
  Wrench Measure(const Wrench& ideal_S);

  /// Whether any axis of the last sample was clipped at its range (before the filter).
  [[nodiscard]] bool saturated() const { return saturated_; }

  /// Forgets the filter history (the next sample primes it). The noise stream goes on.
  void Reset();

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  Rng rng_;
  bool filter_on_ = false;
  std::array<ButterworthLowPass, 6> filters_;  // fx fy fz tx ty tz
  bool saturated_ = false;
};

}  // namespace clever::sensors
