#pragma once
// The device engine: WCSPH's passes and the integrators' updates as loops over particle indices,
// written once for any memory space S (device/host_space.hpp: host arrays and OpenMP threads;
// device/cuda_space.cuh: CUDA buffers and kernels). Each loop body is a small functor on raw
// arrays whose arithmetic is the CPU engine's own: the pair terms of schemes/wcsph_pair.hpp, the
// Adami wall sums of boundaries/wall_adami.hpp, the state equation of physics/eos_tait.hpp, the
// particle updates of integrators/particle_update.hpp. What differs from the CPU engine is the
// neighbour search and the loop shape a GPU needs:
// - each step the particles are sorted by (cell, identity) with cells one support wide; a
//   particle outside the domain gets the key of no cell and sorts past the others, where it is
//   dropped (the CPU engine removes it the same way);
// - every pair is evaluated from each side (a gathers its own sums; no writes to neighbours), so
//   a particle's sums take no atomics and the result does not depend on the launch.
// The sums run in another order than the CPU engine's (whose cells are half a support and whose
// pair pass evaluates a pair once for both particles), so results agree to round-off.
// This header includes no scheme, particle set or CUDA header: nvcc compiles it with the CUDA
// space, g++ with the host space; device/device_wcsph.cpp translates a case's scheme into
// EngineSettings and drives the passes.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "seiche/boundaries/wall_adami.hpp"
#include "seiche/core/config.hpp"
#include "seiche/core/vec.hpp"
#include "seiche/integrators/particle_update.hpp"
#include "seiche/kernels/kernel.hpp"
#include "seiche/physics/eos_tait.hpp"
#include "seiche/physics/time_step.hpp"
#include "seiche/boundaries/wall_repulsive.hpp"
#include "seiche/schemes/riemann_pair.hpp"
#include "seiche/schemes/wcsph_pair.hpp"

namespace seiche::device {

inline constexpr std::uint8_t kFluidKind = 0, kWallKind = 1;  // particles/particle_set.hpp, Kind

// What the passes need, from the case's scheme (device/device_wcsph.cpp).
template <int D>
struct EngineSettings {
  KernelKind kernel = KernelKind::WendlandC2;
  real h = 0, support = 0;
  RatesConstants k{};   // the pair terms' constants (Wcsph::pair_constants)
  TaitEOS eos{};        // the one material's state equation
  Vec<D> gravity = Vec<D>::zero();
  bool adami = false;      // Adami walls
  bool repulsive = false;  // repulsive walls (boundaries/wall_repulsive.hpp); neither: dynamic walls take continuity
  bool ghost = false;      // Adami no-slip: the viscous term sees the walls' ghost velocity
  bool laminar = false;    // laminar viscosity (else artificial)
  bool riemann = false;    // Riemann SPH's pair terms (Zhang's limited solver; schemes/riemann_pair.hpp)
  RiemannConstants rk{};   // their constants (riemann_constants)
  real repulsion_k_over_beta = 0;  // repulsive walls: K / beta
  Vec<D, double> lo{}, hi{};  // the domain: particles outside are removed
};

// Cells one support wide over the domain; key `cells` is outside it.
template <int D>
struct Grid {
  real lo[D], hi[D], inv_cell;
  int n[D];
  std::uint32_t cells;

