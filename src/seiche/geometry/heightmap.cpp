#include "seiche/geometry/heightmap.hpp"

#include "seiche/io/csv_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace seiche {

HeightMap::HeightMap(std::vector<double> xs, std::vector<double> ys, std::vector<double> z)
    : xs_(std::move(xs)), ys_(std::move(ys)), z_(std::move(z)) {
  if (xs_.size() < 2 || (!ys_.empty() && ys_.size() < 2) || z_.size() != xs_.size() * std::max<std::size_t>(ys_.size(), 1))
    throw HeightMapError("a height map needs at least two points per axis and one height per point");
  z_min_ = *std::min_element(z_.begin(), z_.end());
  z_max_ = *std::max_element(z_.begin(), z_.end());
}

namespace {

// The interval [k, k + 1] of sorted coordinates v holding x (clamped), and x's fraction in it.
void locate(const std::vector<double>& v, double x, std::size_t& k, double& f) {
  x = std::clamp(x, v.front(), v.back());
  const auto it = std::upper_bound(v.begin(), v.end(), x);
  k = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(it - v.begin() - 1, 0, static_cast<std::ptrdiff_t>(v.size()) - 2));
  f = (x - v[k]) / (v[k + 1] - v[k]);
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

}  // namespace

double HeightMap::height(double x, double y, double* slope) const {
  std::size_t i;
  double fx;
  locate(xs_, x, i, fx);
  const double dx = xs_[i + 1] - xs_[i];
  if (ys_.empty()) {
    if (slope) *slope = std::fabs(z_[i + 1] - z_[i]) / dx;
    return z_[i] + fx * (z_[i + 1] - z_[i]);
  }
  std::size_t j;
  double fy;
  locate(ys_, y, j, fy);
  const std::size_t nx = xs_.size();
  const double z00 = z_[j * nx + i], z10 = z_[j * nx + i + 1], z01 = z_[(j + 1) * nx + i], z11 = z_[(j + 1) * nx + i + 1];
  if (slope) {
    const double gx = ((1 - fy) * (z10 - z00) + fy * (z11 - z01)) / dx;
    const double gy = ((1 - fx) * (z01 - z00) + fx * (z11 - z10)) / (ys_[j + 1] - ys_[j]);
    *slope = std::hypot(gx, gy);
  }
  return (1 - fy) * ((1 - fx) * z00 + fx * z10) + fy * ((1 - fx) * z01 + fx * z11);
}

std::shared_ptr<const HeightMap> HeightMap::load(const std::string& path, int dim) {
  std::ifstream in(path);
  if (!in) throw HeightMapError(fmt::format("cannot open the height file '{}'", path));
  std::string line;
  int ln = 0;
  auto bad = [&](const std::string& what) { return HeightMapError(fmt::format("{}:{}: {}", path, ln, what)); };
  if (dim == 2) {  // x, z pairs (io/csv_table.hpp: '#' comments, an optional header row)
    CsvTable t;
    try {
      t = read_csv_table(path);
    } catch (const CsvTableError& e) {
      throw HeightMapError(e.what());
    }
    if (t.columns.size() != 2) throw HeightMapError(fmt::format("{}: expected two columns x, z (it has {})", path, t.columns.size()));
    const std::vector<double>&xs = t.columns[0], &zs = t.columns[1];
    for (std::size_t k = 1; k < xs.size(); ++k)
      if (!(xs[k] > xs[k - 1]))
        throw HeightMapError(fmt::format("{}:{}: x = {} does not increase (the previous point's is {})", path, t.lines[k], xs[k], xs[k - 1]));
    if (xs.size() < 2) throw HeightMapError(fmt::format("{}: a profile needs at least two points x, z", path));
    return std::make_shared<HeightMap>(xs, std::vector<double>{}, zs);
  }
  // ESRI ASCII grid.
  std::map<std::string, double> head;
  std::vector<double> values;
  while (std::getline(in, line)) {
    ++ln;
    std::string t = trimmed(line);
    if (t.empty()) continue;
    if (std::isalpha(static_cast<unsigned char>(t[0])) && values.empty()) {
      std::stringstream ss(t);
      std::string key;
      double v;
      ss >> key;
      std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (!(ss >> v)) throw bad(fmt::format("the header line '{}' has no number", t));
      head[key] = v;
      continue;
    }
    std::stringstream ss(t);
    std::string tok;
    while (ss >> tok) {
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0') throw bad(fmt::format("'{}' is not a number", tok));
      values.push_back(v);
    }
  }
  for (const char* k : {"ncols", "nrows", "cellsize"})
    if (!head.count(k)) throw HeightMapError(fmt::format("{}: the ESRI ASCII grid's header lacks {}", path, k));
  const bool centre = head.count("xllcenter") != 0;
  if (!centre && !head.count("xllcorner")) throw HeightMapError(fmt::format("{}: the header lacks xllcorner (or xllcenter)", path));
  const auto nx = static_cast<std::size_t>(head["ncols"]), ny = static_cast<std::size_t>(head["nrows"]);
  const double cell = head["cellsize"];
  if (nx < 2 || ny < 2 || !(cell > 0)) throw HeightMapError(fmt::format("{}: ncols and nrows must be at least 2, cellsize positive", path));
  if (values.size() != nx * ny)
    throw HeightMapError(fmt::format("{}: {} heights for a grid of {} x {} = {}", path, values.size(), nx, ny, nx * ny));
  if (head.count("nodata_value"))
    for (double v : values)
      if (v == head["nodata_value"])
        throw HeightMapError(fmt::format("{}: the grid has NODATA cells ({}); fill them before using it as a bed", path, v));
  // Cell centres: xll(corner) + (i + 1/2) cellsize; rows from the north (largest y) down.
  const double x0 = centre ? head["xllcenter"] : head["xllcorner"] + 0.5 * cell;
  const double y0 = centre ? (head.count("yllcenter") ? head["yllcenter"] : 0) : head["yllcorner"] + 0.5 * cell;
  std::vector<double> xs(nx), ys(ny), z(nx * ny);
  for (std::size_t i = 0; i < nx; ++i) xs[i] = x0 + double(i) * cell;
  for (std::size_t j = 0; j < ny; ++j) ys[j] = y0 + double(j) * cell;
  for (std::size_t r = 0; r < ny; ++r)
    for (std::size_t i = 0; i < nx; ++i) z[(ny - 1 - r) * nx + i] = values[r * nx + i];
  return std::make_shared<HeightMap>(std::move(xs), std::move(ys), std::move(z));
}

}  // namespace seiche
