// Links the installed clever::control and checks equation 15 against its closed form.
#include <cmath>
#include <iostream>

#include "clever/build_info.h"
#include "clever/control/intention.h"

int main() {
  const clever::control::Intention intention({/*rho_per_N2m=*/1.0, /*epsilon_N2m=*/-50.0});
  // kappa = -atan(rho (F_y M_z - epsilon)) / pi + 1/2: exactly 1/2 at F_y M_z = epsilon (10 N x -5
  // Nm); 1/4 at F_y M_z - epsilon = 1 (F_y = 1 N, M_z = -49 Nm): -atan(1) / pi + 1/2 = -1/4 + 1/2.
  const double at_threshold = intention.Kappa(10.0, -5.0);
  const double one_above = intention.Kappa(1.0, -49.0);
  std::cout << "clever " << CLEVER_VERSION_STRING << ": kappa(10, -5) = " << at_threshold
            << ", kappa(1, -49) = " << one_above << "\n";
  const bool ok = std::abs(at_threshold - 0.5) < 1e-12 && std::abs(one_above - 0.25) < 1e-12;
  return ok ? 0 : 1;
}
