#include "clever/runner/operator_builder.h"

#include "clever/core/error.h"

namespace clever::runner {

namespace {
Wrench MakeWrench(const Eigen::Vector3d& f, const Eigen::Vector3d& t) { return Wrench{f, t}; }

op::LeadShape LeadHandOf(const scenario::OperatorSegment& in) {
  op::LeadShape sh;
  sh.position_tolerance_m = in.position_tolerance_m;
  sh.yaw_tolerance_rad = in.yaw_tolerance_rad;
  sh.stiffness_N_per_m = in.stiffness_N_per_m;
  sh.damping_Ns_per_m = in.damping_Ns_per_m;
  sh.rot_stiffness_Nm_per_rad = in.rot_stiffness_Nm_per_rad;
  sh.rot_damping_Nms_per_rad = in.rot_damping_Nms_per_rad;
  sh.force_limit_N = in.force_limit_N;
  sh.torque_limit_Nm = in.torque_limit_Nm;
  sh.reaction_delay_s = in.reaction_delay_s;
  return sh;
}

op::Frame ToFrame(scenario::OperatorFrame f) {
  switch (f) {
    case scenario::OperatorFrame::kWorld:
      return op::Frame::kWorld;
    case scenario::OperatorFrame::kPlatform:
      return op::Frame::kPlatform;
    case scenario::OperatorFrame::kTool:
      return op::Frame::kTool;
  }
  return op::Frame::kWorld;
}
}  // namespace

std::unique_ptr<op::VirtualOperator> BuildOperator(const scenario::Scenario& s, double dt_s) {
  op::VirtualOperator::Params p;
  p.dt_s = dt_s;
  p.tremor = s.operator_.tremor;
  for (std::size_t i = 0; i < s.operator_.segments.size(); ++i) {
    const auto& in = s.operator_.segments[i];
    op::Segment seg;
    seg.name = "operator.segments." + std::to_string(i);
    seg.start_s = in.start_s;
    seg.duration_s = in.duration_s;
    seg.frame = ToFrame(in.frame);
    switch (in.shape) {
      case scenario::OperatorShape::kConstant:
        seg.shape = op::ConstantShape{MakeWrench(in.force_N, in.torque_Nm)};
        break;
      case scenario::OperatorShape::kRamp:
        seg.shape = op::RampShape{MakeWrench(in.force_N, in.torque_Nm),
                                  MakeWrench(in.to_force_N, in.to_torque_Nm)};
        break;
      case scenario::OperatorShape::kSine: {
        op::SineShape sh;
        sh.offset = MakeWrench(in.force_N, in.torque_Nm);
        sh.amplitude = MakeWrench(in.amplitude_force_N, in.amplitude_torque_Nm);
        sh.frequency_hz = in.frequency_hz;
        sh.phase_rad = in.phase_rad;
        seg.shape = sh;
        break;
      }
      case scenario::OperatorShape::kZigzag: {
        op::ZigzagShape sh;
        for (const auto& sym : in.symbols) {
          sh.symbols.push_back(MakeWrench({sym[0], sym[1], sym[2]}, {sym[3], sym[4], sym[5]}));
        }
        sh.symbol_duration_s = in.symbol_duration_s;
        sh.rise_s = in.rise_s;
        sh.pause_s = in.pause_s;
        sh.repetitions = in.repeats;
        seg.shape = sh;
        break;
      }
      case scenario::OperatorShape::kLead: {
        op::LeadShape sh = LeadHandOf(in);
        for (const auto& w : in.waypoints) sh.waypoints.push_back({w[0], w[1], w[2], w[3]});
        seg.shape = sh;
        break;
      }
      case scenario::OperatorShape::kSideways: {
        op::SidewaysShape sh;
        sh.strategy = in.strategy == scenario::SidewaysStrategy::kClassic
                          ? op::SidewaysShape::Strategy::kClassic
                          : op::SidewaysShape::Strategy::kShunting;
        sh.lateral_goal_m = in.lateral_goal_m;
        sh.tolerance_m = in.tolerance_m;
        sh.heading_tolerance_rad = in.heading_tolerance_rad;
        sh.forward_tolerance_m = in.forward_tolerance_m;
        sh.stroke_m = in.stroke_m;
        sh.diagonal_rad = in.diagonal_rad;
        sh.steer_rad = in.steer_rad;
        sh.turn_rad = in.turn_rad;
        sh.symbol_force_N = in.symbol_force_N;
        sh.symbol_torque_Nm = in.symbol_torque_Nm;
        sh.phase_timeout_s = in.phase_timeout_s;
        sh.hand = LeadHandOf(in);
        seg.shape = sh;
        break;
      }
      case scenario::OperatorShape::kRecorded:
        seg.shape = op::RecordedShape{in.recorded};
        break;
    }
    p.timeline.segments.push_back(seg);
  }
  // The operator's own checks (e.g. a zigzag longer than its segment) are bad input of the scenario
  // file.
  try {
    return std::make_unique<op::VirtualOperator>(p, s.seed);
  } catch (const InputError& e) {
    throw InputError(s.source_file, 0, "operator", e.what());
  }
}

}  // namespace clever::runner
