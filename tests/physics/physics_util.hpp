#pragma once
// Helpers for the short physics regression runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "seiche/io/case_reader.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/run/simulation.hpp"

namespace seiche::test {

inline std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A case with a few keys replaced: `edits` are {"old line", "new line"} pairs.
inline CaseSpec edited_case(const std::string& path, const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = read_text(path);
  for (const auto& [from, to] : edits) {
    const auto p = text.find(from);
    if (p == std::string::npos) throw std::runtime_error("edited_case: no '" + from + "' in " + path);
    text.replace(p, from.size(), to);
  }
  return read_case_text(text, path);
}

// A file of the source tree: the one the tests were built from, or $SEICHE_SOURCE_DIR's (a test
// binary run on another machine, scripts/gpu-check.sh).
inline std::string source(const std::string& rel) {
  const char* env = std::getenv("SEICHE_SOURCE_DIR");
  return std::string(env && *env ? env : SEICHE_SOURCE_DIR) + "/" + rel;
}

// A run for a test: no log, no files, this many threads.
inline RunOptions quiet_options(int threads) {
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  opt.threads = threads;
  return opt;
}

// The fluid's kinetic energy (J, per metre in 2-D).
template <int D>
double fluid_kinetic_energy(const ParticleSet<D>& ps) {
  double e = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.is_fluid(i)) e += 0.5 * ps.mass[i] * double(norm2(ps.vel[i]));
  return e;
}

// The surge front: the furthest fluid particle along x plus half a spacing.
inline double surge_front(const ParticleSet<2>& ps, double dp) {
  double front = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.is_fluid(i)) front = std::max(front, double(ps.pos[i][0]) + 0.5 * dp);
  return front;
}

// Z(T) from a reference CSV (comment lines '#', a header row), linearly interpolated.
inline double reference_at(const std::string& file, const std::string& series, int t_col, int z_col, double T) {
  std::ifstream in(std::string(SEICHE_SHARED_DIR) + "/validation/" + file);
  EXPECT_TRUE(in.good()) << file;
  std::string line;
  bool header = true;
  std::vector<std::pair<double, double>> pts;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
    if (!series.empty() && cols[0] != series) continue;
    pts.push_back({std::stod(cols[t_col]), std::stod(cols[z_col])});
  }
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (pts[i].first >= T)
      return pts[i - 1].second + (T - pts[i - 1].first) / (pts[i].first - pts[i - 1].first) * (pts[i].second - pts[i - 1].second);
  ADD_FAILURE() << "T = " << T << " outside " << file;
  return 0;
}


}  // namespace seiche::test
