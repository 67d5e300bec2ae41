#include "seiche/boundaries/open_boundary.hpp"

#include "seiche/core/eigen.hpp"

#include <algorithm>
#include <array>
#include <optional>

#include "seiche/core/execution.hpp"
#include "seiche/io/expression.hpp"

namespace seiche {

template <int D, int NF>
bool CorrectedInterpolation<D, NF>::solve(double h) {
  if (!(sum_w > 0)) return false;
  // Shepard first: the value a singular system falls back to.
  for (int k = 0; k < NF; ++k) {
    value[k] = b[k][0] / A[0][0];
    for (int d = 0; d < D; ++d) grad[k][d] = 0;
  }
  // The system made dimensionless (rows of grad W times h, columns of offsets over h, all over
  // sum V W): its conditioning then says whether the neighbours span the space around the point.
  Eigen::Matrix<double, N, N> M;
  Eigen::Matrix<double, N, NF> rhs;
  const double w0 = A[0][0];
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) M(r, c) = A[r][c] * (r > 0 ? h : 1) * (c > 0 ? 1 / h : 1) / w0;
  for (int k = 0; k < NF; ++k)
    for (int r = 0; r < N; ++r) rhs(r, k) = b[k][r] * (r > 0 ? h : 1) / w0;
  const Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu(M);
  first_order = lu.rcond() > 1e-3;
  if (!first_order) return true;
  const Eigen::Matrix<double, N, NF> x = lu.solve(rhs);
  for (int k = 0; k < NF; ++k) {
    value[k] = x(0, k);
    for (int d = 0; d < D; ++d) grad[k][d] = x(d + 1, k) / h;
  }
  return true;
}

template struct CorrectedInterpolation<2, 3>;
template struct CorrectedInterpolation<3, 4>;
template struct CorrectedInterpolation<2, 1>;
template struct CorrectedInterpolation<3, 1>;

template <int D>
OpenBoundaries<D>::OpenBoundaries(std::vector<OpenBoundarySpec> zones, double dp, KernelKind kernel, real h,
                                  const Material& fluid, const Vec<D>& gravity)
    : zones_(std::move(zones)), dp_(dp), kernel_(kernel), h_(h), fluid_(fluid), gravity_(gravity) {}

template <int D>
real OpenBoundaries<D>::signed_distance(std::size_t z, const Vec<D>& x) const {
  const OpenBoundarySpec& s = zones_[z];
  const int a = s.axis();
  return static_cast<real>((double(x[a]) - s.plane()) * s.normal[a]);
}

template <int D>
bool OpenBoundaries<D>::across(std::size_t z, const Vec<D>& x) const {
  const OpenBoundarySpec& s = zones_[z];
  const int a = s.axis();
  for (int d = 0; d < D; ++d)
    if (d != a && !(x[d] >= s.min[d] && x[d] <= s.max[d])) return false;
  return true;
}

namespace {

// The vertical axis: the one gravity acts along (the last axis without gravity).
template <int D>
int vertical_axis(const Vec<D>& g) {
  int v = D - 1;
  real best = 0;
  for (int d = 0; d < D; ++d)
    if (std::fabs(g[d]) > best) {
      best = std::fabs(g[d]);
      v = d;
    }
  return v;
}

}  // namespace

