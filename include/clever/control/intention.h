#pragma once
/// The user's intention, equation 15 (section 4.5): the membership kappa of a (F_y, M_z) pair in
/// the "move the posture" regions of Figure 7. Equation 16 (moving the virtual preferred point) is
/// in virtual_preferred_point.h, included here for convenience.
#include "clever/control/virtual_preferred_point.h"

namespace clever::control {

class Intention {
 public:
  struct Params {
    double rho_per_N2m = 1.0;    ///< smoothness ρ (section 4.7: 1).
    double epsilon_N2m = -50.0;  ///< threshold ε on F_y M_z (section 4.7: -50 N²m).
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  /// Validates `params` (throws InputError).
  explicit Intention(const Params& params);

  /// Equation 15: `kappa = -atan(ρ (F_y M_z - ε)) / π + 1/2`, in (0, 1). kappa → 1 for F_y M_z ≪ ε
  /// (force and moment of opposite sign, Figure 5b: turn the platform about the grasp), → 0 for
  /// F_y M_z ≫ ε, exactly 1/2 at F_y M_z = ε. `F_y_N`, `M_z_Nm` in P, moment about the TCP.
  /// A non-finite input returns 0 (classic guidance).
  [[nodiscard]] double Kappa(double F_y_N, double M_z_Nm) const;

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace clever::control
