// The new formulations on the still-water tank of cases/hydrostatic_2d.toml (1 m wide, 0.5 m
// deep, Adami walls): ISPH (projection, seed eqs. 22-23) and Riemann SPH (seed eqs. 20-21) hold
// the hydrostatic state: the pressure at the floor is close to rho g H, no particle leaves and
// the water stays still. An ISPH pressure solve that cannot converge stops the run with a
// RunError that says where and why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

#include <unistd.h>

#include "physics_util.hpp"
#include "seiche/core/error.hpp"
#include "seiche/io/case_reader.hpp"
#include "seiche/io/probes.hpp"
#include "seiche/run/simulation.hpp"
#include "../common/periodic_box.hpp"

using namespace seiche;
using namespace seiche::test;

namespace {

using Edits = std::vector<std::pair<std::string, std::string>>;

// The tank as ISPH: laminar viscosity (ISPH's default), no density diffusion.
Edits isph_edits(const std::string& dp, const std::string& end_time) {
  return {{"end_time = 2.0", "end_time = " + end_time},
          {"viscosity = \"artificial\"", "viscosity = \"laminar\""},
          {"dp = 0.02", "dp = " + dp},
          {"density_diffusion = \"fourtakas\"", "density_diffusion = \"none\"\nscheme = \"isph\""}};
}

struct TankResult {
  double H = 0;               // depth of the water on the lattice
  double probe_bottom = 0;    // pressure probe at the middle of the floor, mean over the last third
  double bottom_row = 0;      // mean over the last third of the bottom row's p / (rho g (H - y))
  double vmax = 0;            // largest speed at the end
  std::size_t escaped = 0;    // fluid particles outside the tank at the end
  std::size_t removed = 0;
  std::size_t fluid = 0;
};

TankResult run_tank(const CaseSpec& c, double t_end) {
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  auto& ps = sim.particles();
  TankResult r;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.is_fluid(i)) {
      r.H = std::max(r.H, double(ps.pos[i][1]) + 0.5 * c.dp);
      ++r.fluid;
    }
  const double rho_g = 1000 * 9.81;
  WendlandC2<2> kern(static_cast<real>(c.h));
  double probe_sum = 0, row_sum = 0;
  int samples = 0;
  while (sim.state().time < t_end) {
    sim.step();
    if (sim.state().time > 2.0 / 3.0 * t_end) {
      probe_sum += probe_pressure(sim.cells(), ps, kern, Vec<2>{{real(0.5), real(0)}});
      double s = 0;
      int n = 0;
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.is_fluid(i) && ps.pos[i][1] < c.dp) {  // the bottom row, y ~ dp/2
          s += ps.p[i] / (rho_g * (r.H - ps.pos[i][1]));
          ++n;
        }
      row_sum += s / n;
      ++samples;
    }
  }
  r.probe_bottom = probe_sum / samples / (rho_g * r.H);
  r.bottom_row = row_sum / samples;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.is_fluid(i)) continue;
    r.vmax = std::max(r.vmax, double(norm(ps.vel[i])));
    const auto& x = ps.pos[i];
    if (!(x[0] > 0 && x[0] < 1 && x[1] > 0 && x[1] < 0.8)) ++r.escaped;
  }
  r.removed = sim.state().removed;
  return r;
}

}  // namespace

