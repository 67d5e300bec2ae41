#include "seiche/schemes/isph_pressure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace seiche {

void PpeRows::fix_capacities() {
  const std::size_t n = size();
  start_[0] = 0;
  largest_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    largest_ = std::max(largest_, static_cast<std::uint32_t>(start_[i + 1]));
    start_[i + 1] += start_[i];
  }
  if (entries_.size() < start_[n]) entries_.resize(start_[n] + start_[n] / 4);
}

std::size_t PpeRows::entries() const {
  std::size_t k = 0;
  for (const std::uint32_t s : size_) k += s;
  return k;
}

// A wall particle whose own neighbour query finds no fluid has the identity row p_w = 0, but a
// fluid particle may still list it: positions move after the cell list is built (the predictor,
// moving walls), so a pair at the edge of the support can be found from one side only, where the
// kernel is all but zero. Such a reference would tie the fluid's pressure to p = 0 at a wall
// through a coefficient of round-off size: a closed box would then pass for tied to a known
// pressure, escape pin_untied_groups, and leave the solver a system singular to round-off. The
// reference is dropped and the row rescaled to a unit diagonal (the pair leaves the Laplacian,
// as it would had the query found it from neither side). Returns the number of entries dropped.
std::size_t drop_references_to_dry_walls(PpeRows& rows, const std::vector<char>& fluid, std::vector<double>& scale,
                                         Eigen::VectorXd& b) {
  const std::size_t n = rows.size();
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!fluid[i] || scale[i] == 0) continue;  // fluid rows of the Laplacian only
    double removed = 0;
    std::size_t found = 0;
    const std::span<RowEntry> row = rows[i];
    const auto dry = [&](const RowEntry& e) {
      const auto j = static_cast<std::size_t>(e.col);
      return j != i && !fluid[j] && rows[j].size() <= 1;
    };
    for (const auto& e : row)
      if (dry(e)) {
        removed += e.value;
        ++found;
      }
    if (found == 0) continue;  // by count: an entry of exactly zero (the kernel at its support) links the groups too
    dropped += found;
    rows.resize(i, static_cast<std::size_t>(std::remove_if(row.begin(), row.end(), dry) - row.begin()));
    const double d = 1 + removed;  // the diagonal without the pair, relative to the old one
    for (auto& e : rows[i])
      if (static_cast<std::size_t>(e.col) != i) e.value /= d;
    b[static_cast<Eigen::Index>(i)] /= d;
    scale[i] *= d;
  }
  return dropped;
}

