#include "clever/runner/trajectory_log.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

namespace clever::runner {

const std::vector<std::string>& TrajectoryColumns() {
  static const std::vector<std::string> columns = {"t",
                                                   "base_x",
                                                   "base_y",
                                                   "base_yaw",
                                                   "base_true_x",
                                                   "base_true_y",
                                                   "base_true_yaw",
                                                   "tcp_x",
                                                   "tcp_y",
                                                   "tcp_z",
                                                   "tcp_yaw",
                                                   "tcp_goal_x",
                                                   "tcp_goal_y",
                                                   "tcp_goal_z",
                                                   "pref_x",
                                                   "pref_y",
                                                   "q1",
                                                   "q2",
                                                   "q3",
                                                   "q4",
                                                   "q5",
                                                   "q6",
                                                   "q7",
                                                   "q1_goal",
                                                   "q2_goal",
                                                   "q3_goal",
                                                   "q4_goal",
                                                   "q5_goal",
                                                   "q6_goal",
                                                   "q7_goal",
                                                   "tau1",
                                                   "tau2",
                                                   "tau3",
                                                   "tau4",
                                                   "tau5",
                                                   "tau6",
                                                   "tau7",
                                                   "ft_fx",
                                                   "ft_fy",
                                                   "ft_fz",
                                                   "ft_tx",
                                                   "ft_ty",
                                                   "ft_tz",
                                                   "user_fx",
                                                   "user_fy",
                                                   "user_fz",
                                                   "user_mx",
                                                   "user_my",
                                                   "user_mz",
                                                   "op_fx",
                                                   "op_fy",
                                                   "op_fz",
                                                   "op_mx",
                                                   "op_my",
                                                   "op_mz",
                                                   "v_lin",
                                                   "v_rot",
                                                   "kappa",
                                                   "gripper_width",
                                                   "tone_hz",
                                                   "support",
                                                   "op_phase",
                                                   "mode"};
  return columns;
}

int Column(const std::string& name) {
  static const std::unordered_map<std::string, int> index = [] {
    std::unordered_map<std::string, int> m;
    const auto& c = TrajectoryColumns();
    for (std::size_t i = 0; i < c.size(); ++i) m[c[i]] = static_cast<int>(i);
    return m;
  }();
  const auto it = index.find(name);
  if (it == index.end()) throw std::out_of_range("no trajectory column '" + name + "'");
  return it->second;
}

TrajectoryRow::TrajectoryRow() : values_(TrajectoryColumns().size(), 0.0) {}
void TrajectoryRow::Clear() { std::fill(values_.begin(), values_.end(), 0.0); }

void AppendNumber(std::string& out, double x) {
  if (x == 0.0) x = 0.0;  // no "-0"
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  out.append(buf, r.ptr);
}

TrajectoryWriter::TrajectoryWriter(std::string path)
    : path_(std::move(path)), tmp_path_(path_ + ".tmp") {
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + tmp_path_);
  std::string header;
  for (const auto& c : TrajectoryColumns()) header += (header.empty() ? "" : ",") + c;
  out_ << header << "\n";
  pending_.reserve(kBlockBytes + 4096);
}

TrajectoryWriter::~TrajectoryWriter() {
  if (!finished_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
}

void TrajectoryWriter::Write(const TrajectoryRow& row) {
  line_.clear();
  const auto& v = row.values();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) line_ += ',';
    AppendNumber(line_, v[i]);
  }
  line_ += '\n';
  pending_ += line_;
  if (pending_.size() >= kBlockBytes) {
    out_.write(pending_.data(), static_cast<std::streamsize>(pending_.size()));
    pending_.clear();
  }
}

void TrajectoryWriter::Finish(const std::string& final_path) {
  Close();
  Commit(final_path);
}

void TrajectoryWriter::Close() {
  out_.write(pending_.data(), static_cast<std::streamsize>(pending_.size()));
  pending_.clear();
  out_.close();
  if (!out_) throw std::runtime_error("error writing " + tmp_path_);
}

void TrajectoryWriter::Commit(const std::string& final_path) {
  const std::string dest = final_path.empty() ? path_ : final_path;
  if (std::rename(tmp_path_.c_str(), dest.c_str()) != 0)
    throw std::runtime_error("cannot rename to " + dest);
  finished_ = true;
}

}  // namespace clever::runner
