#include "clever/sweep/sweep_spec.h"

#include <filesystem>

#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/scenario/yaml_reader.h"

namespace clever::sweep {

namespace fs = std::filesystem;

namespace {

std::string DefaultName(const std::string& path) {
  std::string stem = fs::path(path).filename().string();
  const auto dot = stem.find('.');
  if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
  return stem;
}

bool HasControlCharacter(const std::string& text) {
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return true;
  }
  return false;
}

}  // namespace

SweepSpec LoadSweepSpec(const std::string& path) {
  const YAML::Node root = scenario::LoadYamlFile(path);
  if (!root.IsMap()) {
    throw InputError(path, root.IsDefined() ? root.Mark().line + 1 : 0, "",
                     "a sweep file must be a map with at least 'base' and 'parameters'");
  }
  const scenario::SourceInfo source{path, {}};
  SweepSpec s;
  scenario::YamlReader reader(root, source, "");
  VisitFields(reader, s);
  reader.CheckNoUnknownKeys();

  if (!root["base"].IsDefined() || s.base.empty())
    reader.Fail(root, "base", "the base scenario is required (base: scenario.yaml)");
  if (!root["parameters"].IsDefined() || s.parameters.empty())
    reader.Fail(root, "parameters", "at least one parameter is required");

  const YAML::Node params = root["parameters"];
  for (std::size_t i = 0; i < s.parameters.size(); ++i) {
    ParameterSpec& p = s.parameters[i];
    const YAML::Node n = params[i];
    const std::string at = "parameters." + std::to_string(i);
    p.line = n.Mark().line + 1;
    if (p.key.empty()) reader.Fail(n, at + ".key", "a scenario key path is required");
    for (std::size_t j = 0; j < i; ++j) {
      if (s.parameters[j].key == p.key)
        reader.Fail(n["key"], at + ".key",
                    "'" + p.key + "' is already varied by parameters." + std::to_string(j));
    }
    int given = 0;
    for (const char* k : {"values", "grid", "uniform", "normal"}) given += n[k].IsDefined() ? 1 : 0;
    if (given != 1) {
      reader.Fail(
          n, at,
          "give exactly one of values, grid, uniform, normal (got " + std::to_string(given) + ")");
    }
    if (n["values"].IsDefined()) {
      p.kind = ParameterSpec::Kind::kValues;
      if (p.values.empty()) reader.Fail(n["values"], at + ".values", "expected at least one value");
      for (std::size_t j = 0; j < p.values.size(); ++j) {
        if (HasControlCharacter(p.values[j]))
          reader.Fail(n["values"][j], at + ".values." + std::to_string(j),
                      "a value with a control character (a newline, a tab) cannot be passed on "
                      "the one-line commands of --emit parallel or slurm");
      }
    } else if (n["grid"].IsDefined()) {
      p.kind = ParameterSpec::Kind::kGrid;
      for (const char* k : {"from", "to", "count"}) {
        if (!n["grid"][k].IsDefined())
          reader.Fail(n["grid"], at + ".grid." + k, std::string("'") + k + "' is required");
      }
    } else if (n["uniform"].IsDefined()) {
      p.kind = ParameterSpec::Kind::kUniform;
      for (const char* k : {"low", "high"}) {
        if (!n["uniform"][k].IsDefined())
          reader.Fail(n["uniform"], at + ".uniform." + k, std::string("'") + k + "' is required");
      }
      if (!(p.uniform.low <= p.uniform.high))
        reader.Fail(n["uniform"], at + ".uniform", "low must not exceed high");
    } else {
      p.kind = ParameterSpec::Kind::kNormal;
      for (const char* k : {"mean", "std"}) {
        if (!n["normal"][k].IsDefined())
          reader.Fail(n["normal"], at + ".normal." + k, std::string("'") + k + "' is required");
      }
    }
    if (s.sampling == Sampling::kGrid &&
        (p.kind == ParameterSpec::Kind::kUniform || p.kind == ParameterSpec::Kind::kNormal)) {
      reader.Fail(n, at,
                  "a distribution needs sampling: random or latin_hypercube (sampling is grid)");
    }
    if (p.key == "seed" && s.repeats > 1)
      reader.Fail(n["key"], at + ".key", "'seed' cannot be varied together with repeats > 1");
  }
  if (s.sampling == Sampling::kGrid && root["samples"].IsDefined())
    reader.Fail(root["samples"], "samples",
                "samples applies to sampling: random or latin_hypercube; a grid has as many "
                "points as the product of its parameters' values");
  if (s.sampling != Sampling::kGrid && !root["samples"].IsDefined())
    reader.Fail(root["sampling"], "samples", "random and latin_hypercube need samples: N");
  for (std::size_t i = 0; i < s.set.size(); ++i) {
    const auto eq = s.set[i].find('=');
    if (eq == std::string::npos || eq == 0)
      reader.Fail(root["set"][i], "set." + std::to_string(i), "expected key.path=value");
    if (HasControlCharacter(s.set[i]))
      reader.Fail(root["set"][i], "set." + std::to_string(i),
                  "a control character (a newline, a tab) cannot be passed on the one-line "
                  "commands of --emit parallel or slurm");
  }

  s.source_file = path;
  if (s.name.empty()) s.name = DefaultName(path);
  if (const std::string why = OutputNameProblem(s.name); !why.empty()) {
    reader.Fail(root["name"].IsDefined() ? root["name"] : root, "name",
                "expected a plain name for the sweep's directory runs/sweeps/NAME: " + why);
  }
  const fs::path base(s.base);
  s.base_path = base.is_absolute()
                    ? base.string()
                    : (fs::path(path).parent_path() / base).lexically_normal().string();
  if (const std::string why = RegularFileProblem(s.base_path); !why.empty())
    reader.Fail(root["base"], "base", "base scenario '" + s.base_path + "' " + why);
  return s;
}

}  // namespace clever::sweep
