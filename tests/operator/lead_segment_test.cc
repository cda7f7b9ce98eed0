// The lead segment in the loop: a simulated point mass (integrated here) led by the virtual
// operator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "clever/operator/virtual_operator.h"
#include "operator_test_util.h"

namespace clever::op {
namespace {
using testing::Rz;

constexpr double kDt = 0.001;

// m x'' = F - c x', I yaw'' = M_z - c_r yaw'', semi-implicit Euler at 1 ms.
struct PointMass {
  double mass_kg = 5.0;
  double damping_Ns_per_m = 40.0;  // like an admittance-controlled arm: heavy, well damped
  double inertia_kgm2 = 0.05;
  double rot_damping_Nms_per_rad = 0.5;
  Eigen::Vector3d p_W = Eigen::Vector3d(0.0, 0.0, 0.8);
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double w_radps = 0.0;

  Observation Observe() const {
    Observation o;
    o.X_W_tcp.p = p_W;
    o.X_W_tcp.R = Rz(yaw_rad);
    o.v_tcp_W = v_W;
    o.w_tcp_W = Eigen::Vector3d(0, 0, w_radps);
    return o;
  }
  void Advance(const Wrench& w_W) {
    v_W += kDt * (w_W.force_N - damping_Ns_per_m * v_W) / mass_kg;
    p_W += kDt * v_W;
    w_radps += kDt * (w_W.torque_Nm.z() - rot_damping_Nms_per_rad * w_radps) / inertia_kgm2;
    yaw_rad += kDt * w_radps;
  }
};

Segment LeadSegment(std::vector<LeadWaypoint> waypoints, double delay_s) {
  Segment s;
  s.duration_s = 10.0;
  LeadShape lead;
  lead.waypoints = std::move(waypoints);
  lead.stiffness_N_per_m = 100.0;
  lead.damping_Ns_per_m = 20.0;
  lead.rot_stiffness_Nm_per_rad = 5.0;
  lead.rot_damping_Nms_per_rad = 0.5;
  lead.force_limit_N = 30.0;
  lead.torque_limit_Nm = 1.0;
  lead.reaction_delay_s = delay_s;
  s.shape = lead;
  return s;
}

VirtualOperator::Params WithSegment(const Segment& s) {
  VirtualOperator::Params p;
  p.dt_s = kDt;
  p.timeline.segments = {s};
  return p;
}

TEST(LeadSegment, LeadsAPointMassThroughItsWaypointsToTheTargetWithinTheLimits) {
  const LeadWaypoint via{0.3, 0.0, 0.8, 0.0};
  const LeadWaypoint target{0.5, 0.2, 0.9, 0.6};
  VirtualOperator op(WithSegment(LeadSegment({via, target}, 0.05)), 1);
  PointMass body;
  double max_force_N = 0.0, max_moment_Nm = 0.0, closest_to_via_m = 1e9;
  std::int64_t done_tick = -1;
  for (std::int64_t k = 0; k < 10000 && done_tick < 0; ++k) {
    const Wrench w = op.Step(k, body.Observe());
    max_force_N = std::max(max_force_N, w.force_N.norm());
    max_moment_Nm = std::max(max_moment_Nm, w.torque_Nm.norm());
    body.Advance(w);
    closest_to_via_m =
        std::min(closest_to_via_m, (body.p_W - Eigen::Vector3d(0.3, 0.0, 0.8)).norm());
    if (op.lead_done()) done_tick = k;
  }
  ASSERT_GE(done_tick, 0) << "never reached the target";
  // The hand pulls at the limit at first (K |e| = 100 * 0.3 = 30 N at the start).
  EXPECT_LE(max_force_N, 30.0 + 1e-9);
  EXPECT_GT(max_force_N, 29.0);
  EXPECT_LE(max_moment_Nm, 1.0 + 1e-9);
  EXPECT_LT(closest_to_via_m, 0.011);  // passed the via point (1 cm tolerance, 50 ticks of delay)
  // Done is judged on the delayed view; the body is within tolerance plus what it moved in 50 ms.
  EXPECT_LT((body.p_W - Eigen::Vector3d(0.5, 0.2, 0.9)).norm(), 0.02);
  EXPECT_LT(std::abs(body.yaw_rad - 0.6), 0.06);
  // Settles: 1 s or so at the force limit, then the poles of 5 s^2 + 60 s + 100 (-2 and -10 1/s)
  // through two waypoints; measured: done at tick 3446, final error 9 mm, max |F| 30 N, closest to
  // the via point 6 mm.
  EXPECT_LT(done_tick, 5000);
  EXPECT_TRUE(op.lead_done(0));
}

TEST(LeadSegment, TheReactionDelayLagsTheHandByWholeTicks) {
  // Open loop: the TCP is moved along a prescribed path and the hand only reacts. With a delay of
  // 40 ms (40 ticks) it answers at tick k exactly as the undelayed hand answered at tick k - 40;
  // before 40 ticks of history it reacts to the first observation.
  const LeadWaypoint far{5.0, 5.0, 0.8, 0.0};  // never reached: no waypoint switching
  VirtualOperator prompt(WithSegment(LeadSegment({far}, 0.0)), 1);
  VirtualOperator delayed(WithSegment(LeadSegment({far}, 0.040)), 1);
  auto path = [](std::int64_t k) {
    Observation o;
    const double t = static_cast<double>(k) * kDt;
    o.X_W_tcp.p = Eigen::Vector3d(std::sin(3 * t), 0.2 * t, 0.8);
    o.v_tcp_W = Eigen::Vector3d(3 * std::cos(3 * t), 0.2, 0.0);
    o.X_W_tcp.R = Rz(0.5 * t);
    o.w_tcp_W = Eigen::Vector3d(0, 0, 0.5);
    return o;
  };
  std::vector<Wrench> a, b;
  for (std::int64_t k = 0; k < 500; ++k) {
    a.push_back(prompt.Step(k, path(k)));
    b.push_back(delayed.Step(k, path(k)));
  }
  for (std::size_t k = 0; k < 40; ++k) {
    EXPECT_EQ(b[k].force_N, a[0].force_N) << "tick " << k;
  }
  for (std::size_t k = 40; k < 500; ++k) {
    EXPECT_EQ(b[k].force_N, a[k - 40].force_N) << "tick " << k;
    EXPECT_EQ(b[k].torque_Nm, a[k - 40].torque_Nm) << "tick " << k;
  }
  EXPECT_NE(b[300].force_N, a[300].force_N);
}

TEST(LeadSegment, RoundsTheReactionDelayToWholeTicks) {
  // 0.0404 s at 1 ms is 40 ticks, like 0.040 s: both hands answer identically.
  const LeadWaypoint far{5.0, 0.0, 0.8, 0.0};
  VirtualOperator a(WithSegment(LeadSegment({far}, 0.040)), 1);
  VirtualOperator b(WithSegment(LeadSegment({far}, 0.0404)), 1);
  PointMass body;
  for (std::int64_t k = 0; k < 200; ++k) {
    const Wrench wa = a.Step(k, body.Observe());
    EXPECT_EQ(wa.force_N, b.Step(k, body.Observe()).force_N);
    body.Advance(wa);
  }
}

}  // namespace
}  // namespace clever::op