TEST(Formulations, IsphHoldsTheStillTank) {
  const CaseSpec c = edited_case(source("cases/hydrostatic_2d.toml"), isph_edits("0.025", "1.0"));
  ASSERT_EQ(c.scheme, SchemeKind::Isph);
  const TankResult r = run_tank(c, 1.0);
  std::printf("isph dp 0.025: probe at the floor %.4f rho g H, bottom row %.4f rho g (H - y), |u|max %.3g m/s\n",
              r.probe_bottom, r.bottom_row, r.vmax);
  EXPECT_NEAR(r.H, 0.5, 1e-6);
  // The top row is set to p = 0, half a spacing below the true surface: the column is short by
  // dp/2 of H = 20 dp, -2.5%. Measured at 1 s: probe at the floor 0.9738 rho g H (-2.6%), bottom
  // row 0.9744 rho g (H - y), both within 0.15% of 1 - dp/(2H) = 0.975.
  EXPECT_NEAR(r.probe_bottom, 1.0, 0.04);
  EXPECT_NEAR(r.bottom_row, 1.0, 0.04);
  EXPECT_NEAR(r.bottom_row, 1 - c.dp / (2 * r.H), 0.005);
  // Still water: measured |u|max 1.5e-6 m/s (the projection removes the divergence each step);
  // 1e-4 m/s is 5e-5 of sqrt(g H).
  EXPECT_LT(r.vmax, 1e-4);
  EXPECT_EQ(r.escaped, 0u);
  EXPECT_EQ(r.removed, 0u);
}

TEST(Formulations, IsphBottomPressureConvergesWithResolution) {
  // The p = 0 condition half a spacing below the surface costs dp/(2H) of the pressure: the
  // error halves with dp. Short runs (0.3 s): the projection gives the hydrostatic pressure
  // from the first step.
  const CaseSpec coarse = edited_case(source("cases/hydrostatic_2d.toml"), isph_edits("0.025", "0.3"));
  const CaseSpec fine = edited_case(source("cases/hydrostatic_2d.toml"), isph_edits("0.0125", "0.3"));
  const TankResult a = run_tank(coarse, 0.3), b = run_tank(fine, 0.3);
  const double ea = a.bottom_row - 1, eb = b.bottom_row - 1;
  std::printf("isph bottom row error: dp 0.025 %.4f, dp 0.0125 %.4f (ratio %.2f)\n", ea, eb, ea / eb);
  // Measured -0.0256 and -0.0127: ratio 2.03 (first order, as dp/(2H) predicts).
  EXPECT_LT(ea, 0);
  EXPECT_LT(eb, 0);
  EXPECT_GT(ea / eb, 1.5);
  EXPECT_LT(ea / eb, 2.7);
}

// The missing-volume free surface (isph.surface_condition = "missing_volume", with the Morris
// Laplacian that it needs): the top particles are unknowns and p = 0 lies in the air above them;
// the water stays at rest.
// isph.position_update: with "corrected" a particle moves by dt u^{n+1} over a step, with
// "average" (seed eq. 22e) by dt (u^n + u^{n+1}) / 2. The collapsing column of the Lobovsky tank at
// H/dp = 20, no shifting, 30 steps in: the two differ by dt^2 |a| / 2, measured up to 1.5e-5 m,
// against the position's round-off (3e-8 m measured).
TEST(Formulations, IsphPositionUpdateMovesWithTheNamedVelocity) {
  for (const std::string mode : {"average", "corrected"}) {
    const CaseSpec c = edited_case(source("validation/cases/dam_break_lobovsky_2d.toml"),
                                   {{"[sph]\n", "[sph]\nscheme = \"isph\"\n"},
                                    {"dp = 0.005 ", "dp = 0.015 "},
                                    {"viscosity = \"artificial\"", "viscosity = \"laminar\""},
                                    {"alpha = 0.02\n", ""},
                                    {"density_diffusion = \"fourtakas\"", "density_diffusion = \"none\""},
                                    {"delta = 0.1\n", ""},
                                    {"integrator = \"symplectic\"\ncfl = 0.2\n", ""},
                                    {"[walls]\n", "[isph]\nposition_update = \"" + mode + "\"\n\n[walls]\n"}});
    ASSERT_EQ(c.isph_position_update, mode == "corrected" ? IsphPositionUpdate::Corrected : IsphPositionUpdate::Average);
    RunOptions opt;
    opt.log = nullptr;
    opt.write_outputs = false;
    Simulation<2> sim(c, opt);
    for (int k = 0; k < 30; ++k) sim.step();
    const auto& ps = sim.particles();
    std::map<std::uint32_t, std::pair<Vec<2>, Vec<2>>> before;  // id -> (r^n, u^n)
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.is_fluid(i)) before[ps.id[i]] = {ps.pos[i], ps.vel[i]};
    const double t0 = sim.state().time;
    sim.step();
    const double dt = sim.state().time - t0;
    double err_named = 0, err_other = 0, amax = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.is_fluid(i)) continue;
      const auto& [r0, u0] = before.at(ps.id[i]);
      const Vec<2> moved = ps.pos[i] - r0;
      const Vec<2> by_corrected = ps.vel[i] * static_cast<real>(dt);
      const Vec<2> by_average = (u0 + ps.vel[i]) * static_cast<real>(0.5 * dt);
      const double ec = norm(moved - by_corrected), ea = norm(moved - by_average);
      err_named = std::max(err_named, mode == "corrected" ? ec : ea);
      err_other = std::max(err_other, mode == "corrected" ? ea : ec);
      amax = std::max(amax, double(norm(ps.vel[i] - u0)) / dt);
    }
    std::printf("%s: dt %.3g s, |a|max %.3g m/s^2, largest |dr - dr(named)| %.3g m, |dr - dr(other)| %.3g m\n",
                mode.c_str(), dt, amax, err_named, err_other);
    EXPECT_LT(err_named, 2e-7) << mode << ": the position's round-off (about 1e-7 m at x ~ 0.6 m in single precision)";
    EXPECT_GT(err_other, 10 * err_named) << mode << ": the other update must be told apart";
  }
}

