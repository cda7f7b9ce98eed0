#include "clever/sweep/collect.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/scenario/yaml_writer.h"
#include "clever/sweep/sweep_plan.h"

namespace clever::sweep {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

Json ReadJson(const fs::path& p) {
  const std::string text = ReadFileBounded(p.string(), kMaxTextInputBytes);  // regular, bounded
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for 1e400
    throw InputError(p.string(), 0, "", std::string("malformed JSON: ") + e.what());
  }
}

std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// A parameter value as JSON: a number when the text is one, else the text.
Json ParameterJson(const std::string& text) {
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    if (used == text.size()) return x;
  } catch (const std::exception&) {
  }
  return text;
}

void WriteAtomically(const fs::path& p, const std::string& text) {
  WriteFileAtomically(p.string(), text);
}

}  // namespace

int SweepTable::CountIncomplete() const {
  int n = 0;
  for (const auto& r : rows) n += r.complete ? 0 : 1;
  return n;
}

SweepTable CollectSweep(const std::string& dir) {
  const fs::path root(dir);
  if (!fs::exists(root / "sweep.json")) {
    throw InputError(dir, 0, "",
                     "not a sweep directory: no sweep.json (made by `clever sweep SWEEP.yaml`, "
                     "also with --emit)");
  }
  const Json plan = ReadJson(root / "sweep.json");
  SweepTable t;
  t.name = plan.value("name", std::string());
  for (const auto& p : plan.at("parameters")) t.parameters.push_back(p.get<std::string>());
  for (const auto& m : plan.at("metrics")) t.metrics.push_back(m.get<std::string>());
  const bool all_metrics = t.metrics.empty();

  std::vector<Json> summaries;
  for (const auto& name_json : plan.at("variants")) {
    const std::string name = name_json.get<std::string>();
    const fs::path vdir = root / name;
    CollectedRow row;
    row.variant = name;
    const Json v = ReadJson(vdir / "variant.json");
    row.repeat = v.value("repeat", 0);
    for (const auto& p : t.parameters) {
      const auto& params = v.at("parameters");
      row.parameters.push_back(params.contains(p) ? params.at(p).get<std::string>() : "");
    }
    Json summary;
    const std::string problem =
        fs::exists(vdir / "summary.json") ? SummaryProblem((vdir / "summary.json").string()) : "";
    if (!problem.empty()) {
      // Not a result: the table says so (and a resumed sweep runs the variant again).
      row.failure = "unreadable summary.json (" + problem + "): run the sweep again to redo it";
      ++t.unreadable;
    } else if (fs::exists(vdir / "summary.json")) {
      summary = ReadJson(vdir / "summary.json");
      row.finished = true;
      row.complete = summary.value("complete", false);
      row.passed = summary.value("passed", false);
      row.failure = summary.value("failure", std::string());
      row.wall_time_s = summary.value("wall_time_s", 0.0);
      if (all_metrics && summary.contains("metrics")) {
        for (const auto& [k, val] : summary.at("metrics").items()) {
          (void)val;
          if (std::find(t.metrics.begin(), t.metrics.end(), k) == t.metrics.end())
            t.metrics.push_back(k);
        }
      }
    } else {
      row.failure = "no summary.json: not run, interrupted, or bad input (see log.txt)";
    }
    summaries.push_back(summary);
    t.rows.push_back(std::move(row));
  }
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const Json& s = summaries[i];
    for (const auto& m : t.metrics) {
      if (s.is_object() && s.contains("metrics") && s["metrics"].contains(m) &&
          s["metrics"][m].is_number()) {
        t.rows[i].metrics.emplace_back(s["metrics"][m].get<double>());
      } else {
        t.rows[i].metrics.emplace_back(std::nullopt);
      }
    }
  }
  return t;
}

std::string ToCsv(const SweepTable& t) {
  std::ostringstream s;
  s << "variant";
  for (const auto& p : t.parameters) s << "," << CsvCell(p);
  s << ",repeat,finished,complete,passed";
  for (const auto& m : t.metrics) s << "," << CsvCell(m);
  s << ",wall_time_s\n";
  for (const auto& r : t.rows) {
    s << r.variant;
    for (const auto& p : r.parameters) s << "," << CsvCell(p);
    s << "," << r.repeat << "," << (r.finished ? "true" : "false") << ","
      << (r.complete ? "true" : "false") << "," << (r.passed ? "true" : "false");
    for (const auto& m : r.metrics) s << "," << (m ? scenario::ShortestDouble(*m) : "");
    s << "," << (r.finished ? scenario::ShortestDouble(r.wall_time_s) : "") << "\n";
  }
  return s.str();
}

std::string ToJson(const SweepTable& t) {
  Json j;
  j["sweep"] = t.name;
  j["parameters"] = t.parameters;
  j["metrics"] = t.metrics;
  j["variants"] = Json::array();
  for (const auto& r : t.rows) {
    Json v;
    v["variant"] = r.variant;
    v["parameters"] = Json::object();
    for (std::size_t i = 0; i < t.parameters.size(); ++i)
      v["parameters"][t.parameters[i]] = ParameterJson(r.parameters[i]);
    v["repeat"] = r.repeat;
    v["finished"] = r.finished;
    v["complete"] = r.complete;
    v["passed"] = r.passed;
    v["failure"] = r.failure;
    v["metrics"] = Json::object();
    for (std::size_t i = 0; i < t.metrics.size(); ++i)
      v["metrics"][t.metrics[i]] = r.metrics[i] ? Json(*r.metrics[i]) : Json(nullptr);
    v["wall_time_s"] = r.finished ? Json(r.wall_time_s) : Json(nullptr);
    j["variants"].push_back(v);
  }
  return j.dump(2) + "\n";
}

void WriteResults(const std::string& dir, const SweepTable& t) {
  WriteAtomically(fs::path(dir) / "results.csv", ToCsv(t));
  WriteAtomically(fs::path(dir) / "results.json", ToJson(t));
}

}  // namespace clever::sweep
