#pragma once
/// Moving the virtual preferred point, equation 16 (section 4.6).

namespace clever::control {

/// Integrates the sideways offset `P Δr_pref,y` of the preferred point from the user's F_y,
/// weighted by kappa (equation 15). The offset goes into
/// PlatformController::Input::delta_r_pref_P.y().
class VirtualPreferredPoint {
 public:
  struct Params {
    /// h: offset per control period at |F_y| >= F_max and kappa = 1. 0.025 m per period is 0.1 m/s
    /// at 4 Hz, the pace of the slow shunting of section 4.7 (the paper determined h by
    /// experiment).
    double h_m = 0.025;
    double F_max_N =
        40.0;  ///< saturation force of the dead band (as ForceGuidance::Params::F_max_N).
    /// |offset| is clamped here: 1.0 m is about the arm's reach, beyond which the platform would
    /// turn about a point the arm cannot hold the tool at.
    double offset_limit_m = 1.0;
    /// Throws InputError naming the field and its bound.
    void Validate() const;
  };

  struct State {
    double delta_r_pref_y_m = 0.0;  ///< `P Δr_pref,y`.
  };

  struct Result {
    double delta_r_pref_y_m = 0.0;  ///< the new offset.
    bool clamped = false;           ///< the offset hit ±offset_limit_m.
    bool input_rejected = false;    ///< kappa or F_y not finite: offset held.
  };

  /// Validates `params` (throws InputError).
  explicit VirtualPreferredPoint(const Params& params);

  /// Equation 16: `Δr(t + 1/f_c) = Δr(t) + kappa h sign(F_y) e^(1 - F_max/|F_y|)`, clamped to
  /// ±offset_limit_m. kappa is clamped to [0, 1].
  [[nodiscard]] Result Step(double kappa, double F_y_N);

  void Reset() { state_ = State{}; }
  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  State state_;
};

}  // namespace clever::control
