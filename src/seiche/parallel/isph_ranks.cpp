#include "seiche/parallel/isph_ranks.hpp"

#include <stdexcept>

#ifdef SEICHE_WITH_MPI
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include "seiche/schemes/isph_pressure.hpp"
#endif

namespace seiche::parallel {

#ifdef SEICHE_WITH_MPI

namespace {

static_assert(sizeof(HYPRE_Real) == sizeof(double), "hypre built for double precision");

// One group that no row ties to a known pressure, as a rank sees it: the sum and count of its fluid
// rows' unscaled sources and its smallest fluid (else any) identity there.
struct UntiedPart {
  std::uint64_t label = 0;
  double source = 0, count = 0;
  std::uint32_t fluid_id = std::numeric_limits<std::uint32_t>::max(), any_id = std::numeric_limits<std::uint32_t>::max();
};

// What the root decides for each untied group, sent to every rank.
struct UntiedGroup {
  std::uint64_t label = 0;
  double mean = 0;        // of the fluid rows' unscaled source
  std::uint32_t reference = 0;  // the identity of the particle pinned to p = 0
};

// A Krylov method of hypre's ParCSR interface: its functions, alike in shape for each method.
struct HypreKrylov {
  HYPRE_Int (*create)(MPI_Comm, HYPRE_Solver*);
  HYPRE_Int (*destroy)(HYPRE_Solver);
  HYPRE_Int (*set_tolerance)(HYPRE_Solver, HYPRE_Real);
  HYPRE_Int (*set_max_iterations)(HYPRE_Solver, HYPRE_Int);
  HYPRE_Int (*set_preconditioner)(HYPRE_Solver, HYPRE_PtrToParSolverFcn, HYPRE_PtrToParSolverFcn, HYPRE_Solver);
  HYPRE_PtrToParSolverFcn setup, solve;
  HYPRE_Int (*iterations)(HYPRE_Solver, HYPRE_Int*);
  HYPRE_Int (*residual)(HYPRE_Solver, HYPRE_Real*);
};
const HypreKrylov kGmres{HYPRE_ParCSRGMRESCreate, HYPRE_ParCSRGMRESDestroy, HYPRE_ParCSRGMRESSetTol,
                         HYPRE_ParCSRGMRESSetMaxIter, HYPRE_ParCSRGMRESSetPrecond, HYPRE_ParCSRGMRESSetup,
                         HYPRE_ParCSRGMRESSolve, HYPRE_ParCSRGMRESGetNumIterations,
                         HYPRE_ParCSRGMRESGetFinalRelativeResidualNorm};
const HypreKrylov kBicgstab{HYPRE_ParCSRBiCGSTABCreate, HYPRE_ParCSRBiCGSTABDestroy, HYPRE_ParCSRBiCGSTABSetTol,
                            HYPRE_ParCSRBiCGSTABSetMaxIter, HYPRE_ParCSRBiCGSTABSetPrecond, HYPRE_ParCSRBiCGSTABSetup,
                            HYPRE_ParCSRBiCGSTABSolve, HYPRE_ParCSRBiCGSTABGetNumIterations,
                            HYPRE_ParCSRBiCGSTABGetFinalRelativeResidualNorm};

template <class T>
std::vector<char> to_bytes(const std::vector<T>& v) {
  std::vector<char> b(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(b.data(), v.data(), b.size());
  return b;
}

template <class T>
std::vector<T> from_bytes(const std::vector<char>& b) {
  std::vector<T> v(b.size() / sizeof(T));
  if (!v.empty()) std::memcpy(static_cast<void*>(v.data()), b.data(), v.size() * sizeof(T));
  return v;
}

// hypre's objects of one solve, destroyed with it.
struct HypreSystem {
  HYPRE_IJMatrix A = nullptr;
  HYPRE_IJVector b = nullptr, x = nullptr;
  HYPRE_ParCSRMatrix pA = nullptr;
  HYPRE_ParVector pb = nullptr, px = nullptr;
  HypreSystem() = default;
  HypreSystem(const HypreSystem&) = delete;
  HypreSystem& operator=(const HypreSystem&) = delete;
  ~HypreSystem() {
    if (A) HYPRE_IJMatrixDestroy(A);
    if (b) HYPRE_IJVectorDestroy(b);
    if (x) HYPRE_IJVectorDestroy(x);
  }
};

template <int D>
class HypreIsph final : public IsphRanks<D> {
 public:
  explicit HypreIsph(Domain<D>& d) : dom_(d) { HYPRE_Init(); }
  ~HypreIsph() override { HYPRE_Finalize(); }

  const std::vector<std::uint8_t>& halo() const override { return dom_.halo_flags(); }
  void refresh(ParticleSet<D>& ps) override { dom_.refresh(ps); }
  double max(double v) const override { return dom_.comm().max(v); }

  PressureSolveAttempts solve(IsphPressureWork<D>& w, ParticleSet<D>& ps, const PressureSolverSettings& s,
                              const std::vector<PressureSolverSettings>& retries, PressureSolveStats& stats) override {
    number(ps);
    const std::size_t pinned = pin_untied_groups_over_ranks(w, ps);
    HypreSystem sys;
    assemble(w, sys);
    PressureSolveAttempts a;
    a.attempt[a.count++] = attempt(s, sys);
    for (const PressureSolverSettings& r : retries) {
      if (a.last().ok || a.count == PressureSolveAttempts::most) break;
      set_guess(sys);
      a.attempt[a.count++] = attempt(r, sys);
    }
    HYPRE_ClearAllErrors();  // a solve that did not converge leaves hypre's error flag set
    // The owned pressures from the solve, the halo's from their owners.
    std::vector<HYPRE_Real> p(own_.size());
    if (!own_.empty()) HYPRE_IJVectorGetValues(sys.x, static_cast<HYPRE_Int>(own_.size()), own_gid_.data(), p.data());
    center_untied_groups_over_ranks(w, p);
    for (std::size_t k = 0; k < own_.size(); ++k) ps.p[own_[k]] = static_cast<real>(p[k]);
    dom_.share(ps.p);
    // What the solve did, over the ranks.
    std::uint64_t counts[2] = {0, 0};  // unknowns, free surface
    for (const std::uint32_t i : own_) {
      counts[0] += w.rows[i].size() > 1;
      counts[1] += ps.is_fluid(i) && ps.free_surface[i];
    }
    stats = PressureSolveStats{};
    stats.unknowns = dom_.comm().sum(counts[0]);
    stats.surface = dom_.comm().sum(counts[1]);
    stats.iterations = a.last().iterations;
    stats.residual = a.last().residual;
    stats.pinned = pinned;
    stats.retries = static_cast<int>(a.count) - 1;
    return a;
  }

 private:
  // The global row of each local particle: the owned numbered in local order after the lower
  // ranks' (hypre's rows of this rank are one range), each halo copy its owner's number.
  void number(const ParticleSet<D>& ps) {
    const std::vector<std::uint8_t>& halo = dom_.halo_flags();
    own_.clear();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (!halo[i]) own_.push_back(static_cast<std::uint32_t>(i));
    first_ = dom_.comm().exclusive_sum(own_.size());
    total_ = dom_.comm().sum(static_cast<std::uint64_t>(own_.size()));
    if (total_ > static_cast<std::uint64_t>(std::numeric_limits<HYPRE_BigInt>::max()))
      throw std::runtime_error("the ISPH pressure system has more rows than this hypre build's indices can number");
    gid_.assign(ps.size(), 0);
    own_gid_.resize(own_.size());
    for (std::size_t k = 0; k < own_.size(); ++k) {
      gid_[own_[k]] = first_ + k;
      own_gid_[k] = static_cast<HYPRE_BigInt>(first_ + k);
    }
    dom_.share(gid_);
  }

  // pin_untied_groups (schemes/isph_pressure.hpp) over the ranks; returns the groups pinned.
  std::size_t pin_untied_groups_over_ranks(IsphPressureWork<D>& w, const ParticleSet<D>& ps) {
    const std::vector<std::uint8_t>& halo = dom_.halo_flags();
    const std::size_t n = ps.size();
    PpeRows& rows = w.rows;
    // Local groups from the owned rows' entries (a halo copy's row is its owner's to read).
    parent_.resize(n);
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
    auto find = [&](std::uint32_t i) {
      while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
      return i;
    };
    for (const std::uint32_t i : own_)
      for (const auto& e : rows[i]) {
        const std::uint32_t a = find(i), c = find(static_cast<std::uint32_t>(e.col));
        if (a != c) parent_[std::max(a, c)] = std::min(a, c);
      }
    tied_.assign(n, 0);
    for (const std::uint32_t i : own_) {
      double sum = 0, diag = 0;
      for (const auto& e : rows[i]) {
        sum += e.value;
        if (static_cast<std::uint32_t>(e.col) == i) diag = e.value;
      }
      if (rows[i].size() <= 1 || std::fabs(sum) > 1e-6 * std::fabs(diag)) tied_[i] = 1;
    }
    // Labels and ties, each local group's agreed, then carried through the halo both ways,
    // until no owned particle's changes on any rank.
    label_ = gid_;
    std::vector<std::uint64_t> gmin(n);
    std::vector<std::uint8_t> gtie(n);
    bool first = true;
    for (;;) {
      std::fill(gmin.begin(), gmin.end(), std::numeric_limits<std::uint64_t>::max());
      std::fill(gtie.begin(), gtie.end(), std::uint8_t(0));
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t r = find(static_cast<std::uint32_t>(i));
        gmin[r] = std::min(gmin[r], label_[i]);
        gtie[r] = gtie[r] | tied_[i];
      }
      bool changed = false, untied = false;
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t r = find(static_cast<std::uint32_t>(i));
        if (!halo[i]) {
          changed = changed || label_[i] != gmin[r] || tied_[i] != gtie[r];
          untied = untied || !gtie[r];
        }
        label_[i] = gmin[r];
        tied_[i] = gtie[r];
      }
      // The common case: every group is tied where it is seen (one free surface): no group to pin.
      if (first && !dom_.comm().any(untied)) {
        groups_.clear();
        return 0;
      }
      first = false;
      const std::vector<std::uint64_t> before(label_);
      const std::vector<std::uint8_t> tied_before(tied_);
      dom_.send_back(label_, [](std::uint64_t a, std::uint64_t b) { return std::min(a, b); });
      dom_.send_back(tied_, [](std::uint8_t a, std::uint8_t b) { return std::uint8_t(a | b); });
      for (const std::uint32_t i : own_) changed = changed || label_[i] != before[i] || tied_[i] != tied_before[i];
      dom_.share(label_);
      dom_.share(tied_);
      if (!dom_.comm().any(changed)) break;
    }
    // Each untied group's parts on the root; its mean source and reference back to every rank.
    std::map<std::uint64_t, UntiedPart> mine;
    for (const std::uint32_t i : own_) {
      if (tied_[i]) continue;
      UntiedPart& u = mine[label_[i]];
      u.label = label_[i];
      u.any_id = std::min(u.any_id, ps.id[i]);
      if (!w.fluid[i] || w.scale[i] == 0) continue;
      u.source += w.solver.b[static_cast<Eigen::Index>(i)] * w.scale[i];
      u.count += 1;
      u.fluid_id = std::min(u.fluid_id, ps.id[i]);
    }
    std::vector<UntiedPart> parts;
    for (const auto& [label, u] : mine) parts.push_back(u);
    std::vector<char> all;
    dom_.comm().gather(to_bytes(parts), all);
    std::vector<UntiedGroup>& groups = groups_;
    groups.clear();
    if (dom_.comm().root()) {
      std::map<std::uint64_t, UntiedPart> whole;
      for (const UntiedPart& u : from_bytes<UntiedPart>(all)) {
        UntiedPart& g = whole[u.label];
        g.label = u.label;
        g.source += u.source;
        g.count += u.count;
        g.fluid_id = std::min(g.fluid_id, u.fluid_id);
        g.any_id = std::min(g.any_id, u.any_id);
      }
      for (const auto& [label, g] : whole)
        groups.push_back({label, g.count > 0 ? g.source / g.count : 0.0, g.count > 0 ? g.fluid_id : g.any_id});
    }
    std::vector<char> bytes = to_bytes(groups);
    dom_.comm().broadcast(bytes);
    groups = from_bytes<UntiedGroup>(bytes);
    std::map<std::uint64_t, const UntiedGroup*> by_label;
    for (const UntiedGroup& g : groups) by_label[g.label] = &g;
    for (const std::uint32_t i : own_) {
      if (tied_[i]) continue;
      const UntiedGroup& g = *by_label.at(label_[i]);
      const auto k = static_cast<Eigen::Index>(i);
      if (w.fluid[i] && w.scale[i] != 0) w.solver.b[k] -= g.mean / w.scale[i];
      if (ps.id[i] == g.reference) {
        rows.assign_identity(i);
        w.solver.b[k] = 0;
        w.solver.x[k] = 0;
      }
    }
    return groups.size();
  }

