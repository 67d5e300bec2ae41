// Beds from heights (geometry/heightmap.hpp, shape = "heightmap"): a profile's and a grid's
// interpolation and slope, the ESRI ASCII grid's orientation, a flat bed that fills what the same
// box fills, wall layers as thick across a slope as on the flat, and the refusals of bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "seiche/core/error.hpp"
#include "seiche/geometry/lattice_fill.hpp"
#include "seiche/io/case_reader.hpp"
#include "tiny_case.hpp"

using namespace seiche;
namespace fs = std::filesystem;

namespace {

std::string write_file(const std::string& name, const std::string& text) { return test::write_temp_file(name, text); }

std::string load_error(const std::string& path, int dim) {
  try {
    HeightMap::load(path, dim);
  } catch (const HeightMapError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(HeightMap, ProfileAndGrid) {
  const auto p = HeightMap::load(write_file("beach.csv", "# a beach\nx,z\n0, 0.1\n1.0, 0.1\n3.0, 1.1\n"), 2);
  double slope = 0;
  EXPECT_DOUBLE_EQ(p->height(0.5, 0, &slope), 0.1);
  EXPECT_DOUBLE_EQ(slope, 0.0);
  EXPECT_DOUBLE_EQ(p->height(2.0, 0, &slope), 0.6);
  EXPECT_DOUBLE_EQ(slope, 0.5);
  EXPECT_DOUBLE_EQ(p->height(9.0, 0), 1.1);  // clamped
  EXPECT_TRUE(p->profile());
  // 3 columns, 2 rows, the north row (larger y) first; cell centres at x = 10.5, 11.5, 12.5, y = 20.5, 21.5.
  const auto g = HeightMap::load(write_file("bed.asc", "ncols 3\nnrows 2\nxllcorner 10\nyllcorner 20\ncellsize 1\n"
                                                       "NODATA_value -9999\n4 5 6\n1 2 3\n"), 3);
  EXPECT_DOUBLE_EQ(g->x_min(), 10.5);
  EXPECT_DOUBLE_EQ(g->y_max(), 21.5);
  EXPECT_DOUBLE_EQ(g->height(10.5, 20.5), 1.0);
  EXPECT_DOUBLE_EQ(g->height(12.5, 21.5), 6.0);
  EXPECT_DOUBLE_EQ(g->height(11.0, 21.0, &slope), 0.25 * (1 + 2 + 4 + 5));
  EXPECT_DOUBLE_EQ(slope, std::hypot(1.0, 3.0));
}

TEST(HeightMap, FlatBedFillsWhatABoxFillsAndLayersFollowASlope) {
  GeometryBlock bed, box;
  bed.shape = ShapeKind::HeightMap;
  bed.kind = BlockKind::Wall;
  bed.heights = std::make_shared<HeightMap>(std::vector<double>{0, 1}, std::vector<double>{}, std::vector<double>{0.3, 0.3});
  bed.bottom = 0;
  box.shape = ShapeKind::Box;
  box.kind = BlockKind::Wall;
  box.max[0] = 1;
  box.max[1] = 0.3;
  const double dp = 0.02;
  const FilledLattice<2> a = fill_lattice<2>({bed}, dp), b = fill_lattice<2>({box}, dp);
  ASSERT_EQ(a.x.size(), 50u * 15u);
  ASSERT_EQ(a.x.size(), b.x.size());
  for (std::size_t i = 0; i < a.x.size(); ++i)
    for (int d = 0; d < 2; ++d) EXPECT_EQ(a.x[i][d], b.x[i][d]);
  // A 45-degree slope with three layers under it: each column holds about 3 sqrt(2) points (three
  // measured vertically would be 3).
  GeometryBlock slope = bed;
  slope.heights = std::make_shared<HeightMap>(std::vector<double>{0, 2}, std::vector<double>{}, std::vector<double>{0.0, 2.0});
  slope.bottom = -0.5;
  slope.fill = Fill::Hollow;
  slope.side = Side::Inside;
  slope.layers = 3;
  const FilledLattice<2> s = fill_lattice<2>({slope}, dp);
  const double per_column = double(s.x.size()) / 100.0;
  EXPECT_NEAR(per_column, 3 * std::sqrt(2.0), 0.3);
}

TEST(HeightMap, RefusesBadFiles) {
  EXPECT_NE(load_error("/nonexistent/bed.csv", 2).find("cannot open"), std::string::npos);
  const std::string back = load_error(write_file("back.csv", "0, 0\n1, 0\n0.5, 0\n"), 2);
  EXPECT_NE(back.find("does not increase"), std::string::npos) << back;
  EXPECT_NE(back.find(":3:"), std::string::npos) << back;  // the line
  const std::string nan = load_error(write_file("word.csv", "0, 0\n1, deep\n"), 2);
  EXPECT_NE(nan.find("'deep', not a finite number"), std::string::npos) << nan;
  EXPECT_NE(nan.find(":2:"), std::string::npos) << nan;
  const std::string nodata = load_error(write_file("nodata.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n"
                                                                 "NODATA_value -9999\n1 -9999\n1 1\n"), 3);
  EXPECT_NE(nodata.find("NODATA"), std::string::npos) << nodata;
  const std::string count = load_error(write_file("short.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n4 5\n"), 3);
  EXPECT_NE(count.find("5 heights for a grid of 3 x 2"), std::string::npos) << count;
}

TEST(HeightMap, CaseReaderTakesABed) {
  const std::string path = write_file("bed2d.csv", "x,z\n-0.1,0.0\n0.6,0.2\n");
  const std::string dir = fs::path(path).parent_path().string();
  const std::string text = test::kTinyHead + R"(
[[geometry]]
shape = "box"
kind = "fluid"
min = [0.0, 0.0]
max = [0.5, 0.5]

[[geometry]]
shape = "heightmap"
kind = "wall"
file = "bed2d.csv"
)";
  const CaseSpec c = read_case_text(text, dir + "/case.toml");
  ASSERT_TRUE(c.geometry[1].heights);
  EXPECT_LT(c.geometry[1].bottom, 0.0);  // the lowest height less the support
  std::string t = text;
  t.replace(t.find("file = \"bed2d.csv\""), 18, "file = \"bed2d.csv\"\nbottom = 0.1");
  try {
    read_case_text(t, dir + "/case.toml");
    ADD_FAILURE() << "accepted a bottom above the bed's lowest point";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must lie below the lowest height"), std::string::npos) << e.what();
  }
}
