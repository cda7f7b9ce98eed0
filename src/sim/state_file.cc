#include "clever/sim/state_file.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <utility>
#include <vector>

#include "clever/core/error.h"

namespace clever::sim {
namespace {

constexpr char kMagic[8] = {'C', 'L', 'V', 'S', 'T', 'A', 'T', '\0'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kByteOrderMark = 0x01020304u;

struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t header_bytes;
  std::uint32_t byte_order;
  std::int32_t nq, nv, na, nu, nbody;
  std::uint64_t checksum;
  double timestep;
  std::uint8_t padding[4];
};
static_assert(sizeof(Header) == 64, "the state file header is 64 bytes");

class Fnv1a {
 public:
  template <typename T>
  void Add(const T* p, int n) {
    if (n <= 0 || p == nullptr) return;
    const auto* b = reinterpret_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < sizeof(T) * static_cast<std::size_t>(n); ++i) {
      h_ ^= b[i];
      h_ *= 0x100000001b3ull;
    }
  }
  template <typename T>
  void Add(const T& v) {
    Add(&v, 1);
  }
  [[nodiscard]] std::uint64_t Value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::size_t FrameDoubles(const mjModel* m) {
  return static_cast<std::size_t>(1 + m->nq + m->nv + m->na + m->nu + 6 * m->nbody);
}

std::string Sizes(int nq, int nv, int na, int nu, int nbody) {
  std::ostringstream s;
  s << "nq=" << nq << " nv=" << nv << " na=" << na << " nu=" << nu << " nbody=" << nbody;
  return s.str();
}

}  // namespace

std::uint64_t StateFileModelChecksum(const mjModel* m) {
  Fnv1a h;
  for (int n : {m->nq, m->nv, m->na, m->nu, m->nbody, m->njnt, m->ngeom}) h.Add(n);
  h.Add(m->jnt_type, m->njnt);
  h.Add(m->jnt_qposadr, m->njnt);
  h.Add(m->body_parentid, m->nbody);
  h.Add(m->body_jntnum, m->nbody);
  h.Add(m->body_pos, 3 * m->nbody);
  h.Add(m->body_quat, 4 * m->nbody);
  h.Add(m->body_mass, m->nbody);
  h.Add(m->geom_type, m->ngeom);
  h.Add(m->geom_size, 3 * m->ngeom);
  return h.Value();
}

StateFileWriter::StateFileWriter(std::string path, const mjModel* m)
    : path_(std::move(path)), partial_path_(path_ + ".partial"), model_(m) {
  if (m == nullptr) throw InputError("StateFileWriter: the model is null");
  out_.open(partial_path_, std::ios::binary | std::ios::trunc);
  if (!out_)
    throw InputError("StateFileWriter: cannot create '" + partial_path_ +
                     "': " + std::strerror(errno));
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof(kMagic));
  h.version = kVersion;
  h.header_bytes = sizeof(Header);
  h.byte_order = kByteOrderMark;
  h.nq = m->nq;
  h.nv = m->nv;
  h.na = m->na;
  h.nu = m->nu;
  h.nbody = m->nbody;
  h.checksum = StateFileModelChecksum(m);
  h.timestep = m->opt.timestep;
  out_.write(reinterpret_cast<const char*>(&h), sizeof(h));
  pending_.reserve(kBlockBytes + 4096);
}

void StateFileWriter::Put(const mjtNum* p, int n) {
  if (n > 0) {
    pending_.append(reinterpret_cast<const char*>(p), sizeof(mjtNum) * static_cast<std::size_t>(n));
  }
}

void StateFileWriter::WritePending() {
  out_.write(pending_.data(), static_cast<std::streamsize>(pending_.size()));
  pending_.clear();
}

StateFileWriter::~StateFileWriter() {
  if (finished_) return;
  out_.close();
  std::remove(partial_path_.c_str());
}

void StateFileWriter::Append(const mjData* d) {
  if (finished_) throw RunError("StateFileWriter::Append after Finish() on '" + path_ + "'");
  const mjModel* m = model_;
  Put(&d->time, 1);
  Put(d->qpos, m->nq);
  Put(d->qvel, m->nv);
  Put(d->act, m->na);
  Put(d->ctrl, m->nu);
  Put(d->xfrc_applied, 6 * m->nbody);
  if (pending_.size() >= kBlockBytes) WritePending();
  if (!out_) throw RunError("StateFileWriter: write to '" + partial_path_ + "' failed");
  ++frames_;
}

void StateFileWriter::Finish() {
  Close();
  Commit();
}

void StateFileWriter::Close() {
  if (finished_ || closed_) return;
  WritePending();
  out_.close();
  if (!out_) throw RunError("StateFileWriter: closing '" + partial_path_ + "' failed");
  closed_ = true;
}

void StateFileWriter::Commit() {
  if (finished_) return;
  Close();
  if (std::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    throw RunError("StateFileWriter: cannot rename '" + partial_path_ + "' to '" + path_ +
                   "': " + std::strerror(errno));
  }
  finished_ = true;
}

