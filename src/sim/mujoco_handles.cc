#include "clever/sim/mujoco_handles.h"

#include <cstdio>
#include <fstream>
#include <string>

#include "clever/core/error.h"

namespace clever::sim {

namespace {

void WarnToStderr(const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); }

[[noreturn]] void ThrowMujocoError(const char* msg) {
  throw RunError(std::string("MuJoCo error: ") + msg);
}

}  // namespace

void RouteMujocoMessages() {
  if (mju_user_warning == nullptr) mju_user_warning = WarnToStderr;
  if (mju_user_error == nullptr) mju_user_error = ThrowMujocoError;
}

ModelPtr LoadModel(const std::string& path) {
  RouteMujocoMessages();
  if (!std::ifstream(path).good())
    throw InputError(path, 0, "", "cannot open the model file (does it exist?)");
  char error[1024] = "";
  mjModel* m = nullptr;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".mjb") == 0) {
    m = mj_loadModel(path.c_str(), nullptr);
    if (!m) throw InputError(path, 0, "", "MuJoCo could not load this binary model");
  } else {
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    if (!m) {
      // MuJoCo reports "... line = N, column = M" in its message where it knows it.
      throw InputError(path, 0, "", std::string("bad MJCF: ") + error);
    }
  }
  return ModelPtr(m);
}

int RequireId(const mjModel* m, mjtObj type, const std::string& name,
              const std::string& model_file) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw InputError(model_file, 0, "",
                     std::string("the model has no ") + mju_type2Str(type) + " named '" + name +
                         "' (the robot's name contract is in models/README.md)");
  }
  return id;
}

}  // namespace clever::sim
