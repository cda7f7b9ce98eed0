#pragma once
/// Where clever's shipped data is found at run time: models, scenarios and the plot scripts.
#include <filesystem>

namespace clever {

/// The directory holding `models/`, `scenarios/`, `sweeps/` and `tools/` (the plot scripts `plot`,
/// `plot-*`).
///
/// Found from the running executable (`/proc/self/exe`), never from a path baked in at build time:
/// - installed (`cmake --install`): `PREFIX/share/clever`, next to `PREFIX/bin/clever`;
/// - in the build tree: `BUILD/share/clever`, whose entries CMake links to the source tree at
/// configure time,
///   next to `BUILD/tools/clever`, `BUILD/tests/*_tests` and `BUILD/bench/*`.
///
/// The environment variable `CLEVER_DATA_DIR`, when set and not empty, is used instead (for
/// programs linking the installed libraries from elsewhere). Throws std::runtime_error naming the
/// directories tried when the one chosen holds no `models/`.
std::filesystem::path DataRoot();

}  // namespace clever
