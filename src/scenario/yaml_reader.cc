#include "clever/scenario/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "clever/core/file_io.h"
#include "clever/scenario/yaml_writer.h"

namespace clever::scenario {

namespace {
std::string FormatNumber(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

std::string ShortestDouble(double x) {
  if (x == 0.0) x = 0.0;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, r.ptr);
}

std::string Bounds::Describe() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (!has_min && !has_max) return "";
  if (has_min && !has_max) return std::string(min_open ? "> " : ">= ") + FormatNumber(min);
  if (!has_min && has_max) return std::string(max_open ? "< " : "<= ") + FormatNumber(max);
  return std::string("in ") + (min_open ? "(" : "[") + FormatNumber(min) + ", " +
         FormatNumber(max) + (max_open ? ")" : "]");
}

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = 1 << 30;
  for (const auto& c : candidates) {
    const int d = EditDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // A typo is at most about a third of the word.
  const int allowed = std::max(2, static_cast<int>(word.size()) / 3);
  return best_d <= allowed ? best : "";
}

YamlReader::YamlReader(const YAML::Node& node, const SourceInfo& source, std::string path)
    : node_(node), source_(source), path_(std::move(path)) {}

const std::string* YamlReader::OverrideOf(const std::string& key_path) const {
  for (const auto& [p, text] : source_.overrides) {
    if (key_path == p || key_path.rfind(p + ".", 0) == 0 || p.rfind(key_path + ".", 0) == 0)
      return &text;
  }
  return nullptr;
}

void YamlReader::Fail(const YAML::Node& node, const std::string& key_path,
                      const std::string& what) const {
  // A value that came from --set is reported against the command line, not the file.
  if (const std::string* text = OverrideOf(key_path))
    throw InputError("--set " + *text, 0, key_path, what);
  int line = 0;
  if (node.IsDefined() && node.Mark().line >= 0) line = node.Mark().line + 1;
  throw InputError(source_.file, line, key_path, what);
}

void YamlReader::Renamed(const char* old_key, const char* new_key) const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar() || kv.first.Scalar() != old_key) continue;
    Fail(kv.first, Join(old_key), "this key was renamed (did you mean '" + Join(new_key) + "'?)");
  }
}

void YamlReader::CheckNoUnknownKeys() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    // A key that is a map or a list (`{a: 1}: 2`, from a file or a --set value) names nothing.
    if (!kv.first.IsScalar())
      Fail(kv.first, path_.empty() ? std::string("(key)") : path_ + ".(key)",
           "a key must be a plain name, not a list or a map");
    const std::string key = kv.first.Scalar();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    const std::string hint = ClosestMatch(key, known_);
    std::string allowed;
    for (const auto& k : known_) allowed += (allowed.empty() ? "" : ", ") + k;
    std::string why = "unknown key";
    if (!hint.empty()) why += " (did you mean '" + hint + "'?)";
    why += "; known keys here: " + allowed;
    Fail(kv.first, path_.empty() ? key : path_ + "." + key, why);
  }
}

std::string YamlReader::Scalar(const YAML::Node& n, const std::string& p,
                               const std::string& expected) const {
  if (!n.IsScalar()) Fail(n, p, "expected " + expected);
  return n.Scalar();
}

double YamlReader::Number(const YAML::Node& n, const std::string& p) const {
  const std::string s = Scalar(n, p, "a number");
  try {
    const double x = n.as<double>();
    if (!std::isfinite(x)) Fail(n, p, "expected a finite number, got '" + s + "'");
    return x;
  } catch (const YAML::BadConversion&) {
    Fail(n, p, "expected a number, got '" + s + "'");
  }
}

void YamlReader::CheckBounds(const YAML::Node& n, const std::string& p, double x,
                             const Bounds& b) const {
  if (!b.Contains(x))
    Fail(n, p, "value " + FormatNumber(x) + " is out of range: expected " + b.Describe());
}

