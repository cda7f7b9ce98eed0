// An object model cut out of a scan (perception/object_model.h): the table's plane under the object
// is removed, the object's own level top kept. A box drawn from just above the table holds only a
// sliver of the table (its points raised by range noise) and the object's whole top face; the top
// face held more points and was removed as the table until the plane was looked for at the box's
// floor only (the teaching station's cup model lost its top so: 557 points of about 800).
#include "clever/perception/object_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "clever/core/error.h"
#include "clever/core/rng.h"
#include "clever/perception/synthetic_shapes.h"

namespace clever::perception {
namespace {

constexpr double kTable = 0.75;

struct Scan {
  PointCloud cloud_W;
  Eigen::Vector3d scanner_W;
};

// A 0.08 x 0.08 x 0.10 m box on a table top at 0.75 m, seen from 0.9 m away and 0.7 m above.
Scan BoxOnTable(std::uint64_t seed) {
  Rng rng(seed, "object_model_test");
  Transform X_WT;
  X_WT.p = Eigen::Vector3d(0, 0, kTable);
  PointCloud surface = SampleRectangle(0.6, 0.6, 40000, rng, "T").Transformed(X_WT, "W");
  BoxShape box;
  surface.Append(SampleSurface(box, 8000, rng).Transformed(X_WT, "W"));
  Scan s;
  s.scanner_W = Eigen::Vector3d(0.0, -0.9, kTable + 0.7);
  s.cloud_W = ScanView(surface, s.scanner_W, 0.005, rng);
  return s;
}

ObjectModelParams BoxFromJustAboveTheTable() {
  ObjectModelParams p;
  p.box.min_B_m = Eigen::Vector3d(-0.08, -0.08, kTable + 0.005);
  p.box.max_B_m = Eigen::Vector3d(0.08, 0.08, kTable + 0.12);
  return p;
}

std::size_t PointsNearHeight(const PointCloud& model_O, double z_O, double tolerance_m) {
  std::size_t n = 0;
  for (const auto& p : model_O.points()) n += std::abs(p.z() - z_O) <= tolerance_m ? 1 : 0;
  return n;
}

TEST(ObjectModel, TheObjectsOwnLevelTopIsKeptWhenTheTablesPlaneIsRemoved) {
  const Scan s = BoxOnTable(1);
  const ObjectModelParams p = BoxFromJustAboveTheTable();
  const ObjectModel m = MakeObjectModel(s.cloud_W, s.scanner_W, p);
  // O on the box's floor, 5 mm above the table: the box's top at 0.095 m in O.
  const std::size_t top = PointsNearHeight(m.model_O, 0.095, 0.01);
  PointCloud in_box = Crop(s.cloud_W, p.box);
  const std::size_t top_in_scan =
      PointsNearHeight(in_box.Transformed(m.X_FO.inverse(), "O"), 0.095, 0.01);
  ASSERT_GT(top_in_scan, 100u);
  EXPECT_EQ(top, top_in_scan);
  // The table's sliver inside the box is gone.
  EXPECT_EQ(PointsNearHeight(m.model_O, -0.005, 0.004), 0u);
}

TEST(ObjectModel, WithoutPlaneRemovalEveryPointInTheBoxIsKept) {
  const Scan s = BoxOnTable(2);
  ObjectModelParams p = BoxFromJustAboveTheTable();
  p.remove_plane = false;
  const ObjectModel m = MakeObjectModel(s.cloud_W, s.scanner_W, p);
  EXPECT_EQ(m.model_O.size(), Crop(s.cloud_W, p.box).size());
  EXPECT_EQ(m.table_points, 0u);
}

TEST(ObjectModel, ABadTableSlabIsRefusedNamingTheField) {
  ObjectModelParams p = BoxFromJustAboveTheTable();
  p.table_slab_m = 0.0;
  try {
    p.Validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("table_slab_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace clever::perception