TEST(Formulations, IsphMissingVolumeHoldsTheStillTank) {
  Edits e = isph_edits("0.025", "1.0");
  e.push_back({"[walls]", "[isph]\nlaplacian = \"morris\"\nsurface_condition = \"missing_volume\"\n\n[walls]"});
  const CaseSpec c = edited_case(source("cases/hydrostatic_2d.toml"), e);
  ASSERT_EQ(c.ppe_surface, PpeSurface::MissingVolume);
  const TankResult r = run_tank(c, 1.0);
  std::printf("isph, missing volume, dp 0.025: probe at the floor %.4f rho g H, bottom row %.4f rho g (H - y), |u|max %.3g m/s\n",
              r.probe_bottom, r.bottom_row, r.vmax);
  // Measured at 1 s: probe at the floor 1.0301 rho g H, bottom row 1.0308 rho g (H - y): p = 0 lies
  // 0.62 dp above the water's top (H), where the top row's missing neighbours would be; with p = 0
  // on the top row the column is short by dp/2 (IsphHoldsTheStillTank). First order in dp either way.
  EXPECT_GT(r.bottom_row, 1.0);
  EXPECT_LT(r.bottom_row, 1 + c.dp / r.H);
  EXPECT_NEAR(r.probe_bottom, r.bottom_row, 0.01);
  // Measured |u|max 5.1e-4 m/s, 2.3e-4 of sqrt(g H).
  EXPECT_LT(r.vmax, 2e-3);
  EXPECT_EQ(r.escaped, 0u);
  EXPECT_EQ(r.removed, 0u);
}

