#include "clever/runner/posture_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace clever::runner {

void MaxDeviationFromFirst::Add(double x) {
  if (!started_) {
    started_ = true;
    first_ = x;
    return;
  }
  max_abs_deviation_ = std::max(max_abs_deviation_, std::abs(x - first_));
}

void SignChangeCounter::Add(double x) {
  const int sign = x > 0.0 ? 1 : (x < 0.0 ? -1 : 0);
  if (sign == 0) return;
  if (last_sign_ != 0 && sign != last_sign_) ++count_;
  last_sign_ = sign;
}

double MinLimitMargin_rad(const Eigen::Ref<const Eigen::VectorXd>& q_rad,
                          const Eigen::Ref<const Eigen::VectorXd>& q_min_rad,
                          const Eigen::Ref<const Eigen::VectorXd>& q_max_rad) {
  if (q_min_rad.size() != q_rad.size() || q_max_rad.size() != q_rad.size()) {
    throw std::invalid_argument("MinLimitMargin_rad: q, q_min and q_max differ in size");
  }
  double margin = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < q_rad.size(); ++i) {
    margin = std::min({margin, q_rad[i] - q_min_rad[i], q_max_rad[i] - q_rad[i]});
  }
  return margin;
}

}  // namespace clever::runner
