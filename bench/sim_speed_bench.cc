// Speed and memory of the headless runner against bare MuJoCo on the same model, measured in one
// run:
//   1. `mujoco-testspeed MODEL NSTEP 1` (the reference the issue names),
//   2. a bare mj_step loop in this process,
//   3. the full loop of a 60 s scenario (sensor models, bridges, operator, logging, state file).
// Prints steps/s of each, the ratios, the real-time factor and the peak resident memory.
// Usage: sim_speed_bench [SCENARIO.yaml] [--repeats N]
#include <mujoco/mujoco.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "clever/runner/runner.h"
#include "clever/scenario/scenario_loader.h"
#include "clever/sim/mujoco_handles.h"

namespace {

double TestspeedStepsPerSecond(const std::string& model, long nstep) {
  const std::string cmd = "mujoco-testspeed " + model + " " + std::to_string(nstep) + " 1 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return 0;
  char line[512];
  double sps = 0;
  while (fgets(line, sizeof(line), p)) {
    const std::string s(line);
    const auto pos = s.find("Steps per second");
    if (pos != std::string::npos) sps = std::stod(s.substr(s.find(':', pos) + 1));
  }
  pclose(p);
  return sps;
}

double BareStepsPerSecond(const std::string& model_path, long nstep) {
  clever::sim::ModelPtr m = clever::sim::LoadModel(model_path);
  clever::sim::DataPtr d(mj_makeData(m.get()));
  const int key = mj_name2id(m.get(), mjOBJ_KEY, "home");
  if (key >= 0) mj_resetDataKeyframe(m.get(), d.get(), key);
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < nstep; ++i) mj_step(m.get(), d.get());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(nstep) / s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path = std::string(CLEVER_SOURCE_DIR) + "/scenarios/bench_60s.yaml";
  int repeats = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::stoi(argv[++i]));
    } else {
      scenario_path = a;
    }
  }
  try {
    const clever::scenario::Scenario s = clever::scenario::LoadScenario(scenario_path);
    const long nstep = static_cast<long>(s.duration_s / s.timestep_s);
    const auto out = std::filesystem::temp_directory_path() / "clever_sim_speed_bench";
    // Best of N for each, interleaved, so a busy machine affects all three alike.
    double ts = 0, bare = 0, full = 0;
    for (int r = 0; r < repeats; ++r) {
      ts = std::max(ts, TestspeedStepsPerSecond(s.model_path, nstep));
      bare = std::max(bare, BareStepsPerSecond(s.model_path, nstep));
      clever::runner::RunOptions opt;
      opt.out_dir = out.string();
      const auto res = clever::runner::Run(s, opt);
      if (!res.complete) {
        std::cerr << "benchmark scenario failed: " << res.failure << "\n";
        return 1;
      }
      full = std::max(full, static_cast<double>(res.steps) / res.wall_time_s);
    }
    std::filesystem::remove_all(out);
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("model: %s (timestep %.4g s, %ld steps per run, best of %d)\n",
                s.model_path.c_str(), s.timestep_s, nstep, repeats);
    std::printf("mujoco-testspeed      : %10.0f steps/s\n", ts);
    std::printf("bare mj_step loop     : %10.0f steps/s\n", bare);
    std::printf("clever full loop      : %10.0f steps/s  (real-time factor %.1fx)\n", full,
                full * s.timestep_s);
    std::printf("ratio full/testspeed  : %10.3f\n", ts > 0 ? full / ts : 0.0);
    std::printf("ratio full/bare       : %10.3f\n", full / bare);
    std::printf("peak resident memory  : %10.1f MB\n", static_cast<double>(ru.ru_maxrss) / 1024.0);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
