#pragma once
/// A discrete Butterworth low-pass of order 1 or 2 for one channel: the analog prototype mapped by
/// the bilinear transform with the cutoff pre-warped, so the gain is exactly 1 at DC and 1/sqrt(2)
/// at `cutoff_hz`. Pure code, no allocation: safe in the step loop.

namespace clever::sensors {

class ButterworthLowPass {
 public:
  struct Params {
    double cutoff_hz = 10.0;         ///< -3 dB frequency; must lie in (0, sample_rate_hz / 2).
    double sample_rate_hz = 1000.0;  ///< Rate at which Filter() is called.
    int order = 2;                   ///< 1 or 2.
    /// Throws clever::InputError naming the field and the bound.
    void Validate() const;
  };

  /// Validates `params`.
  explicit ButterworthLowPass(const Params& params);

  /// Filters one sample. The first sample after construction or Reset() sets the filter at rest on
  /// that value (as if it had been held forever), so there is no start-up transient from zero.
  double Filter(double x);

  /// Forgets the history; the next sample primes the state again.
  void Reset() { primed_ = false; }

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  // y[k] = b0 x[k] + b1 x[k-1] + b2 x[k-2] - a1 y[k-1] - a2 y[k-2]  (a0 normalised to 1).
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
  bool primed_ = false;
};

}  // namespace clever::sensors