  // center_untied_groups over the ranks: each pinned group's pressure (p: the owned particles')
  // less its fluid particles' mean.
  void center_untied_groups_over_ranks(const IsphPressureWork<D>& w, std::vector<HYPRE_Real>& p) const {
    if (groups_.empty()) return;
    std::map<std::uint64_t, std::size_t> index;
    for (std::size_t g = 0; g < groups_.size(); ++g) index[groups_[g].label] = g;
    std::vector<double> sums(2 * groups_.size(), 0.0);  // per group: the sum and count of fluid pressures
    for (std::size_t k = 0; k < own_.size(); ++k) {
      const std::uint32_t i = own_[k];
      if (tied_[i] || !w.fluid[i]) continue;
      const std::size_t g = index.at(label_[i]);
      sums[2 * g] += p[k];
      sums[2 * g + 1] += 1;
    }
    dom_.comm().sum(sums.data(), static_cast<int>(sums.size()));
    for (std::size_t k = 0; k < own_.size(); ++k) {
      const std::uint32_t i = own_[k];
      if (tied_[i]) continue;
      const std::size_t g = index.at(label_[i]);
      if (sums[2 * g + 1] > 0) p[k] -= sums[2 * g] / sums[2 * g + 1];
    }
  }

  // The owned rows as this rank's block of hypre's matrix, the right side and the guess.
  void assemble(const IsphPressureWork<D>& w, HypreSystem& sys) {
    const auto lo = static_cast<HYPRE_BigInt>(first_), hi = static_cast<HYPRE_BigInt>(first_ + own_.size()) - 1;
    const MPI_Comm comm = MPI_COMM_WORLD;
    HYPRE_IJMatrixCreate(comm, lo, hi, lo, hi, &sys.A);
    HYPRE_IJMatrixSetObjectType(sys.A, HYPRE_PARCSR);
    ncols_.resize(own_.size());
    cols_.clear();
    values_.clear();
    largest_row_ = 1;
    for (std::size_t k = 0; k < own_.size(); ++k) {
      const auto row = w.rows[own_[k]];
      ncols_[k] = static_cast<HYPRE_Int>(row.size());
      largest_row_ = std::max<HYPRE_Int>(largest_row_, ncols_[k]);
      for (const RowEntry& e : row) {
        cols_.push_back(static_cast<HYPRE_BigInt>(gid_[static_cast<std::size_t>(e.col)]));
        values_.push_back(e.value);
      }
    }
    largest_row_ = static_cast<HYPRE_Int>(dom_.comm().max(static_cast<std::uint64_t>(largest_row_)));
    HYPRE_IJMatrixSetRowSizes(sys.A, ncols_.data());
    HYPRE_IJMatrixInitialize(sys.A);
    if (!own_.empty())
      HYPRE_IJMatrixSetValues(sys.A, static_cast<HYPRE_Int>(own_.size()), ncols_.data(), own_gid_.data(), cols_.data(),
                              values_.data());
    HYPRE_IJMatrixAssemble(sys.A);
    HYPRE_IJMatrixGetObject(sys.A, reinterpret_cast<void**>(&sys.pA));
    b_.resize(own_.size());
    x0_.resize(own_.size());
    for (std::size_t k = 0; k < own_.size(); ++k) {
      b_[k] = w.solver.b[static_cast<Eigen::Index>(own_[k])];
      x0_[k] = w.solver.x[static_cast<Eigen::Index>(own_[k])];
    }
    for (HYPRE_IJVector* v : {&sys.b, &sys.x}) {
      HYPRE_IJVectorCreate(comm, lo, hi, v);
      HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
      HYPRE_IJVectorInitialize(*v);
    }
    if (!own_.empty()) HYPRE_IJVectorSetValues(sys.b, static_cast<HYPRE_Int>(own_.size()), own_gid_.data(), b_.data());
    HYPRE_IJVectorAssemble(sys.b);
    HYPRE_IJVectorGetObject(sys.b, reinterpret_cast<void**>(&sys.pb));
    set_guess(sys);
  }

