#pragma once
// `clever settle MODEL.xml`: the rest state of a model's `home` keyframe, for whoever changes the
// model (a contact's softness, a mass, a posture). The robot starts from the keyframe, its servos
// hold the keyframe's posture (with the load feed-forward of `--payload BODY` held in the
// gripper, as a run with `calibration.source: ideal` gives), and after `--seconds` of physics the
// state is printed as a `<key>` element to paste into the model. The keyframe's ctrl is kept: the
// servo goals stay the posture asked for, the joints settle where the servos hold them.
#include <CLI/CLI.hpp>
#include <string>

#include "command.h"

namespace clever::cli {

struct SettleOptions {
  std::string model;
  std::string payload_body;  ///< a free body held in the gripper, or empty
  double seconds = 3.0;
};

/// Adds the subcommand with options of its own.
Command AddSettleCommand(CLI::App* app);
/// Prints the settled keyframe; returns 0, or 1 when the model is not at rest after the time;
/// clever::InputError for bad input.
int RunSettle(const SettleOptions& options);

}  // namespace clever::cli
