#include "seiche/boundaries/free_surface.hpp"

#include <cmath>

#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/free_surface.hpp"
#include "seiche/physics/operators.hpp"
#include "seiche/physics/shifting.hpp"

namespace seiche {

template <int D>
void free_surface_indicator(const CellList<D>& cells, const ParticleSet<D>& ps, KernelKind kernel, real h,
                            FreeSurfaceCriterion c, std::vector<real>& out) {
  out.assign(ps.size(), real(0));
  with_kernel<D>(kernel, h, [&](const auto& kern) {
    const real support = kernel_support_factor(kernel) * h, support2 = support * support;
    const Vec<D>* pos = ps.pos.data();
    for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
      if (!ps.is_fluid(a)) return;
      real div = 0;
      Mat<D> M = Mat<D>::zero();
      for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t b, const Vec<D>& dx, real r2) {
        const real F = kern.F(std::sqrt(r2));
        const real V = ps.mass[b] / ps.rho[b];
        if (c == FreeSurfaceCriterion::Divergence)
          div += position_divergence_term(V, r2 * F);
        else
          correction_matrix_add<D>(M, dx, dx * F, V);
      });
      out[a] = c == FreeSurfaceCriterion::Divergence ? div : smallest_eigenvalue<D>(M);
    });
  });
}

namespace {

// Marrone et al. (2010): lambda, then the scan region along the normal where lambda is between
// the bounds (the upper one is the threshold).
template <int D>
void marrone_flags(const CellList<D>& cells, const ParticleSet<D>& ps, KernelKind kernel, real h, real upper,
                   std::vector<std::uint8_t>& flags) {
  flags.assign(ps.size(), 0);
  with_kernel<D>(kernel, h, [&](const auto& kern) {
    const real support = kernel_support_factor(kernel) * h, support2 = support * support;
    const Vec<D>* pos = ps.pos.data();
    for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
      if (!ps.is_fluid(a)) return;
      Mat<D> M = Mat<D>::zero();
      Vec<D> sum_gW = Vec<D>::zero();
      for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t b, const Vec<D>& dx, real r2) {
        const real V = ps.mass[b] / ps.rho[b];
        const Vec<D> gW = dx * kern.F(std::sqrt(r2));
        correction_matrix_add<D>(M, dx, gW, V);
        sum_gW += gW * V;
      });
      const real lambda = smallest_eigenvalue<D>(M);
      if (lambda > upper) return;
      if (lambda <= marrone_lambda_surface) {
        flags[a] = 1;
        return;
      }
      const Vec<D> n = surface_normal<D>(correction_matrix_inverse<D>(M), sum_gW);
      bool blocked = false;
      for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t b, const Vec<D>& dx, real) {
        if (b != a && !blocked) blocked = in_marrone_scan_region<D>(dx * real(-1), n, h);
      });
      flags[a] = blocked ? 0 : 1;
    });
  });
}

}  // namespace

template <int D>
void detect_free_surface(const CellList<D>& cells, const ParticleSet<D>& ps, KernelKind kernel, real h,
                         const FreeSurfaceSettings& s, std::vector<std::uint8_t>& flags, std::vector<real>& ind) {
  if (s.criterion == FreeSurfaceCriterion::Marrone) {
    marrone_flags(cells, ps, kernel, h, s.threshold, flags);
    return;
  }
  free_surface_indicator(cells, ps, kernel, h, s.criterion, ind);
  const std::size_t n = ps.size();
  flags.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (std::size_t i = 0; i < n; ++i) flags[i] = ps.is_fluid(i) && ind[i] < s.threshold ? 1 : 0;
}

template void detect_free_surface<2>(const CellList<2>&, const ParticleSet<2>&, KernelKind, real,
                                     const FreeSurfaceSettings&, std::vector<std::uint8_t>&, std::vector<real>&);
template void detect_free_surface<3>(const CellList<3>&, const ParticleSet<3>&, KernelKind, real,
                                     const FreeSurfaceSettings&, std::vector<std::uint8_t>&, std::vector<real>&);
template void free_surface_indicator<2>(const CellList<2>&, const ParticleSet<2>&, KernelKind, real,
                                        FreeSurfaceCriterion, std::vector<real>&);
template void free_surface_indicator<3>(const CellList<3>&, const ParticleSet<3>&, KernelKind, real,
                                        FreeSurfaceCriterion, std::vector<real>&);

}  // namespace seiche