template <int D>
void OpenBoundaries<D>::fill(ParticleSet<D>& ps, std::uint16_t group, std::uint32_t& next_id) const {
  if (ps.zone.size() != ps.size()) ps.enable(ps.zone, true);
  const int v = vertical_axis<D>(gravity_);
  const real m = static_cast<real>(fluid_.rho0 * std::pow(dp_, D));
  for (std::size_t z = 0; z < zones_.size(); ++z) {
    const OpenBoundarySpec& s = zones_[z];
    int n[D];
    for (int d = 0; d < D; ++d) n[d] = std::max(0, static_cast<int>(std::floor((s.max[d] - s.min[d]) / dp_ + 1e-9)));
    int idx[D] = {};
    const long total = [&] {
      long t = 1;
      for (int d = 0; d < D; ++d) t *= n[d];
      return t;
    }();
    for (long k = 0; k < total; ++k) {
      long r = k;
      for (int d = 0; d < D; ++d) {
        idx[d] = static_cast<int>(r % n[d]);
        r /= n[d];
      }
      Vec<D> x;
      for (int d = 0; d < D; ++d) x[d] = static_cast<real>(s.min[d] + (idx[d] + 0.5) * dp_);
      if (std::isfinite(s.level) && !(double(x[v]) < s.level)) continue;
      ps.push_back(x, Vec<D>::zero(), fluid_.rho0, real(0), m, Kind::Buffer, group, 0);
      const std::size_t np = ps.size();
      ps.for_each_field([np](std::string_view, auto& f) {  // the optional fields in use, one more entry
        if (!f.empty() && f.size() + 1 == np) f.emplace_back();
      });
      ps.zone.resize(np);
      ps.id.back() = next_id++;
      ps.zone.back() = static_cast<std::uint8_t>(z + 1);
    }
  }
}

template <int D>
void OpenBoundaries<D>::impose(const CellList<D>& cells, ParticleSet<D>& ps, double t) const {
  if (zones_.empty()) return;
  const std::size_t n = ps.size();
  // Prescribed velocities given as expressions: evaluated one particle at a time (a parser is not
  // shared between threads).
  std::vector<std::array<std::optional<SpaceExpression>, 3>> expr(zones_.size());
  bool any_expr = false;
  for (std::size_t z = 0; z < zones_.size(); ++z)
    for (int d = 0; d < D; ++d)
      if (zones_[z].velocity_mode == OpenVelocity::Prescribed && !zones_[z].velocity_expr[d].empty()) {
        expr[z][static_cast<std::size_t>(d)].emplace(zones_[z].velocity_expr[d]);
        any_expr = true;
      }
  const TaitEOS eos = fluid_.eos();
  const int v = vertical_axis<D>(gravity_);
  const real gmag = norm(gravity_);
  with_kernel<D>(kernel_, h_, [&](const auto& kern) {
    const real support = kernel_support_factor(kernel_) * h_, support2 = support * support;
    Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
      if (ps.kind[i] != static_cast<std::uint8_t>(Kind::Buffer)) return;
      const std::size_t z = ps.zone[i] - 1u;
      const OpenBoundarySpec& s = zones_[z];
      const int a = s.axis();
      const Vec<D> xb = ps.pos[i];
      const real depth = -signed_distance(z, xb);
      Vec<D> xg = xb;
      xg[a] += static_cast<real>(2 * double(depth) * s.normal[a]);
      constexpr int NF = D + 1;  // pressure, then the velocity
      CorrectedInterpolation<D, NF> ci;
      NeighborRange<D> R[CellList<D>::max_ranges];
      const int nr = cells.neighbor_ranges(cells.cell_of(xg), R);
      for (int k = 0; k < nr; ++k)
        for (std::uint32_t j = R[k].begin; j < R[k].end; ++j) {
          if (!ps.is_fluid(j)) continue;
          const Vec<D> xj = ps.pos[j] + R[k].shift;
          const Vec<D> dx = xg - xj;
          const real r2 = norm2(dx);
          if (r2 >= support2) continue;
          const real r = std::sqrt(r2);
          double f[NF], rr[D], gW[D];
          f[0] = ps.p[j];
          for (int d = 0; d < D; ++d) {
            f[d + 1] = ps.vel[j][d];
            rr[d] = -double(dx[d]);
            gW[d] = double(dx[d]) * double(kern.F(r));
          }
          ci.add(f, double(ps.mass[j]) / double(ps.rho[j]), double(kern.W(r)), rr, gW);
        }
      const bool known = ci.solve(double(h_));
      auto extrapolated = [&](int k) {
        double out = ci.value[k];
        for (int d = 0; d < D; ++d) out += ci.grad[k][d] * (double(xb[d]) - double(xg[d]));
        return static_cast<real>(out);
      };
      real p = ps.p[i];
      if (s.pressure_mode == OpenPressure::Prescribed) p = static_cast<real>(s.pressure);
      else if (s.pressure_mode == OpenPressure::Hydrostatic) p = fluid_.rho0 * gmag * static_cast<real>(s.level - double(xb[v]));
      else if (known) p = extrapolated(0);
      ps.p[i] = p;
      ps.rho[i] = eos.density(p);
      if (s.velocity_mode == OpenVelocity::Extrapolated) {
        if (known)
          for (int d = 0; d < D; ++d) ps.vel[i][d] = extrapolated(d + 1);
      } else {
        for (int d = 0; d < D; ++d)
          if (!s.velocity_series[d].empty()) ps.vel[i][d] = static_cast<real>(s.velocity_series[d](t));
          else if (s.velocity_expr[d].empty()) ps.vel[i][d] = static_cast<real>(s.velocity[d]);
      }
    });
  });
  if (any_expr)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != static_cast<std::uint8_t>(Kind::Buffer)) continue;
      const std::size_t z = ps.zone[i] - 1u;
      const Vec<D>& x = ps.pos[i];
      for (int d = 0; d < D; ++d)
        if (const auto& e = expr[z][static_cast<std::size_t>(d)])
          ps.vel[i][d] = static_cast<real>((*e)(x[0], x[1], D == 3 ? double(x[D - 1]) : 0.0));
    }
}

