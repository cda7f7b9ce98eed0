#include "clever/control/intention.h"

#include <cmath>
#include <string>

#include "clever/core/error.h"
#include "clever/core/types.h"

namespace clever::control {

void Intention::Params::Validate() const {
  if (!(std::isfinite(rho_per_N2m) && rho_per_N2m > 0.0)) {
    throw InputError("Intention.rho_per_N2m must be finite and > 0, got " +
                     std::to_string(rho_per_N2m));
  }
  if (!std::isfinite(epsilon_N2m)) {
    throw InputError("Intention.epsilon_N2m must be finite, got " + std::to_string(epsilon_N2m));
  }
}

Intention::Intention(const Params& params) : params_(params) { params_.Validate(); }

double Intention::Kappa(double F_y_N, double M_z_Nm) const {
  const double product_N2m = F_y_N * M_z_Nm;
  if (!std::isfinite(product_N2m)) return 0.0;
  return -std::atan(params_.rho_per_N2m * (product_N2m - params_.epsilon_N2m)) / kPi + 0.5;
}

}  // namespace clever::control
