#include "clever/scenario/scenario_loader.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/core/number_format.h"
#include "clever/scenario/scenario_fields.h"
#include "clever/scenario/yaml_reader.h"

namespace clever::scenario {

namespace fs = std::filesystem;

namespace {

/// The YAML node at a key path, for locating cross-field errors (undefined when absent).
YAML::Node NodeAt(const YAML::Node& root, const std::string& path) {
  YAML::Node cur = root;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string part =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    YAML::Node next;
    if (cur.IsSequence()) {
      const std::size_t idx = std::stoul(part);
      if (idx >= cur.size()) return YAML::Node(YAML::NodeType::Undefined);
      next = cur[idx];
    } else if (cur.IsMap()) {
      next = cur[part];
    } else {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (!next.IsDefined()) return cur;  // the nearest enclosing node that exists
    cur.reset(next);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return cur;
}

class CrossChecks {
 public:
  CrossChecks(const YAML::Node& root, const SourceInfo& source)
      : root_(root), reader_(root, source, "") {}
  void Require(bool ok, const std::string& path, const std::string& what) {
    if (!ok) reader_.Fail(NodeAt(root_, path), path, what);
  }

 private:
  const YAML::Node& root_;
  YamlReader reader_;
};

void CheckScenario(const Scenario& s, const YAML::Node& root, const SourceInfo& source) {
  CrossChecks c(root, source);
  c.Require(s.initial.arm_q_rad.empty() || s.initial.arm_q_rad.size() == 7, "initial.arm_q_rad",
            "expected 7 joint angles (or none for the home posture), got " +
                std::to_string(s.initial.arm_q_rad.size()));
  {
    const auto& law = s.control.platform.law;
    std::ostringstream why;
    why << "the preferred point lies on the wheel axis (|x| < min_abs_r_pref_x_m = "
        << law.min_abs_r_pref_x_m
        << " m): the decoupling matrix of equation 10 is singular there (det = x); put it ahead of "
           "the axis, e.g. [0.8, 0]";
    c.Require(std::abs(law.r_pref_P.x()) >= law.min_abs_r_pref_x_m, "control.platform.r_pref_P_m",
              why.str());
  }
  c.Require(s.render.width % 2 == 0, "render.width",
            "expected an even width (H.264 in yuv420p needs even sizes), got " +
                std::to_string(s.render.width));
  c.Require(s.render.height % 2 == 0, "render.height",
            "expected an even height (H.264 in yuv420p needs even sizes), got " +
                std::to_string(s.render.height));
  c.Require(s.sensors.ft.lowpass_cutoff_hz < 0.5 / s.timestep_s, "sensors.ft.lowpass_cutoff_hz",
            "must be below the Nyquist frequency of the physics rate (" +
                std::to_string(0.5 / s.timestep_s) + " Hz)");
  const double control_ticks = 1.0 / (s.control.f_c_hz * s.timestep_s);
  c.Require(std::abs(control_ticks - std::round(control_ticks)) < 1e-6, "control.f_c_hz",
            "the control period must be a whole number of physics steps (1/(f_c * timestep) = " +
                std::to_string(control_ticks) + ")");
  for (std::size_t i = 0; i < s.operator_.segments.size(); ++i) {
    const auto& seg = s.operator_.segments[i];
    const std::string p = "operator.segments." + std::to_string(i);
    if (seg.shape == OperatorShape::kZigzag) {
      c.Require(!seg.symbols.empty(), p + ".symbols", "a zigzag needs at least one symbol");
      for (std::size_t k = 0; k < seg.symbols.size(); ++k) {
        c.Require(seg.symbols[k].size() == 6, p + ".symbols",
                  "symbol " + std::to_string(k) + " must be [fx, fy, fz, mx, my, mz]");
      }
    }
    if (seg.shape == OperatorShape::kLead) {
      c.Require(!seg.waypoints.empty(), p + ".waypoints",
                "a lead needs at least one waypoint [x, y, z, yaw]");
      for (std::size_t k = 0; k < seg.waypoints.size(); ++k) {
        c.Require(seg.waypoints[k].size() == 4, p + ".waypoints",
                  "waypoint " + std::to_string(k) + " must be [x, y, z, yaw]");
      }
    }
  }
  for (std::size_t i = 0; i < s.arm_poses.size(); ++i) {
    const auto& step = s.arm_poses[i];
    const std::string p = "arm_poses." + std::to_string(i);
    c.Require(step.offset_rad.size() == 7, p + ".offset_rad",
              "expected 7 joint offsets, got " + std::to_string(step.offset_rad.size()));
    if (i > 0) {
      const auto& prev = s.arm_poses[i - 1];
      c.Require(step.start_s >= prev.start_s + prev.duration_s - 1e-9, p + ".start_s",
                "a pose starts after the previous one is reached (at " +
                    FormatNumber(prev.start_s + prev.duration_s) + " s)");
    }
  }
  if (s.handover.enabled) {
    const auto& h = s.handover;
    c.Require(!h.object_body.empty(), "handover.object_body",
              "name the MJCF body of the object in the gripper");
    c.Require(h.pose_offset_rad.empty() || h.pose_offset_rad.size() == 7,
              "handover.pose_offset_rad",
              "expected 7 joint offsets or none, got " + std::to_string(h.pose_offset_rad.size()));
    c.Require(
        h.retract_offset_rad.empty() || h.retract_offset_rad.size() == 7,
        "handover.retract_offset_rad",
        "expected 7 joint offsets or none, got " + std::to_string(h.retract_offset_rad.size()));
  }
  for (std::size_t i = 0; i < s.initial.objects.size(); ++i) {
    c.Require(!s.initial.objects[i].body.empty(), "initial.objects." + std::to_string(i) + ".body",
              "name the MJCF body to place");
  }
  auto check_scan = [&c](const HeadScanSettings& scan, const std::string& p) {
    c.Require(
        scan.arm_offset_rad.empty() || scan.arm_offset_rad.size() == 7, p + ".arm_offset_rad",
        "expected 7 joint offsets or none, got " + std::to_string(scan.arm_offset_rad.size()));
    c.Require(scan.tilt_start_deg != scan.tilt_end_deg, p + ".tilt_end_deg",
              "a sweep needs a tilt range (start and end are equal)");
  };
  if (s.teach.enabled) {
    const auto& t = s.teach;
    c.Require(t.crop_m.size() == 6, "teach.crop_m",
              "expected [xmin, ymin, zmin, xmax, ymax, zmax], got " +
                  std::to_string(t.crop_m.size()) + " values");
    if (t.crop_m.size() == 6) {
      c.Require(t.crop_m[0] < t.crop_m[3] && t.crop_m[1] < t.crop_m[4] && t.crop_m[2] < t.crop_m[5],
                "teach.crop_m", "each minimum must be below its maximum");
    }
    c.Require(!t.object_frame.empty() && t.object_frame != "W", "teach.object_frame",
              "a name other than W (the world's)");
    c.Require(!t.phases.empty(), "teach.phases", "at least one phase mark starts the recording");
    for (std::size_t i = 0; i < t.phases.size(); ++i) {
      const std::string p = "teach.phases." + std::to_string(i);
      c.Require(!t.phases[i].phase.empty(), p + ".phase", "a phase name is required");
      if (i > 0)
        c.Require(t.phases[i].at_s > t.phases[i - 1].at_s, p + ".at_s",
                  "phase marks in time order (after " + FormatNumber(t.phases[i - 1].at_s) + " s)");
    }
    check_scan(t.scan, "teach.scan");
    for (std::size_t i = 0; i < t.gui_waypoints.size(); ++i) {
      const GuiWaypoint& g = t.gui_waypoints[i];
      const std::string p = "teach.gui_waypoints." + std::to_string(i);
      c.Require(g.tool_W.empty() != g.q_rad.empty(), p + ".tool_W",
                "give the goal either as tool_W [x_m, y_m, z_m, yaw_rad] or as q_rad (7 joint "
                "angles), not both or neither");
      c.Require(
          g.tool_W.empty() || g.tool_W.size() == 4, p + ".tool_W",
          "expected [x_m, y_m, z_m, yaw_rad], got " + std::to_string(g.tool_W.size()) + " values");
      c.Require(g.q_rad.empty() || g.q_rad.size() == 7, p + ".q_rad",
                "expected 7 joint angles, got " + std::to_string(g.q_rad.size()));
      c.Require(!g.phase.empty(), p + ".phase", "a phase name is required");
      c.Require(t.phases.empty() || g.at_s >= t.phases.front().at_s - 1e-9, p + ".at_s",
                "a crude move is recorded: it starts at or after the first phase mark (" +
                    (t.phases.empty() ? std::string("none") : FormatNumber(t.phases.front().at_s)) +
                    " s)");
      if (i > 0) {
        const GuiWaypoint& prev = t.gui_waypoints[i - 1];
        c.Require(g.at_s >= prev.at_s + prev.duration_s - 1e-9, p + ".at_s",
                  "a crude move starts after the previous one's duration (at " +
                      FormatNumber(prev.at_s + prev.duration_s) + " s)");
      }
    }
  }
  if (s.replay.enabled) {
    const auto& r = s.replay;
    c.Require(!r.taught_file.empty(), "replay.taught_file", "name the taught-motion file");
    c.Require(!r.model_file.empty(), "replay.model_file", "name the object model's cloud file");
    c.Require(
        r.guess.size() == 4, "replay.guess",
        "expected [x_m, y_m, z_m, yaw_deg], got " + std::to_string(r.guess.size()) + " values");
    c.Require(
        r.guess_offset.empty() || r.guess_offset.size() == 3, "replay.guess_offset",
        "expected [dx_m, dy_m, dyaw_deg] or none, got " + std::to_string(r.guess_offset.size()));
    c.Require(r.guess_body.empty() || !r.truth_body.empty(), "replay.guess_body",
              "a hint from a body needs replay.truth_body (its model frame's truth sidecar)");
    c.Require(r.container_inside_m.empty() || r.container_inside_m.size() == 3,
              "replay.container_inside_m",
              "expected [half x, half y, wall height] or none, got " +
                  std::to_string(r.container_inside_m.size()));
    c.Require(r.container_body.empty() == r.container_inside_m.empty(), "replay.container_inside_m",
              "give both container_body and its inside or neither");
    check_scan(r.scan, "replay.scan");
  }
  for (std::size_t i = 0; i < s.expect.size(); ++i) {
    c.Require(!s.expect[i].metric.empty(), "expect." + std::to_string(i) + ".metric",
              "a metric name is required");
  }
}

/// Both loads after the YAML is parsed: `path` names the source in errors, `base_dir` is where a
/// relative model path starts.
Scenario LoadScenarioNode(YAML::Node root, const std::string& path, const fs::path& base_dir,
                          const std::vector<std::string>& overrides) {
  if (!root.IsMap() && !root.IsNull()) {
    throw InputError(path, root.Mark().line + 1, "", "a scenario must be a map of keys");
  }
  SourceInfo source{path, {}};
  for (const auto& o : overrides) ApplyOverride(root, o, source);
  Scenario s;
  YamlReader reader(root, source, "");
  VisitFields(reader, s);
  reader.CheckNoUnknownKeys();
  CheckScenario(s, root, source);
  // Where each expectation's metric came from, for the runner's check of the metric names.
  for (std::size_t i = 0; i < s.expect.size(); ++i) {
    const std::string key = "expect." + std::to_string(i) + ".metric";
    if (const std::string* text = reader.OverrideOf(key)) {
      s.expect[i].source_override = *text;
      continue;
    }
    const YAML::Node node = NodeAt(root, key);
    if (node.IsDefined() && node.Mark().line >= 0) s.expect[i].source_line = node.Mark().line + 1;
  }

  s.source_file = path;
  if (s.name.empty()) s.name = fs::path(path).stem().string();
  if (const std::string why = OutputNameProblem(s.name); !why.empty()) {
    reader.Fail(NodeAt(root, "name"), "name",
                "expected a plain name for the run's directory runs/NAME: " + why);
  }
  const fs::path model = fs::path(s.model);
  s.model_path =
      model.is_absolute() ? model.string() : (base_dir / model).lexically_normal().string();
  if (const std::string why = RegularFileProblem(s.model_path); !why.empty()) {
    reader.Fail(NodeAt(root, "model"), "model", "model file '" + s.model_path + "' " + why);
  }
  auto resolve = [&](const std::string& file, const std::string& key) {
    const fs::path f(file);
    std::string resolved =
        f.is_absolute() ? f.string() : (base_dir / f).lexically_normal().string();
    if (const std::string why = RegularFileProblem(resolved); !why.empty())
      reader.Fail(NodeAt(root, key), key, "file '" + resolved + "' " + why);
    return resolved;
  };
  for (std::size_t i = 0; i < s.operator_.segments.size(); ++i) {
    OperatorSegment& seg = s.operator_.segments[i];
    if (seg.shape != OperatorShape::kRecorded) continue;
    const std::string key = "operator.segments." + std::to_string(i) + ".file";
    if (seg.file.empty()) reader.Fail(NodeAt(root, key), key, "name the operator timeline file");
    seg.file_path = resolve(seg.file, key);
    // InputError: file, line, column; its times bounded as every scenario time is.
    static_assert(op::kMaxRecordedTime_s == kMaxTimeMagnitude_s);
    seg.recorded = op::ReadRecordedTimeline(seg.file_path);
  }
  if (s.replay.enabled) {
    s.replay.taught_path = resolve(s.replay.taught_file, "replay.taught_file");
    s.replay.model_path = resolve(s.replay.model_file, "replay.model_file");
  }
  return s;
}

}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  return LoadScenarioNode(LoadYamlFile(path), path, fs::path(path).parent_path(), overrides);
}

Scenario LoadScenarioText(const std::string& text, const std::string& source_name,
                          const std::string& base_dir, const std::vector<std::string>& overrides) {
  return LoadScenarioNode(LoadYamlText(text, source_name), source_name, fs::path(base_dir),
                          overrides);
}

std::string ToResolvedYaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  YamlWriter w(out);
  // The model as an absolute path: the resolved file runs wherever it is (a path relative to the
  // original scenario's directory would not resolve from the run's directory).
  Scenario resolved = s;
  if (!s.model_path.empty())
    resolved.model = fs::absolute(s.model_path).lexically_normal().string();
  if (!s.replay.taught_path.empty())
    resolved.replay.taught_file = fs::absolute(s.replay.taught_path).lexically_normal().string();
  if (!s.replay.model_path.empty())
    resolved.replay.model_file = fs::absolute(s.replay.model_path).lexically_normal().string();
  for (auto& seg : resolved.operator_.segments) {
    if (!seg.file_path.empty()) seg.file = fs::absolute(seg.file_path).lexically_normal().string();
  }
  w.WriteStruct(resolved);
  return std::string(out.c_str()) + "\n";
}

std::vector<FieldDoc> ScenarioSchema() {
  std::vector<FieldDoc> rows;
  Scenario s;
  DocCollector d(&rows);
  VisitFields(d, s);
  return rows;
}

std::string ScenarioSchemaMarkdown() {
  std::string md =
      "| key | type | unit | default | bounds | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& r : ScenarioSchema()) {
    auto esc = [](const std::string& x) {
      std::string o;
      for (char ch : x) o += ch == '|' ? std::string("\\|") : std::string(1, ch);
      return o;
    };
    md += "| `" + r.path + "` | " + esc(r.type) + " | " + esc(r.unit) + " | " +
          (r.default_value.empty() ? "" : "`" + esc(r.default_value) + "`") + " | " +
          esc(r.bounds) + " | " + esc(r.doc) + " |\n";
  }
  return md;
}

}  // namespace clever::scenario
