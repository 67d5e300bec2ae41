#pragma once
// The rates pass of Riemann-solver SPH (seed eqs. 20-21; physics/riemann.hpp), beside the
// fused WCSPH pass of wcsph.cpp: same staged arrays (PairStage), same neighbour lists
// (collect_neighbors), same walls and integrators. Wcsph::evaluate calls it instead of the
// WCSPH pass when WcsphSettings::pairs is PairModel::Riemann, after the state equation and
// the Adami wall update. Against an Adami wall particle the right state is the wall's
// extrapolated pressure and the mirrored velocity (Zhang et al. 2017, sec. 3.3); a dynamic
// boundary particle enters with its own state. Density diffusion is not applied: the
// solver's U* carries it. Viscosity (laminar, or artificial on top of the solver's
// dissipation) is added as in WCSPH.

#include <vector>

#include "seiche/neighbors/cell_list.hpp"
#include "seiche/neighbors/neighbor_buffer.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/schemes/pair_stage.hpp"
#include "seiche/schemes/riemann_pair.hpp"
#include "seiche/schemes/wcsph.hpp"

namespace seiche {

// The pair pass's constants of material 0 (what a device pass reads too).
template <int D>
RiemannConstants riemann_constants(const WcsphSettings<D>& s);

// Writes ps.acc and ps.drho of fluid particles (and d rho/dt of dynamic boundary particles);
// returns max_a max_b |h u_ab.r_ab/(r^2+eta^2)| for the time step.
template <int D>
real riemann_rates_pass(const CellList<D>& cells, ParticleSet<D>& ps, const PairStage<D>& st,
                        const WcsphSettings<D>& s, std::vector<NeighborBuffer<D>>& buffers,
                        typename Wcsph<D>::PairCounts& counts);

}  // namespace seiche
