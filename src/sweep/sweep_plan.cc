#include "clever/sweep/sweep_plan.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/scenario/scenario_loader.h"

namespace clever::sweep {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteAtomically(const fs::path& p, const std::string& text) {
  WriteFileAtomically(p.string(), text);
}

Json VariantJson(const Variant& v) {
  Json j;
  j["variant"] = v.name;
  j["index"] = v.index;
  j["point"] = v.point;
  j["repeat"] = v.repeat;
  j["parameters"] = Json::object();
  for (const auto& [k, val] : v.parameters) j["parameters"][k] = val;
  j["sets"] = v.sets;
  return j;
}

const char* SamplingName(Sampling s) { return scenario::EnumToString(s); }

}  // namespace

std::string SweepPlan::VariantDir(const Variant& v) const {
  return (fs::path(out_dir) / v.name).string();
}

std::vector<std::string> SweepPlan::Command(const Variant& v) const {
  // Variants make their trajectory and summary only, whatever the scenario's output: section asks.
  std::vector<std::string> argv = {exe,           "run",     base_path,    "--out",
                                   VariantDir(v), "--quiet", "--no-video", "--no-plot"};
  for (const auto& s : v.sets) {
    argv.emplace_back("--set");
    argv.push_back(s);
  }
  return argv;
}

SweepPlan MakePlan(const std::string& sweep_file, const std::string& out_dir,
                   const std::string& exe, const ScenarioCheck& check) {
  SweepPlan plan;
  plan.spec = LoadSweepSpec(sweep_file);
  plan.base_path = fs::absolute(plan.spec.base_path).lexically_normal().string();
  plan.out_dir = fs::absolute(out_dir).lexically_normal().string();
  if (!plan.out_dir.empty() && plan.out_dir.back() == '/') plan.out_dir.pop_back();
  plan.exe = exe;

  std::uint64_t base_seed = 1;  // Scenario::seed's type: an int64 would turn a large seed negative
  try {
    const scenario::Scenario base = scenario::LoadScenario(plan.base_path, plan.spec.set);
    if (check) check(base);
    base_seed = base.seed;
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + "\n  (loading the base scenario of " + sweep_file +
                     " with its 'set' overrides)");
  }
  plan.variants = GenerateVariants(plan.spec, base_seed);
  if (plan.variants.empty()) throw InputError(sweep_file, 0, "parameters", "the sweep is empty");

  // Every key must exist in the scenario: load the base with the first variant's value of it.
  const Variant& first = plan.variants.front();
  for (std::size_t j = 0; j < plan.spec.parameters.size(); ++j) {
    const ParameterSpec& p = plan.spec.parameters[j];
    std::vector<std::string> sets = plan.spec.set;
    sets.push_back(p.key + "=" + first.parameters[j].second);
    try {
      const scenario::Scenario variant = scenario::LoadScenario(plan.base_path, sets);
      if (check) check(variant);
    } catch (const InputError& e) {
      throw InputError(sweep_file, p.line, "parameters." + std::to_string(j) + ".key",
                       "setting '" + p.key + "' to its first value '" + first.parameters[j].second +
                           "' in the base scenario fails: " + e.what());
    }
  }
  return plan;
}

void WritePlan(const SweepPlan& plan) {
  fs::create_directories(plan.out_dir);
  Json j;
  j["name"] = plan.spec.name;
  j["sweep_file"] = fs::absolute(plan.spec.source_file).lexically_normal().string();
  j["base"] = plan.base_path;
  j["exe"] = plan.exe;
  j["set"] = plan.spec.set;
  j["parameters"] = Json::array();
  for (const auto& p : plan.spec.parameters) j["parameters"].push_back(p.key);
  j["metrics"] = plan.spec.metrics;
  j["sampling"] = SamplingName(plan.spec.sampling);
  j["samples"] = plan.spec.samples;
  j["seed"] = plan.spec.seed;
  j["repeats"] = plan.spec.repeats;
  j["variants"] = Json::array();
  for (const auto& v : plan.variants) j["variants"].push_back(v.name);
  WriteAtomically(fs::path(plan.out_dir) / "sweep.json", j.dump(2) + "\n");

  for (const auto& v : plan.variants) {
    const fs::path dir = plan.VariantDir(v);
    fs::create_directories(dir);
    const std::string text = VariantJson(v).dump(2) + "\n";
    const fs::path vj = dir / "variant.json";
    if (fs::exists(vj) && ReadText(vj) == text) continue;
    // New, or the sweep changed: results of other settings must not pass for this variant's.
    fs::remove(dir / "summary.json");
    WriteAtomically(vj, text);
  }
}

