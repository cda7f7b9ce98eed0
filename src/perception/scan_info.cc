#include "clever/perception/scan_info.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "clever/core/error.h"
#include "clever/core/file_io.h"

namespace clever::perception {
namespace {

using nlohmann::json;

json ToJson(const Transform& X) {
  const Eigen::Quaterniond q(X.R);
  return {{"p_m", {X.p.x(), X.p.y(), X.p.z()}}, {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(path_ + ": " + key + ": " + what);
  }

  // Fail on key `k` of the object at `where` ("" for the top level).
  [[noreturn]] void FailAt(const std::string& where, const std::string& k,
                           const std::string& what) const {
    Fail(where.empty() ? k : where + "." + k, what);
  }

  // The object's keys must be exactly `keys`.
  void ExpectKeys(const json& j, const std::string& where,
                  const std::set<std::string>& keys) const {
    if (!j.is_object()) Fail(where, "expected an object");
    for (const auto& [k, v] : j.items()) {
      if (keys.count(k) == 0) FailAt(where, k, "unknown key");
    }
    for (const std::string& k : keys) {
      if (!j.contains(k)) FailAt(where, k, "missing");
    }
  }

  [[nodiscard]] double Number(const json& j, const std::string& key) const {
    if (!j.is_number()) Fail(key, "expected a number, got " + j.dump());
    const double v = j.get<double>();
    if (!std::isfinite(v)) Fail(key, "not finite");
    return v;
  }

  [[nodiscard]] std::string String(const json& j, const std::string& key) const {
    if (!j.is_string()) Fail(key, "expected a string, got " + j.dump());
    return j.get<std::string>();
  }

  [[nodiscard]] std::uint64_t Unsigned(const json& j, const std::string& key) const {
    if (!j.is_number_unsigned()) Fail(key, "expected a non-negative integer, got " + j.dump());
    return j.get<std::uint64_t>();
  }

  [[nodiscard]] Eigen::VectorXd Numbers(const json& j, const std::string& key, int n) const {
    if (!j.is_array() || static_cast<int>(j.size()) != n) {
      Fail(key, "expected an array of " + std::to_string(n) + " numbers, got " + j.dump());
    }
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = Number(j[static_cast<std::size_t>(i)], key);
    return v;
  }

  [[nodiscard]] Transform ToTransform(const json& j, const std::string& key) const {
    ExpectKeys(j, key, {"p_m", "quat_wxyz"});
    const Eigen::VectorXd p = Numbers(j["p_m"], key + ".p_m", 3);
    const Eigen::VectorXd q = Numbers(j["quat_wxyz"], key + ".quat_wxyz", 4);
    if (std::abs(q.norm() - 1.0) > 1e-6) {
      Fail(key + ".quat_wxyz",
           "norm " + std::to_string(q.norm()) + " (expected a unit quaternion)");
    }
    Transform X;
    X.p = p;
    X.R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    return X;
  }

 private:
  std::string path_;
};

}  // namespace

void WriteScanInfo(const std::string& path, const ScanInfo& info) {
  json objects = json::object();
  for (const auto& [name, X] : info.X_W_objects) objects[name] = ToJson(X);
  json scanner = json::object();
  for (const auto& [name, v] : info.scanner) scanner[name] = v;
  json j = {
      {"format", ScanInfo::kFormat},
      {"cloud_file", info.cloud_file},
      {"frame", info.frame},
      {"points", info.points},
      {"scene", info.scene},
      {"seed", info.seed},
      {"written_utc", info.written_utc},
      {"t_first_line_s", info.t_first_line_s},
      {"t_last_line_s", info.t_last_line_s},
      {"X_W_scanner_first", ToJson(info.X_W_scanner_first)},
      {"X_W_scanner_last", ToJson(info.X_W_scanner_last)},
      {"X_WP", ToJson(info.X_WP)},
      {"platform_pose_W",
       {{"x_m", info.platform_pose_W.x_m},
        {"y_m", info.platform_pose_W.y_m},
        {"phi_rad", info.platform_pose_W.phi_rad}}},
      {"scanner", scanner},
      {"X_W_objects", objects},
  };
  if (!info.line_t_s.empty() || !info.line_points.empty()) {
    j["line_t_s"] = info.line_t_s;
    j["line_points"] = info.line_points;
  }
  WriteFileAtomically(path, j.dump(2) + "\n");
}

ScanInfo ReadScanInfo(const std::string& path) {
  const std::string text = ReadFileBounded(path, std::size_t{64} << 20);
  const Reader r(path);
  json j;
  try {
    // Nested at most kMaxDepth deep (a sidecar is 4: X_W_objects.cup.p_m[0]): the messages below
    // show a value with json::dump, which recurses, and 100,000 '[' (a 200 kB file) overflowed
    // the stack.
    constexpr int kMaxDepth = 16;
    j = json::parse(text, [&](int depth, json::parse_event_t, json&) {
      if (depth > kMaxDepth) {
        throw InputError(path + ": nested deeper than " + std::to_string(kMaxDepth) +
                         " levels (a scan sidecar has 4)");
      }
      return true;
    });
  } catch (const json::exception& e) {
    // Every error of the parser's: malformed text (parse_error) and numbers beyond a double's range
    // (out_of_range 406, "number overflow": 1e400).
    throw InputError(path + ": not JSON: " + e.what());
  }
  // The lines' times and counts are optional (sidecars of `clever scan` and of runs before them
  // have none): both or neither.
  const bool has_lines = j.is_object() && (j.contains("line_t_s") || j.contains("line_points"));
  std::set<std::string> keys = {"format",
                                "cloud_file",
                                "frame",
                                "points",
                                "scene",
                                "seed",
                                "written_utc",
                                "t_first_line_s",
                                "t_last_line_s",
                                "X_W_scanner_first",
                                "X_W_scanner_last",
                                "X_WP",
                                "platform_pose_W",
                                "scanner",
                                "X_W_objects"};
  if (has_lines) keys.insert({"line_t_s", "line_points"});
  r.ExpectKeys(j, "", keys);
  if (r.String(j["format"], "format") != ScanInfo::kFormat) {
    r.Fail("format",
           "'" + j["format"].get<std::string>() + "' (expected " + ScanInfo::kFormat + ")");
  }
  ScanInfo info;
  info.cloud_file = r.String(j["cloud_file"], "cloud_file");
  info.frame = r.String(j["frame"], "frame");
  info.points = r.Unsigned(j["points"], "points");
  info.scene = r.String(j["scene"], "scene");
  info.seed = r.Unsigned(j["seed"], "seed");
  info.written_utc = r.String(j["written_utc"], "written_utc");
  info.t_first_line_s = r.Number(j["t_first_line_s"], "t_first_line_s");
  info.t_last_line_s = r.Number(j["t_last_line_s"], "t_last_line_s");
  info.X_W_scanner_first = r.ToTransform(j["X_W_scanner_first"], "X_W_scanner_first");
  info.X_W_scanner_last = r.ToTransform(j["X_W_scanner_last"], "X_W_scanner_last");
  info.X_WP = r.ToTransform(j["X_WP"], "X_WP");
  const json& pose = j["platform_pose_W"];
  r.ExpectKeys(pose, "platform_pose_W", {"x_m", "y_m", "phi_rad"});
  info.platform_pose_W = {r.Number(pose["x_m"], "platform_pose_W.x_m"),
                          r.Number(pose["y_m"], "platform_pose_W.y_m"),
                          r.Number(pose["phi_rad"], "platform_pose_W.phi_rad")};
  if (!j["scanner"].is_object()) r.Fail("scanner", "expected an object");
  for (const auto& [k, v] : j["scanner"].items()) info.scanner[k] = r.Number(v, "scanner." + k);
  if (!j["X_W_objects"].is_object()) r.Fail("X_W_objects", "expected an object");
  for (const auto& [k, v] : j["X_W_objects"].items()) {
    info.X_W_objects[k] = r.ToTransform(v, "X_W_objects." + k);
  }
  if (has_lines) {
    const json& t = j["line_t_s"];
    const json& n = j["line_points"];
    if (!t.is_array()) r.Fail("line_t_s", "expected an array of times");
    if (!n.is_array() || n.size() != t.size()) {
      r.Fail("line_points",
             "expected an array of counts, one per line_t_s (" + std::to_string(t.size()) + ")");
    }
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string k = "[" + std::to_string(i) + "]";
      info.line_t_s.push_back(r.Number(t[i], "line_t_s" + k));
      if (i > 0 && info.line_t_s[i] < info.line_t_s[i - 1])
        r.Fail("line_t_s" + k, "times out of order");
      info.line_points.push_back(r.Unsigned(n[i], "line_points" + k));
      // Summed without wrapping around: counts whose sum passes 2^64 are not `points`.
      if (info.line_points.back() > info.points - std::min(sum, info.points)) {
        r.Fail("line_points" + k, "the counts up to here sum to more than points (" +
                                      std::to_string(info.points) + ")");
      }
      sum += info.line_points.back();
    }
    if (sum != info.points) {
      r.Fail("line_points", "the counts sum to " + std::to_string(sum) + ", not points (" +
                                std::to_string(info.points) + ")");
    }
  }
  return info;
}

}  // namespace clever::perception