void YamlReader::CheckLength(const YAML::Node& n, const std::string& p, const Bounds& b) const {
  // For lists the bounds give the allowed number of items.
  if (!b.Contains(static_cast<double>(n.size()))) {
    Fail(n, p,
         "expected a list of length " + b.Describe() + ", got " + std::to_string(n.size()) +
             " items");
  }
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, double& v, const Bounds& b) {
  v = Number(n, p);
  CheckBounds(n, p, v, b);
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, int& v, const Bounds& b) {
  const std::string s = Scalar(n, p, "an integer");
  try {
    v = n.as<int>();
  } catch (const YAML::BadConversion&) {
    Fail(n, p, "expected an integer, got '" + s + "'");
  }
  CheckBounds(n, p, v, b);
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, std::int64_t& v, const Bounds& b) {
  const std::string s = Scalar(n, p, "an integer");
  try {
    v = n.as<std::int64_t>();
  } catch (const YAML::BadConversion&) {
    Fail(n, p, "expected an integer, got '" + s + "'");
  }
  CheckBounds(n, p, static_cast<double>(v), b);
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, std::uint64_t& v,
                      const Bounds& b) {
  const std::string s = Scalar(n, p, "a non-negative integer");
  if (!s.empty() && s[0] == '-') Fail(n, p, "expected a non-negative integer, got '" + s + "'");
  try {
    v = n.as<std::uint64_t>();
  } catch (const YAML::BadConversion&) {
    Fail(n, p, "expected a non-negative integer, got '" + s + "'");
  }
  CheckBounds(n, p, static_cast<double>(v), b);
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, bool& v, const Bounds&) {
  const std::string s = Scalar(n, p, "true or false");
  try {
    v = n.as<bool>();
  } catch (const YAML::BadConversion&) {
    Fail(n, p, "expected true or false, got '" + s + "'");
  }
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, std::string& v, const Bounds&) {
  v = Scalar(n, p, "a string");
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, Eigen::Vector3d& v,
                      const Bounds& b) {
  if (!n.IsSequence() || n.size() != 3) Fail(n, p, "expected a list of 3 numbers, like [0, 0, 0]");
  for (int i = 0; i < 3; ++i) {
    v[i] = Number(n[i], p);
    CheckBounds(n[i], p, v[i], b);
  }
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, Eigen::Vector2d& v,
                      const Bounds& b) {
  if (!n.IsSequence() || n.size() != 2) Fail(n, p, "expected a list of 2 numbers, like [0, 0]");
  for (int i = 0; i < 2; ++i) {
    v[i] = Number(n[i], p);
    CheckBounds(n[i], p, v[i], b);
  }
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, std::vector<double>& v,
                      const Bounds& b) {
  if (!n.IsSequence()) Fail(n, p, "expected a list of numbers, like [0.1, 0.2]");
  v.clear();
  for (std::size_t i = 0; i < n.size(); ++i) {
    v.push_back(Number(n[i], p));
    CheckBounds(n[i], p, v.back(), b);
  }
}

void YamlReader::Read(const YAML::Node& n, const std::string& p, std::vector<std::string>& v,
                      const Bounds&) {
  if (!n.IsSequence()) Fail(n, p, "expected a list of strings");
  v.clear();
  for (std::size_t i = 0; i < n.size(); ++i) v.push_back(Scalar(n[i], p, "a string"));
}

