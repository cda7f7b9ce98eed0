#include "clever/perception/ply_io.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/file_io.h"

namespace clever::perception {
namespace {

struct Property {
  std::string name;
  std::string type;             // scalar type, or the item type of a list
  std::string list_count_type;  // empty for a scalar
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> props;
};

int ScalarSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" ||
      t == "float32") {
    return 4;
  }
  if (t == "double" || t == "float64") return 8;
  return 0;
}

template <typename T>
double Load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

double DecodeScalar(const std::string& t, const char* p) {
  if (t == "char" || t == "int8") return Load<std::int8_t>(p);
  if (t == "uchar" || t == "uint8") return Load<std::uint8_t>(p);
  if (t == "short" || t == "int16") return Load<std::int16_t>(p);
  if (t == "ushort" || t == "uint16") return Load<std::uint16_t>(p);
  if (t == "int" || t == "int32") return Load<std::int32_t>(p);
  if (t == "uint" || t == "uint32") return Load<std::uint32_t>(p);
  if (t == "float" || t == "float32") return Load<float>(p);
  return Load<double>(p);
}

class Fail {
 public:
  explicit Fail(const std::string& path) : path_(path) {}
  [[noreturn]] void operator()(const std::string& what) const {
    throw InputError(path_ + ": PLY: " + what);
  }
  /// A header line's fault: `where` names the line.
  [[noreturn]] void operator()(const std::string& where, const std::string& what) const {
    throw InputError(path_ + ": PLY: " + where + ": " + what);
  }

 private:
  std::string path_;
};

// Reads the body of binary files by offset and ASCII files by whitespace tokens.
class BodyReader {
 public:
  BodyReader(const std::string& bytes, std::size_t pos, bool ascii, const Fail& fail)
      : bytes_(bytes), pos_(pos), ascii_(ascii), fail_(fail) {}

  double Scalar(const std::string& type, const std::string& what) {
    if (ascii_) {
      const std::string tok = Token(what);
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end != tok.c_str() + tok.size()) fail_("'" + tok + "' is not a number (" + what + ")");
      return v;
    }
    const auto size = static_cast<std::size_t>(ScalarSize(type));
    if (bytes_.size() - pos_ < size) fail_("the file ends inside " + what);
    const double v = DecodeScalar(type, bytes_.data() + pos_);
    pos_ += size;
    return v;
  }

  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - pos_; }

  void ExpectEnd() {
    if (ascii_) {
      while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    }
    if (pos_ != bytes_.size()) {
      fail_(std::to_string(bytes_.size() - pos_) + " bytes after the last element (expected end)");
    }
  }

 private:
  std::string Token(const std::string& what) {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    if (start == pos_) fail_("the file ends before " + what);
    return bytes_.substr(start, pos_ - start);
  }

  const std::string& bytes_;
  std::size_t pos_;
  bool ascii_;
  const Fail& fail_;
};

void AppendScalar(std::string* out, double v, PlyScalar scalar) {
  if (scalar == PlyScalar::kFloat32) {
    const auto f = static_cast<float>(v);
    out->append(reinterpret_cast<const char*>(&f), sizeof f);
  } else {
    out->append(reinterpret_cast<const char*>(&v), sizeof v);
  }
}

}  // namespace

void WritePly(const std::string& path, const PointCloud& cloud, const PlyWriteOptions& options) {
  static_assert(std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559);
  const bool ascii = options.encoding == PlyEncoding::kAscii;
  const char* type = options.scalar == PlyScalar::kFloat32 ? "float" : "double";
  std::ostringstream h;
  h << "ply\nformat " << (ascii ? "ascii" : "binary_little_endian") << " 1.0\n"
    << "comment frame " << cloud.frame() << "\ncomment written by clever\n"
    << "element vertex " << cloud.size() << "\n";
  for (const char* name : {"x", "y", "z"}) h << "property " << type << " " << name << "\n";
  if (cloud.has_normals()) {
    for (const char* name : {"nx", "ny", "nz"}) h << "property " << type << " " << name << "\n";
  }
  h << "end_header\n";
  std::string out = h.str();
  if (ascii) {
    std::ostringstream body;
    body.precision(options.scalar == PlyScalar::kFloat32 ? 9 : 17);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      auto put = [&](const Eigen::Vector3d& v) {
        for (int d = 0; d < 3; ++d) {
          if (options.scalar == PlyScalar::kFloat32) {
            body << static_cast<float>(v[d]);
          } else {
            body << v[d];
          }
          body << (d < 2 ? " " : "");
        }
      };
      put(cloud.points()[i]);
      if (cloud.has_normals()) {
        body << " ";
        put(cloud.normals()[i]);
      }
      body << "\n";
    }
    out += body.str();
  } else {
    static_assert(sizeof(float) == 4 && sizeof(double) == 8);
    const std::uint16_t probe = 1;
    unsigned char first = 0;
    std::memcpy(&first, &probe, 1);
    if (first != 1) throw InputError(path + ": PLY: binary writing needs a little-endian host");
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      for (int d = 0; d < 3; ++d) AppendScalar(&out, cloud.points()[i][d], options.scalar);
      if (cloud.has_normals()) {
        for (int d = 0; d < 3; ++d) AppendScalar(&out, cloud.normals()[i][d], options.scalar);
      }
    }
  }
  WriteFileAtomically(path, out);
}