  // The cell's coordinates of x, false outside the domain.
  SEICHE_HD bool coords(const Vec<D>& x, int* c) const {
    for (int d = 0; d < D; ++d) {
      if (!(x[d] >= lo[d] && x[d] < hi[d])) return false;
      int k = static_cast<int>((x[d] - lo[d]) * inv_cell);
      c[d] = k < n[d] ? k : n[d] - 1;
    }
    return true;
  }
  SEICHE_HD std::uint32_t linear(const int* c) const {
    return D == 2 ? static_cast<std::uint32_t>(c[0] + n[0] * c[1])
                  : static_cast<std::uint32_t>(c[0] + n[0] * (c[1] + n[1] * c[D - 1]));
  }
  SEICHE_HD std::uint32_t cell_of(const Vec<D>& x) const {
    int c[D];
    return coords(x, c) ? linear(c) : cells;
  }
};

template <int D>
Grid<D> make_grid(const EngineSettings<D>& s) {
  Grid<D> g{};
  g.inv_cell = real(1) / s.support;
  std::uint64_t total = 1;
  for (int d = 0; d < D; ++d) {
    g.lo[d] = static_cast<real>(s.lo[d]);
    g.hi[d] = static_cast<real>(s.hi[d]);
    g.n[d] = std::max(1, static_cast<int>(std::ceil((s.hi[d] - s.lo[d]) / double(s.support))));
    total *= static_cast<std::uint64_t>(g.n[d]);
  }
  g.cells = static_cast<std::uint32_t>(total);
  return g;
}

// pair(b, x_a - x_b, r^2) for every b != a within the support of a.
template <int D, class Pair>
SEICHE_HD inline void for_each_neighbor(const Grid<D>& g, const std::uint32_t* start, const std::uint32_t* end,
                                        const Vec<D>* pos, std::uint32_t a, real support2, Pair&& pair) {
  int c[D];
  const Vec<D> xa = pos[a];
  if (!g.coords(xa, c)) return;
  const int z0 = D == 3 ? -1 : 0, z1 = D == 3 ? 1 : 0;
  for (int dz = z0; dz <= z1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        int nc[D];
        nc[0] = c[0] + dx;
        nc[1] = c[1] + dy;
        if constexpr (D == 3) nc[2] = c[2] + dz;
        bool inside = true;
        for (int d = 0; d < D; ++d) inside = inside && nc[d] >= 0 && nc[d] < g.n[d];
        if (!inside) continue;
        const std::uint32_t cell = g.linear(nc);
        for (std::uint32_t b = start[cell]; b < end[cell]; ++b) {
          if (b == a) continue;
          const Vec<D> r = xa - pos[b];
          const real r2 = norm2(r);
          if (r2 < support2) pair(b, r, r2);
        }
      }
}

// ---- neighbour search ----

template <int D>
struct KeyFn {
  Grid<D> g;
  const Vec<D>* pos;
  const std::uint32_t* id;
  std::uint64_t* key;
  std::uint32_t* idx;
  SEICHE_HD void operator()(std::size_t i) const {
    key[i] = (static_cast<std::uint64_t>(g.cell_of(pos[i])) << 32) | id[i];
    idx[i] = static_cast<std::uint32_t>(i);
  }
};

template <class T>
struct GatherFn {
  const T* in;
  const std::uint32_t* idx;
  T* out;
  SEICHE_HD void operator()(std::size_t i) const { out[i] = in[idx[i]]; }
};

template <class T>
struct FillFn {
  T* out;
  T value;
  SEICHE_HD void operator()(std::size_t i) const { out[i] = value; }
};

struct IotaFn {
  std::uint32_t* out;
  SEICHE_HD void operator()(std::size_t i) const { out[i] = static_cast<std::uint32_t>(i); }
};

// Each cell's range [start, end) in the sorted keys; `active` the first particle outside the
// domain (left at n when none is).
struct CellRangeFn {
  const std::uint64_t* key;
  std::size_t n;
  std::uint32_t cells;
  std::uint32_t *start, *end, *active;
  SEICHE_HD void operator()(std::size_t i) const {
    const std::uint32_t c = static_cast<std::uint32_t>(key[i] >> 32);
    const std::uint32_t prev = i > 0 ? static_cast<std::uint32_t>(key[i - 1] >> 32) : 0xffffffffu;
    if (c != prev) {
      if (c < cells) start[c] = static_cast<std::uint32_t>(i);
      if (prev < cells) end[prev] = static_cast<std::uint32_t>(i);
      if (c >= cells) *active = static_cast<std::uint32_t>(i);
    }
    if (i + 1 == n && c < cells) end[c] = static_cast<std::uint32_t>(n);
  }
};

// ---- the passes of one evaluation ----

// The state equation (fluid; every particle with dynamic walls), p / rho^2 and the velocity the
// viscous term sees (the walls' ghost velocity replaces it in the wall pass).
template <int D>
struct StateFn {
  TaitEOS eos;
  bool adami;
  const std::uint8_t* kind;
  const real* rho;
  const Vec<D>* vel;
  real *p, *pr2, *fl;
  Vec<D>* uv;  // nullptr without ghost velocities
  SEICHE_HD void operator()(std::size_t i) const {
    const bool fluid = kind[i] == kFluidKind;
    fl[i] = fluid ? real(1) : real(0);
    if (fluid || !adami) {
      p[i] = eos.pressure(rho[i]);
      pr2[i] = p[i] / (rho[i] * rho[i]);
    }
    if (uv) uv[i] = vel[i];
  }
};

// Adami et al. (2012): each wall particle's pressure, density and ghost velocity from the fluid
// around it (boundaries/wall_adami.hpp; the walls do not move: g - a_w = g).
template <int D, class K>
struct AdamiFn {
  K kn;
  Grid<D> g;
  real support2;
  Vec<D> gravity;
  TaitEOS eos;
  const std::uint32_t *start, *end;
  const std::uint8_t* kind;
  const Vec<D>* pos;
  const Vec<D>* vel;
  const real* fl;
  real *rho, *p, *pr2;
  Vec<D>* uv;  // nullptr without ghost velocities
  SEICHE_HD void operator()(std::size_t i) const {
    if (kind[i] != kWallKind) return;
    AdamiSums<D> s;
    const std::uint32_t w = static_cast<std::uint32_t>(i);
    for_each_neighbor<D>(g, start, end, pos, w, support2, [&](std::uint32_t f, const Vec<D>& r, real r2) {
      if (fl[f] == real(0)) return;
      s.add(kn.W(std::sqrt(r2)), p[f], rho[f], r, vel[f]);
    });
    const real pw = s.pressure(gravity);
    p[i] = pw;
    rho[i] = eos.density(pw);
    pr2[i] = pw / (rho[i] * rho[i]);
    if (uv) uv[i] = s.ghost(GhostVelocity::Mean, vel[i], real(0));
  }
};

// How walls enter the pair terms: plain (dynamic walls, free-slip Adami walls), through their
// ghost velocity (no-slip Adami walls), or by their force alone (repulsive walls).
enum class WallTerms { Plain, Ghost, Repulsive };

// What the rates functors read and write.
template <int D, class K>
struct RatesArgs {
  K kn;
  Grid<D> g;
  Vec<D> gravity;
  real dbc;           // 1: walls take continuity (dynamic boundaries)
  real support;       // the kernel's support (repulsive walls)
  real k_over_beta;   // repulsive walls: K / beta
  const std::uint32_t *start, *end;
  const std::uint8_t* kind;
  const Vec<D>* pos;
  const Vec<D>* vel;
  const Vec<D>* uv;
  const real *rho, *pr2, *p, *mass, *fl;
  Vec<D>* acc;
  real *drho, *vs, *a2;
};

// The push of repulsive wall particles on fluid particle a (added after the pair terms, as the
// CPU engine's repulsive_wall_pass does).
template <int D, class K>
SEICHE_HD inline Vec<D> repulsive_push(const RatesArgs<D, K>& r, std::uint32_t a) {
  Vec<D> f = Vec<D>::zero();
  const real q_per_r = real(2) / r.support;
  for_each_neighbor<D>(r.g, r.start, r.end, r.pos, a, r.support * r.support, [&](std::uint32_t b, const Vec<D>& dx, real r2) {
    if (r.kind[b] == kWallKind && r2 > real(0))
      f += repulsive_wall_acceleration<D>(dx, r2, r.k_over_beta, q_per_r, r.mass[a], r.mass[b]);
  });
  return f;
}

// The rates of fluid particles (every term of wcsph_pair) and of dynamic walls (continuity);
// `vs` the largest advection term of the particle's pairs, `a2` |a|^2 of a fluid particle.
template <int D, class K, bool Laminar, WallTerms Walls>
struct RatesFn {
  RatesArgs<D, K> r;
  RatesConstants k;
  SEICHE_HD void operator()(std::size_t i) const {
    constexpr bool Ghost = Walls == WallTerms::Ghost, Rep = Walls == WallTerms::Repulsive;
    const std::uint32_t a = static_cast<std::uint32_t>(i);
    const bool fluid = r.fl[a] != real(0);
    Vec<D> acc_a = fluid ? r.gravity : Vec<D>::zero();
    real dr = 0, v = 0;
    if (fluid || r.dbc != real(0)) {
      const PairCoeffs pc{real(1), real(0), real(0), real(0)};
      const Vec<D> ua = r.vel[a];
      const real rho_a = r.rho[a], pr2_a = r.pr2[a], m_a = r.mass[a];
      for_each_neighbor<D>(r.g, r.start, r.end, r.pos, a, k.support2, [&](std::uint32_t b, const Vec<D>& dx, real r2) {
        const Vec<D> u_ab = ua - r.vel[b];
        const Vec<D> uv_ab = Ghost ? ua - r.uv[b] : u_ab;
        const PairOut<D> o =
            fluid ? wcsph_pair<D, K, Laminar, false, Rep, true, false, false>(r.kn, k, pc, r.gravity, r.dbc, dx, u_ab, uv_ab, -uv_ab,
                                                                               Vec<D>::zero(), r2, m_a, r.mass[b], r.fl[b], rho_a,
                                                                               r.rho[b], pr2_a, r.pr2[b])
                  : wcsph_pair<D, K, Laminar, false, Rep, false, false, false>(r.kn, k, pc, r.gravity, r.dbc, dx, u_ab, uv_ab,
                                                                                -uv_ab, Vec<D>::zero(), r2, m_a, r.mass[b],
                                                                                r.fl[b], rho_a, r.rho[b], pr2_a, r.pr2[b]);
        dr += o.dr_a;
        acc_a += o.acc_a;
        v = smax(v, o.vs);
      });
      if (Rep && fluid) acc_a += repulsive_push(r, a);
    }
    r.acc[a] = acc_a;
    r.drho[a] = dr;
    r.vs[a] = v;
    r.a2[a] = fluid ? norm2(acc_a) : real(0);
  }
};

// Riemann SPH (schemes/riemann_pair.hpp, Zhang's limited solver, one material): fluid particles
// take riemann_pair's terms, dynamic walls the continuity of the fluid around them.
template <int D, class K, bool Laminar, WallTerms Walls>
struct RiemannRatesFn {
  RatesArgs<D, K> r;
  RiemannConstants k;
  SEICHE_HD void operator()(std::size_t i) const {
    constexpr bool Ghost = Walls == WallTerms::Ghost, Rep = Walls == WallTerms::Repulsive;
    const std::uint32_t a = static_cast<std::uint32_t>(i);
    const bool fluid = r.fl[a] != real(0);
    Vec<D> sum = Vec<D>::zero();
    real dr = 0, v = 0;
    const Vec<D> ua = r.vel[a];
    const real rho_a = r.rho[a], p_a = r.p[a];
    if (fluid) {
      const RiemannPairCoeffs pc{k.c0, k.c0, real(0), k.hydro, k.nu, k.nu, real(1)};
      for_each_neighbor<D>(r.g, r.start, r.end, r.pos, a, k.support2, [&](std::uint32_t b, const Vec<D>& dx, real r2) {
        const Vec<D> u_ab = ua - r.vel[b];
        const Vec<D> uv_ab = Ghost ? ua - r.uv[b] : u_ab;
        const RiemannPairOut<D> o = riemann_pair<D, K, RiemannSolverKind::ZhangLimited, Laminar, Rep, false>(
            r.kn, k, pc, r.gravity, dx, u_ab, uv_ab, r2, r.mass[b], r.fl[b], rho_a, r.rho[b], p_a, r.p[b], real(0), real(0));
        dr += o.dr;
        v = smax(v, o.vs);
        sum += o.acc;
      });
      sum += r.gravity;
      if (Rep) sum += repulsive_push(r, a);
    } else if (r.dbc != real(0)) {  // dynamic boundary (Crespo et al. 2007): continuity from the fluid
      for_each_neighbor<D>(r.g, r.start, r.end, r.pos, a, k.support2, [&](std::uint32_t b, const Vec<D>& dx, real r2) {
        const Vec<D> gW = dx * r.kn.F(std::sqrt(r2));
        dr += r.fl[b] * pair_continuity<D, false>(r.mass[b], rho_a, r.rho[b], ua - r.vel[b], gW);
      });
    }
    r.acc[a] = sum;
    r.drho[a] = dr;
    r.vs[a] = v;
    r.a2[a] = fluid ? norm2(sum) : real(0);
  }
};

// ---- the integrators' updates ----

struct DensityFloor {
  real rho0;
  bool fluid;
  SEICHE_HD real operator()(real r) const { return update::floor_density(fluid, rho0, r); }
};

template <int D>
struct UpdateView {
  const std::uint8_t* kind;
  bool dynamic;  // walls integrate their density
  real rho0;
  Vec<D> *pos, *pos_old, *vel, *vel_old;
  const Vec<D>* acc;
  real *rho, *rho_old;
  const real* drho;
  SEICHE_HD bool fluid(std::size_t i) const { return kind[i] == kFluidKind; }
  SEICHE_HD bool integrates(std::size_t i) const { return fluid(i) || (dynamic && kind[i] == kWallKind); }
};

template <int D>
struct PredictFn {
  UpdateView<D> v;
  real h2;
  SEICHE_HD void operator()(std::size_t i) const {
    update::symplectic_predict<D>(v.integrates(i), v.fluid(i), h2, v.rho[i], v.rho_old[i], v.drho[i], v.pos[i], v.pos_old[i],
                                  v.vel[i], v.vel_old[i], v.acc[i], DensityFloor{v.rho0, v.fluid(i)});
  }
};

template <int D>
struct CorrectFn {
  UpdateView<D> v;
  real h2, rdt;
  SEICHE_HD void operator()(std::size_t i) const {
    update::symplectic_correct<D>(v.integrates(i), v.fluid(i), h2, rdt, v.rho[i], v.rho_old[i], v.drho[i], v.pos[i],
                                  v.pos_old[i], v.vel[i], v.vel_old[i], v.acc[i], DensityFloor{v.rho0, v.fluid(i)});
  }
};

template <int D>
struct VerletFn {
  UpdateView<D> v;
  bool euler;
  real k, rdt, half_dt2;
  SEICHE_HD void operator()(std::size_t i) const {
    update::verlet<D>(v.integrates(i), v.fluid(i), euler, k, rdt, half_dt2, v.rho[i], v.rho_old[i], v.drho[i], v.pos[i],
                      v.vel[i], v.vel_old[i], v.acc[i], DensityFloor{v.rho0, v.fluid(i)});
  }
};

template <int D>
struct LeapfrogFirstFn {
  UpdateView<D> v;
  real h2, rdt;
  SEICHE_HD void operator()(std::size_t i) const {
    update::leapfrog_first<D>(v.integrates(i), v.fluid(i), h2, rdt, v.rho[i], v.rho_old[i], v.drho[i], v.pos[i], v.vel[i],
                              v.vel_old[i], v.acc[i], DensityFloor{v.rho0, v.fluid(i)});
  }
};

template <int D>
struct LeapfrogSecondFn {
  UpdateView<D> v;
  real h2;
  SEICHE_HD void operator()(std::size_t i) const {
    update::leapfrog_second<D>(v.integrates(i), v.fluid(i), h2, v.rho[i], v.rho_old[i], v.drho[i], v.vel[i], v.vel_old[i],
                               v.acc[i], DensityFloor{v.rho0, v.fluid(i)});
  }
};

// ---- the engine ----

// The particle state the host hands over and takes back (arrays of n; pos_old may be null).
template <int D>
struct HostArrays {
  std::size_t n = 0;
  Vec<D>* pos = nullptr;
  Vec<D>* vel = nullptr;
  Vec<D>* vel_old = nullptr;
  Vec<D>* pos_old = nullptr;
  Vec<D>* acc = nullptr;
  real* rho = nullptr;
  real* rho_old = nullptr;
  real* p = nullptr;
  real* drho = nullptr;
  real* mass = nullptr;
  std::uint8_t* kind = nullptr;
  std::uint32_t* id = nullptr;
  std::uint32_t* origin = nullptr;  // download: each particle's index in the set last uploaded
};

// The passes as the host drives them (device/device_wcsph.cpp); one implementation per space.
template <int D>
class EngineBase {
 public:
  virtual ~EngineBase() = default;
  virtual void upload(const HostArrays<D>& a) = 0;
  virtual void download(const HostArrays<D>& a) const = 0;
  virtual std::size_t size() const = 0;
  // Sorts by cell, drops what left the domain; returns how many were dropped.
  virtual std::size_t sort() = 0;
  virtual TimeStepLimits evaluate() = 0;
  virtual void predict(real h2) = 0;
  virtual void correct(real h2, real rdt) = 0;
  virtual void verlet(bool euler, real k, real rdt, real half_dt2) = 0;
  virtual void leapfrog_first(real h2, real rdt) = 0;
  virtual void leapfrog_second(real h2) = 0;
  virtual const char* space() const = 0;
};

template <int D, class S>
class Engine final : public EngineBase<D> {
  template <class T>
  using Buf = typename S::template Buffer<T>;