namespace {

// Nodes visited by CheckKeys at most: far above any real scenario (a few thousand), far below what
// an alias bomb (a list of lists of aliases) expands to.
constexpr std::size_t kMaxYamlNodes = 1000000;

// Every map's keys are plain scalars, each given once. yaml-cpp keeps a repeated key's pairs and
// answers a lookup with the first: a second `control:` map would be silently ignored.
void CheckKeys(const YAML::Node& n, const std::string& path, const std::string& file,
               std::size_t* visited) {
  if (++*visited > kMaxYamlNodes) {
    throw InputError(
        file, n.Mark().line + 1, path,
        "more than " + std::to_string(kMaxYamlNodes) + " values (aliases expanding without end?)");
  }
  const auto join = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (n.IsMap()) {
    std::map<std::string, int> line_of;
    for (const auto& kv : n) {
      const YAML::Node& key = kv.first;
      if (!key.IsScalar()) {
        throw InputError(file, key.Mark().line + 1, path,
                         "a key must be a plain name, not a list or a map");
      }
      const int line = key.Mark().line + 1;
      const auto [it, first] = line_of.emplace(key.Scalar(), line);
      if (!first) {
        throw InputError(
            file, line, join(key.Scalar()),
            "given twice (first at line " + std::to_string(it->second) + "): give each key once");
      }
      CheckKeys(kv.second, join(key.Scalar()), file, visited);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      CheckKeys(n[i], join(std::to_string(i)), file, visited);
    }
  }
}

/// Counts the parser's events and stops it beyond a bound. yaml-cpp 0.7 can loop on some malformed
/// inputs (found by fuzz/fuzz_scenario: a line that begins with ',' after a comment), emitting node
/// after node without reading on until memory runs out; a document of B bytes has at most about 2 B
/// events (every scalar takes a byte, every collection a start and an end).
class EventBudget final : public YAML::EventHandler {
 public:
  explicit EventBudget(std::size_t limit) : limit_(limit) {}
  struct Exceeded {
    YAML::Mark mark;
  };
  void OnDocumentStart(const YAML::Mark& m) override { Count(m); }
  void OnDocumentEnd() override { Count(last_); }
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { Count(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { Count(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Count(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Count(m);
  }
  void OnSequenceEnd() override { Count(last_); }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Count(m);
  }
  void OnMapEnd() override { Count(last_); }

 private:
  void Count(const YAML::Mark& m) {
    last_ = m;
    if (++events_ > limit_) throw Exceeded{m};
  }
  std::size_t limit_;
  std::size_t events_ = 0;
  YAML::Mark last_;
};

}  // namespace

YAML::Node LoadYamlFile(const std::string& path) {
  std::string text;
  try {
    text = ReadFileBounded(path, kMaxTextInputBytes);
  } catch (const InputError& e) {
    // ReadFileBounded's message starts with the path; keep the file:line form.
    const std::string what = e.what();
    throw InputError(path, 0, "",
                     what.rfind(path + ": ", 0) == 0 ? what.substr(path.size() + 2) : what);
  }
  return LoadYamlText(text, path);
}

YAML::Node LoadYamlText(const std::string& text, const std::string& path) {
  std::vector<YAML::Node> documents;
  try {
    // First the events alone, within a budget (no nodes are built), then the nodes.
    std::istringstream in(text);
    YAML::Parser parser(in);
    EventBudget budget(2 * text.size() + 64);
    while (parser.HandleNextDocument(budget)) {
    }
    documents = YAML::LoadAll(text);
  } catch (const EventBudget::Exceeded& e) {
    throw InputError(path, e.mark.line + 1, "",
                     "malformed YAML: the parser stopped advancing here (more than " +
                         std::to_string(2 * text.size() + 64) + " events from " +
                         std::to_string(text.size()) + " bytes)");
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  if (documents.empty()) return YAML::Node();
  if (documents.size() > 1) {
    throw InputError(path, documents[1].Mark().line + 1, "",
                     "a second YAML document ('---'): a file holds one (the second would be "
                     "ignored)");
  }
  std::size_t visited = 0;
  CheckKeys(documents[0], "", path, &visited);
  return documents[0];
}

void ApplyOverride(YAML::Node& root, const std::string& assignment, SourceInfo& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + assignment, 0, "", "expected key.path=value");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError("--set " + assignment, 0, path, "the value is not valid YAML: " + e.msg);
  }
  if (path.back() == '.')  // getline below would drop the empty last component
    throw InputError("--set " + assignment, 0, path,
                     "empty component in the key path (a trailing '.')");
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty())
      throw InputError("--set " + assignment, 0, path, "empty component in the key path");
    parts.push_back(part);
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // yaml-cpp nodes are handles: walking with copies edits the shared tree.
  YAML::Node cur = root;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    const std::string& key = parts[i];
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(key);
      } catch (...) {
        throw InputError("--set " + assignment, 0, path, "'" + key + "' must be a list index here");
      }
      if (idx >= cur.size()) {
        throw InputError("--set " + assignment, 0, path,
                         "list index " + key + " is out of range (the list has " +
                             std::to_string(cur.size()) + " items)");
      }
      if (last) {
        cur[idx] = value;
      } else {
        YAML::Node next = cur[idx];
        cur.reset(next);
      }
    } else {
      if (!cur.IsMap() && !cur.IsNull()) {
        throw InputError("--set " + assignment, 0, path,
                         "cannot descend into a value that is not a map");
      }
      if (last) {
        cur[key] = value;
      } else {
        if (!cur[key].IsDefined() || cur[key].IsNull()) cur[key] = YAML::Node(YAML::NodeType::Map);
        YAML::Node next = cur[key];
        cur.reset(next);
      }
    }
  }
  source.overrides[path] = assignment;
}

}  // namespace clever::scenario