TEST(Formulations, RiemannHoldsTheStillTank) {
  for (const char* solver : {"zhang_limited", "parshikov_medin"}) {
    SCOPED_TRACE(solver);
    const CaseSpec c = edited_case(source("cases/hydrostatic_2d.toml"),
                                   {{"end_time = 2.0", "end_time = 1.5"},
                                    {"viscosity = \"artificial\"", "viscosity = \"none\""},
                                    {"dp = 0.02", "dp = 0.025"},
                                    {"density_diffusion = \"fourtakas\"",
                                     std::string("density_diffusion = \"none\"\nscheme = \"riemann\"\nriemann_solver = \"") +
                                         solver + "\""}});
    ASSERT_EQ(c.scheme, SchemeKind::Riemann);
    const TankResult r = run_tank(c, 1.5);
    std::printf("riemann %s dp 0.025: probe at the floor %.4f rho g H, bottom row %.4f, |u|max %.3g m/s\n", solver,
                r.probe_bottom, r.bottom_row, r.vmax);
    // Measured at 1.5 s: probe 1.0085 rho g H (zhang_limited), 1.0063 (parshikov_medin); the
    // bottom row 1.0065 and 1.0061 of rho g (H - y).
    EXPECT_NEAR(r.probe_bottom, 1.0, 0.02);
    EXPECT_NEAR(r.bottom_row, 1.0, 0.02);
    // Without viscosity the start-up motion decays slowly under Zhang's low-dissipation limiter:
    // |u|max at 1.5 s measured 0.022 m/s (zhang_limited), 0.0084 m/s (parshikov_medin), i.e.
    // 1.0% and 0.4% of sqrt(g H) = 2.2 m/s; bound 3%.
    EXPECT_LT(r.vmax, 0.03 * std::sqrt(9.81 * r.H));
    EXPECT_EQ(r.escaped, 0u);
    EXPECT_EQ(r.removed, 0u);
  }
}

namespace {

// The still tank as ISPH with the [isph] keys given: what its first step's solve reported, and
// the error when the step threw.
struct FirstStep {
  std::string message;  // empty when the step ran
  PressureSolveStats solve;
};

FirstStep first_step(const std::string& isph_keys) {
  Edits e = isph_edits("0.025", "1.0");
  e.push_back({"[walls]", "[isph]\n" + isph_keys + "\n[walls]"});
  const CaseSpec c = edited_case(source("cases/hydrostatic_2d.toml"), e);
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  FirstStep f;
  try {
    sim.step();
  } catch (const RunError& err) {
    f.message = err.what();
    std::printf("%s\n", f.message.c_str());
  }
  if (sim.isph()) f.solve = sim.isph()->last_solve();
  return f;
}

// The first step with one iteration to 1e-12, which no solve reaches.
FirstStep first_step_failure(const std::string& isph_keys) {
  const FirstStep f = first_step(isph_keys + "max_iterations = 1\ntolerance = 1e-12\n");
  EXPECT_FALSE(f.message.empty()) << "the pressure solve converged in one iteration to 1e-12";
  return f;
}

}  // namespace

TEST(Formulations, IsphSolverFailureStopsTheRun) {
  // One Jacobi-preconditioned iteration cannot reach a relative residual of 1e-12 (measured
  // 0.024 at step 1; with ilut 2e-5, still far off): the first step throws.
  // Measured: "... did not converge at step 1, t = 0.0123655 s: relative residual 0.0239 after
  // 1 iterations (isph.tolerance = 1e-12, isph.max_iterations = 1; 951 unknowns, 40 free-surface
  // particles). No checkpoint was written yet; a larger isph.max_iterations or ...".
  const FirstStep f = first_step_failure("preconditioner = \"jacobi\"\n");
  const std::string& m = f.message;
  EXPECT_NE(m.find("the ISPH pressure solve did not converge at step 1"), std::string::npos) << m;
  EXPECT_NE(m.find("relative residual"), std::string::npos) << m;
  EXPECT_NE(m.find("after 1 iterations"), std::string::npos) << m;
  EXPECT_NE(m.find("isph.tolerance = 1e-12, isph.max_iterations = 1"), std::string::npos) << m;
  EXPECT_NE(m.find("No checkpoint was written yet"), std::string::npos) << m;
  EXPECT_NE(m.find("a larger isph.max_iterations or isph.tolerance"), std::string::npos) << m;
  // The hint names only settings not in use: this case has Jacobi, BiCGSTAB and the consistent Laplacian.
  EXPECT_NE(m.find("isph.preconditioner = \"ilut\""), std::string::npos) << m;
  EXPECT_NE(m.find("isph.solver = \"gmres\""), std::string::npos) << m;
  EXPECT_NE(m.find("isph.laplacian = \"morris\""), std::string::npos) << m;
  // isph.retry (on by default) tried the incomplete LU, then GMRES as well, before it gave up.
  EXPECT_NE(m.find("retried with the incomplete LU and BiCGSTAB: residual"), std::string::npos) << m;
  EXPECT_NE(m.find("then the incomplete LU and GMRES: residual"), std::string::npos) << m;
  EXPECT_EQ(f.solve.retries, 2);
  EXPECT_EQ(f.solve.iterations, 1);
  EXPECT_GT(f.solve.residual, 1e-12);
}

