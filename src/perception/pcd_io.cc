#include "clever/perception/pcd_io.h"

#include <algorithm>
#include <cctype>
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

class Fail {
 public:
  explicit Fail(const std::string& path) : path_(path) {}
  [[noreturn]] void operator()(const std::string& what) const {
    throw InputError(path_ + ": PCD: " + what);
  }

 private:
  std::string path_;
};

struct Field {
  std::string name;
  int size = 0;
  char type = 'F';
  int count = 1;
  std::size_t offset = 0;  // bytes into a binary point
};

template <typename T>
double Load(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

double Decode(const Field& f, const char* p) {
  if (f.type == 'F') return f.size == 4 ? Load<float>(p) : Load<double>(p);
  if (f.type == 'I') {
    switch (f.size) {
      case 1:
        return Load<std::int8_t>(p);
      case 2:
        return Load<std::int16_t>(p);
      case 4:
        return Load<std::int32_t>(p);
      default:
        return Load<std::int64_t>(p);
    }
  }
  switch (f.size) {
    case 1:
      return Load<std::uint8_t>(p);
    case 2:
      return Load<std::uint16_t>(p);
    case 4:
      return Load<std::uint32_t>(p);
    default:
      return Load<std::uint64_t>(p);
  }
}

bool ValidSize(char type, int size) {
  if (type == 'F') return size == 4 || size == 8;
  return size == 1 || size == 2 || size == 4 || size == 8;
}

// "KEY v1 v2 ..." split into words; the key checked against `expected`.
std::vector<std::string> Words(const std::string& line) {
  std::istringstream ls(line);
  std::vector<std::string> out;
  for (std::string w; ls >> w;) out.push_back(w);
  return out;
}

long long ParseInt(const std::string& s, const Fail& fail, const std::string& where) {
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size()) fail(where + ": '" + s + "' is not an integer");
  return v;
}

}  // namespace

void WritePcd(const std::string& path, const PointCloud& cloud, const PcdWriteOptions& options) {
  static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4);
  const bool ascii = options.encoding == PcdEncoding::kAscii;
  const bool normals = cloud.has_normals();
  std::ostringstream h;
  h << "# .PCD v0.7 - Point Cloud Data file format\n# frame " << cloud.frame()
    << "\n# written by clever\nVERSION 0.7\n";
  h << (normals ? "FIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
                  "COUNT 1 1 1 1 1 1\n"
                : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n");
  h << "WIDTH " << cloud.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << cloud.size()
    << "\nDATA " << (ascii ? "ascii" : "binary") << "\n";
  std::string out = h.str();
  if (ascii) {
    std::ostringstream body;
    body.precision(9);  // float32 round trip
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3f p = cloud.points()[i].cast<float>();
      body << p.x() << " " << p.y() << " " << p.z();
      if (normals) {
        const Eigen::Vector3f n = cloud.normals()[i].cast<float>();
        body << " " << n.x() << " " << n.y() << " " << n.z();
      }
      body << "\n";
    }
    out += body.str();
  } else {
    const std::uint16_t probe = 1;
    unsigned char first = 0;
    std::memcpy(&first, &probe, 1);
    if (first != 1) throw InputError(path + ": PCD: binary writing needs a little-endian host");
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3f p = cloud.points()[i].cast<float>();
      out.append(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
      if (normals) {
        const Eigen::Vector3f n = cloud.normals()[i].cast<float>();
        out.append(reinterpret_cast<const char*>(n.data()), 3 * sizeof(float));
      }
    }
  }
  WriteFileAtomically(path, out);
}

