#include "clever/runner/localisation_file.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "clever/core/error.h"
#include "clever/core/file_io.h"
#include "clever/scenario/yaml_reader.h"

namespace clever::runner {

std::string LocalisationYaml(const LocalisationRecord& record) {
  const Transform& X = record.X_WO;
  const Eigen::Quaterniond q(X.R);
  std::ostringstream o;
  o.precision(17);
  o << "# The object's model frame as the replay found it in its scan (scan.ply, frame W).\n"
    << "recognised: " << (record.recognised ? "true" : "false") << "\n"
    << "status: " << record.status << "\n"
    << "p_WO_m: [" << X.p.x() << ", " << X.p.y() << ", " << X.p.z() << "]\n"
    << "quat_WO_wxyz: [" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]\n"
    << "mse_m2: " << record.mse_m2 << "\n"
    << "surface_mse_m2: " << record.surface_mse_m2 << "\n"
    << "inlier_fraction: " << record.inlier_fraction << "\n"
    << "hypotheses: " << record.hypotheses << "\n";
  return o.str();
}

void WriteLocalisationFile(const std::string& path, const LocalisationRecord& record) {
  WriteFileAtomically(path, LocalisationYaml(record));
}

LocalisationRecord ReadLocalisationFile(const std::string& path) {
  if (RegularFileProblem(path) == "does not exist") {
    throw InputError(path, 0, "",
                     "missing: the model is drawn where the replay's ICP put it (a replay run "
                     "writes localisation.yaml)");
  }
  const YAML::Node y = scenario::LoadYamlFile(path);
  // The value of `key`; a null node (line 0) when the file is no map or has no such key (yaml-cpp's
  // node of a missing key throws YAML::InvalidNode on everything but IsDefined).
  const auto find = [&](const char* key) {
    if (!y.IsMap()) return YAML::Node();
    const YAML::Node v = y[key];
    return v.IsDefined() ? v : YAML::Node();
  };
  const auto line_of = [](const YAML::Node& v) { return v.Mark().line + 1; };
  const auto numbers = [&](const char* key, std::size_t n) {
    const YAML::Node v = find(key);
    const int line = line_of(v);
    std::vector<double> out;
    try {
      if (v.IsSequence()) out = v.as<std::vector<double>>();
    } catch (const YAML::Exception&) {
      out.clear();
    }
    const bool finite =
        std::all_of(out.begin(), out.end(), [](double x) { return std::isfinite(x); });
    if (out.size() != n || !finite) {
      throw InputError(path, line, key,
                       "expected a list of " + std::to_string(n) + " finite numbers");
    }
    return out;
  };
  const std::vector<double> p = numbers("p_WO_m", 3);
  const std::vector<double> q = numbers("quat_WO_wxyz", 4);
  // Scaled by its largest component before its length is taken: the squared length of [1e300,
  // 1e300, 0, 0] (a quarter turn about x) would overflow and normalise it to zero, the identity.
  Eigen::Vector4d wxyz(q[0], q[1], q[2], q[3]);
  const double largest = wxyz.cwiseAbs().maxCoeff();
  if (largest > 0) wxyz /= largest;
  if (!(largest * wxyz.norm() > 1e-9)) {
    throw InputError(path, line_of(find("quat_WO_wxyz")), "quat_WO_wxyz",
                     "a quaternion of no length is no rotation");
  }
  const YAML::Node r = find("recognised");
  if (!r.IsScalar() || (r.Scalar() != "true" && r.Scalar() != "false")) {
    throw InputError(path, line_of(r), "recognised", "expected true or false");
  }
  LocalisationRecord record;
  record.recognised = r.Scalar() == "true";
  record.X_WO.p = Eigen::Vector3d(p[0], p[1], p[2]);
  record.X_WO.R =
      Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix();
  return record;
}

}  // namespace clever::runner
