#pragma once
/// The smooth dead band of equations 1, 3 and 16 (section 4.1).

namespace clever::control {

/// `sign(v) e^(1 - max/|v|)` with |v| saturated at `max` (equations 1, 3, 16).
/// Returns exactly 0 at v = 0 (the limit of the expression), ±1 at and beyond |v| = max, and stays
/// below e^-9 ≈ 1.2e-4 for |v| < max/10: small, noisy readings are filtered out.
/// Precondition: max > 0 (checked by the Params::Validate() of each caller). A non-finite `value`
/// returns 0 so that a bad sample never commands a step.
double SmoothDeadBand(double value, double max);

}  // namespace clever::control