template <int D>
OpenFlux OpenBoundaries<D>::advance(ParticleSet<D>& ps, double dt, std::uint32_t& next_id) const {
  OpenFlux flux;
  if (zones_.empty()) return flux;
  constexpr auto kBuffer = static_cast<std::uint8_t>(Kind::Buffer), kFluid = static_cast<std::uint8_t>(Kind::Fluid);
  const std::size_t n0 = ps.size();
  std::vector<std::uint8_t> keep(n0, 1);
  const real rdt = static_cast<real>(dt);
  for (std::size_t i = 0; i < n0; ++i) {
    if (ps.kind[i] == kBuffer) {
      const std::size_t z = ps.zone[i] - 1u;
      const OpenBoundarySpec& s = zones_[z];
      ps.pos[i] += ps.vel[i] * rdt;
      const real sd = signed_distance(z, ps.pos[i]);
      if (!across(z, ps.pos[i]) || sd < -static_cast<real>(s.depth())) {  // out of the buffer's far or side faces
        keep[i] = 0;
        ++flux.removed;
      } else if (sd >= 0) {  // into the fluid
        if (s.type == OpenType::Inlet) {
          const std::size_t c = ps.append_copy(i, next_id++);
          ps.pos[c][s.axis()] -= static_cast<real>(s.depth() * s.normal[s.axis()]);
          ++flux.created;
        }
        ps.kind[i] = kFluid;
        ps.zone[i] = 0;
        flux.inflow += double(ps.mass[i]);
      }
    } else if (ps.kind[i] == kFluid) {
      for (std::size_t z = 0; z < zones_.size(); ++z) {
        if (!across(z, ps.pos[i])) continue;
        const real sd = signed_distance(z, ps.pos[i]);
        if (!(sd < 0 && sd >= -static_cast<real>(zones_[z].depth()))) continue;
        flux.outflow += double(ps.mass[i]);
        if (zones_[z].type == OpenType::Outlet) {
          ps.kind[i] = kBuffer;
          ps.zone[i] = static_cast<std::uint8_t>(z + 1);
        } else {  // back into an inlet: removed
          keep[i] = 0;
        }
        break;
      }
    }
  }
  if (std::find(keep.begin(), keep.end(), std::uint8_t(0)) != keep.end()) {
    keep.resize(ps.size(), 1);  // the particles created above stay
    ps.compact(keep);
  }
  return flux;
}

template class OpenBoundaries<2>;
template class OpenBoundaries<3>;

}  // namespace seiche
