#pragma once
// Test helper: compiles an MJCF string through MuJoCo's virtual file system, no temporary file.
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace clever::render::testing {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline ModelPtr LoadModelFromString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "model.xml", static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  }
  const int id = mj_findFileVFS(vfs.get(), "model.xml");
  std::memcpy(vfs->filedata[id], xml.data(), xml.size());
  char error[1000] = "";
  ModelPtr model(mj_loadXML("model.xml", vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("mj_loadXML: ") + error);
  return model;
}

/// A red 0.4 m box (body "base") resting on a grey plane under a light, a camera "front" 2 m away
/// looking at it horizontally, and an off-screen buffer of only 320x240.
inline const char* kRedBoxXml = R"(
<mujoco>
  <visual><global offwidth="320" offheight="240"/></visual>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.5 0.5 0.5 1"/>
    <camera name="front" pos="0 -2 0.2" xyaxes="1 0 0 0 0 1"/>
    <body name="base" pos="0 0 0.2">
      <freejoint/>
      <geom type="box" size="0.2 0.2 0.2" rgba="1 0 0 1"/>
    </body>
  </worldbody>
</mujoco>)";

}  // namespace clever::render::testing
