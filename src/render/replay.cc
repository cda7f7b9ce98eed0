#include "clever/render/replay.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "clever/core/data_root.h"
#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/scenario/scenario_loader.h"
#include "clever/scenario/yaml_reader.h"

namespace clever::render {
namespace fs = std::filesystem;

namespace {

int ColumnIndex(const runner::CsvTable& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  return it == t.columns.end() ? -1 : static_cast<int>(it - t.columns.begin());
}

/// The model of the run in `run_dir`, as described in RecordedRun's comment.
std::string FindModel(const fs::path& run_dir, const std::string& resolved_yaml,
                      const std::string& given) {
  if (!given.empty()) {
    if (!fs::exists(given)) throw InputError(given, 0, "", "model file does not exist");
    return fs::absolute(given).string();
  }
  const fs::path summary_path = run_dir / "summary.json";
  if (!fs::exists(summary_path)) {
    throw InputError(summary_path.string(), 0, "",
                     "missing: is " + run_dir.string() + " the output directory of `clever run`?");
  }
  const std::string text = ReadFileBounded(summary_path.string(), kMaxTextInputBytes);
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(summary_path.string(), 0, "", std::string("not valid JSON: ") + e.what());
  }
  std::vector<std::string> tried;
  // A relative path is relative to where the run was started: usually here or clever's data
  // directory (DataRoot(): the source tree's models/ and scenarios/, or PREFIX/share/clever when
  // installed).
  const auto relative_to_here_or_data = [&tried](const fs::path& p) -> std::string {
    if (fs::exists(p)) return fs::absolute(p).string();
    tried.push_back(p.string());
    if (p.is_absolute()) return "";
    fs::path in_data;
    try {
      in_data = DataRoot() / p;
    } catch (const std::exception&) {
      return "";  // no data directory: the message lists what was tried
    }
    if (fs::exists(in_data)) return in_data.string();
    tried.push_back(in_data.string());
    return "";
  };
  const std::string model = summary.value("model", "");
  if (!model.empty()) {
    std::string found = relative_to_here_or_data(model);
    if (!found.empty()) return found;
  }
  const std::string scenario_file = summary.value("scenario_file", "");
  std::string relative;
  try {
    const YAML::Node y = scenario::LoadYamlFile(resolved_yaml);  // bounded, file and line in errors
    if (y.IsMap() && y["model"].IsScalar()) relative = y["model"].Scalar();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(resolved_yaml, 0, "model", std::string("cannot read: ") + e.what());
  }
  if (!relative.empty()) {
    const fs::path p = fs::path(relative).is_absolute()
                           ? fs::path(relative)
                           : fs::path(scenario_file).parent_path() / relative;
    std::string found = relative_to_here_or_data(p);
    if (!found.empty()) return found;
  }
  std::string list;
  for (const auto& t : tried) list += (list.empty() ? "'" : ", '") + t + "'";
  throw InputError(summary_path.string(), 0, "model",
                   "cannot find the run's model (tried " + list +
                       "); run from the directory the run was started in, or give it with "
                       "--model");
}

}  // namespace

RecordedRun::RecordedRun(const std::string& run_dir, const std::string& model_path) {
  const fs::path dir(run_dir);
  if (!fs::is_directory(dir)) throw InputError(run_dir, 0, "", "not a run directory");
  const std::string resolved = (dir / "scenario.resolved.yaml").string();
  if (!fs::exists(resolved)) {
    throw InputError(resolved, 0, "",
                     "missing: is " + run_dir + " the output directory of `clever run`?");
  }
  const std::string model = FindModel(dir, resolved, model_path);
  scenario_ = scenario::LoadScenario(resolved, {"model=" + model});
  sim_ = std::make_unique<sim::CleverSim>(scenario_.model_path, scenario_.timestep_s);
  const std::string state_path = (dir / "state.bin").string();
  if (!fs::exists(state_path)) {
    throw InputError(state_path, 0, "",
                     "missing: the run recorded no state (logging.state_file: false?)");
  }
  states_ = std::make_unique<sim::StateFileReader>(state_path, sim_->model());
  if (states_->frame_count() == 0) throw InputError(state_path, 0, "", "holds no state");
  state_period_ticks_ = std::max<std::int64_t>(
      1, std::llround(1.0 / (scenario_.logging.state_rate_hz * scenario_.timestep_s)));
  gripper_body_ = mj_name2id(sim_->model(), mjOBJ_BODY, "gripper");

  for (const char* name : {"trajectory.csv", "trajectory.partial.csv"}) {
    const fs::path p = dir / name;
    if (!fs::exists(p)) continue;
    trajectory_ = runner::ReadCsv(p.string());
    break;
  }
  col_t_ = ColumnIndex(trajectory_, "t");
  col_mode_ = ColumnIndex(trajectory_, "mode");
  col_kappa_ = ColumnIndex(trajectory_, "kappa");
  col_v_lin_ = ColumnIndex(trajectory_, "v_lin");
  col_v_rot_ = ColumnIndex(trajectory_, "v_rot");
  col_user_fx_ = ColumnIndex(trajectory_, "user_fx");
  col_user_mz_ = ColumnIndex(trajectory_, "user_mz");
  col_op_phase_ = ColumnIndex(trajectory_, "op_phase");  // runs before the column: none
  col_support_ = ColumnIndex(trajectory_, "support");    // the same
  col_pref_x_ = ColumnIndex(trajectory_, "pref_x");
  col_pref_y_ = ColumnIndex(trajectory_, "pref_y");
  if (col_t_ < 0) trajectory_.rows.clear();
}

