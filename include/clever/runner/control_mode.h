#pragma once
/// What drives the arm in a control period. Logged as the number of the trajectory's `mode`
/// column; the numbers are part of the file contract (scenarios/README.md) and never change.
/// The controllers' modes are listed here; a skill that takes the arm declares its own value beside
/// its class (e.g. CalibrationCoordinator::kMode), from the ranges below.
namespace clever::runner {

enum class Mode : int {
  kHold = 0,      ///< the arm holds its posture; the platform follows `platform_script`
  kGuidance = 1,  ///< force-guided motion (equations 1-8) and the platform controller (10-14)
  kShunting = 2,  ///< guidance with intention (15) and the virtual preferred point (16)
  // 3..9: skills (3 payload calibration, 4 teaching's scan, 5 replay)
};

/// The value of the trajectory's `mode` column.
inline double ModeColumnValue(Mode m) { return static_cast<double>(static_cast<int>(m)); }

}  // namespace clever::runner
