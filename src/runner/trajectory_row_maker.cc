#include "clever/runner/trajectory_row_maker.h"

#include <cmath>

namespace clever::runner {

void MakeTrajectoryRow(const RowInputs& in, TrajectoryRow& row) {
  // Column indices are looked up once: the row is made at every logged tick.
  static const int t = Column("t"), base_x = Column("base_x"), base_y = Column("base_y"),
                   base_yaw = Column("base_yaw"), base_true_x = Column("base_true_x"),
                   base_true_y = Column("base_true_y"), base_true_yaw = Column("base_true_yaw"),
                   tcp_x = Column("tcp_x"), tcp_y = Column("tcp_y"), tcp_z = Column("tcp_z"),
                   tcp_yaw = Column("tcp_yaw"), tcp_goal_x = Column("tcp_goal_x"),
                   tcp_goal_y = Column("tcp_goal_y"), tcp_goal_z = Column("tcp_goal_z"),
                   pref_x = Column("pref_x"), pref_y = Column("pref_y"), q1 = Column("q1"),
                   q1_goal = Column("q1_goal"), tau1 = Column("tau1"), ft_fx = Column("ft_fx"),
                   ft_tx = Column("ft_tx"), user_fx = Column("user_fx"),
                   user_mx = Column("user_mx"), op_fx = Column("op_fx"), op_mx = Column("op_mx"),
                   v_lin = Column("v_lin"), v_rot = Column("v_rot"), kappa = Column("kappa"),
                   gripper_width = Column("gripper_width"), tone_hz = Column("tone_hz"),
                   mode = Column("mode"), op_phase = Column("op_phase"),
                   support = Column("support");
  const ControlOutput& c = *in.control;
  row.Clear();
  row.Set(t, in.t_s);
  row.Set(base_x, in.odometry_W.x_m);
  row.Set(base_y, in.odometry_W.y_m);
  row.Set(base_yaw, in.odometry_W.phi_rad);
  row.Set(base_true_x, in.base_true_W.x_m);
  row.Set(base_true_y, in.base_true_W.y_m);
  row.Set(base_true_yaw, in.base_true_W.phi_rad);
  row.Set(tcp_x, in.X_WTcp.p.x());
  row.Set(tcp_y, in.X_WTcp.p.y());
  row.Set(tcp_z, in.X_WTcp.p.z());
  row.Set(tcp_yaw, ToolYaw_rad(in.X_WTcp.R));
  row.Set(tcp_goal_x, c.tcp_goal_W.x());
  row.Set(tcp_goal_y, c.tcp_goal_W.y());
  row.Set(tcp_goal_z, c.tcp_goal_W.z());
  row.Set(pref_x, c.pref_W.x());
  row.Set(pref_y, c.pref_W.y());
  for (int i = 0; i < sim::kArmDof; ++i) {
    row.Set(q1 + i, in.q_rad[i]);
    row.Set(q1_goal + i, in.q_goal_rad[i]);
    row.Set(tau1 + i, in.tau_Nm[i]);
  }
  for (int i = 0; i < 3; ++i) {
    row.Set(ft_fx + i, in.ft_S.force_N[i]);
    row.Set(ft_tx + i, in.ft_S.torque_Nm[i]);
    row.Set(user_fx + i, c.user_P.force_N[i]);
    row.Set(user_mx + i, c.user_P.torque_Nm[i]);
    row.Set(op_fx + i, in.operator_P.force_N[i]);
    row.Set(op_mx + i, in.operator_P.torque_Nm[i]);
  }
  row.Set(v_lin, c.v_lin_mps);
  row.Set(v_rot, c.v_rot_radps);
  row.Set(kappa, c.kappa);
  row.Set(gripper_width, in.gripper_width_m);
  row.Set(tone_hz, in.tone_hz);
  row.Set(mode, ModeColumnValue(c.mode));
  row.Set(op_phase, in.op_phase);
  row.Set(support, c.support);
}

}  // namespace clever::runner
