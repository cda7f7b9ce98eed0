#pragma once
/// A compact binary recording of simulation states for replay (e.g. rendering a run afterwards).
///
/// Layout (native little-endian, doubles bit-exact): a 64-byte header
///   magic "CLVSTAT\0", u32 version (1), u32 header bytes (64), u32 byte-order mark 0x01020304,
///   i32 nq, nv, na, nu, nbody, u64 model checksum, f64 timestep, 4 bytes padding
/// then frames of (1 + nq + nv + na + nu + 6 nbody) doubles: time, qpos, qvel, act, ctrl,
/// xfrc_applied. The checksum covers sizes and the kinematic tree (joint types, body tree, body
/// poses and masses, geom types and sizes), so a recording is refused for a model it was not made
/// with.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <fstream>
#include <string>

namespace clever::sim {

/// Fingerprint of the parts of a model a recording depends on (FNV-1a 64 over their bytes).
std::uint64_t StateFileModelChecksum(const mjModel* m);

/// Writes frames to `path + ".partial"`; Finish() renames it to `path`. Destroyed without Finish(),
/// it removes the partial file, so a recording at `path` is always complete.
class StateFileWriter {
 public:
  /// Throws clever::InputError when the file cannot be created.
  StateFileWriter(std::string path, const mjModel* m);
  ~StateFileWriter();
  StateFileWriter(const StateFileWriter&) = delete;
  StateFileWriter& operator=(const StateFileWriter&) = delete;

  /// Records d->time, qpos, qvel, act, ctrl and xfrc_applied. Throws clever::RunError on a write
  /// error.
  void Append(const mjData* d);
  /// Flushes, closes and renames. Throws clever::RunError on failure. Further calls do nothing.
  void Finish();
  /// Finish() in two halves: flush and close (RunError on failure; the partial file is removed
  /// when destroyed uncommitted) ...
  void Close();
  /// ... then the rename. Further calls of either do nothing.
  void Commit();

  long frames_written() const { return frames_; }
  const std::string& partial_path() const { return partial_path_; }

 private:
  std::string path_;
  std::string partial_path_;
  const mjModel* model_;
  std::ofstream out_;
  /// Frames not yet written: they go to the file in blocks of about kBlockBytes (a frame written
  /// on its own costs a system call: std::filebuf passes writes of 1 KB and more straight through).
  std::string pending_;
  static constexpr std::size_t kBlockBytes = 1 << 18;
  void Put(const mjtNum* p, int n);
  void WritePending();
  long frames_ = 0;
  bool finished_ = false;
  bool closed_ = false;  ///< Close() done, Commit() not yet
};

/// Reads a recording made by StateFileWriter for the same model.
class StateFileReader {
 public:
  /// Throws clever::InputError naming the file when it is missing, not a state file, truncated, or
  /// recorded with a different model (the message lists the recorded and the model's sizes).
  StateFileReader(const std::string& path, const mjModel* m);
  StateFileReader(const StateFileReader&) = delete;
  StateFileReader& operator=(const StateFileReader&) = delete;

  long frame_count() const { return frame_count_; }
  double timestep() const { return timestep_; }

  /// Writes frame `index` into d (time, qpos, qvel, act, ctrl, xfrc_applied); run mj_forward before
  /// rendering. Throws clever::InputError for an index out of range and for a frame the model
  /// cannot be in (a number not finite or beyond 1e9, a time outside [0, 1e6] s, a free or ball
  /// joint's quaternion not of unit norm): a corrupt file, never rendered as if it were a run.
  void ReadFrame(long index, mjData* d);
  /// Reads the frame after the last one read (the first at the start); false at the end.
  bool ReadNext(mjData* d);

 private:
  void CheckFrame(long index, const mjData* d) const;

  std::string path_;
  const mjModel* model_;
  std::ifstream in_;
  long frame_count_ = 0;
  long next_ = 0;
  double timestep_ = 0.0;
};

}  // namespace clever::sim
