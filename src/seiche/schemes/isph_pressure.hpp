#pragma once
// The pressure system of ISPH (schemes/isph.hpp, seed eq. 22c) in parts, one plain function each,
// called in this order by Isph::solve_pressure:
//   wall_predicted_velocities  u*_w = u_w + dt (g - a_w) of the wall particles
//   size_rows                  room for each row: its particle's neighbour count
//   assemble_rows              one row per particle: fluid_row, surface_row or wall_row
//   drop_references_to_dry_walls, pin_untied_groups   edits of the assembled rows
//   center_untied_groups       after the solve: a pinned group's mean fluid pressure made zero
//   compress_rows              the rows as Eigen's compressed sparse matrix
//   solve_with_retries         solve_attempt with the settings, then with retry_settings
//   solve_failure_text         the error of a solve that did not converge
// Every buffer they use is in IsphPressureWork, which the scheme keeps from step to step and which
// grows only with the particle count and the neighbour count. What a step in steady state still
// allocates is Eigen's: BiCGSTAB's work vectors, GMRES's Krylov basis (on a retry) and the
// incomplete LU's work storage (isph.preconditioner = "ilut"), new on every call
// (docs/performance.md, "Memory the steps give back"). Included by isph.cpp and isph_pressure.cpp
// only: it brings in Eigen.

#include <omp.h>

#include "seiche/core/eigen.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "seiche/boundaries/motion.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/physics/operators.hpp"
#include "seiche/physics/ppe.hpp"
#include "seiche/schemes/isph.hpp"

namespace seiche {

using PpeMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// One entry of a row of the pressure system.
struct RowEntry {
  int col;
  double value;
};

// The rows of the system while they are assembled and edited, in one buffer: row i has room for
// capacity(i) entries (size_rows) and holds the first size(i) of them.
class PpeRows {
 public:
  // n rows, with the room of each to be set by set_capacity and then fixed by fix_capacities.
  void start(std::size_t n) { start_.resize(n + 1); size_.resize(n); }
  void set_capacity(std::size_t i, std::uint32_t room) { start_[i + 1] = room; }
  // The rows' places from their room; the buffer grows (a quarter to spare) only when they outgrow it.
  void fix_capacities();

  std::size_t size() const { return size_.size(); }
  std::span<RowEntry> operator[](std::size_t i) { return {entries_.data() + start_[i], size_[i]}; }
  std::span<const RowEntry> operator[](std::size_t i) const { return {entries_.data() + start_[i], size_[i]}; }
  std::size_t capacity(std::size_t i) const { return start_[i + 1] - start_[i]; }
  std::uint32_t largest_capacity() const { return largest_; }
  std::size_t entries() const;  // the entries of all rows
  void resize(std::size_t i, std::size_t n) {
    assert(n <= capacity(i));
    size_[i] = static_cast<std::uint32_t>(n);
  }
  void assign_identity(std::size_t i) {  // p_i alone, coefficient 1
    entries_[start_[i]] = RowEntry{static_cast<int>(i), 1.0};
    size_[i] = 1;
  }

  // Row i being assembled: entries appended within its room.
  class Builder {
   public:
    Builder(RowEntry* first, std::size_t room) : first_(first), room_(room) {}
    void add(int col, double value) {
      assert(size_ < room_);  // room: the neighbours within the support, i itself included
      first_[size_++] = RowEntry{col, value};
    }
    void clear() { size_ = 0; }
    std::span<RowEntry> entries() const { return {first_, size_}; }

   private:
    RowEntry* first_;
    [[maybe_unused]] std::size_t room_;  // read by the assertion only
    std::size_t size_ = 0;
  };
  Builder builder(std::size_t i) { return Builder(entries_.data() + start_[i], capacity(i)); }
  void close(std::size_t i, const Builder& b) { size_[i] = static_cast<std::uint32_t>(b.entries().size()); }

