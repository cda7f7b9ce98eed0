#pragma once
// A subcommand that owns its options: added to the app, run when it was parsed.
#include <CLI/CLI.hpp>
#include <functional>

namespace clever::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  ///< the exit code; throws clever::InputError for bad input
};

}  // namespace clever::cli
