#pragma once
/// RAII handles for MuJoCo's model and data, and model loading with a clear error.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "clever/core/types.h"

namespace clever::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Loads an MJCF (or .mjb) file. Throws clever::InputError naming the file and MuJoCo's message.
/// Routes MuJoCo's messages first (RouteMujocoMessages).
ModelPtr LoadModel(const std::string& path);

/// Installs MuJoCo's message handlers where none is installed (a test's own is kept): a warning
/// goes to stderr ("MuJoCo warning: ...") instead of MUJOCO_LOG.TXT in the working directory, and
/// an error throws clever::RunError ("MuJoCo error: ...") instead of MuJoCo's default, which
/// appends to that file, waits for Enter on stdin and exits. Idempotent.
void RouteMujocoMessages();

/// A MuJoCo position and row-major rotation matrix (xpos/xmat, site_xpos/site_xmat) as a Transform.
inline Transform TransformFromMj(const mjtNum* pos, const mjtNum* mat) {
  Transform X;
  for (int r = 0; r < 3; ++r) {
    X.p[r] = pos[r];
    for (int c = 0; c < 3; ++c) X.R(r, c) = mat[3 * r + c];
  }
  return X;
}

/// Resolves a name to an id; throws clever::InputError("model FILE has no TYPE named NAME") when
/// missing.
int RequireId(const mjModel* m, mjtObj type, const std::string& name,
              const std::string& model_file);

}  // namespace clever::sim
