#pragma once
/// Struct → YAML (the effective scenario after defaults and overrides), and struct → documentation
/// rows. Both use the same VisitFields lists as the reader.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "clever/scenario/field_visit.h"

namespace clever::scenario {

/// The shortest text that reads back to the same double (0.03, not 0.029999999999999999).
std::string ShortestDouble(double x);

class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void Field(const char* key, const T& value, const char*, const char*, Bounds = {}) {
    out_ << YAML::Key << key << YAML::Value;
    Write(value);
  }
  [[nodiscard]] bool documenting() const { return false; }
  void Renamed(const char*, const char*) const {}

  template <class S>
  void WriteStruct(const S& s) {
    out_ << YAML::BeginMap;
    // VisitFields takes a non-const reference so that one list serves reading and writing.
    VisitFields(*this, const_cast<S&>(s));
    out_ << YAML::EndMap;
  }

 private:
  void Write(double v) { out_ << ShortestDouble(v); }
  void Write(int v) { out_ << v; }
  void Write(std::int64_t v) { out_ << v; }
  void Write(std::uint64_t v) { out_ << v; }
  void Write(bool v) { out_ << v; }
  void Write(const std::string& v) { out_ << YAML::DoubleQuoted << v; }
  void Write(const Eigen::Vector3d& v) {
    out_ << YAML::Flow << YAML::BeginSeq << ShortestDouble(v[0]) << ShortestDouble(v[1])
         << ShortestDouble(v[2]) << YAML::EndSeq;
  }
  void Write(const Eigen::Vector2d& v) {
    out_ << YAML::Flow << YAML::BeginSeq << ShortestDouble(v[0]) << ShortestDouble(v[1])
         << YAML::EndSeq;
  }
  void Write(const std::vector<double>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (double x : v) out_ << ShortestDouble(x);
    out_ << YAML::EndSeq;
  }
  void Write(const std::vector<std::string>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (const auto& x : v) out_ << x;
    out_ << YAML::EndSeq;
  }
  template <class E, std::enable_if_t<IsNamedEnum<E>::value, int> = 0>
  void Write(const E& v) {
    out_ << EnumToString(v);
  }
  template <class S, std::enable_if_t<std::is_class_v<S> && !IsNamedEnum<S>::value, int> = 0>
  void Write(const S& s) {
    WriteStruct(s);
  }
  template <class S, std::enable_if_t<std::is_class_v<S>, int> = 0>
  void Write(const std::vector<S>& v) {
    out_ << YAML::BeginSeq;
    for (const auto& s : v) Write(s);
    out_ << YAML::EndSeq;
  }

  YAML::Emitter& out_;
};

/// One documented key: its path, type, unit, default and bounds.
struct FieldDoc {
  std::string path;
  std::string type;
  std::string unit;
  std::string default_value;
  std::string bounds;
  std::string doc;
};

class DocCollector {
 public:
  explicit DocCollector(std::vector<FieldDoc>* rows, std::string prefix = "")
      : rows_(rows), prefix_(std::move(prefix)) {}

  template <class T>
  void Field(const char* key, T& value, const char* unit, const char* doc, Bounds bounds = {}) {
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    Describe(path, value, unit, doc, WithUnitLimits(bounds, unit));
  }
  /// Variant structs (e.g. operator segment shapes) list all their fields when documenting.
  [[nodiscard]] bool documenting() const { return true; }
  void Renamed(const char*, const char*) const {}

 private:
  template <class T>
  void Row(const std::string& path, const std::string& type, const T& value, const char* unit,
           const char* doc, const Bounds& b) {
    YAML::Emitter e;
    e << YAML::Flow;
    YamlWriterProxy(e, value);
    rows_->push_back({path, type, unit, e.c_str(), b.Describe(), doc});
  }
  template <class T>
  static void YamlWriterProxy(YAML::Emitter& e, const T& value) {
    if constexpr (IsNamedEnum<T>::value) {
      e << EnumToString(value);
    } else if constexpr (std::is_same_v<T, double>) {
      e << ShortestDouble(value);
    } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      e << YAML::BeginSeq << ShortestDouble(value[0]) << ShortestDouble(value[1])
        << ShortestDouble(value[2]) << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d>) {
      e << YAML::BeginSeq << ShortestDouble(value[0]) << ShortestDouble(value[1]) << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      e << YAML::BeginSeq;
      for (const auto& x : value) e << ShortestDouble(x);
      e << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
      e << YAML::BeginSeq;
      for (const auto& x : value) e << x;
      e << YAML::EndSeq;
    } else {
      e << value;
    }
  }

  void Describe(const std::string& p, double& v, const char* u, const char* d, const Bounds& b) {
    Row(p, "number", v, u, d, b);
  }
  void Describe(const std::string& p, int& v, const char* u, const char* d, const Bounds& b) {
    Row(p, "integer", v, u, d, b);
  }
  void Describe(const std::string& p, std::int64_t& v, const char* u, const char* d,
                const Bounds& b) {
    Row(p, "integer", v, u, d, b);
  }
  void Describe(const std::string& p, std::uint64_t& v, const char* u, const char* d,
                const Bounds& b) {
    Row(p, "integer", v, u, d, b);
  }
  void Describe(const std::string& p, bool& v, const char* u, const char* d, const Bounds& b) {
    Row(p, "bool", v, u, d, b);
  }
  void Describe(const std::string& p, std::string& v, const char* u, const char* d,
                const Bounds& b) {
    Row(p, "string", v, u, d, b);
  }
  void Describe(const std::string& p, Eigen::Vector3d& v, const char* u, const char* d,
                const Bounds& b) {
    Row(p, "[x, y, z]", v, u, d, b);
  }
  void Describe(const std::string& p, Eigen::Vector2d& v, const char* u, const char* d,
                const Bounds& b) {
    Row(p, "[x, y]", v, u, d, b);
  }
  void Describe(const std::string& p, std::vector<double>& v, const char* u, const char* d,
                const Bounds& b) {
    Row(p, "list of numbers", v, u, d, b);
  }
  void Describe(const std::string& p, std::vector<std::string>& v, const char* u, const char* d,
                const Bounds& b) {
    Row(p, "list of strings", v, u, d, b);
  }
  void Describe(const std::string& p, std::vector<std::vector<double>>& v, const char* u,
                const char* d, const Bounds& b) {
    rows_->push_back({p, "list of number lists", u,
                      v.empty() ? "[]" : std::to_string(v.size()) + " items", b.Describe(), d});
  }
  template <class E, std::enable_if_t<IsNamedEnum<E>::value, int> = 0>
  void Describe(const std::string& p, E& v, const char* u, const char* d, const Bounds& b) {
    Row(p, "one of: " + EnumChoices<E>(), v, u, d, b);
  }
  template <class S, std::enable_if_t<std::is_class_v<S> && !IsNamedEnum<S>::value, int> = 0>
  void Describe(const std::string& p, S& v, const char*, const char* d, const Bounds&) {
    rows_->push_back({p, "map", "", "", "", d});
    DocCollector sub(rows_, p);
    VisitFields(sub, v);
  }
  template <class S, std::enable_if_t<std::is_class_v<S>, int> = 0>
  void Describe(const std::string& p, std::vector<S>& v, const char*, const char* d,
                const Bounds& b) {
    rows_->push_back({p, "list of maps", "", v.empty() ? "[]" : std::to_string(v.size()) + " items",
                      b.Describe(), d});
    S item{};
    DocCollector sub(rows_, p + "[i]");
    VisitFields(sub, item);
  }

  std::vector<FieldDoc>* rows_;
  std::string prefix_;
};

}  // namespace clever::scenario