// Groups of unknowns that no row ties to a known pressure: a closed box or a periodic domain
// without a free surface, or a droplet beside a wall that the free-surface criterion did not
// flag (walls count as volume), with the wall particles that extrapolate from it. Each such
// group's rows sum to zero: its pressure is fixed only up to a constant, the system is
// singular and the Krylov solver stalls. A row is tied when its entries do not sum to zero (a
// neighbour at the free surface, p = 0, dropped out of it). In each untied group the mean of
// the fluid rows' source (div u*/dt, before the rows were scaled by `scale`) is removed, as the
// Neumann problem's solvability asks (the discrete divergence sums to zero only to round-off
// and the lattice error), and the fluid particle nearest the group's middle in index order is
// given p = 0 in the solve, the reference of that group's pressure (a constant, which moves
// nothing; center_untied_groups then sets the constant by the group's mean); returns the number of
// groups so fixed.
std::size_t pin_untied_groups(PpeRows& rows, const std::vector<char>& fluid, const std::vector<double>& scale,
                              Eigen::VectorXd& b, Eigen::VectorXd& x, PpeGroupScratch& g) {
  const std::size_t n = rows.size();
  constexpr std::uint32_t none = ~std::uint32_t(0);
  std::vector<std::uint32_t>& parent = g.parent;
  parent.resize(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::uint32_t>(i);
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& e : rows[i]) {
      const std::uint32_t a = find(static_cast<std::uint32_t>(i)), c = find(static_cast<std::uint32_t>(e.col));
      if (a != c) parent[std::max(a, c)] = std::min(a, c);
    }
  std::vector<char>& tied = g.tied;
  tied.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0, diag = 0;
    for (const auto& e : rows[i]) {
      sum += e.value;
      if (static_cast<std::size_t>(e.col) == i) diag = e.value;
    }
    if (rows[i].size() <= 1 || std::fabs(sum) > 1e-6 * std::fabs(diag)) tied[find(static_cast<std::uint32_t>(i))] = 1;
  }
  std::vector<double>&source = g.source, &count = g.count;  // by group root: sum of the unscaled fluid sources
  source.assign(n, 0.0);
  count.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = find(static_cast<std::uint32_t>(i));
    if (tied[r] || !fluid[i] || scale[i] == 0) continue;
    source[r] += b[static_cast<Eigen::Index>(i)] * scale[i];
    count[r] += 1;
  }
  std::vector<std::uint32_t>& reference = g.reference;  // by group root
  std::vector<double>& seen = g.seen;
  reference.assign(n, none);
  seen.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {  // the source's mean removed; the middle fluid particle
    const std::uint32_t r = find(static_cast<std::uint32_t>(i));
    if (tied[r] || !fluid[i] || scale[i] == 0) continue;
    b[static_cast<Eigen::Index>(i)] -= source[r] / count[r] / scale[i];
    if ((seen[r] += 1) >= 0.5 * count[r] && reference[r] == none) reference[r] = static_cast<std::uint32_t>(i);
  }
  for (std::size_t i = 0; i < n; ++i) {  // a group without fluid rows: any particle
    const std::uint32_t r = find(static_cast<std::uint32_t>(i));
    if (!tied[r] && reference[r] == none) reference[r] = static_cast<std::uint32_t>(i);
  }
  std::size_t pinned = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (reference[r] == none) continue;
    const std::uint32_t i = reference[r];
    rows.assign_identity(i);
    b[static_cast<Eigen::Index>(i)] = 0;
    x[static_cast<Eigen::Index>(i)] = 0;
    ++pinned;
  }
  return pinned;
}

// After the solve: each group pin_untied_groups fixed, its pressure shifted by a constant so that
// its fluid particles' mean pressure is zero (the pinned particle is a choice of the method, which a
// run over ranks makes otherwise: the mean is not).
void center_untied_groups(const std::vector<char>& fluid, Eigen::VectorXd& x, PpeGroupScratch& g) {
  const std::size_t n = static_cast<std::size_t>(x.size());
  constexpr std::uint32_t none = ~std::uint32_t(0);
  auto find = [&](std::uint32_t i) {
    while (g.parent[i] != i) i = g.parent[i] = g.parent[g.parent[i]];
    return i;
  };
  std::vector<double>&sum = g.source, &count = g.count;  // by group root, reused
  bool any = false;
  for (std::size_t r = 0; r < n; ++r) any = any || g.reference[r] != none;
  if (!any) return;
  sum.assign(n, 0.0);
  count.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = find(static_cast<std::uint32_t>(i));
    if (g.reference[r] == none || !fluid[i]) continue;
    sum[r] += x[static_cast<Eigen::Index>(i)];
    count[r] += 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = find(static_cast<std::uint32_t>(i));
    if (g.reference[r] != none && count[r] > 0) x[static_cast<Eigen::Index>(i)] -= sum[r] / count[r];
  }
}

// The rows have their columns sorted: A's compressed row storage is filled directly, in place.
void compress_rows(const PpeRows& rows, PpeMatrix& A) {
  const std::size_t n = rows.size();
  const auto m = static_cast<Eigen::Index>(n);
  if (A.rows() != m || A.cols() != m) A.resize(m, m);  // a new outer index only when n changes
  // The entries' storage grows (a quarter to spare) only when the rows outgrow it.
  A.data().resize(static_cast<Eigen::Index>(rows.entries()), 0.25);
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  double* value = A.valuePtr();
  outer[0] = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::span<const RowEntry> row = rows[i];
    int k = outer[i];
    for (const RowEntry& e : row) {
      inner[k] = e.col;
      value[k] = e.value;
      ++k;
    }
    outer[i + 1] = k;
  }
}

