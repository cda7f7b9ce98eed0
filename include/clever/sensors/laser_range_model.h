#pragma once
/// Model of a 2D time-of-flight laser range finder (SICK LMS 200/291 class) over ideal ranges: the
/// fan of beam directions of one scan line, and what the device reports for a true range (range
/// limits, Gaussian range noise, quantisation, dropouts). MuJoCo-free: the ray casts that give the
/// true ranges live in sim/laser_scanner.h.
///
/// Frame: the beams of one line lie in a plane of the scanner frame L (a model site), at angles
/// `RayAngle_rad(i)` from L's +x, counter-clockwise about L's +z (plane kXY: direction
/// (cos a, sin a, 0)) or about L's -y (plane kXZ: direction (cos a, 0, sin a), + = up). Ray 0 is
/// the most negative angle (-field/2: right, or down).
///
/// Reported ranges follow ROS REP 117: a valid return is a finite range in metres; no return
/// (nothing within the maximum range) is +inf; a target closer than the minimum range is -inf; a
/// dropout (the device saw a target but gave no valid echo) is NaN. `status` says which.
#include <cstdint>

#include "clever/core/rng.h"

namespace clever::sensors {

/// The plane of the scanner frame in which the beams of one line fan out.
enum class ScanPlane {
  kXY,  ///< about L's z: a horizontal fan for a level site (platform laser, nodding head scanner)
  kXZ,  ///< about L's y: a vertical fan (for a sweep by the pan joint)
};

enum class RangeStatus {
  kValid,     ///< a finite, noisy, quantised range
  kNoReturn,  ///< nothing hit within max_range_m: +inf
  kTooClose,  ///< hit closer than min_range_m: -inf
  kDropout,   ///< a target was in range but the echo was lost: NaN
};

/// One beam's report.
struct RangeReading {
  double range_m = 0.0;
  RangeStatus status = RangeStatus::kNoReturn;
};

class LaserRangeModel {
 public:
  /// Figures of a SICK LMS 200 in its 8 m / mm mode unless noted. Source: SICK, "LMS200/211/221/291
  /// Laser Measurement Systems, Technical Description" (8008970, 2006): scanning angle 180 deg (or
  /// 100 deg), angular resolution 1 / 0.5 / 0.25 deg (0.25 only with 100 deg) with response times
  /// 13 / 26 / 53 ms (one mirror revolution at 75 Hz per 1 deg line, interlaced revolutions for the
  /// finer ones); measurement range up to 8.183 m in mm mode (80 m in cm mode), range resolution
  /// 1 mm (10 mm in cm mode); systematic error typ. +-15 mm, statistical error (1 sigma) typ. 5 mm
  /// in mm mode. The LMS 291 (outdoor) has +-35 mm / 10 mm. The data sheet gives no minimum range
  /// and no dropout rate: `min_range_m` and `dropout_probability` are modelling choices.
  struct Params {
    double field_of_view_deg = 180.0;     ///< (0, 360); the fan is symmetric about L's +x
    double angular_resolution_deg = 0.5;  ///< > 0; field / resolution must be a whole number
    double mirror_rate_hz = 75.0;         ///< > 0: one 1-degree line per revolution
    double min_range_m = 0.1;             ///< >= 0 (modelling choice, see above)
    double max_range_m = 8.0;             ///< > min_range_m (mm mode: 8.183 m readable)
    double range_sigma_m = 0.005;         ///< >= 0, statistical error (1 sigma)
    double range_bias_m = 0.0;            ///< constant offset (data sheet: within +-0.015 m)
    double range_resolution_m = 0.001;    ///< >= 0; 0 = no quantisation
    double dropout_probability = 0.01;    ///< [0, 1): per beam that sees a target in range
    ScanPlane plane = ScanPlane::kXY;

    /// Number of beams of one line: field / resolution + 1 (361 at 180 deg / 0.5 deg).
    [[nodiscard]] int RayCount() const;
    /// Angle of beam i from L's +x: -field/2 + i * resolution.
    [[nodiscard]] double RayAngle_rad(int i) const;
    /// Time the device takes for one complete line: (1 deg / resolution) mirror revolutions,
    /// rounded up to whole revolutions (13.3 ms at 1 deg, 26.7 ms at 0.5 deg, 53.3 ms at 0.25 deg).
    [[nodiscard]] double LinePeriod_s() const;
    /// Throws clever::InputError naming the field, its value and the bound.
    void Validate() const;
  };

  /// Noise drawn from `rng` (e.g. Rng(seed, "laser:scanner3d")). Validates `params`.
  LaserRangeModel(const Params& params, Rng rng);

  /// What the device reports for a beam whose true range is `true_range_m` (< 0: nothing hit).
  /// Draws the same number of random values for every beam, whatever it hits, so the noise of one
  /// beam does not depend on the scene seen by the others.
  RangeReading Measure(double true_range_m);

  [[nodiscard]] const Params& params() const { return params_; }

 private:
  Params params_;
  Rng rng_;
};

}  // namespace clever::sensors