StateFileReader::StateFileReader(const std::string& path, const mjModel* m)
    : path_(path), model_(m) {
  if (m == nullptr) throw InputError("StateFileReader: the model is null");
  in_.open(path, std::ios::binary);
  if (!in_)
    throw InputError(path, 0, "",
                     "cannot open the state file: " + std::string(std::strerror(errno)));
  Header h{};
  in_.read(reinterpret_cast<char*>(&h), sizeof(h));
  if (!in_ || std::memcmp(h.magic, kMagic, sizeof(kMagic)) != 0) {
    throw InputError(path, 0, "", "not a clever state file (no CLVSTAT header)");
  }
  if (h.byte_order != kByteOrderMark)
    throw InputError(path, 0, "", "state file written with another byte order");
  if (h.version != kVersion || h.header_bytes != sizeof(Header)) {
    throw InputError(path, 0, "",
                     "state file version " + std::to_string(h.version) +
                         ", this build reads version " + std::to_string(kVersion));
  }
  const std::uint64_t checksum = StateFileModelChecksum(m);
  if (h.nq != m->nq || h.nv != m->nv || h.na != m->na || h.nu != m->nu || h.nbody != m->nbody ||
      h.checksum != checksum) {
    std::ostringstream msg;
    msg << "recorded with a different model: file has " << Sizes(h.nq, h.nv, h.na, h.nu, h.nbody)
        << " checksum " << std::hex << h.checksum << ", the model has " << std::dec
        << Sizes(m->nq, m->nv, m->na, m->nu, m->nbody) << " checksum " << std::hex << checksum;
    throw InputError(path, 0, "", msg.str());
  }
  timestep_ = h.timestep;
  const auto bytes = static_cast<std::uintmax_t>(std::filesystem::file_size(path));
  const std::uintmax_t frame_bytes = FrameDoubles(m) * sizeof(double);
  const std::uintmax_t body = bytes - sizeof(Header);
  if (body % frame_bytes != 0) {
    throw InputError(path, 0, "",
                     "state file is truncated: " + std::to_string(body) +
                         " bytes of frames is not a multiple of " + std::to_string(frame_bytes));
  }
  frame_count_ = static_cast<long>(body / frame_bytes);
}

void StateFileReader::ReadFrame(long index, mjData* d) {
  if (index < 0 || index >= frame_count_) {
    throw InputError(path_, 0, "",
                     "frame " + std::to_string(index) + " is out of range 0.." +
                         std::to_string(frame_count_ - 1));
  }
  const mjModel* m = model_;
  const std::uintmax_t frame_bytes = FrameDoubles(m) * sizeof(double);
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(sizeof(Header) +
                                        frame_bytes * static_cast<std::uintmax_t>(index)));
  auto get = [this](mjtNum* p, int n) {
    if (n > 0)
      in_.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(sizeof(mjtNum) * n));
  };
  get(&d->time, 1);
  get(d->qpos, m->nq);
  get(d->qvel, m->nv);
  get(d->act, m->na);
  get(d->ctrl, m->nu);
  get(d->xfrc_applied, 6 * m->nbody);
  if (!in_) throw InputError(path_, 0, "", "read of frame " + std::to_string(index) + " failed");
  CheckFrame(index, d);
  next_ = index + 1;
}

void StateFileReader::CheckFrame(long index, const mjData* d) const {
  const mjModel* m = model_;
  const auto bad = [&](const std::string& what) {
    throw InputError(path_, 0, "",
                     "frame " + std::to_string(index) + ": " + what +
                         ": not a state the model can be in (a corrupt state file)");
  };
  // Every number finite and of a size a run can reach (positions within 1000 km, speeds,
  // controls and forces within 1e9); time within what a run can last.
  constexpr double kLargest = 1e9;
  if (!(d->time >= 0.0 && d->time <= 1e6)) bad("time " + std::to_string(d->time) + " s");
  const auto check = [&](const mjtNum* p, int n, const char* name) {
    for (int i = 0; i < n; ++i) {
      if (!(std::abs(p[i]) <= kLargest))
        bad(std::string(name) + "[" + std::to_string(i) + "] = " + std::to_string(p[i]));
    }
  };
  check(d->qpos, m->nq, "qpos");
  check(d->qvel, m->nv, "qvel");
  check(d->act, m->na, "act");
  check(d->ctrl, m->nu, "ctrl");
  check(d->xfrc_applied, 6 * m->nbody, "xfrc_applied");
  // The quaternions of free and ball joints are unit ones (MuJoCo normalises them every step).
  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    if (type != mjJNT_FREE && type != mjJNT_BALL) continue;
    const int a = m->jnt_qposadr[j] + (type == mjJNT_FREE ? 3 : 0);
    const double norm =
        std::sqrt(d->qpos[a] * d->qpos[a] + d->qpos[a + 1] * d->qpos[a + 1] +
                  d->qpos[a + 2] * d->qpos[a + 2] + d->qpos[a + 3] * d->qpos[a + 3]);
    if (!(std::abs(norm - 1.0) <= 1e-6))
      bad("joint " + std::to_string(j) + "'s quaternion has norm " + std::to_string(norm));
  }
}

bool StateFileReader::ReadNext(mjData* d) {
  if (next_ >= frame_count_) return false;
  ReadFrame(next_, d);
  return true;
}

}  // namespace clever::sim