namespace {

// What the header says about the points.
struct Header {
  std::string frame;
  std::vector<Field> fields;
  std::size_t point_bytes = 0;           // bytes of one binary point
  int ix[6] = {-1, -1, -1, -1, -1, -1};  // fields of x, y, z, normal_x, normal_y, normal_z
  int n_normals = 0;
  std::size_t n = 0;  // points
  bool ascii = false;
  std::size_t body = 0;  // offset of the first point in the file
};

// The FIELDS, SIZE, TYPE and COUNT lines into header->fields, point_bytes, ix and n_normals.
void ParseFields(const std::vector<std::string>& names, const std::vector<std::string>& sizes,
                 const std::vector<std::string>& types, const std::vector<std::string>& counts,
                 const Fail& fail, Header* header) {
  if (sizes.size() != names.size() || types.size() != names.size() ||
      counts.size() != names.size()) {
    fail(std::to_string(names.size()) + " FIELDS but " + std::to_string(sizes.size()) + " SIZE, " +
         std::to_string(types.size()) + " TYPE and " + std::to_string(counts.size()) +
         " COUNT entries (expected one each)");
  }
  std::vector<Field>& fields = header->fields;
  fields.resize(names.size());
  std::size_t& point_bytes = header->point_bytes;
  int* ix = header->ix;
  const char* wanted[6] = {"x", "y", "z", "normal_x", "normal_y", "normal_z"};
  for (std::size_t k = 0; k < names.size(); ++k) {
    Field& f = fields[k];
    f.name = names[k];
    f.size = static_cast<int>(ParseInt(sizes[k], fail, "SIZE of " + f.name));
    f.type = types[k].size() == 1 ? types[k][0] : '?';
    f.count = static_cast<int>(ParseInt(counts[k], fail, "COUNT of " + f.name));
    if ((f.type != 'F' && f.type != 'I' && f.type != 'U') || !ValidSize(f.type, f.size)) {
      fail("field " + f.name + ": TYPE " + types[k] + " SIZE " + sizes[k] +
           " (expected F 4|8, I or U 1|2|4|8)");
    }
    if (f.count < 1 || f.count > 4096) {
      fail("field " + f.name + ": COUNT " + counts[k] + " (expected 1 to 4096)");
    }
    f.offset = point_bytes;
    point_bytes += static_cast<std::size_t>(f.size) * static_cast<std::size_t>(f.count);
    for (int c = 0; c < 6; ++c) {
      if (f.name != wanted[c]) continue;
      if (f.count != 1) fail("field " + f.name + " has COUNT " + counts[k] + " (expected 1)");
      if (ix[c] >= 0) fail("field " + f.name + " appears twice");
      ix[c] = static_cast<int>(k);
    }
  }
  if (ix[0] < 0 || ix[1] < 0 || ix[2] < 0) fail("FIELDS lacks x, y or z");
  header->n_normals = (ix[3] >= 0) + (ix[4] >= 0) + (ix[5] >= 0);
  if (header->n_normals != 0 && header->n_normals != 3)
    fail("FIELDS has only some of normal_x, normal_y, normal_z");
}

Header ReadHeader(const std::string& bytes, const Fail& fail, const std::string& default_frame) {
  Header header;
  std::size_t pos = 0;
  int line_no = 0;
  std::string& frame = header.frame;
  frame = default_frame;
  // The next header line that is not a comment or blank.
  auto next_line = [&](const char* expected) -> std::string {
    for (;;) {
      if (pos >= bytes.size()) fail(std::string("the header ends before ") + expected);
      std::size_t eol = bytes.find('\n', pos);
      if (eol == std::string::npos) eol = bytes.size();
      std::string line = bytes.substr(pos, eol - pos);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      pos = std::min(bytes.size(), eol + 1);
      ++line_no;
      if (!line.empty() && line[0] == '#') {
        const std::vector<std::string> w = Words(line.substr(1));
        if (w.size() == 2 && w[0] == "frame") frame = w[1];
        continue;
      }
      if (Words(line).empty()) continue;
      return line;
    }
  };
  auto expect_key = [&](const char* key, bool* present) -> std::vector<std::string> {
    const std::size_t saved_pos = pos;
    const int saved_line = line_no;
    std::vector<std::string> w = Words(next_line(key));
    if (w[0] != key) {
      if (present != nullptr) {  // optional: put the line back
        pos = saved_pos;
        line_no = saved_line;
        *present = false;
        return {};
      }
      fail("header line " + std::to_string(line_no) + " starts with '" + w[0] + "' (expected " +
           key + ")");
    }
    if (present != nullptr) *present = true;
    w.erase(w.begin());
    return w;
  };
  const std::vector<std::string> version = expect_key("VERSION", nullptr);
  if (version.size() != 1 ||
      (version[0] != "0.7" && version[0] != ".7" && version[0] != "0.6" && version[0] != ".6")) {
    fail("VERSION " + (version.empty() ? std::string() : version[0]) + " (expected 0.7)");
  }
  const std::vector<std::string> names = expect_key("FIELDS", nullptr);
  if (names.empty()) fail("FIELDS names no field");
  const std::vector<std::string> sizes = expect_key("SIZE", nullptr);
  const std::vector<std::string> types = expect_key("TYPE", nullptr);
  bool have_count = false;
  std::vector<std::string> counts = expect_key("COUNT", &have_count);
  if (!have_count) counts.assign(names.size(), "1");
  ParseFields(names, sizes, types, counts, fail, &header);

  const std::vector<std::string> width = expect_key("WIDTH", nullptr);
  const std::vector<std::string> height = expect_key("HEIGHT", nullptr);
  if (width.size() != 1 || height.size() != 1) fail("WIDTH and HEIGHT take one integer each");
  const long long w = ParseInt(width[0], fail, "WIDTH");
  const long long hgt = ParseInt(height[0], fail, "HEIGHT");
  bool have_viewpoint = false;
  const std::vector<std::string> viewpoint = expect_key("VIEWPOINT", &have_viewpoint);
  if (have_viewpoint && viewpoint.size() != 7) {
    fail("VIEWPOINT has " + std::to_string(viewpoint.size()) +
         " numbers (expected 7: tx ty tz qw qx qy qz)");
  }
  const std::vector<std::string> points_word = expect_key("POINTS", nullptr);
  if (points_word.size() != 1) fail("POINTS takes one integer");
  const long long n_points = ParseInt(points_word[0], fail, "POINTS");
  // The product checked for overflow (a HEIGHT of 2^63 - 1 wrapped it: found by fuzz_cloud).
  long long w_times_h = 0;
  if (w < 0 || hgt < 0 || n_points < 0 || __builtin_mul_overflow(w, hgt, &w_times_h) ||
      w_times_h != n_points) {
    fail("WIDTH " + width[0] + " x HEIGHT " + height[0] + " is not POINTS " + points_word[0]);
  }
  const std::vector<std::string> data = expect_key("DATA", nullptr);
  if (data.size() != 1 || (data[0] != "ascii" && data[0] != "binary")) {
    fail("DATA " + (data.empty() ? std::string() : data[0]) +
         " (expected ascii or binary; binary_compressed is not supported)");
  }
  header.ascii = data[0] == "ascii";
  header.n = static_cast<std::size_t>(n_points);
  if (header.n > bytes.size() - pos) {
    fail("POINTS " + points_word[0] + " is more than the file can hold");
  }
  header.body = pos;
  return header;
}

}  // namespace

