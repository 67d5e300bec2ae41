#pragma once
// Detection of free-surface particles, by a named criterion (physics/free_surface.hpp): a
// fluid particle is at the surface where its indicator falls below the threshold. ISPH gives
// these particles the Dirichlet condition p = 0; shifting moves them along the surface only.

#include <cstdint>
#include <vector>

#include "seiche/kernels/kernel.hpp"
#include "seiche/neighbors/cell_list.hpp"
#include "seiche/particles/particle_set.hpp"

namespace seiche {

enum class FreeSurfaceCriterion { Divergence, Eigenvalue, Marrone };

struct FreeSurfaceSettings {
  FreeSurfaceCriterion criterion = FreeSurfaceCriterion::Divergence;
  real threshold = real(1.5);  // divergence: 1.5 in 2-D, 2.4 in 3-D; eigenvalue: 0.75; marrone: 0.75 (the upper bound)
};

// The default threshold of a criterion: about halfway between a lattice's top layer and the
// layer below it at h = 1.5 dp (div r: 1.24 | 1.82 in 2-D, 2.0 | 2.83 in 3-D; lambda: 0.5 | 0.85).
inline real default_free_surface_threshold(FreeSurfaceCriterion c, int dim) {
  if (c == FreeSurfaceCriterion::Eigenvalue || c == FreeSurfaceCriterion::Marrone) return real(0.75);
  return dim == 2 ? real(1.5) : real(2.4);
}

// flags[i] = 1 for fluid particles at the free surface, 0 otherwise (walls: 0). `indicator`: the
// buffer of the indicator, which a caller that detects every step keeps (no allocation).
template <int D>
void detect_free_surface(const CellList<D>& cells, const ParticleSet<D>& ps, KernelKind kernel, real h,
                         const FreeSurfaceSettings& s, std::vector<std::uint8_t>& flags, std::vector<real>& indicator);
template <int D>
void detect_free_surface(const CellList<D>& cells, const ParticleSet<D>& ps, KernelKind kernel, real h,
                         const FreeSurfaceSettings& s, std::vector<std::uint8_t>& flags) {
  std::vector<real> indicator;
  detect_free_surface(cells, ps, kernel, h, s, flags, indicator);
}

// The indicator itself (div r, or lambda_min for both eigenvalue criteria) of every particle,
// for tests and output.
template <int D>
void free_surface_indicator(const CellList<D>& cells, const ParticleSet<D>& ps, KernelKind kernel, real h,
                            FreeSurfaceCriterion c, std::vector<real>& out);

}  // namespace seiche