TEST(Formulations, IsphSolverRetryIsOffWithRetryFalse) {
  const FirstStep f = first_step_failure("preconditioner = \"jacobi\"\nretry = false\n");
  const std::string& m = f.message;
  EXPECT_NE(m.find("did not converge at step 1"), std::string::npos) << m;
  EXPECT_EQ(m.find("retried"), std::string::npos) << m;
  EXPECT_EQ(f.solve.retries, 0);
}

TEST(Formulations, IsphSolverRetryWithTheIncompleteLuConvergesWhereJacobiDoesNot) {
  // Three Jacobi-preconditioned BiCGSTAB iterations do not reach 1e-6 on the still tank's first
  // step; with the incomplete LU they do (the default's measured 2e-5 after one iteration). The
  // retry's solve is the step's: it converges, and the step runs on.
  const std::string keys = "preconditioner = \"jacobi\"\nmax_iterations = 3\ntolerance = 1e-6\n";
  const FirstStep off = first_step(keys + "retry = false\n");
  ASSERT_FALSE(off.message.empty()) << "Jacobi converged in 3 iterations: the test needs a case where it does not";
  EXPECT_GT(off.solve.residual, 1e-6);
  const FirstStep on = first_step(keys);
  EXPECT_TRUE(on.message.empty()) << on.message;
  EXPECT_EQ(on.solve.retries, 1);
  EXPECT_LE(on.solve.iterations, 3);
  EXPECT_LE(on.solve.residual, 1e-6);
}

TEST(Formulations, IsphSolverFailureHintNamesOnlySettingsNotInUse) {
  // With ilut, GMRES and the Morris Laplacian already chosen, the hint does not suggest them
  // again (one iteration to 1e-12 still fails: 2e-5 with ilut and BiCGSTAB at step 1).
  const FirstStep f =
      first_step_failure("solver = \"gmres\"\npreconditioner = \"ilut\"\nlaplacian = \"morris\"\n");
  const std::string& m = f.message;
  EXPECT_NE(m.find("did not converge at step 1"), std::string::npos) << m;
  EXPECT_EQ(m.find("isph.preconditioner = \"ilut\""), std::string::npos) << m;
  EXPECT_EQ(m.find("isph.solver = \"gmres\""), std::string::npos) << m;
  EXPECT_EQ(m.find("isph.laplacian = \"morris\""), std::string::npos) << m;
  EXPECT_NE(m.find("a longer isph.gmres_restart (now 30) or isph.solver = \"bicgstab\""), std::string::npos) << m;
}

