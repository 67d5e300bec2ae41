#pragma once
// A bed from heights (geometry[].shape = "heightmap"): in 2-D a profile z(x) from a CSV file of
// x, z pairs; in 3-D a grid z(x, y) from an ESRI ASCII grid (.asc: ncols, nrows, xllcorner or
// xllcenter, yllcorner or yllcenter, cellsize, optional NODATA_value, then nrows rows of ncols
// heights from the north edge, largest y, to the south). Linear (bilinear) between the points;
// the shape is what lies below the surface, down to a bottom height, over the data's horizontal
// extent. Its signed distance is the height above the surface over sqrt(1 + |grad z|^2), the
// distance to a plane of the local slope, so that wall layers measured by it are as thick across
// a slope as on the flat.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace seiche {

struct HeightMapError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class HeightMap {
 public:
  // dim 2: a CSV profile; dim 3: an ESRI ASCII grid. Throws HeightMapError naming the file, the
  // line and what is wrong.
  static std::shared_ptr<const HeightMap> load(const std::string& path, int dim);
  // From values (tests): a profile (ny = 1, ys empty) or a grid of nx x ny heights, x fastest.
  HeightMap(std::vector<double> xs, std::vector<double> ys, std::vector<double> z);

  // The surface's height at (x, y) (y ignored for a profile), clamped to the data's extent, and
  // the magnitude of its gradient there.
  double height(double x, double y, double* slope = nullptr) const;
  double x_min() const { return xs_.front(); }
  double x_max() const { return xs_.back(); }
  double y_min() const { return ys_.empty() ? 0 : ys_.front(); }
  double y_max() const { return ys_.empty() ? 0 : ys_.back(); }
  double z_min() const { return z_min_; }
  double z_max() const { return z_max_; }
  bool profile() const { return ys_.empty(); }
  std::size_t points() const { return z_.size(); }

 private:
  std::vector<double> xs_, ys_, z_;  // z_[j * nx + i]
  double z_min_ = 0, z_max_ = 0;
};

}  // namespace seiche