std::int64_t RecordedRun::Load(long index) {
  mjData* d = sim_->mutable_data();
  states_->ReadFrame(index, d);
  mj_forward(sim_->model(), d);
  tick_ = std::llround(d->time / scenario_.timestep_s);
  return tick_;
}

double RecordedRun::Column(std::size_t row, int column) const {
  return column < 0 ? 0.0 : trajectory_.rows[row][static_cast<std::size_t>(column)];
}

FrameQuantities RecordedRun::Quantities() const {
  FrameQuantities q;
  const double t = static_cast<double>(tick_) * scenario_.timestep_s;
  q.t_s = t;
  if (gripper_body_ >= 0) {
    const mjtNum* f = sim_->data()->xfrc_applied + 6 * gripper_body_;
    q.has_operator = true;
    q.operator_force_W = Eigen::Vector3d(f[0], f[1], f[2]);
  }
  if (!trajectory_.rows.empty()) {
    const auto col = static_cast<std::size_t>(col_t_);
    const double half_tick = 0.5 * scenario_.timestep_s;
    const auto it =
        std::lower_bound(trajectory_.rows.begin(), trajectory_.rows.end(), t - half_tick,
                         [col](const std::vector<double>& r, double v) { return r[col] < v; });
    const std::size_t row = it == trajectory_.rows.end()
                                ? trajectory_.rows.size() - 1
                                : static_cast<std::size_t>(it - trajectory_.rows.begin());
    q.has_control = true;
    q.mode = static_cast<int>(std::lround(Column(row, col_mode_)));
    q.kappa = Column(row, col_kappa_);
    q.v_lin_mps = Column(row, col_v_lin_);
    q.v_rot_radps = Column(row, col_v_rot_);
    if (col_user_fx_ >= 0) {
      q.user_force_P = Eigen::Vector3d(Column(row, col_user_fx_), Column(row, col_user_fx_ + 1),
                                       Column(row, col_user_fx_ + 2));
    }
    q.pref_W = Eigen::Vector2d(Column(row, col_pref_x_), Column(row, col_pref_y_));
    q.user_mz_Nm = Column(row, col_user_mz_);
    q.operator_phase =
        col_op_phase_ < 0 ? -1 : static_cast<int>(std::lround(Column(row, col_op_phase_)));
    q.support = col_support_ < 0 ? 0.0 : Column(row, col_support_);
  }
  return q;
}

std::int64_t ReplayVideoPeriodTicks(const RecordedRun& run, double fps) {
  const FrameTiming wanted = FrameTimingFor(fps, run.scenario().timestep_s);
  const std::int64_t ps = run.state_period_ticks();
  const std::int64_t k = std::max<std::int64_t>(
      1, std::llround(static_cast<double>(wanted.period_ticks) / static_cast<double>(ps)));
  return k * ps;
}

long Replay(RecordedRun* run, RunRecorder* recorder) {
  const std::int64_t video_period = recorder->video_timing().period_ticks;
  const std::int64_t still_period = recorder->still_timing().period_ticks;
  std::int64_t next_still = 0;
  long n = 0;
  for (long i = 0; i < run->frame_count(); ++i, ++n) {
    const std::int64_t tick = run->Load(i);
    const bool video = recorder->has_video() && tick % video_period == 0;
    bool still = false;
    if (recorder->has_stills() && tick >= next_still) {
      still = true;
      next_still = (tick / still_period + 1) * still_period;
    }
    recorder->AddState(run->model(), run->data(), run->Quantities(), video, still);
  }
  recorder->Finish(true);
  return n;
}

}  // namespace clever::render