namespace {

// One Krylov solve of w.A x = w.b from the guess in w.x with the preconditioner `precond`, which
// is computed here; ok when it converged (Eigen's Success) to a finite x.
template <class Precond>
SolveAttempt solve_with(const PressureSolverSettings& s, Precond& precond, PpeSolverWork& w) {
  SolveAttempt a;
  a.settings = s;
  precond.compute(w.A);
  if (precond.info() != Eigen::Success) {
    a.residual = std::numeric_limits<double>::quiet_NaN();
    return a;
  }
  Eigen::Index iterations = s.max_iterations < 0 ? 2 * w.A.cols() : s.max_iterations;
  double residual = s.tolerance;
  bool converged = true;
  // Eigen's own algorithms, which allocate their work vectors on every call (BiCGSTAB 10 of the
  // system's size, GMRES its Krylov basis): iterations and residual are the most and the
  // tolerance in, what was done and reached out.
  if (s.solver == LinearSolverKind::GMRES)
    converged = Eigen::internal::gmres(w.A, w.b, w.x, precond, iterations, Eigen::Index(s.gmres_restart), residual);
  else
    converged = Eigen::internal::bicgstab(w.A, w.b, w.x, precond, iterations, residual);
  a.iterations = static_cast<int>(iterations);
  a.residual = residual;
  a.ok = converged && residual <= s.tolerance && std::isfinite(residual) && w.x.allFinite();
  return a;
}

std::string describe(const PressureSolverSettings& s) {
  return fmt::format("{} and {}", s.preconditioner == PreconditionerKind::IncompleteLU ? "the incomplete LU" : "Jacobi",
                     s.solver == LinearSolverKind::GMRES ? "GMRES" : "BiCGSTAB");
}

}  // namespace

SolveAttempt solve_attempt(const PressureSolverSettings& s, PpeSolverWork& w) {
  if (s.preconditioner == PreconditionerKind::IncompleteLU) {
    // Eigen's IncompleteLUT reuses its factor's storage, but its ordering, its copies of the
    // matrix and its solves' permutations allocate on every call.
    w.ilut.setDroptol(s.ilut_drop_tolerance);
    w.ilut.setFillfactor(s.ilut_fill_factor);
    return solve_with(s, w.ilut, w);
  }
  return solve_with(s, w.jacobi, w);
}

PressureSolveAttempts solve_with_retries(const PressureSolverSettings& s,
                                         const std::vector<PressureSolverSettings>& retries, PpeSolverWork& w) {
  PressureSolveAttempts a;
  w.x0 = w.x;  // every retry starts from the last step's pressure
  a.attempt[a.count++] = solve_attempt(s, w);
  for (const PressureSolverSettings& r : retries) {
    if (a.last().ok || a.count == PressureSolveAttempts::most) break;
    w.x = w.x0;
    a.attempt[a.count++] = solve_attempt(r, w);
  }
  return a;
}

std::string solve_failure_text(const PressureSolveAttempts& a, const PressureSolverSettings& s, std::uint64_t step,
                               double t, std::size_t unknowns, std::size_t surface) {
  const SolveAttempt& first = a.attempt[0];
  std::string retried;
  for (std::size_t k = 1; k < a.count; ++k)
    retried += fmt::format("{}{}: residual {:.3g} after {} iterations", k == 1 ? "; retried with " : ", then ",
                           describe(a.attempt[k].settings), a.attempt[k].residual, a.attempt[k].iterations);
  return fmt::format(
      "the ISPH pressure solve did not converge at step {}, t = {:.6g} s: relative residual {:.3g} after {} "
      "iterations (isph.tolerance = {:g}, isph.max_iterations = {}; {} unknowns, {} free-surface particles){}",
      step, t, first.residual, first.iterations, s.tolerance, s.max_iterations, unknowns, surface, retried);
}

std::vector<PressureSolverSettings> retry_settings(const PressureSolverSettings& s) {
  std::vector<PressureSolverSettings> r;
  if (!s.retry) return r;
  PressureSolverSettings t = s;
  if (t.preconditioner == PreconditionerKind::Jacobi) {
    t.preconditioner = PreconditionerKind::IncompleteLU;
    r.push_back(t);
  }
  if (t.solver == LinearSolverKind::BiCGSTAB) {
    t.solver = LinearSolverKind::GMRES;
    r.push_back(t);
  }
  return r;
}

}  // namespace seiche
