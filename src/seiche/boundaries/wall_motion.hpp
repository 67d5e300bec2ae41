#pragma once
// Prescribed motion applied to the wall particles of each geometry block (boundaries/motion.hpp):
// moves them from t0 to t1 and sets their velocity at t1. Shared by the schemes.

#include <algorithm>
#include <vector>

#include "seiche/boundaries/motion.hpp"
#include "seiche/particles/particle_set.hpp"

namespace seiche {

template <int D>
bool any_moving(const std::vector<Motion<D>>& motions) {
  return std::any_of(motions.begin(), motions.end(), [](const Motion<D>& m) { return m.moving(); });
}

template <int D>
void move_wall_blocks(const std::vector<Motion<D>>& motions, ParticleSet<D>& ps, double t0, double t1) {
  if (!any_moving(motions)) return;
  std::vector<Vec<D>> shift(motions.size()), vel(motions.size());
  std::vector<char> moving(motions.size());
  for (std::size_t g = 0; g < motions.size(); ++g) {
    moving[g] = motions[g].moving();
    shift[g] = (motions[g].displacement(t1) - motions[g].displacement(t0)).template cast<real>();
    vel[g] = motions[g].velocity(t1).template cast<real>();
  }
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (std::size_t i = 0; i < n; ++i) {
    const auto g = ps.group[i];
    if (!ps.is_wall(i) || !moving[g]) continue;
    ps.pos[i] += shift[g];
    ps.vel[i] = vel[g];
  }
}

}  // namespace seiche
