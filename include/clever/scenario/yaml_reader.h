#pragma once
/// Strict YAML → struct reader: unknown keys, wrong types and out-of-range values are errors that
/// name the file, the line, the key path and what was expected (with a "did you mean" for typos).
/// Missing keys keep the struct's default, which is documented by the same visit list.
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "clever/core/error.h"
#include "clever/scenario/field_visit.h"

namespace clever::scenario {

/// Where a value came from, for messages: the scenario file or a `--set` override.
struct SourceInfo {
  std::string file;
  /// Key paths set on the command line, with the text of their `--set` argument.
  std::map<std::string, std::string> overrides;
};

class YamlReader {
 public:
  /// `node` must be a map (or null, meaning "all defaults"); `path` is the key path of `node` (""
  /// at the root).
  YamlReader(const YAML::Node& node, const SourceInfo& source, std::string path);

  /// Reads one field if present; checks its type and bounds.
  template <class T>
  void Field(const char* key, T& value, const char* unit, const char* doc, Bounds bounds = {}) {
    (void)doc;
    known_.push_back(key);
    if (!node_.IsMap()) return;
    const YAML::Node child = node_[key];
    if (!child.IsDefined()) return;
    Read(child, Join(key), value, WithUnitLimits(bounds, unit));
  }

  /// A key that a struct no longer has under this name: its use is an error naming the new one
  /// (`new_key` relative to this map, named in the message by its full path).
  void Renamed(const char* old_key, const char* new_key) const;

  /// The reader visits every field a struct can have only when documenting; reading visits what
  /// applies.
  bool documenting() const { return false; }

  /// Fails on keys of this map that no Field() asked for.
  void CheckNoUnknownKeys() const;

  /// Throws an InputError located at `node` (or at this map) for key path `key_path`.
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key_path,
                         const std::string& what) const;

  const SourceInfo& source() const { return source_; }

  /// The `--set` argument that set `key_path`, a key above it or a key below it; nullptr when the
  /// value at `key_path` came from the file.
  const std::string* OverrideOf(const std::string& key_path) const;

 private:
  std::string Join(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

  void Read(const YAML::Node& n, const std::string& p, double& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, int& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, std::int64_t& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, std::uint64_t& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, bool& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, std::string& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, Eigen::Vector3d& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, Eigen::Vector2d& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, std::vector<double>& v, const Bounds& b);
  void Read(const YAML::Node& n, const std::string& p, std::vector<std::string>& v,
            const Bounds& b);

  template <class E, std::enable_if_t<IsNamedEnum<E>::value, int> = 0>
  void Read(const YAML::Node& n, const std::string& p, E& v, const Bounds&) {
    const std::string s = Scalar(n, p, "one of: " + EnumChoices<E>());
    for (const auto& [value, name] : EnumNames<E>::Get()) {
      if (s == name) {
        v = value;
        return;
      }
    }
    std::vector<std::string> names;
    for (const auto& [value, name] : EnumNames<E>::Get()) names.emplace_back(name);
    const std::string hint = ClosestMatch(s, names);
    Fail(n, p,
         "'" + s + "' is not one of: " + EnumChoices<E>() +
             (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }

  /// A nested struct with a VisitFields overload.
  template <class S, std::enable_if_t<std::is_class_v<S> && !IsNamedEnum<S>::value, int> = 0>
  void Read(const YAML::Node& n, const std::string& p, S& v, const Bounds&) {
    if (!n.IsMap() && !n.IsNull()) Fail(n, p, "expected a map of keys");
    YamlReader sub(n, source_, p);
    VisitFields(sub, v);
    sub.CheckNoUnknownKeys();
  }

  /// A list of nested structs.
  template <class S, std::enable_if_t<std::is_class_v<S>, int> = 0>
  void Read(const YAML::Node& n, const std::string& p, std::vector<S>& v, const Bounds& b) {
    if (n.IsNull()) {
      v.clear();
      return;
    }
    if (!n.IsSequence()) Fail(n, p, "expected a list");
    CheckLength(n, p, b);
    v.assign(n.size(), S{});
    for (std::size_t i = 0; i < n.size(); ++i)
      Read(n[i], p + "." + std::to_string(i), v[i], Bounds{});
  }

  std::string Scalar(const YAML::Node& n, const std::string& p, const std::string& expected) const;
  double Number(const YAML::Node& n, const std::string& p) const;
  void CheckBounds(const YAML::Node& n, const std::string& p, double x, const Bounds& b) const;
  void CheckLength(const YAML::Node& n, const std::string& p, const Bounds& b) const;

  YAML::Node node_;
  const SourceInfo& source_;
  std::string path_;
  std::vector<std::string> known_;
};

/// Loads a YAML file with a clear error (file, line) on syntax errors or a missing file.
YAML::Node LoadYamlFile(const std::string& path);
/// The same for YAML text already in memory; errors name `source_name` as their file.
YAML::Node LoadYamlText(const std::string& text, const std::string& source_name);

/// Applies `key.path=value` (value parsed as YAML; list items by index, e.g.
/// `operator.segments.0.start_s=2`) to `root`, recording the path in `source.overrides`. Throws
/// InputError for a malformed override.
void ApplyOverride(YAML::Node& root, const std::string& assignment, SourceInfo& source);

}  // namespace clever::scenario