PointCloud ReadPcd(const std::string& path, const PcdReadOptions& options) {
  const Fail fail(path);
  const std::string bytes = ReadFileBounded(path, options.max_bytes);
  const Header header = ReadHeader(bytes, fail, options.default_frame);
  const std::vector<Field>& fields = header.fields;
  const int* ix = header.ix;
  const int n_normals = header.n_normals;
  const std::size_t n = header.n;
  const std::size_t point_bytes = header.point_bytes;
  std::size_t pos = header.body;

  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;
  points.reserve(n);
  if (n_normals == 3) normals.reserve(n);
  std::vector<double> v(fields.size());
  const auto take = [&](std::size_t i) {
    const Eigen::Vector3d p(v[ix[0]], v[ix[1]], v[ix[2]]);
    if (!p.allFinite()) fail("point " + std::to_string(i) + " is not finite");
    points.push_back(p);
    if (n_normals == 3) {
      const Eigen::Vector3d nv(v[ix[3]], v[ix[4]], v[ix[5]]);
      if (!nv.allFinite() || !(nv.norm() > 0.5)) {
        fail("point " + std::to_string(i) + " has a normal that is not a unit vector");
      }
      normals.push_back(nv.normalized());  // float32 holds a unit vector to 1e-7
    }
  };
  if (header.ascii) {
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t eol = bytes.find('\n', pos);
      if (eol == std::string::npos) eol = bytes.size();
      const std::string line = bytes.substr(pos, eol - pos);
      if (pos >= bytes.size()) fail("the file ends at point " + std::to_string(i));
      pos = std::min(bytes.size(), eol + 1);
      std::istringstream ls(line);
      for (std::size_t k = 0; k < fields.size(); ++k) {
        for (int c = 0; c < fields[k].count; ++c) {
          std::string tok;
          if (!(ls >> tok)) {
            fail("point " + std::to_string(i) + " has too few values (expected " +
                 std::to_string(fields.size()) + " fields)");
          }
          char* end = nullptr;
          const double value = std::strtod(tok.c_str(), &end);
          if (end != tok.c_str() + tok.size()) {
            fail("point " + std::to_string(i) + ": '" + tok + "' is not a number");
          }
          if (c == 0) v[k] = value;
        }
      }
      std::string extra;
      if (ls >> extra) fail("point " + std::to_string(i) + " has more values than FIELDS");
      take(i);
    }
    while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    if (pos != bytes.size()) fail("data after the last point (expected end of file)");
  } else {
    if (bytes.size() - pos != n * point_bytes) {
      fail(std::to_string(bytes.size() - pos) + " bytes of binary data (expected POINTS " +
           std::to_string(n) + " x " + std::to_string(point_bytes) + " = " +
           std::to_string(n * point_bytes) + ")");
    }
    for (std::size_t i = 0; i < n; ++i) {
      const char* base = bytes.data() + pos + i * point_bytes;
      for (std::size_t k = 0; k < fields.size(); ++k)
        v[k] = Decode(fields[k], base + fields[k].offset);
      take(i);
    }
  }
  return PointCloud(header.frame, std::move(points), std::move(normals));
}

}  // namespace clever::perception
