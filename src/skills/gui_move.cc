#include "clever/skills/gui_move.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "clever/core/error.h"

namespace clever::skills {

GuiMove::GuiMove(const Vector7& q_start_rad, const Vector7& q_goal_rad, double duration_s,
                 double qd_max_radps, double period_s)
    : q_start_(q_start_rad), q_goal_(q_goal_rad), period_s_(period_s) {
  if (!(duration_s > 0) || !(qd_max_radps > 0) || !(period_s > 0) || !std::isfinite(duration_s)) {
    std::ostringstream why;
    why << "GuiMove: duration " << duration_s << " s, speed limit " << qd_max_radps
        << " rad/s, period " << period_s << " s (expected all > 0)";
    throw InputError(why.str());
  }
  if (!q_start_rad.allFinite() || !q_goal_rad.allFinite())
    throw InputError("GuiMove: a joint angle of the start or the goal is not finite");
  const double largest_rad = (q_goal_ - q_start_).cwiseAbs().maxCoeff();
  // A small slack so that a move exactly at the limit is not given one more period by rounding.
  const double by_time = std::ceil(duration_s / period_s - 1e-9);
  const double by_speed = std::ceil(largest_rad / (qd_max_radps * period_s) - 1e-9);
  periods_ = static_cast<int>(std::max({1.0, by_time, by_speed}));
}

GuiMove::Vector7 GuiMove::GoalAt(int k) const {
  if (k <= 0) return q_start_;
  if (k >= periods_) return q_goal_;
  const double s = static_cast<double>(k) / periods_;
  return q_start_ + s * (q_goal_ - q_start_);
}

}  // namespace clever::skills