 public:
  explicit Engine(const EngineSettings<D>& s) : s_(s), g_(make_grid(s)) {
    start_.fill(0u, g_.cells);
    end_.fill(0u, g_.cells);
  }

  const char* space() const override { return S::name; }
  std::size_t size() const override { return n_; }

  void upload(const HostArrays<D>& a) override {
    n_ = a.n;
    pos_.upload(a.pos, n_);
    vel_.upload(a.vel, n_);
    vel_old_.upload(a.vel_old, n_);
    if (a.pos_old) pos_old_.upload(a.pos_old, n_);
    else pos_old_.upload(a.pos, n_);
    acc_.upload(a.acc, n_);
    rho_.upload(a.rho, n_);
    rho_old_.upload(a.rho_old, n_);
    p_.upload(a.p, n_);
    drho_.upload(a.drho, n_);
    mass_.upload(a.mass, n_);
    kind_.upload(a.kind, n_);
    id_.upload(a.id, n_);
    origin_.resize(n_);
    S::for_each(n_, IotaFn{origin_.data()});
    for (auto* b : {&pr2_, &fl_, &vs_, &a2_}) b->resize(n_);
    if (s_.ghost) uv_.resize(n_);
    sort();
  }

  void download(const HostArrays<D>& a) const override {
    S::synchronize();
    pos_.download(a.pos, n_);
    vel_.download(a.vel, n_);
    vel_old_.download(a.vel_old, n_);
    if (a.pos_old) pos_old_.download(a.pos_old, n_);
    acc_.download(a.acc, n_);
    rho_.download(a.rho, n_);
    rho_old_.download(a.rho_old, n_);
    p_.download(a.p, n_);
    drho_.download(a.drho, n_);
    mass_.download(a.mass, n_);
    kind_.download(a.kind, n_);
    id_.download(a.id, n_);
    origin_.download(a.origin, n_);
  }

