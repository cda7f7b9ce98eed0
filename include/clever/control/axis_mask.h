#pragma once
/// Which Cartesian axes of P a guidance law may move.
#include <array>

namespace clever::control {

/// Translation along and rotation about the axes x, y, z of P. A disabled axis never moves.
struct AxisMask {
  std::array<bool, 3> translation{true, true, true};
  std::array<bool, 3> rotation{true, true, true};

  /// All six axes enabled.
  static AxisMask All() { return {}; }
  /// The arm restricted to the platform's x-y plane (section 4.7): x, y and rotation about z.
  static AxisMask Planar() { return {{true, true, false}, {false, false, true}}; }
};

}  // namespace clever::control
