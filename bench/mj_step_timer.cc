// An LD_PRELOAD shim that times MuJoCo's step functions from outside the process: it wraps mj_step,
// mj_step1 and mj_step2 (the real ones found with dlsym(RTLD_NEXT)), adds up the wall time spent
// inside them and notes when the first step began and the last one ended. At exit it writes one
// line (format below) to the file named by CLEVER_STEP_TIMER_OUT (appended), or to stderr:
//   mj_step_timer steps=N step1=N step2=N inside_s=X window_s=Y load_steps=N
// window_s runs from the first step's start to the last step's end, so the share of the stepping
// time inside MuJoCo's step is inside_s / window_s. A process that never stepped writes nothing.
// Each wrapped call costs two clock reads (about 20 ns each, vDSO), counted as time outside.
// MuJoCo 2.2's XML compiler steps the new model once inside mj_loadXML: that step is loading, not
// stepping, so the shim wraps mj_loadXML too and counts no step made inside it (load_steps=N says
// how many there were). Without this the window began at the model's load and took in the rest of
// loading and the run's set-up (0.2-3 % of a run's window, most for the short ones).
//
// Usage: LD_PRELOAD=build/bench/libclever_mj_step_timer.so CLEVER_STEP_TIMER_OUT=t.txt
//          build/tools/clever run scenarios/bench_60s.yaml --no-video --no-plot --out /tmp/x
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>

namespace {

using StepFunction = void (*)(const mjModel*, mjData*);
using LoadXmlFunction = mjModel* (*)(const char*, const mjVFS*, char*, int);

std::int64_t NowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void* NextSymbol(const char* name) {
  void* f = dlsym(RTLD_NEXT, name);
  if (f == nullptr) {
    std::fprintf(stderr, "mj_step_timer: no %s after the shim (is libmujoco linked?)\n", name);
    std::abort();
  }
  return f;
}

StepFunction Next(const char* name) {
  return reinterpret_cast<StepFunction>(NextSymbol(name));  // NOLINT(*-reinterpret-cast): dlsym
}

struct Totals {
  std::int64_t first_start_ns = -1;
  std::int64_t last_end_ns = 0;
  std::int64_t inside_ns = 0;
  long steps = 0, step1 = 0, step2 = 0;
  long load_steps = 0;  // steps MuJoCo took inside mj_loadXML (not counted)
  int depth = 0;        // a step function called from inside another one is counted once
  int loading = 0;      // inside mj_loadXML
};
Totals totals;  // NOLINT(*-avoid-non-const-global-variables): the shim's one state

void Timed(StepFunction f, const mjModel* m, mjData* d, long* count) {
  if (totals.loading > 0) {
    ++totals.load_steps;
    f(m, d);
    return;
  }
  if (totals.depth > 0) {
    f(m, d);
    return;
  }
  ++totals.depth;
  const std::int64_t t0 = NowNs();
  if (totals.first_start_ns < 0) totals.first_start_ns = t0;
  f(m, d);
  const std::int64_t t1 = NowNs();
  --totals.depth;
  totals.inside_ns += t1 - t0;
  totals.last_end_ns = t1;
  ++*count;
}

__attribute__((destructor)) void Report() {
  if (totals.first_start_ns < 0) return;
  const char* path = std::getenv("CLEVER_STEP_TIMER_OUT");
  std::FILE* out = path != nullptr ? std::fopen(path, "a") : stderr;
  if (out == nullptr) out = stderr;
  std::fprintf(
      out,
      "mj_step_timer steps=%ld step1=%ld step2=%ld inside_s=%.6f window_s=%.6f "
      "load_steps=%ld\n",
      totals.steps, totals.step1, totals.step2, static_cast<double>(totals.inside_ns) * 1e-9,
      static_cast<double>(totals.last_end_ns - totals.first_start_ns) * 1e-9, totals.load_steps);
  if (out != stderr) std::fclose(out);
}

}  // namespace

extern "C" {

void mj_step(const mjModel* m, mjData* d) {
  static const StepFunction f = Next("mj_step");
  Timed(f, m, d, &totals.steps);
}

void mj_step1(const mjModel* m, mjData* d) {
  static const StepFunction f = Next("mj_step1");
  Timed(f, m, d, &totals.step1);
}

void mj_step2(const mjModel* m, mjData* d) {
  static const StepFunction f = Next("mj_step2");
  Timed(f, m, d, &totals.step2);
}

mjModel* mj_loadXML(const char* filename, const mjVFS* vfs, char* error, int error_sz) {
  static const auto f =
      reinterpret_cast<LoadXmlFunction>(NextSymbol("mj_loadXML"));  // NOLINT(*-reinterpret-cast)
  ++totals.loading;
  mjModel* m = f(filename, vfs, error, error_sz);
  --totals.loading;
  return m;
}

}  // extern "C"