  std::size_t sort() override {
    key_.resize(n_);
    idx_.resize(n_);
    S::for_each(n_, KeyFn<D>{g_, pos_.data(), id_.data(), key_.data(), idx_.data()});
    S::sort_by_key(key_.data(), idx_.data(), n_);
    gather(pos_, vs3_);
    gather(vel_, vs3_);
    gather(vel_old_, vs3_);
    gather(pos_old_, vs3_);
    gather(acc_, vs3_);
    gather(rho_, sc_);
    gather(rho_old_, sc_);
    gather(p_, sc_);
    gather(drho_, sc_);
    gather(mass_, sc_);
    gather(kind_, u8_);
    gather(id_, u32_);
    gather(origin_, u32_);
    S::for_each(g_.cells, FillFn<std::uint32_t>{start_.data(), 0u});
    S::for_each(g_.cells, FillFn<std::uint32_t>{end_.data(), 0u});
    active_.fill(static_cast<std::uint32_t>(n_), 1);
    if (n_ > 0) S::for_each(n_, CellRangeFn{key_.data(), n_, g_.cells, start_.data(), end_.data(), active_.data()});
    std::uint32_t active = 0;
    active_.download(&active, 1);
    const std::size_t dropped = n_ - active;
    n_ = active;  // the arrays keep their length; the passes read the first n_
    return dropped;
  }

