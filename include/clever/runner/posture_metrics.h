#pragma once
/// The pure parts of the arm-posture metrics (scenarios/README.md, "Metrics"):
/// `tool_height_max_deviation_m`, `joint_limit_min_margin_rad`, `elbow_singularity_crossings`.
#include <Eigen/Core>

namespace clever::runner {

/// Largest |x - x_0| over the samples added, x_0 the first of them; 0 before two samples.
class MaxDeviationFromFirst {
 public:
  void Add(double x);
  [[nodiscard]] bool started() const { return started_; }
  [[nodiscard]] double value() const { return max_abs_deviation_; }

 private:
  bool started_ = false;
  double first_ = 0.0;
  double max_abs_deviation_ = 0.0;
};

/// Passes of a signal through 0: a sample whose sign is opposite to the last non-zero sample's
/// counts one. A sample of exactly 0 keeps the sign before it, so 1, 0, 1 is no crossing and
/// 1, 0, -1 one.
class SignChangeCounter {
 public:
  void Add(double x);
  [[nodiscard]] long count() const { return count_; }

 private:
  int last_sign_ = 0;  // of the last non-zero sample; 0 before any
  long count_ = 0;
};

/// min over i of min(q_i - q_min_i, q_max_i - q_i): the distance of the nearest joint from its
/// nearest limit, negative beyond a limit. Throws std::invalid_argument on a size mismatch.
double MinLimitMargin_rad(const Eigen::Ref<const Eigen::VectorXd>& q_rad,
                          const Eigen::Ref<const Eigen::VectorXd>& q_min_rad,
                          const Eigen::Ref<const Eigen::VectorXd>& q_max_rad);

}  // namespace clever::runner