 private:
  std::vector<RowEntry> entries_;
  std::vector<std::size_t> start_;  // n + 1: row i's room is [start_[i], start_[i + 1])
  std::vector<std::uint32_t> size_;
  std::uint32_t largest_ = 0;
};

// What a fluid row keeps of each pair while the row is assembled.
template <int D>
struct PairTerm {
  int b;
  double c;        // Laplacian coefficient c_ab
  Vec<D> VgW;      // V_b grad_a W_ab
  bool dirichlet;  // b is a free-surface particle (p_b = 0)
};

// What the rows are made of besides the particles.
struct PpeRowSettings {
  real support2 = 0, eta2 = 0;
  bool consistent = true;  // PpeLaplacian::Consistent
  bool air = false;        // PpeSurface::MissingVolume; else p = 0 on the flagged particles
  double full_sum = 0;     // C_full of physics/ppe.hpp
  double dt = 0;
};

// One row's right side, initial guess and scale: the diagonal a fluid row was divided by (0 for
// the other rows).
struct RowSide {
  double b = 0, x = 0, scale = 0;
};

// The groups' union-find and sums of pin_untied_groups.
struct PpeGroupScratch {
  std::vector<std::uint32_t> parent, reference;
  std::vector<char> tied;
  std::vector<double> source, count, seen;
};

// The solve: the matrix, right side and solution, and the preconditioners.
struct PpeSolverWork {
  PpeMatrix A;
  Eigen::VectorXd b, x, x0;  // x0: the guess every retry starts from
  Eigen::DiagonalPreconditioner<double> jacobi;
  Eigen::IncompleteLUT<double> ilut;
};

template <int D>
struct IsphPressureWork {
  PpeRows rows;
  std::vector<double> scale;        // per row: the diagonal a fluid row was divided by
  std::vector<char> fluid;          // per row: a fluid particle's
  std::vector<Vec<D>> wall_ustar;   // u*_w of the wall particles
  std::vector<std::vector<PairTerm<D>>> pairs;  // per thread: a fluid row's pairs
  PpeGroupScratch groups;
  PpeSolverWork solver;

  // Room for n particles (nothing is allocated when n and the thread count are unchanged).
  void resize(std::size_t n, int threads) {
    scale.resize(n);
    fluid.resize(n);
    wall_ustar.resize(n);
    if (pairs.size() < static_cast<std::size_t>(threads)) pairs.resize(static_cast<std::size_t>(threads));
    const auto m = static_cast<Eigen::Index>(n);
    solver.b.resize(m);
    solver.x.resize(m);
    solver.x0.resize(m);
  }
};

// ---- The rows.

// The acceleration of the prescribed motion of group g (0 for a group that does not move).
template <int D>
Vec<D> group_acceleration(const std::vector<Motion<D>>& motions, std::uint16_t g, double t) {
  return g < motions.size() ? motions[g].acceleration(t).template cast<real>() : Vec<D>::zero();
}

template <int D>
Mat<D> transpose(const Mat<D>& A) {
  Mat<D> T;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) T.m[i][j] = A.m[j][i];
  return T;
}

template <int D>
Mat<D> matmul(const Mat<D>& A, const Mat<D>& B) {
  Mat<D> C = Mat<D>::zero();
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j)
      for (int k = 0; k < D; ++k) C.m[i][j] += A.m[i][k] * B.m[k][j];
  return C;
}

// u*_w = u_w + dt (g - a_w) of each wall particle (fluid particles: 0), the velocity with which a
// wall particle enters div u*: fluid held by the wall's pressure would move so.
template <int D>
void wall_predicted_velocities(const ParticleSet<D>& ps, const std::vector<Motion<D>>& motions, const Vec<D>& gravity,
                               double t, double dt, std::vector<Vec<D>>& ustar) {
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ustar[i] = Vec<D>::zero();
    if (!ps.is_fluid(i))
      ustar[i] = ps.vel[i] + (gravity - group_acceleration(motions, ps.group[i], t)) * static_cast<real>(dt);
  }
}

// Each row's room: its particle's neighbours within the support, itself included (a row has at
// most one entry per neighbour other than itself, and its diagonal).
template <int D>
void size_rows(const CellList<D>& cells, const ParticleSet<D>& ps, real support2, PpeRows& rows) {
  rows.start(ps.size());
  const Vec<D>* pos = ps.pos.data();
  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    std::uint32_t k = 0;
    for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t, const Vec<D>&, real) { ++k; });
    rows.set_capacity(a, k);
  });
  rows.fix_capacities();
}

// The row of a free-surface particle under the Dirichlet condition (Lind et al. 2012): p_a = 0.
inline RowSide surface_row(std::uint32_t a, PpeRows::Builder& row) {
  row.add(static_cast<int>(a), 1.0);
  return {};
}