  // The guess every attempt starts from: the last step's pressure.
  void set_guess(HypreSystem& sys) {
    if (!own_.empty()) HYPRE_IJVectorSetValues(sys.x, static_cast<HYPRE_Int>(own_.size()), own_gid_.data(), x0_.data());
    HYPRE_IJVectorAssemble(sys.x);
    HYPRE_IJVectorGetObject(sys.x, reinterpret_cast<void**>(&sys.px));
  }

  // One Krylov solve with the settings s, from the guess in sys.x.
  SolveAttempt attempt(const PressureSolverSettings& s, HypreSystem& sys) {
    SolveAttempt a;
    a.settings = s;
    const MPI_Comm comm = MPI_COMM_WORLD;
    HYPRE_Solver pre = nullptr;
    HYPRE_PtrToParSolverFcn pre_solve = HYPRE_ParCSRDiagScale, pre_setup = HYPRE_ParCSRDiagScaleSetup;
    if (s.preconditioner == PreconditionerKind::IncompleteLU) {
      HYPRE_ILUCreate(&pre);
      HYPRE_ILUSetType(pre, 1);  // ILUT on each rank's block, block Jacobi across them
      HYPRE_ILUSetDropThreshold(pre, s.ilut_drop_tolerance);
      HYPRE_ILUSetMaxNnzPerRow(pre, std::max(1, s.ilut_fill_factor) * largest_row_);
      HYPRE_ILUSetMaxIter(pre, 1);
      HYPRE_ILUSetTol(pre, 0.0);
      HYPRE_ILUSetPrintLevel(pre, 0);
      pre_solve = HYPRE_ILUSolve;
      pre_setup = HYPRE_ILUSetup;
    }
    const HYPRE_Int most = s.max_iterations < 0 ? static_cast<HYPRE_Int>(std::min<std::uint64_t>(2 * total_, 1u << 30))
                                                : static_cast<HYPRE_Int>(s.max_iterations);
    const bool gmres = s.solver == LinearSolverKind::GMRES;
    const HypreKrylov& m = gmres ? kGmres : kBicgstab;
    HYPRE_Solver k = nullptr;
    HYPRE_Int iterations = 0;
    HYPRE_Real residual = std::numeric_limits<double>::quiet_NaN();
    m.create(comm, &k);
    if (gmres) HYPRE_ParCSRGMRESSetKDim(k, s.gmres_restart);
    m.set_tolerance(k, s.tolerance);
    m.set_max_iterations(k, most);
    m.set_preconditioner(k, pre_solve, pre_setup, pre);
    m.setup(k, sys.pA, sys.pb, sys.px);
    m.solve(k, sys.pA, sys.pb, sys.px);
    m.iterations(k, &iterations);
    m.residual(k, &residual);
    m.destroy(k);
    if (pre) HYPRE_ILUDestroy(pre);
    // A finite answer on every rank (the residual is global already).
    std::vector<HYPRE_Real> x(own_.size());
    if (!own_.empty()) HYPRE_IJVectorGetValues(sys.x, static_cast<HYPRE_Int>(own_.size()), own_gid_.data(), x.data());
    bool finite = std::isfinite(residual);
    for (const HYPRE_Real v : x) finite = finite && std::isfinite(v);
    finite = !dom_.comm().any(!finite);
    a.iterations = static_cast<int>(iterations);
    a.residual = residual;
    a.ok = finite && residual <= s.tolerance;
    return a;
  }