namespace {

// The lid-driven cavity of the validation as ISPH with the validation's keys (Lind shifting;
// without it the consistent Laplacian at the corners fails at step 11 at L/dp = 50; Wendland C2 at
// h = 1.5 dp, its lid 3 dp thick), at L/dp = n:
// a closed box, no free surface, so each step's pressure is fixed by pinning one particle. Runs
// `steps` steps and checks that each solve converges with one group pinned.
void check_cavity_pinned(int n, int steps) {
  const std::string dp = n == 50 ? "0.02" : "0.01", lid = n == 50 ? "0.06" : "0.03";
  Edits e = {{"density_diffusion = \"molteni\"", "density_diffusion = \"none\"\nscheme = \"isph\""},
             {"delta = 0.1", ""},
             {"kernel = \"wendland_c4\"", "kernel = \"wendland_c2\""},
             {"h_over_dp = 2.0", "h_over_dp = 1.5"},
             {"[walls]", "[shifting]\nmodel = \"lind\"\n\n[walls]"},
             {"dp = 0.02", "dp = " + dp},
             {"min = [-0.08, 1.0]", "min = [-" + lid + ", 1.0]"},
             {"max = [1.08, 1.08]", "max = [1." + lid.substr(2) + ", 1." + lid.substr(2) + "]"}};
  const CaseSpec c = edited_case(source("validation/cases/cavity_re100.toml"), e);
  ASSERT_EQ(c.scheme, SchemeKind::Isph);
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  ASSERT_NE(sim.isph(), nullptr);
  for (int k = 0; k < steps; ++k) {
    ASSERT_NO_THROW(sim.step()) << "L/dp = " << n << ", step " << k + 1;
    const PressureSolveStats& s = sim.isph()->last_solve();
    EXPECT_EQ(s.pinned, 1u) << "L/dp = " << n << ", step " << k + 1;
    EXPECT_EQ(s.surface, 0u) << "L/dp = " << n << ", step " << k + 1;
    EXPECT_LE(s.residual, c.pressure_solver.tolerance) << "L/dp = " << n << ", step " << k + 1;
  }
  double vmax = 0;
  const auto& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.is_fluid(i)) vmax = std::max(vmax, double(norm(ps.vel[i])));
  EXPECT_GT(vmax, 0.01);  // the lid drags the fluid
  EXPECT_LT(vmax, 1.2);   // and no faster than the lid (1 m/s)
}

}  // namespace

TEST(Formulations, IsphClosedBoxWithSlidingLidIsPinnedEveryStep) {
  // Positions move after the cell list is built, and a wall particle at the edge of a fluid
  // particle's support can find no fluid of its own; its p = 0 row tied the box to a known
  // pressure, the box went unpinned and the solve failed: at L/dp = 50 BiCGSTAB diverged at step 2
  // (relative residual 1.79 after 1000 iterations) through a coefficient of round-off size, at
  // L/dp = 100 it stalled at step 14 (2.5e-4) through a coefficient of exactly zero (the kernel
  // at its support). Measured since: 3 to 7 iterations a step, one group pinned at each.
  check_cavity_pinned(50, 30);
  check_cavity_pinned(100, 16);
}

