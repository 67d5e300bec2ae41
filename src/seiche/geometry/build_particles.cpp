#include "seiche/geometry/build_particles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "seiche/geometry/lattice_fill.hpp"
#include "seiche/io/expression.hpp"
#include "seiche/physics/eos_tait.hpp"

namespace seiche {

namespace {

// A uniform number in [-1, 1) from (seed, particle, axis): SplitMix64 (Steele, Lea & Flood 2014)
// of the three mixed together, so that a particle's jitter does not depend on the order in which
// particles are made, the thread count or the standard library.
double jitter_unit(long long seed, std::size_t particle, int axis) {
  std::uint64_t z = static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ull + particle * 4 + static_cast<std::uint64_t>(axis);
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * 0x1.0p-52 - 1.0;  // 53 bits: [0, 2) - 1
}

}  // namespace

template <int D>
ParticleSet<D> build_particles(const CaseSpec& c) {
  const FilledLattice<D> lat = fill_lattice<D>(c.geometry, c.dp);
  const WcsphSettings<D> s = c.wcsph_settings<D>();
  const TaitEOS& eos = s.eos;
  double gmag = 0;
  Vec<D, double> up = Vec<D, double>::zero();
  for (int d = 0; d < D; ++d) gmag += c.gravity[d] * c.gravity[d];
  gmag = std::sqrt(gmag);
  if (gmag > 0)
    for (int d = 0; d < D; ++d) up[d] = -c.gravity[d] / gmag;

  // Height of each block's free surface: its highest particle plus half a spacing.
  std::vector<double> top(c.geometry.size(), -1e300);
  for (std::size_t i = 0; i < lat.x.size(); ++i)
    top[lat.block[i]] = std::max(top[lat.block[i]], dot(lat.x[i], up));

  // The initial fields given as expressions of x, y, z, compiled once per block.
  struct BlockFields {
    std::optional<SpaceExpression> velocity[3], pressure;
  };
  std::vector<BlockFields> fields(c.geometry.size());
  for (std::size_t b = 0; b < c.geometry.size(); ++b) {
    const GeometryBlock& g = c.geometry[b];
    for (int d = 0; d < D; ++d)
      if (!g.velocity_expr[d].empty()) fields[b].velocity[d].emplace(g.velocity_expr[d]);
    if (!g.pressure_expr.empty()) fields[b].pressure.emplace(g.pressure_expr);
  }
  // An expression's value at a particle; a value that is not finite is an input error.
  auto eval = [&](const SpaceExpression& e, const Vec<D, double>& x, const GeometryBlock& g, const std::string& key) {
    const double v = e(x[0], x[1], D == 3 ? x[2] : 0.0);
    if (!std::isfinite(v))
      throw InputError({c.file, g.key + "." + key, 0, 0},
                       fmt::format("\"{}\" gives {} at the particle at ({}, {}, {})", e.text(), v, x[0], x[1],
                                   D == 3 ? x[2] : 0.0));
    return v;
  };

  const double vol = std::pow(c.dp, D);
  ParticleSet<D> ps;
  std::size_t nfluid = 0;
  for (std::size_t i = 0; i < lat.x.size(); ++i) {
    const GeometryBlock& g = c.geometry[lat.block[i]];
    Vec<D> x = lat.x[i].template cast<real>();
    if (g.kind == BlockKind::Fluid && g.jitter > 0)
      for (int d = 0; d < D; ++d)
        x[d] = static_cast<real>(lat.x[i][d] + g.jitter * c.dp * jitter_unit(g.seed, i, d));
    const auto grp = static_cast<std::uint16_t>(lat.block[i]);
    if (g.kind == BlockKind::Fluid) {
      const BlockFields& f = fields[lat.block[i]];
      double p = c.p_background;
      if (g.hydrostatic && gmag > 0) p += c.rho0 * gmag * (top[lat.block[i]] + 0.5 * c.dp - dot(lat.x[i], up));
      if (f.pressure) p += eval(*f.pressure, lat.x[i], g, "pressure");
      const real rho = eos.density(static_cast<real>(p));
      if (f.pressure && !(p - c.p_background > -double(eos.B())))
        throw InputError({c.file, g.key + ".pressure", 0, 0},
                         fmt::format("the pressure {} Pa at ({}, {}) has no density by the state equation (the Tait "
                                     "equation needs p above p_b - rho0 c0^2 / gamma)",
                                     p - c.p_background, lat.x[i][0], lat.x[i][1]));
      Vec<D> u;
      for (int d = 0; d < D; ++d)
        u[d] = static_cast<real>(f.velocity[d] ? eval(*f.velocity[d], lat.x[i], g, fmt::format("velocity[{}]", d))
                                               : g.velocity[d]);
      ps.push_back(x, u, rho, eos.pressure(rho), static_cast<real>(rho * vol), Kind::Fluid, grp);
      ++nfluid;
    } else if (c.walls != WallKind::Repulsive) {
      const real rho = static_cast<real>(c.rho0);
      ps.push_back(x, Vec<D>::zero(), rho, static_cast<real>(c.p_background), static_cast<real>(c.rho0 * vol),
                   Kind::Wall, grp);
    }
  }
  if (c.walls == WallKind::Repulsive) {
    // Repulsive walls (boundaries/wall_repulsive.hpp): each wall block becomes one layer of wall
    // particles at spacing dp / beta on its fluid side (the first layer of a lattice that fine;
    // solid blocks the layer just inside their surface). Blocks keep their order, so a later
    // fluid or void block still removes the wall particles it covers. Each carries the fluid's
    // mass (the mass factor of Monaghan & Kajtar's eq. 3.1 is then 1).
    std::vector<GeometryBlock> shells = c.geometry;
    for (auto& g : shells)
      if (g.kind == BlockKind::Wall) {
        if (g.fill == Fill::Solid) g.side = Side::Inside;
        g.fill = Fill::Hollow;
        g.layers = 1;
      }
    const FilledLattice<D> fine = fill_lattice<D>(shells, c.dp / c.repulsion_beta);
    for (std::size_t i = 0; i < fine.x.size(); ++i)
      if (c.geometry[fine.block[i]].kind == BlockKind::Wall)
        ps.push_back(fine.x[i].template cast<real>(), Vec<D>::zero(), static_cast<real>(c.rho0),
                     static_cast<real>(c.p_background), static_cast<real>(c.rho0 * vol), Kind::Wall,
                     static_cast<std::uint16_t>(fine.block[i]));
  }
  if (nfluid == 0)
    throw InputError({c.file, "geometry", 0, 0},
                     fmt::format("the [[geometry]] blocks make no fluid particles at dp = {} m "
                                 "(is a fluid block smaller than dp, or covered by a later block?)",
                                 c.dp));
  if (ps.size() > 0xFFFFFFF0u) throw InputError({c.file, "sph.dp", 0, 0}, "more than 4e9 particles");
  return ps;
}

template <int D>
void domain_bounds(const CaseSpec& c, const ParticleSet<D>& ps, Vec<D, double>& lo, Vec<D, double>& hi) {
  if (c.domain_given) {
    for (int d = 0; d < D; ++d) {
      lo[d] = c.domain_min[d];
      hi[d] = c.domain_max[d];
    }
    return;
  }
  const double margin = c.domain_margin;
  for (int d = 0; d < D; ++d) {
    lo[d] = 1e300;
    hi[d] = -1e300;
  }
  for (const auto& x : ps.pos)
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(lo[d], double(x[d]));
      hi[d] = std::max(hi[d], double(x[d]));
    }
  for (int d = 0; d < D; ++d) {
    const double grow = margin * (hi[d] - lo[d]) + c.dp;
    lo[d] -= grow;
    hi[d] += grow;
  }
}

template ParticleSet<2> build_particles<2>(const CaseSpec&);
template ParticleSet<3> build_particles<3>(const CaseSpec&);
template void domain_bounds<2>(const CaseSpec&, const ParticleSet<2>&, Vec<2, double>&, Vec<2, double>&);
template void domain_bounds<3>(const CaseSpec&, const ParticleSet<3>&, Vec<3, double>&, Vec<3, double>&);

}  // namespace seiche
