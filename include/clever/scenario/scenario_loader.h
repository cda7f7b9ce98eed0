#pragma once
/// Loading a scenario file strictly: every bad input is a clever::InputError naming the file, line
/// and key.
#include <string>
#include <vector>

#include "clever/scenario/scenario.h"
#include "clever/scenario/yaml_writer.h"

namespace clever::scenario {

/// Reads `path`, applies the `--set key.path=value` overrides, checks every key, type, bound and
/// the cross-field rules, and resolves the model path. The model itself is loaded by the runner.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same strict load of a scenario given as YAML text (JSON is YAML too), e.g. built by a
/// program: errors name `source_name` as their file and the line in `text`; a relative model path
/// is resolved against `base_dir`, and the name defaults to `source_name`'s stem.
Scenario LoadScenarioText(const std::string& text, const std::string& source_name,
                          const std::string& base_dir,
                          const std::vector<std::string>& overrides = {});

/// The effective scenario as YAML, after defaults and overrides (scenario.resolved.yaml).
std::string ToResolvedYaml(const Scenario& s);

/// Every key with type, unit, default, bounds and documentation, in visit order.
std::vector<FieldDoc> ScenarioSchema();
/// The schema as a Markdown table (scenarios/README.md embeds it).
std::string ScenarioSchemaMarkdown();

}  // namespace clever::scenario