PointCloud ReadPly(const std::string& path, const PlyReadOptions& options) {
  const Fail fail(path);
  const std::string bytes = ReadFileBounded(path, options.max_bytes);
  std::size_t pos = 0;
  int line_no = 0;
  auto next_line = [&]() -> std::string {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) fail("the header has no end_header line");
    std::string line = bytes.substr(pos, eol - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = eol + 1;
    ++line_no;
    return line;
  };
  if (next_line() != "ply") fail("the first line is not 'ply' (not a PLY file)");
  bool ascii = false;
  bool have_format = false;
  std::string frame = options.default_frame;
  std::vector<Element> elements;
  for (;;) {
    const std::string line = next_line();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    const std::string where = "header line " + std::to_string(line_no) + " '" + line + "'";
    if (word == "end_header") break;
    if (word == "comment") {
      std::string key, value;
      ls >> key >> value;
      if (key == "frame" && !value.empty()) frame = value;
    } else if (word == "obj_info" || word.empty()) {
      continue;
    } else if (word == "format") {
      std::string enc, version;
      ls >> enc >> version;
      if (enc == "ascii") {
        ascii = true;
      } else if (enc != "binary_little_endian") {
        fail(where, "format '" + enc + "' (expected ascii or binary_little_endian)");
      }
      if (version != "1.0") fail(where, "version '" + version + "' (expected 1.0)");
      have_format = true;
    } else if (word == "element") {
      Element e;
      long long count = -1;
      ls >> e.name >> count;
      if (e.name.empty() || count < 0 || ls.fail()) fail(where, "expected 'element NAME COUNT'");
      e.count = static_cast<std::size_t>(count);
      elements.push_back(e);
    } else if (word == "property") {
      if (elements.empty()) fail(where, "a property before any element");
      Property p;
      std::string t;
      ls >> t;
      if (t == "list") {
        ls >> p.list_count_type >> p.type >> p.name;
        if (ScalarSize(p.list_count_type) == 0 || ScalarSize(p.type) == 0 || p.name.empty()) {
          fail(where, "expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        }
      } else {
        p.type = t;
        ls >> p.name;
        if (ScalarSize(p.type) == 0 || p.name.empty()) {
          fail(where,
               "expected 'property TYPE NAME' with TYPE one of char uchar short ushort "
               "int uint float double (or int8 ... float64)");
        }
      }
      elements.back().props.push_back(p);
    } else {
      fail(where, "unknown header keyword '" + word + "'");
    }
  }
  if (!have_format) fail("no format line in the header");

  BodyReader body(bytes, pos, ascii, fail);
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;
  bool seen_vertex = false;
  for (const Element& e : elements) {
    int ix[6] = {-1, -1, -1, -1, -1, -1};
    const char* names[6] = {"x", "y", "z", "nx", "ny", "nz"};
    const bool is_vertex = e.name == "vertex";
    if (is_vertex) {
      if (seen_vertex) fail("two vertex elements");
      seen_vertex = true;
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        for (int c = 0; c < 6; ++c) {
          if (e.props[k].name == names[c]) {
            if (!e.props[k].list_count_type.empty()) {
              fail(std::string("vertex property ") + names[c] + " is a list (expected a scalar)");
            }
            ix[c] = static_cast<int>(k);
          }
        }
      }
      if (ix[0] < 0 || ix[1] < 0 || ix[2] < 0) fail("the vertex element lacks x, y or z");
      const int n_normals = (ix[3] >= 0) + (ix[4] >= 0) + (ix[5] >= 0);
      if (n_normals != 0 && n_normals != 3) fail("the vertex element has only some of nx, ny, nz");
      // Every vertex takes at least one byte: a count beyond the file is an error, not a
      // reservation.
      if (e.count > body.remaining()) {
        fail("element vertex " + std::to_string(e.count) + " is more than the file can hold");
      }
      points.reserve(e.count);
      if (n_normals == 3) normals.reserve(e.count);
    }
    // A row of an element without properties holds nothing: none to read, whatever the count
    // (looping over a count of 5e12 such rows never ended). A row with properties takes at least
    // a byte, so a count beyond the rest of the file is an error for every element.
    if (e.props.empty()) continue;
    if (e.count > body.remaining()) {
      fail("element " + e.name + " " + std::to_string(e.count) + " is more than the file can hold");
    }
    std::vector<double> v(e.props.size());
    for (std::size_t i = 0; i < e.count; ++i) {
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const Property& p = e.props[k];
        const std::string what = e.name + " " + std::to_string(i) + " property " + p.name;
        if (p.list_count_type.empty()) {
          v[k] = body.Scalar(p.type, what);
        } else {
          const double count = body.Scalar(p.list_count_type, what + " (list count)");
          if (count < 0 || count != std::floor(count) || count > 1e6) {
            fail(what + ": list count " + std::to_string(count));
          }
          for (int j = 0; j < static_cast<int>(count); ++j) body.Scalar(p.type, what);
        }
      }
      if (is_vertex) {
        const Eigen::Vector3d p(v[ix[0]], v[ix[1]], v[ix[2]]);
        if (!p.allFinite()) fail("vertex " + std::to_string(i) + " is not finite");
        points.push_back(p);
        if (ix[3] >= 0) {
          Eigen::Vector3d n(v[ix[3]], v[ix[4]], v[ix[5]]);
          if (!(n.norm() > 0.5) || !n.allFinite()) {
            fail("vertex " + std::to_string(i) + " has normal (" + std::to_string(n.x()) + ", " +
                 std::to_string(n.y()) + ", " + std::to_string(n.z()) + "), not a unit vector");
          }
          normals.push_back(n.normalized());  // float32 files hold normals to 1e-7
        }
      }
    }
  }
  if (!seen_vertex) fail("no vertex element");
  body.ExpectEnd();
  return PointCloud(frame, std::move(points), std::move(normals));
}

}  // namespace clever::perception
