#include "clever/perception/crop_box.h"

#include <cstdlib>
#include <sstream>

#include "clever/core/error.h"
#include "clever/core/number_list.h"

namespace clever::perception {

void CropBox::Validate() const {
  if (!min_B_m.allFinite() || !max_B_m.allFinite() || !X_FB.R.allFinite() || !X_FB.p.allFinite()) {
    throw InputError("crop box: not finite");
  }
  for (int d = 0; d < 3; ++d) {
    if (!(min_B_m[d] < max_B_m[d])) {
      std::ostringstream msg;
      msg << "crop box: min " << min_B_m[d] << " >= max " << max_B_m[d] << " on axis "
          << "xyz"[d] << " (expected min < max)";
      throw InputError(msg.str());
    }
  }
}

bool CropBox::Contains(const Eigen::Vector3d& p_F) const {
  const Eigen::Vector3d p_B = X_FB.R.transpose() * (p_F - X_FB.p);
  return (p_B.array() >= min_B_m.array()).all() && (p_B.array() <= max_B_m.array()).all();
}

CropBox CropBox::Parse(const std::string& text, const std::string& what) {
  const std::string expected =
      " (expected six numbers xmin,ymin,zmin,xmax,ymax,zmax in metres, min < max)";
  const std::vector<double> v = ParseNumberList(text, 6, what + ":", expected);
  CropBox box;
  box.min_B_m = Eigen::Vector3d(v[0], v[1], v[2]);
  box.max_B_m = Eigen::Vector3d(v[3], v[4], v[5]);
  try {
    box.Validate();
  } catch (const InputError& e) {
    throw InputError(what + ": '" + text + "': " + e.what() + expected);
  }
  return box;
}

std::vector<std::size_t> CropIndices(const PointCloud& cloud, const CropBox& box) {
  box.Validate();
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (box.Contains(cloud.points()[i])) out.push_back(i);
  }
  return out;
}

PointCloud Crop(const PointCloud& cloud, const CropBox& box) {
  return cloud.Select(CropIndices(cloud, box));
}

}  // namespace clever::perception