TEST(Formulations, IsphSolverFailureKeepsTheLastCheckpoint) {
  // A run writes its checkpoint (at 0.05 s, step 5); continued with a solver that cannot
  // converge, the error names the checkpoint that is kept and leaves it in place (measured:
  // step 6, residual 5.9e-8 after 1 iteration).
  const std::string dir = (std::filesystem::temp_directory_path() / ("seiche_isph_failure_test_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  {
    const CaseSpec c = edited_case(source("cases/hydrostatic_2d.toml"), isph_edits("0.025", "0.05"));
    RunOptions opt;
    opt.log = nullptr;
    opt.output_dir = dir;
    Simulation<2> sim(c, opt);
    sim.run();
  }
  ASSERT_TRUE(std::filesystem::exists(dir + "/checkpoint.bin"));
  const auto size0 = std::filesystem::file_size(dir + "/checkpoint.bin");
  Edits e = isph_edits("0.025", "1.0");
  e.push_back({"[walls]", "[isph]\npreconditioner = \"jacobi\"\nmax_iterations = 1\ntolerance = 1e-12\n\n[walls]"});
  const CaseSpec c = edited_case(source("cases/hydrostatic_2d.toml"), e);
  RunOptions opt;
  opt.log = nullptr;
  opt.output_dir = dir;
  opt.restart = true;
  Simulation<2> sim(c, opt);
  const auto step0 = sim.state().integrator.step;
  EXPECT_GT(step0, 0u);
  try {
    sim.run();
    FAIL() << "the pressure solve converged in one iteration to 1e-12";
  } catch (const RunError& err) {
    const std::string m = err.what();
    std::printf("%s\n", m.c_str());
    EXPECT_NE(m.find("did not converge at step " + std::to_string(step0 + 1)), std::string::npos) << m;
    EXPECT_NE(m.find("The last good checkpoint, " + dir + "/checkpoint.bin, is kept"), std::string::npos) << m;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/checkpoint.bin"));
  EXPECT_EQ(std::filesystem::file_size(dir + "/checkpoint.bin"), size0);
  std::filesystem::remove_all(dir);
}

namespace {

RunOptions silent_run() {
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  return opt;
}

// The Taylor-Green velocity u = (sin kx cos ky, -cos kx sin ky), k = 2 pi, U = 1 m/s, on every particle.
void set_taylor_green_velocity(Simulation<2>& sim) {
  auto& ps = sim.particles();
  const double k = 2 * std::numbers::pi;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double x = ps.pos[i][0], y = ps.pos[i][1];
    ps.vel[i] = Vec<2>{{real(std::sin(k * x) * std::cos(k * y)), real(-std::cos(k * x) * std::sin(k * y))}};
  }
  sim.initial_state_changed();
}

// A doubly periodic box with the Taylor-Green velocity u = U (sin x cos y, -cos x sin y), k = 2 pi:
// no free surface and no wall, so no row of the pressure system is tied to a known pressure.
std::string periodic_isph_box(double dp) {
  return periodic_box_case("density = 1.0\nsound_speed = 10.0\nviscosity = \"laminar\"\nkinematic_viscosity = 0.01",
                           fmt::format("scheme = \"isph\"\ndp = {}\nkernel = \"wendland_c4\"\nh_over_dp = 2.0", dp), 0.05);
}

struct PeriodicPressure {
  double corr = 0;       // correlation of p with the analytical field (means removed)
  double amplitude = 0;  // least-squares slope of p on it, over the analytical amplitude
};

// Five steps of the box from the Taylor-Green velocity; every solve must converge with one
// reference pressure. The analytical pressure is (rho U^2 / 4)(cos 2kx + cos 2ky) exp(-4 nu k^2 t)
// (the velocity decays as exp(-2 nu k^2 t)), up to a constant.
PeriodicPressure run_periodic_box(double dp) {
  CaseSpec c = read_case_text(periodic_isph_box(dp), "periodic_isph.toml");
  Simulation<2> sim(c, silent_run());
  auto& ps = sim.particles();
  const double k = 2 * std::numbers::pi;
  set_taylor_green_velocity(sim);
  for (int s = 0; s < 5; ++s) {
    sim.step();
    const PressureSolveStats& st = sim.isph()->last_solve();
    EXPECT_EQ(st.pinned, 1u) << "step " << s;  // one group, one reference
    EXPECT_EQ(st.surface, 0u);
    EXPECT_LE(st.residual, c.pressure_solver.tolerance);
  }
  double pm = 0, em = 0;
  std::vector<double> e(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    e[i] = 0.25 * (std::cos(2 * k * ps.pos[i][0]) + std::cos(2 * k * ps.pos[i][1]));
    pm += ps.p[i];
    em += e[i];
  }
  pm /= double(ps.size());
  em /= double(ps.size());
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    sxy += (ps.p[i] - pm) * (e[i] - em);
    sxx += (ps.p[i] - pm) * (ps.p[i] - pm);
    syy += (e[i] - em) * (e[i] - em);
  }
  PeriodicPressure r;
  r.corr = sxy / std::sqrt(sxx * syy);
  r.amplitude = sxy / syy / (c.rho0 * std::exp(-4 * 0.01 * k * k * sim.state().time));
  std::printf("periodic ISPH box, dp = %g: correlation with the Taylor-Green pressure %.4f, amplitude %.4f of it\n", dp,
              r.corr, r.amplitude);
  return r;
}

}  // namespace