  Domain<D>& dom_;
  std::vector<std::uint32_t> own_;        // the owned particles, in local order
  std::vector<HYPRE_BigInt> own_gid_;     // their global rows
  std::vector<std::uint64_t> gid_;        // per local particle: its global row
  std::uint64_t first_ = 0, total_ = 0;   // this rank's first row; the rows of all ranks
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint64_t> label_;
  std::vector<std::uint8_t> tied_;
  std::vector<UntiedGroup> groups_;  // this step's pinned groups, alike on every rank
  std::vector<HYPRE_Int> ncols_;
  std::vector<HYPRE_BigInt> cols_;
  std::vector<HYPRE_Real> values_, b_, x0_;
  HYPRE_Int largest_row_ = 1;
};

}  // namespace

template <int D>
std::unique_ptr<IsphRanks<D>> make_isph_ranks(Domain<D>& domain) {
  return std::make_unique<HypreIsph<D>>(domain);
}

#else

template <int D>
std::unique_ptr<IsphRanks<D>> make_isph_ranks(Domain<D>&) {
  throw std::logic_error("ISPH over ranks needs a build with MPI");
}

#endif

template std::unique_ptr<IsphRanks<2>> make_isph_ranks<2>(Domain<2>&);
template std::unique_ptr<IsphRanks<3>> make_isph_ranks<3>(Domain<3>&);

}  // namespace seiche::parallel
