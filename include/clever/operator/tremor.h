#pragma once
/// Hand tremor: band-limited Gaussian noise on the six wrench components, in W (moment about the
/// TCP). Each component is white Gaussian noise through a first-order low-pass (discretised
/// exactly, impulse invariant): y[k] = a y[k-1] + sigma sqrt(1 - a^2) n[k], a = exp(-2 pi f_b dt),
/// n ~ N(0, 1), started from the stationary distribution, so its std is sigma from the first tick
/// and its autocorrelation at lag tau is exp(-2 pi f_b tau) (a -3 dB bandwidth of about f_b for f_b
/// << 1/dt).
#include "clever/core/rng.h"
#include "clever/core/types.h"

namespace clever::op {

class Tremor {
 public:
  struct Params {
    double force_std_N = 0.0;    ///< Stationary std per force axis (>= 0; 0 = no tremor).
    double torque_std_Nm = 0.0;  ///< Stationary std per moment axis (>= 0).
    double bandwidth_hz = 5.0;   ///< f_b, > 0 and below half the tick rate.
    /// Throws clever::InputError naming the field and the bound; `dt_s` is the tick period.
    void Validate(double dt_s) const;
  };

  /// Validates `params`. Pass Rng(seed, "tremor").
  Tremor(const Params& params, double dt_s, Rng rng);

  /// The tremor wrench of the next tick. Draws six normals per call, whatever the std.
  Wrench Step();

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  Rng rng_;
  double a_ = 0.0;                // pole
  double innovation_gain_ = 0.0;  // sqrt(1 - a^2): keeps the variance stationary
  bool started_ = false;
  Eigen::Matrix<double, 6, 1> y_ = Eigen::Matrix<double, 6, 1>::Zero();
};

}  // namespace clever::op
