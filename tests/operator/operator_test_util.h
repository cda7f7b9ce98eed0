#pragma once
// Small builders shared by the operator tests.
#include "clever/core/types.h"
#include "clever/operator/observation.h"

namespace clever::op::testing {

inline Wrench MakeWrench(double fx, double fy, double fz, double mx = 0, double my = 0,
                         double mz = 0) {
  Wrench w;
  w.force_N = Eigen::Vector3d(fx, fy, fz);
  w.torque_Nm = Eigen::Vector3d(mx, my, mz);
  return w;
}

inline Eigen::Matrix3d Rz(double a_rad) {
  return Eigen::AngleAxisd(a_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

inline Observation AtRest() { return Observation{}; }

}  // namespace clever::op::testing
