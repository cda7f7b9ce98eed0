#include "clever/operator/sideways_worker.h"

#include <algorithm>
#include <cmath>

#include "clever/operator/lead_hand.h"

namespace clever::op {

namespace {
double Sign(double x) { return x >= 0 ? 1.0 : -1.0; }
Eigen::Vector3d Heading(double phi) { return {std::cos(phi), std::sin(phi), 0.0}; }
Eigen::Vector3d Left(double phi) { return {-std::sin(phi), std::cos(phi), 0.0}; }
}  // namespace

SidewaysWorker::SidewaysWorker(const SidewaysShape& shape, double dt_s)
    : shape_(shape), dt_s_(dt_s) {
  shape_.Validate("sideways");
}

const char* SidewaysWorker::phase_name() const {
  switch (phase_) {
    case Phase::kStart:
      return "start";
    case Phase::kTurnOut:
      return "turn_out";
    case Phase::kStroke:
      return "stroke";
    case Phase::kTurnBack:
      return "turn_back";
    case Phase::kDiagonal:
      return "diagonal";
    case Phase::kBack:
      return "back";
    case Phase::kDone:
      return "done";
  }
  return "?";
}

bool SidewaysWorker::GoalMet(double heading_error_rad) const {
  return std::abs(shape_.lateral_goal_m - lateral_m_) <= shape_.tolerance_m &&
         std::abs(heading_error_rad) <= shape_.heading_tolerance_rad;
}

void SidewaysWorker::Enter(Phase p, const Observation& seen) {
  phase_ = p;
  phase_ticks_ = 0;
  const Eigen::Vector3d tool = seen.X_W_tcp.p;
  const double phi = seen.platform_W.phi_rad;
  const double e = shape_.lateral_goal_m - lateral_m_;
  target_yaw_rad_ = LeadHand::TcpYaw(seen.X_W_tcp);
  switch (p) {
    case Phase::kStroke: {
      // Drive along the turned heading, forward or back, whichever brings the platform sideways
      // toward the goal; no longer than the remaining displacement needs.
      const double delta = WrapAngle(phi - p0_W_.phi_rad);
      const double along =
          std::abs(std::sin(delta)) > 1e-3 ? std::abs(e / std::sin(delta)) : shape_.stroke_m;
      const double dir = Sign(std::sin(delta) * e);
      target_W_ = tool + dir * std::min(shape_.stroke_m, along) * Heading(phi);
      break;
    }
    case Phase::kDiagonal: {
      // Forward and sideways at once, in the start frame: the only way to move the platform
      // sideways when only the tool can be moved.
      const double side = std::min(shape_.stroke_m * std::sin(shape_.diagonal_rad), std::abs(e));
      target_W_ =
          tool +
          stroke_sign_ * shape_.stroke_m * std::cos(shape_.diagonal_rad) * Heading(p0_W_.phi_rad) +
          Sign(e) * side * Left(p0_W_.phi_rad);
      stroke_sign_ = -stroke_sign_;  // the zigzag: forward-sideways, then back-sideways
      break;
    }
    case Phase::kBack:
      target_W_ = tool - shape_.stroke_m * std::cos(shape_.diagonal_rad) * Heading(p0_W_.phi_rad);
      target_yaw_rad_ =
          p0_W_.phi_rad + (target_yaw_rad_ - phi);  // tool heading relative to the start
      break;
    default:
      target_W_ = tool;
      break;
  }
}

bool SidewaysWorker::Reached(const Observation& seen) const {
  return (target_W_ - seen.X_W_tcp.p).head<2>().norm() <= shape_.hand.position_tolerance_m;
}

Wrench SidewaysWorker::Pull(const Observation& seen) const {
  const LeadShape& h = shape_.hand;
  Wrench w;
  Eigen::Vector3d e = target_W_ - seen.X_W_tcp.p;
  e.z() = 0.0;  // the worker moves the tool in the floor plane
  w.force_N = h.stiffness_N_per_m * e -
              h.damping_Ns_per_m * Eigen::Vector3d(seen.v_tcp_W.x(), seen.v_tcp_W.y(), 0.0);
  const double f = w.force_N.norm();
  if (f > h.force_limit_N) w.force_N *= h.force_limit_N / f;
  const double m =
      h.rot_stiffness_Nm_per_rad * WrapAngle(target_yaw_rad_ - LeadHand::TcpYaw(seen.X_W_tcp)) -
      h.rot_damping_Nms_per_rad * seen.w_tcp_W.z();
  w.torque_Nm.z() = std::clamp(m, -h.torque_limit_Nm, h.torque_limit_Nm);
  return w;
}

Wrench SidewaysWorker::Symbol(const Observation& seen, double sigma) const {
  // Figure 5b: a sideways force and a moment of opposite sign, as when turning a bar about the
  // grasp point.
  const double phi = seen.platform_W.phi_rad;
  Wrench w;
  w.force_N = sigma * shape_.symbol_force_N * Left(phi);
  w.torque_Nm.z() = -sigma * shape_.symbol_torque_Nm;
  return w;
}

Wrench SidewaysWorker::Step(const Observation& seen) {
  const Pose2& p = seen.platform_W;
  const bool shunting = shape_.strategy == SidewaysShape::Strategy::kShunting;
  if (phase_ == Phase::kStart) {
    p0_W_ = p;
    // Shunting turns first, toward the goal side: a left turn then a backward stroke would undo the
    // forward displacement of the next cycle, so the turns alternate sides and the strokes
    // direction.
    target_heading_rad_ = p0_W_.phi_rad + Sign(shape_.lateral_goal_m) * shape_.turn_rad;
    Enter(shunting ? Phase::kTurnOut : Phase::kDiagonal, seen);
  }
  lateral_m_ = -(p.x_m - p0_W_.x_m) * std::sin(p0_W_.phi_rad) +
               (p.y_m - p0_W_.y_m) * std::cos(p0_W_.phi_rad);
  const double delta = WrapAngle(p.phi_rad - p0_W_.phi_rad);
  const double e = shape_.lateral_goal_m - lateral_m_;
  const auto timeout = static_cast<std::int64_t>(std::llround(shape_.phase_timeout_s / dt_s_));
  ++phase_ticks_;

  switch (phase_) {
    case Phase::kTurnOut:
    case Phase::kTurnBack: {
      // The symbol with F_y > 0 moves the virtual preferred point left (equation 16), and the
      // platform turns right to bring it back onto the tool: to turn by +x the worker pushes right
      // with a positive moment.
      const double to_go = WrapAngle(target_heading_rad_ - p.phi_rad);
      const bool arrived = std::abs(to_go) <= shape_.heading_tolerance_rad / 2;
      if (arrived || phase_ticks_ > timeout) {
        if (phase_ == Phase::kTurnBack) {
          ++cycles_;
          Enter(Phase::kDone, seen);
          break;
        }
        Enter(Phase::kStroke, seen);
        break;
      }
      return Symbol(seen, -Sign(to_go));
    }
    case Phase::kStroke:
      if (Reached(seen) || phase_ticks_ > timeout) {
        ++cycles_;
        if (std::abs(e) <= shape_.tolerance_m) {
          target_heading_rad_ = p0_W_.phi_rad;  // finally: straighten up
          Enter(Phase::kTurnBack, seen);
        } else {
          target_heading_rad_ = p0_W_.phi_rad - Sign(delta) * shape_.turn_rad;  // mirror the turn
          Enter(Phase::kTurnOut, seen);
        }
        break;
      }
      return Pull(seen);
    case Phase::kDiagonal:
      if (Reached(seen) || phase_ticks_ > timeout) {
        ++cycles_;
        // Classic guidance cannot restore the heading on its own; the worker stops at the lateral
        // goal.
        if (std::abs(e) <= shape_.tolerance_m) {
          Enter(Phase::kDone, seen);
        } else {
          Enter(Phase::kDiagonal, seen);
        }
        break;
      }
      return Pull(seen);
    case Phase::kBack:
    case Phase::kDone:
    case Phase::kStart:
      break;
  }
  return Wrench{};
}

}  // namespace clever::op
