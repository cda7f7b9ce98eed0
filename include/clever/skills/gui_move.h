#pragma once
/// A crude move of the paper's GUI (section 5: the worker moved the arm coarsely through a GUI,
/// then taught the fine moves by leading it): the arm driven in joint space from q_start to q_goal
/// as goals of the 4 Hz position-mode bridge, one goal per control period on the straight line
/// between them, reached after `duration_s` or, when a joint's speed limit needs more, after as
/// many periods as the fastest joint needs at that limit. MuJoCo-free.
#include <Eigen/Core>

namespace clever::skills {

class GuiMove {
 public:
  using Vector7 = Eigen::Matrix<double, 7, 1>;

  /// clever::InputError for a non-positive duration, speed limit or period, or a non-finite goal.
  GuiMove(const Vector7& q_start_rad, const Vector7& q_goal_rad, double duration_s,
          double qd_max_radps, double period_s);

  /// Control periods from the start to the goal, at least 1: the larger of ceil(duration_s /
  /// period_s) and ceil(max_i |q_goal_i - q_start_i| / (qd_max_radps period_s)).
  [[nodiscard]] int periods() const { return periods_; }
  /// The bridge's goal for the period `k` periods after the start (k = 1: the first goal;
  /// k >= periods(): q_goal; k <= 0: q_start). No joint changes by more than qd_max_radps
  /// period_s from one period's goal to the next.
  [[nodiscard]] Vector7 GoalAt(int k) const;
  [[nodiscard]] double duration_s() const { return periods_ * period_s_; }
  [[nodiscard]] const Vector7& q_goal_rad() const { return q_goal_; }

 private:
  Vector7 q_start_;
  Vector7 q_goal_;
  double period_s_;
  int periods_ = 1;
};

}  // namespace clever::skills
