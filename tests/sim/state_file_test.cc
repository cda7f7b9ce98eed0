#include "clever/sim/state_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "clever/core/error.h"
#include "clever/sim/mujoco_handles.h"

namespace clever::sim {
namespace {

namespace fs = std::filesystem;

// A hinged, motor-driven arm carrying a free box: qpos 1 + 7, qvel 1 + 6, one actuator, three
// bodies.
constexpr const char* kArmXml = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <geom type="plane" size="2 2 0.1"/>
    <body name="arm" pos="0 0 0.5">
      <joint name="hinge" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.03" mass="1"/>
    </body>
    <body name="box" pos="0.2 0 1">
      <freejoint/>
      <geom type="box" size="SIZE" mass="0.5"/>
    </body>
  </worldbody>
  <actuator><motor joint="hinge" gear="1"/></actuator>
</mujoco>)";

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("clever_state_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

ModelPtr LoadInline(const TempDir& dir, const std::string& name, const std::string& box_size,
                    const std::string& extra_body = "") {
  std::string xml = kArmXml;
  xml.replace(xml.find("SIZE"), 4, box_size);
  if (!extra_body.empty()) xml.replace(xml.find("</worldbody>"), 0, extra_body);
  const std::string path = dir.File(name);
  std::ofstream(path) << xml;
  char error[1000] = "";
  ModelPtr m(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!m) throw std::runtime_error(error);
  return m;
}

struct Recorded {
  std::vector<double> time;
  std::vector<std::vector<double>> qpos, qvel, xpos;
};

// Steps the model with a varying torque and a push on the box, recording every step.
Recorded Record(const mjModel* m, const std::string& path, int steps) {
  DataPtr d(mj_makeData(m));
  StateFileWriter writer(path, m);
  Recorded r;
  for (int i = 0; i < steps; ++i) {
    d->ctrl[0] = 0.5 * std::sin(0.05 * i);
    d->xfrc_applied[6 * 2 + 1] = (i % 50 < 25) ? 2.0 : -2.0;  // body 2 (box), force along y
    mj_step(m, d.get());
    mj_forward(
        m, d.get());  // positions for the state just reached (mj_step's are from before the update)
    writer.Append(d.get());
    r.time.push_back(d->time);
    r.qpos.emplace_back(d->qpos, d->qpos + m->nq);
    r.qvel.emplace_back(d->qvel, d->qvel + m->nv);
    r.xpos.emplace_back(d->xpos, d->xpos + 3 * m->nbody);
  }
  writer.Finish();
  return r;
}

TEST(StateFile, RecordedFramesReadBackBitForBit) {
  TempDir dir;
  ModelPtr m = LoadInline(dir, "arm.xml", "0.05 0.05 0.05");
  const std::string path = dir.File("run.state");
  const Recorded rec = Record(m.get(), path, 300);

  StateFileReader reader(path, m.get());
  ASSERT_EQ(reader.frame_count(), 300);
  EXPECT_EQ(reader.timestep(), 0.002);
  DataPtr d(mj_makeData(m.get()));
  for (long i = 0; reader.ReadNext(d.get()); ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(std::memcmp(d->qpos, rec.qpos[k].data(), sizeof(double) * rec.qpos[k].size()), 0)
        << "frame " << i;
    EXPECT_EQ(std::memcmp(d->qvel, rec.qvel[k].data(), sizeof(double) * rec.qvel[k].size()), 0)
        << "frame " << i;
    EXPECT_EQ(d->ctrl[0], 0.5 * std::sin(0.05 * i));
    EXPECT_EQ(d->time, rec.time[k]);
  }
}

TEST(StateFile, ReplayingFramesReproducesTheRecordedBodyPositionsExactly) {
  TempDir dir;
  ModelPtr m = LoadInline(dir, "arm.xml", "0.05 0.05 0.05");
  const std::string path = dir.File("run.state");
  const Recorded rec = Record(m.get(), path, 200);
  StateFileReader reader(path, m.get());
  DataPtr d(mj_makeData(m.get()));
  for (long i : {0L, 57L, 199L, 3L}) {  // random access, also backwards
    reader.ReadFrame(i, d.get());
    mj_forward(m.get(), d.get());
    const auto& x = rec.xpos[static_cast<std::size_t>(i)];
    EXPECT_EQ(std::memcmp(d->xpos, x.data(), sizeof(double) * x.size()), 0) << "frame " << i;
  }
}

TEST(StateFile, TheFileAppearsUnderItsNameOnlyAfterFinishAndNotAtAllWithout) {
  TempDir dir;
  ModelPtr m = LoadInline(dir, "arm.xml", "0.05 0.05 0.05");
  DataPtr d(mj_makeData(m.get()));
  const std::string path = dir.File("run.state");
  {
    StateFileWriter writer(path, m.get());
    writer.Append(d.get());
    EXPECT_FALSE(fs::exists(path));
    EXPECT_TRUE(fs::exists(writer.partial_path()));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(StateFile, ARecordingOfAnotherModelIsRefusedWithBothSizes) {
  TempDir dir;
  ModelPtr m = LoadInline(dir, "arm.xml", "0.05 0.05 0.05");
  const std::string path = dir.File("run.state");
  Record(m.get(), path, 5);
  ModelPtr bigger = LoadInline(dir, "bigger.xml", "0.05 0.05 0.05",
                               "<body pos='1 1 1'><geom size='0.1'/></body>");
  try {
    StateFileReader reader(path, bigger.get());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("different model"), std::string::npos) << what;
    EXPECT_NE(what.find("nbody=3"), std::string::npos) << what;
    EXPECT_NE(what.find("nbody=4"), std::string::npos) << what;
  }
  // Same sizes, different geometry: caught by the checksum.
  ModelPtr other_box = LoadInline(dir, "other.xml", "0.1 0.05 0.05");
  EXPECT_THROW(StateFileReader(path, other_box.get()), InputError);
}

TEST(StateFile, ATruncatedOrForeignFileIsRefused) {
  TempDir dir;
  ModelPtr m = LoadInline(dir, "arm.xml", "0.05 0.05 0.05");
  const std::string path = dir.File("run.state");
  Record(m.get(), path, 5);
  fs::resize_file(path, fs::file_size(path) - 8);
  try {
    StateFileReader reader(path, m.get());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  std::ofstream(dir.File("junk.state"))
      << "hello, this is not a state file at all; padding padding padding padding";
  EXPECT_THROW(StateFileReader(dir.File("junk.state"), m.get()), InputError);
  EXPECT_THROW(StateFileReader(dir.File("missing.state"), m.get()), InputError);
}

// Issue 18, results that look valid but are not: `clever render` of a state file holding NaN or
// random frames rendered garbage and exited 0.
TEST(StateFile, AFrameHoldingNaNOrRandomBytesIsRefusedNamingTheFrame) {
  TempDir dir;
  ModelPtr m = LoadInline(dir, "arm.xml", "0.05 0.05 0.05");
  const std::string path = dir.File("run.state");
  Record(m.get(), path, 10);
  const std::size_t frame_bytes =
      sizeof(double) * (1 + m->nq + m->nv + m->na + m->nu + 6 * m->nbody);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    f.seekp(static_cast<std::streamoff>(64 + 3 * frame_bytes + sizeof(double) * 2));  // qpos[1]
    f.write(reinterpret_cast<const char*>(&nan), sizeof nan);
    std::uint64_t x = 0x9E3779B97F4A7C15ull;  // frame 6: random bytes (a fixed xorshift stream)
    f.seekp(static_cast<std::streamoff>(64 + 6 * frame_bytes));
    for (std::size_t i = 0; i < frame_bytes / 8; ++i) {
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      f.write(reinterpret_cast<const char*>(&x), sizeof x);
    }
  }
  StateFileReader reader(path, m.get());
  DataPtr d(mj_makeData(m.get()));
  EXPECT_NO_THROW(reader.ReadFrame(2, d.get()));
  for (long frame : {3L, 6L}) {
    try {
      reader.ReadFrame(frame, d.get());
      ADD_FAILURE() << "frame " << frame << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("frame " + std::to_string(frame) + ": "),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("corrupt state file"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(reader.ReadFrame(9, d.get()));
}

}  // namespace
}  // namespace clever::sim