  TimeStepLimits evaluate() override {
    Vec<D>* uv = s_.ghost ? uv_.data() : nullptr;
    S::for_each(n_, StateFn<D>{s_.eos, s_.adami, kind_.data(), rho_.data(), vel_.data(), p_.data(), pr2_.data(), fl_.data(), uv});
    const real support2 = s_.support * s_.support;
    with_kernel<D>(s_.kernel, s_.h, [&](const auto& kn) {
      using K = std::decay_t<decltype(kn)>;
      if (s_.adami)
        S::for_each(n_, AdamiFn<D, K>{kn, g_, support2, s_.gravity, s_.eos, start_.data(), end_.data(), kind_.data(),
                                      pos_.data(), vel_.data(), fl_.data(), rho_.data(), p_.data(), pr2_.data(), uv});
      const RatesArgs<D, K> args{kn,          g_,          s_.gravity,   dynamic() ? real(1) : real(0), s_.support,
                                 s_.repulsion_k_over_beta, start_.data(), end_.data(), kind_.data(), pos_.data(),
                                 vel_.data(), s_.ghost ? uv_.data() : vel_.data(), rho_.data(), pr2_.data(), p_.data(),
                                 mass_.data(), fl_.data(), acc_.data(), drho_.data(), vs_.data(), a2_.data()};
      auto rates = [&](auto lam, auto walls) {
        constexpr bool L = decltype(lam)::value;
        constexpr WallTerms W = decltype(walls)::value;
        if (s_.riemann) S::for_each(n_, RiemannRatesFn<D, K, L, W>{args, s_.rk});
        else S::for_each(n_, RatesFn<D, K, L, W>{args, s_.k});
      };
      auto walls = [&](auto lam) {
        using Plain = std::integral_constant<WallTerms, WallTerms::Plain>;
        using Ghost = std::integral_constant<WallTerms, WallTerms::Ghost>;
        using Rep = std::integral_constant<WallTerms, WallTerms::Repulsive>;
        if (s_.ghost) rates(lam, Ghost{});
        else if (s_.repulsive) rates(lam, Rep{});
        else rates(lam, Plain{});
      };
      if (s_.laminar) walls(std::true_type{});
      else walls(std::false_type{});
    });
    TimeStepLimits lim;
    lim.max_visc_speed = S::reduce_max(vs_.data(), n_);
    lim.max_accel = std::sqrt(S::reduce_max(a2_.data(), n_));
    return lim;
  }