// The row of a fluid particle a at r*, seed eq. 22c (physics/ppe.hpp):
//   sum_b c_ab (p_a - p_b) = div u*_a / dt,
// with the consistent Laplacian's correction q_a and the renormalised divergence where
// s.consistent, scaled to a unit diagonal; neighbours at the free surface (p = 0) drop out, and
// with s.air the unfilled part of the support adds c_air p_a (a flagged particle's row then has
// no source). A particle with no neighbour keeps p_a = 0. `pairs`: scratch.
template <int D, class K>
RowSide fluid_row(const ParticleSet<D>& ps, const K& kern, const PpeRowSettings& s,
                  const std::vector<Vec<D>>& wall_ustar, std::uint32_t a, const NeighborRange<D>* R, int nr,
                  std::vector<PairTerm<D>>& pairs, PpeRows::Builder& row) {
  const Vec<D>* pos = ps.pos.data();
  const std::vector<std::uint8_t>& surf = ps.free_surface;
  pairs.clear();
  Mat<D> M = Mat<D>::zero(), Gu = Mat<D>::zero();
  Vec<D> s_a = Vec<D>::zero();
  double sum_c = 0, div_plain = 0;
  const Vec<D> ua = ps.vel[a];
  for_each_neighbor<D>(pos[a], R, nr, pos, s.support2, [&](std::uint32_t nb, const Vec<D>& dx, real r2) {
    if (nb == a) return;
    const real F = kern.F(std::sqrt(r2));
    const Vec<D> gW = dx * F;
    const bool fl = ps.is_fluid(nb);
    const real V = ps.mass[nb] / ps.rho[nb];
    const Vec<D> ub = fl ? ps.vel[nb] : wall_ustar[nb];
    div_plain += divergence_difference_term<D>(V, ub - ua, gW);
    add_outer(Gu, ub - ua, gW, V);
    correction_matrix_add<D>(M, dx, gW, V);
    const real c = ppe_laplacian_coefficient(ps.mass[nb], ps.rho[a], ps.rho[nb], r2 * F, r2, s.eta2);
    sum_c += c;
    s_a += dx * c;
    pairs.push_back({static_cast<int>(nb), double(c), gW * V, fl && surf[nb] != 0 && !s.air});
  });
  if (!(sum_c < 0)) {  // no neighbour at all: keep the pressure at zero
    row.add(static_cast<int>(a), 1.0);
    return {};
  }
  double diag = 0, div = div_plain;
  Vec<D> q = Vec<D>::zero();
  if (s.consistent) {
    const Mat<D> L = correction_matrix_inverse<D>(M);
    q = ppe_consistency_vector<D>(L, s_a);
    div = 0;
    const Mat<D> LG = matmul(Gu, transpose(L));  // corrected grad u: du_i/dx_j = sum_k L_jk Gu_ik
    for (int d = 0; d < D; ++d) div += LG.m[d][d];
  }
  for (const auto& pt : pairs) {
    const double off = ppe_offdiagonal<D>(pt.c, pt.VgW, q);
    diag -= off;
    if (!pt.dirichlet) row.add(pt.b, off);
  }
  if (!(std::fabs(diag) > 0)) diag = sum_c;
  if (s.air) diag += ppe_air_coefficient(sum_c, s.full_sum);  // the unfilled support: air at p = 0
  for (auto& e : row.entries()) e.value /= diag;                // unit diagonal
  row.add(static_cast<int>(a), 1.0);
  RowSide side;
  side.x = ps.p[a];
  side.b = s.air && surf[a] ? 0.0 : div / s.dt / diag;  // a flagged particle's cut support: no source
  side.scale = diag;
  return side;
}

// The row of a wall particle w with fluid near (Adami et al. 2012, eq. 27), g_w = g - a_w:
//   p_w - sum_f W_wf p_f / sum_f W_wf = g_w . sum_f rho_f r_wf W_wf / sum_f W_wf;
// fluid at the free surface (p = 0) drops out under the Dirichlet condition. Without fluid: p_w = 0.
template <int D, class K>
RowSide wall_row(const ParticleSet<D>& ps, const K& kern, const PpeRowSettings& s, const Vec<D>& g_w, std::uint32_t w,
                 const NeighborRange<D>* R, int nr, PpeRows::Builder& row) {
  const std::vector<std::uint8_t>& surf = ps.free_surface;
  double sum_w = 0, rhs = 0;
  for_each_neighbor<D>(ps.pos[w], R, nr, ps.pos.data(), s.support2, [&](std::uint32_t f, const Vec<D>& dx, real r2) {
    if (!ps.is_fluid(f)) return;
    const double W = kern.W(std::sqrt(r2));
    sum_w += W;
    rhs += double(dot(g_w, dx)) * ps.rho[f] * W;
    if (!surf[f] || s.air) row.add(static_cast<int>(f), -W);
  });
  RowSide side;
  if (!(sum_w > 0)) {
    row.clear();
  } else {
    for (auto& e : row.entries()) e.value /= sum_w;
    side.b = rhs / sum_w;
    side.x = ps.p[w];
  }
  row.add(static_cast<int>(w), 1.0);
  return side;
}