bool VariantFinished(const SweepPlan& plan, const Variant& v) {
  const fs::path summary = fs::path(plan.VariantDir(v)) / "summary.json";
  return fs::exists(summary) && SummaryProblem(summary.string()).empty();
}

std::string SummaryProblem(const std::string& path) {
  try {
    const Json j = Json::parse(ReadFileBounded(path, kMaxTextInputBytes));
    if (!j.is_object()) return "not a JSON object";
    for (const char* key : {"complete", "passed"}) {
      if (!j.contains(key) || !j.at(key).is_boolean())
        return std::string("no boolean '") + key + "'";
    }
    if (j.contains("metrics") && !j.at("metrics").is_object()) return "'metrics' is not an object";
  } catch (const InputError& e) {
    return e.what();
  } catch (const Json::exception& e) {
    return std::string("malformed JSON: ") + e.what();
  }
  return "";
}

std::string ShellQuote(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789_-+=./:,@%") == std::string::npos) {
    return word;
  }
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string ShellLine(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) line += (line.empty() ? "" : " ") + ShellQuote(a);
  return line;
}

std::string EmitJobList(const SweepPlan& plan) {
  std::string text;
  for (const auto& v : plan.variants) text += ShellLine(plan.Command(v)) + "\n";
  const fs::path p = fs::path(plan.out_dir) / "jobs.txt";
  WriteAtomically(p, text);
  return p.string();
}

std::string EmitSlurm(const SweepPlan& plan, int max_parallel) {
  const std::string jobs = EmitJobList(plan);
  const fs::path logs = fs::path(plan.out_dir) / "slurm";
  fs::create_directories(logs);
  const int n = static_cast<int>(plan.variants.size());
  const std::string digits = std::to_string(plan.variants.back().name.size() - 8);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Generated by `clever sweep " << plan.spec.source_file
    << " --emit slurm`: one array task\n"
    << "# per variant; task i runs line i+1 of jobs.txt, the same `clever run` command as the\n"
    << "# local mode. Submit with: sbatch " << ShellQuote(plan.out_dir + "/sweep.sbatch") << "\n"
    << "#SBATCH --job-name=" << ShellQuote("clever-sweep-" + plan.spec.name) << "\n"
    << "#SBATCH --array=0-" << (n - 1) << "%" << max_parallel << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << (logs / "%A_%a.out").string() << "\n"
    << "set -u\n"
    << "out=" << ShellQuote(plan.out_dir) << "\n"
    << "task=${SLURM_ARRAY_TASK_ID:?not running as a Slurm array task}\n"
    << "variant=$(printf 'variant_%0" << digits << "d' \"$task\")\n"
    << "if [ -f \"$out/$variant/summary.json\" ]; then\n"
    << "  echo \"$variant: already finished, skipped\"\n"
    << "  exit 0\n"
    << "fi\n"
    << "line=$(sed -n \"$((task + 1))p\" " << ShellQuote(jobs) << ")\n"
    << "echo \"$variant on $(hostname): $line\"\n"
    << "eval \"$line\"\n"
    << "rc=$?\n"
    << "echo \"$variant: exit $rc\"\n"
    << "exit $rc\n";
  const fs::path p = fs::path(plan.out_dir) / "sweep.sbatch";
  WriteAtomically(p, s.str());
  fs::permissions(p, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
  return p.string();
}

}  // namespace clever::sweep
