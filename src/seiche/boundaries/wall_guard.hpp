#pragma once
// A short-range guard against fluid passing into a wall, added to a wall condition (Adami dummy
// particles or dynamic boundaries) that holds the fluid by pressure alone: the Lennard-Jones
// boundary force of Monaghan (1994), J. Comput. Phys. 110:399, section 4, from each wall particle k
// on fluid particle a (acceleration),
//   f_ak = D [(r0 / r)^12 - (r0 / r)^4] r_ak / r^2   for r = |r_ak| < r0, else 0,
// with D a speed squared (walls.guard_strength) and r0 = kGuardRadius dp. On the lattice a fluid
// particle that stays on its side of the wall surface is at least dp from every wall particle, so
// the guard is exactly zero there: it acts only on a particle that has come within dp/4 of the
// wall surface (straight in front of a wall particle) or is passing between two of them (dp/2
// from each at the gap's middle).

#include <cmath>

#include "seiche/core/vec.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/particles/particle_set.hpp"

namespace seiche {

inline constexpr double kGuardRadius = 0.75;  // r0 / dp

// Monaghan's (1994) force per unit mass; dx = x_a - x_k, r2 = |dx|^2.
template <int D>
SEICHE_HD inline Vec<D> lennard_jones_wall_acceleration(const Vec<D>& dx, real r2, real d_coef, real r0) {
  if (!(r2 < r0 * r0) || !(r2 > real(0))) return Vec<D>::zero();
  const real q2 = r0 * r0 / r2;  // (r0/r)^2
  const real q4 = q2 * q2;
  return dx * (d_coef * (q4 * q4 * q4 - q4) / r2);
}

// The guard's acceleration f on a particle of velocity u over a step dt, limited so that its
// velocity change |f| dt is at most 2 |u| + sqrt(D): what an elastic bounce on the guard's
// potential gives a particle that comes in at |u| (Monaghan's force is conservative), plus the
// guard's own speed scale for a particle at rest inside its range. The force grows as r^-13: over
// a step of ISPH's length (about ten of WCSPH's) a particle that enters the range at a few m/s
// comes within a fraction of r0 of a wall particle before the force has acted, and the next step
// would throw it out at many times its speed (isph.guard_limit, docs/formulations.md, "Known limitation: ISPH on the
// dam break").
template <int D>
SEICHE_HD inline Vec<D> guard_step_limited(const Vec<D>& f, const Vec<D>& u, real d_coef, real dt) {
  const real fm = norm(f), cap = (real(2) * norm(u) + std::sqrt(d_coef)) / dt;
  return fm > cap ? f * (cap / fm) : f;
}

// Calls add(a, f) with the guard's acceleration f of each fluid particle a that has wall
// particles within r0.
template <int D, class Add>
void wall_guard_pass(const CellList<D>& cells, const ParticleSet<D>& ps, real d_coef, real r0, Add&& add) {
  const Vec<D>* pos = ps.pos.data();
  const real r02 = r0 * r0;
  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    if (!ps.is_fluid(a)) return;
    Vec<D> f = Vec<D>::zero();
    bool near = false;
    for_each_neighbor<D>(pos[a], R, nr, pos, r02, [&](std::uint32_t k, const Vec<D>& dx, real r2) {
      if (!ps.is_wall(k)) return;
      f += lennard_jones_wall_acceleration<D>(dx, r2, d_coef, r0);
      near = true;
    });
    if (near) add(a, f);
  });
}

}  // namespace seiche