// ISPH in a closed (here periodic) domain: the pressure is fixed only up to a constant, which the
// solver settles by fixing one particle of the untied group at p = 0 after removing the mean of
// the source; the solves then converge and the pressure is the Taylor-Green one,
// p = (rho U^2 / 4)(cos 2kx + cos 2ky), up to that constant.
TEST(Formulations, IsphPeriodicBoxHasOneReferencePressure) {
  const PeriodicPressure coarse = run_periodic_box(0.05), fine = run_periodic_box(0.025);
  // A wrong or missing reference gives a spike and a poor correlation: measured 0.9999.
  EXPECT_GT(coarse.corr, 0.95);
  EXPECT_GT(fine.corr, 0.95);
  // The amplitude converges to the analytical one: the pressure's wavelength is 10 dp at dp = 0.05,
  // where the kernel (h = 2 dp) smooths the operators. Measured 1.1856 and 1.0437 (the error falls
  // 4.2 times, second order); asserted: within 8 % at dp = 0.025 and an order above 1.3.
  EXPECT_NEAR(fine.amplitude, 1.0, 0.08);
  EXPECT_GT(std::fabs(coarse.amplitude - 1), 2.5 * std::fabs(fine.amplitude - 1));
}

namespace {

// The periodic Taylor-Green box as ISPH with the given [fluid] viscosity lines, run to t = 0.2 s:
// the kinetic energy at the end over the energy at the start.
double isph_box_energy_ratio(const std::string& viscosity) {
  CaseSpec c = read_case_text(
      periodic_box_case("density = 1.0\nsound_speed = 10.0\n" + viscosity,
                        "scheme = \"isph\"\ndp = 0.05\nkernel = \"wendland_c4\"\nh_over_dp = 2.0", 0.2),
      "isph_viscosity.toml");
  Simulation<2> sim(c, silent_run());
  auto& ps = sim.particles();
  auto energy = [&] {
    double e = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) e += 0.5 * ps.mass[i] * norm2(ps.vel[i]);
    return e;
  };
  set_taylor_green_velocity(sim);
  const double e0 = energy();
  while (sim.state().time < 0.2 - 1e-9) sim.step();
  return energy() / e0;
}

}  // namespace

// ISPH's artificial viscosity (fluid.viscosity = "artificial"): WCSPH's Monaghan pair term in the
// predictor, with c0 as its speed scale. On the Taylor-Green box it dissipates, and by about its
// laminar equivalent nu = alpha c0 h / 8 (Monaghan 2005): here alpha = 0.08, c0 = 10 m/s and
// h = 0.1 m give nu = 0.01 m^2/s, the laminar run beside it. The energy decay rate each viscosity
// adds to the inviscid run's (its own numerical decay) is compared. Measured: laminar 1.508 1/s
// (analytical 1.579), artificial 0.905 1/s, 0.60 of it: Monaghan's term acts on approaching pairs
// only. Asserted: 0.4 to 1 of the laminar rate.
TEST(Formulations, IsphArtificialViscosityDampsAsItsLaminarEquivalent) {
  const double none = isph_box_energy_ratio("viscosity = \"none\"");
  const double lam = isph_box_energy_ratio("viscosity = \"laminar\"\nkinematic_viscosity = 0.01");
  const double art = isph_box_energy_ratio("viscosity = \"artificial\"\nalpha = 0.08");
  const double rate_lam = std::log(none / lam) / 0.2, rate_art = std::log(none / art) / 0.2;
  std::printf("ISPH Taylor-Green box, dp = 0.05, t = 0.2 s: kinetic energy ratio none %.5f, laminar %.5f, artificial %.5f; "
              "added decay rates laminar %.4f 1/s (analytical 4 nu k^2 = %.4f), artificial %.4f 1/s\n",
              none, lam, art, rate_lam, 4 * 0.01 * 4 * std::numbers::pi * std::numbers::pi, rate_art);
  EXPECT_LT(none, 1.0 + 1e-9);  // no viscosity creates energy
  EXPECT_GT(rate_lam, 0.5 * 4 * 0.01 * 4 * std::numbers::pi * std::numbers::pi);
  EXPECT_GT(rate_art, 0.0);
  EXPECT_GT(rate_art, 0.4 * rate_lam);
  EXPECT_LT(rate_art, 1.0 * rate_lam);
}