// Every particle's row at r*, its columns sorted, with its right side, guess and scale.
template <int D, class K>
void assemble_rows(const CellList<D>& cells, const ParticleSet<D>& ps, const K& kern, const PpeRowSettings& s,
                   const std::vector<Motion<D>>& motions, const Vec<D>& gravity, double t, IsphPressureWork<D>& w) {
  double* b = w.solver.b.data();
  double* x = w.solver.x.data();
  for (auto& p : w.pairs) p.reserve(w.rows.largest_capacity());
  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    PpeRows::Builder row = w.rows.builder(a);
    RowSide side;
    if (ps.is_fluid(a) && ps.free_surface[a] && !s.air)
      side = surface_row(a, row);
    else if (ps.is_fluid(a))
      side = fluid_row(ps, kern, s, w.wall_ustar, a, R, nr, w.pairs[static_cast<std::size_t>(omp_get_thread_num())],
                       row);
    else
      side = wall_row(ps, kern, s, gravity - group_acceleration(motions, ps.group[a], t), a, R, nr, row);
    const std::span<RowEntry> e = row.entries();
    std::sort(e.begin(), e.end(), [](const RowEntry& l, const RowEntry& r) { return l.col < r.col; });
    w.rows.close(a, row);
    b[a] = side.b;
    x[a] = side.x;
    w.scale[a] = side.scale;
    w.fluid[a] = ps.is_fluid(a);
  });
}

// ---- Edits of the assembled rows (isph_pressure.cpp).

std::size_t drop_references_to_dry_walls(PpeRows& rows, const std::vector<char>& fluid, std::vector<double>& scale,
                                         Eigen::VectorXd& b);
std::size_t pin_untied_groups(PpeRows& rows, const std::vector<char>& fluid, const std::vector<double>& scale,
                              Eigen::VectorXd& b, Eigen::VectorXd& x, PpeGroupScratch& g);
// After the solve: each pinned group's pressure less its fluid particles' mean.
void center_untied_groups(const std::vector<char>& fluid, Eigen::VectorXd& x, PpeGroupScratch& g);

// ---- The solve (isph_pressure.cpp).

// The rows as A, in its own storage (which grows only when the rows outgrow it).
void compress_rows(const PpeRows& rows, PpeMatrix& A);

// One solve with the settings s, from the guess in w.x.
struct SolveAttempt {
  PressureSolverSettings settings;
  int iterations = 0;
  double residual = 0;
  bool ok = false;
};
SolveAttempt solve_attempt(const PressureSolverSettings& s, PpeSolverWork& w);

// The first attempt, and while it fails the retries in order, each from the same guess.
struct PressureSolveAttempts {
  static constexpr std::size_t most = 3;  // the settings and at most two retries (retry_settings)
  std::array<SolveAttempt, most> attempt;
  std::size_t count = 0;
  const SolveAttempt& last() const { return attempt[count - 1]; }
  bool ok() const { return count > 0 && last().ok; }
};
PressureSolveAttempts solve_with_retries(const PressureSolverSettings& s,
                                         const std::vector<PressureSolverSettings>& retries, PpeSolverWork& w);

// What the solve did (probes/solver.csv).
template <int D>
PressureSolveStats solve_stats(const PressureSolveAttempts& a, const PpeRows& rows, const ParticleSet<D>& ps,
                               std::size_t pinned) {
  PressureSolveStats st;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    st.surface += ps.is_fluid(i) && ps.free_surface[i];
    st.unknowns += rows[i].size() > 1;
  }
  st.iterations = a.last().iterations;
  st.residual = a.last().residual;
  st.pinned = pinned;
  st.retries = static_cast<int>(a.count) - 1;
  return st;
}

// The RunError text of a solve whose every attempt failed.
std::string solve_failure_text(const PressureSolveAttempts& a, const PressureSolverSettings& s, std::uint64_t step,
                               double t, std::size_t unknowns, std::size_t surface);

}  // namespace seiche