  void predict(real h2) override { S::for_each(n_, PredictFn<D>{view(), h2}); }
  void correct(real h2, real rdt) override { S::for_each(n_, CorrectFn<D>{view(), h2, rdt}); }
  void verlet(bool euler, real k, real rdt, real half_dt2) override {
    S::for_each(n_, VerletFn<D>{view(), euler, k, rdt, half_dt2});
  }
  void leapfrog_first(real h2, real rdt) override { S::for_each(n_, LeapfrogFirstFn<D>{view(), h2, rdt}); }
  void leapfrog_second(real h2) override { S::for_each(n_, LeapfrogSecondFn<D>{view(), h2}); }

 private:
  bool dynamic() const { return !s_.adami && !s_.repulsive; }
  UpdateView<D> view() {
    return UpdateView<D>{kind_.data(), dynamic(), s_.eos.rho0, pos_.data(), pos_old_.data(), vel_.data(), vel_old_.data(),
                         acc_.data(), rho_.data(), rho_old_.data(), drho_.data()};
  }

  // field = field[idx], through the scratch buffer of its type.
  template <class T>
  void gather(Buf<T>& field, Buf<T>& scratch) {
    scratch.resize(n_);
    S::for_each(n_, GatherFn<T>{field.data(), idx_.data(), scratch.data()});
    field.swap(scratch);
  }

  EngineSettings<D> s_;
  Grid<D> g_;
  std::size_t n_ = 0;
  Buf<Vec<D>> pos_, vel_, vel_old_, pos_old_, acc_, uv_, vs3_;
  Buf<real> rho_, rho_old_, p_, drho_, mass_, pr2_, fl_, vs_, a2_, sc_;
  Buf<std::uint8_t> kind_, u8_;
  Buf<std::uint32_t> id_, origin_, idx_, u32_, start_, end_, active_;
  Buf<std::uint64_t> key_;
};

}  // namespace seiche::device
