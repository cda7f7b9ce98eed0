#pragma once
// `clever view FILE.yaml`: the scenario live in a window, with the mouse as the operator's hand
// (clever/view/view_session.h, docs/view.md). Without a display it says so and exits 2; in a
// build without GLFW it says that and exits 2.
#include <CLI/CLI.hpp>

#include "command.h"

namespace clever::cli {

/// Adds the subcommand with options of its own.
Command AddViewCommand(CLI::App* app);

}  // namespace clever::cli
