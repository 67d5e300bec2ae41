// Lid-driven cavity at Re = 100 and Re = 1000: u on the vertical centreline and v on the
// horizontal centreline against Ghia, Ghia & Shin (1982), Tables I and II, at L/dp = 25, 50, 100.
// Velocities are Shepard-interpolated from the fluid at Ghia's points (the wall points, where
// the values are boundary conditions, are left out) and averaged over the last tenth of the run.
// Issue threshold: at Re = 100 the largest deviation < 3% of the lid speed (finest level);
// Re = 1000 is reported as it is.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "seiche/validation/case_registry.hpp"
#include "seiche/validation/case_setup.hpp"
#include "seiche/validation/reference_data.hpp"
#include "seiche/validation/sampling.hpp"

namespace seiche::validation {
namespace {

constexpr double L = 1, U = 1;
constexpr double re100_bound = 0.03;  // the threshold at Re = 100: largest deviation < 3 % of U

struct Ghia {
  std::vector<double> y, u, x, v;  // interior points only
};

struct CavityRun {
  Level level;
  std::vector<double> u, v;        // time-averaged at Ghia's points
  std::vector<double> t, ke;       // kinetic energy series
  std::vector<double> line, u_line, v_line;  // dense centrelines (finest figure)
  std::string formulation;
  double max_dev = 0;
  std::size_t escaped = 0;         // fluid particles outside the cavity at the end, or removed on leaving the domain
  std::uint64_t retried = 0;       // ISPH: steps whose pressure solve converged only on a retry (isph.retry)
};

CavityRun run_level(const Context& ctx, const std::string& file, int n, const Ghia& g, std::vector<Override> ov = {}) {
  const double dp = L / n;
  ov.push_back({"sph.dp", dp});
  if (ctx.quick) ov.push_back({"case.end_time", 5.0});  // quick runs: 5 L/U
  // The lid as thick as the walls' shell (the kernel support in lattice layers, 3 at h = 1.5 dp
  // with Wendland C2, 4 at 2 dp) and over the side walls' shell, so that no fluid particle near it
  // sees a truncated wall. (A lid between the side walls, which then rise to its top, was tried:
  // WCSPH let up to 87 fluid particles into the lid at L/dp = 50, Riemann SPH lost 30, and ISPH,
  // which holds there at L/dp = 50 and 100, stops at L/dp = 25 with a particle shot up the left
  // wall at the lid's corner; docs/formulations.md, scripts/cavity-lid-corner.sh.)
  const CaseSpec first = load_case(ctx.case_file(file), ov);
  const double lid = dp * std::ceil(kernel_support_factor(first.kernel) * first.h / dp - 1e-9);
  ov.push_back({"geometry[1].min", std::vector<double>{-lid, L}});
  ov.push_back({"geometry[1].max", std::vector<double>{L + lid, L + lid}});
  const CaseSpec spec = load_case(ctx.case_file(file), ov);
  Stopwatch sw;
  Simulation<2> sim(spec, run_options(ctx));
  CavityRun r;
  r.formulation = formulation_text(spec);
  r.level = level_of("L", n, dp, sim.particles().size());
  std::size_t fluid0 = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) fluid0 += sim.particles().is_fluid(i);
  const double t_end = spec.end_time, t_avg = 0.9 * t_end, dt_sample = t_end / 200;
  r.u.assign(g.y.size(), 0.0);
  r.v.assign(g.x.size(), 0.0);
  for (int j = 0; j <= 100; ++j) r.line.push_back(0.005 + 0.99 * j / 100.0);
  r.u_line.assign(r.line.size(), 0.0);
  r.v_line.assign(r.line.size(), 0.0);
  int samples = 0;
  for (int k = 1; k * dt_sample <= t_end + 1e-9; ++k) {
    r.level.steps += advance_to(sim, k * dt_sample);
    const auto& ps = sim.particles();
    double e = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.is_fluid(i)) e += 0.5 * ps.mass[i] * double(norm2(ps.vel[i]));
    r.t.push_back(sim.state().time);
    r.ke.push_back(e);
    if (sim.state().time < t_avg) continue;
    ++samples;
    with_kernel<2>(spec.kernel, static_cast<real>(spec.h), [&](const auto& kern) {
      auto at = [&](double x, double y) {
        return probe_velocity(sim.cells(), ps, kern, Vec<2>{{static_cast<real>(x), static_cast<real>(y)}});
      };
      for (std::size_t i = 0; i < g.y.size(); ++i) r.u[i] += at(0.5, g.y[i])[0];
      for (std::size_t i = 0; i < g.x.size(); ++i) r.v[i] += at(g.x[i], 0.5)[1];
      for (std::size_t i = 0; i < r.line.size(); ++i) {
        r.u_line[i] += at(0.5, r.line[i])[0];
        r.v_line[i] += at(r.line[i], 0.5)[1];
      }
    });
  }
  for (auto& x : r.u) x /= samples;
  for (auto& x : r.v) x /= samples;
  for (auto& x : r.u_line) x /= samples;
  for (auto& x : r.v_line) x /= samples;
  NormAccumulator acc;
  for (std::size_t i = 0; i < g.y.size(); ++i) acc.add(r.u[i] - g.u[i]);
  for (std::size_t i = 0; i < g.x.size(); ++i) acc.add(r.v[i] - g.v[i]);
  r.level.err = acc.result(U);
  r.level.wall_seconds = sw.seconds();
  const auto& ps = sim.particles();
  const double tol = dp / 2;  // half way to the first wall layer: beyond it, the particle is in the wall
  std::size_t fluid1 = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) fluid1 += ps.is_fluid(i);
  r.escaped = fluid0 - fluid1;  // those that went through a wall and out of the domain
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.is_fluid(i) && !(ps.pos[i][0] > -tol && ps.pos[i][0] < L + tol && ps.pos[i][1] > -tol && ps.pos[i][1] < L + tol))
      ++r.escaped;
  if (sim.isph()) r.retried = sim.isph()->retried_steps();
  return r;
}

// What shifting and the case file's kernel do for ISPH at Re = 100 (full runs): each change alone
// on ISPH's settings, at L/dp = 25.
void try_isph_variants(const Context& ctx, CaseReport& rep, const std::string& file, const Ghia& g, const Formulation& fm,
                       const std::vector<Override>& ov_fm) {
  if (ctx.quick) return;
  const std::string who = fm.name + ", ";
  struct Variant {
    std::string what;
    int n;
    std::vector<Override> overrides;
  };
  std::vector<Override> unshifted = ov_fm, c4 = ov_fm;  // a later override of a key replaces an earlier one
  unshifted.push_back({"shifting.model", std::string("none")});
  c4.insert(c4.end(), {{"sph.kernel", std::string("wendland_c4")}, {"sph.h_over_dp", 2.0}});
  const std::vector<Variant> variants = {{"without particle shifting", 25, unshifted},
                                         {"the case file's Wendland C4, h = 2 dp", 25, c4}};
  std::vector<std::vector<std::string>> rows;
  for (const auto& v : variants) {
    ctx.note(rep.name, fmt::format("{}Re = 100 variant at L/dp = {}: {} ...", who, v.n, v.what));
    std::vector<std::string> row = {v.what, fmt::format("L/dp = {}", v.n)};
    try {
      const CavityRun r = run_level(ctx, file, v.n, g, v.overrides);
      row.insert(row.end(), {fmt_pct(r.level.err.l2), fmt_pct(r.level.err.linf), fmt_secs(r.level.wall_seconds)});
    } catch (const std::exception& e) {
      row.insert(row.end(), {"stopped", std::string("the run stopped: ") + e.what(), ""});
    }
    rows.push_back(row);
  }
  rep.text("What else was tried with ISPH at Re = 100: errors against Ghia et al. (relative to the lid speed).\n\n" +
           md_table({"variant", "resolution", "L2", "Linf", "wall time"}, rows));
}

void run_re(const Context& ctx, CaseReport& rep, int re, const Formulation& fm) {
  const std::string who = fm.primary() ? "" : fm.name + ", ";
  const std::string file = fmt::format("cavity_re{}.toml", re);
  // The formulation's keys; ISPH keeps Wendland C2 at h = 1.5 dp in place of the Re = 100 case
  // file's Wendland C4 at 2 dp: it reached 1.82 % at L/dp = 50 with them, and a wider kernel makes
  // its L/dp = 100 solve (about an hour on 2 cores) denser still. The C4 runs are tried below.
  // ISPH takes the Jacobi preconditioner: a third of the default incomplete LU's cost per step at
  // L/dp = 100 on 2 threads (docs/performance.md). Its BiCGSTAB broke down once at L/dp = 50
  // (t = 6.68 s, a residual of NaN), which isph.retry (on by default) now solves again with the
  // incomplete LU; the report counts the steps so retried.
  // The formulation's keys and this Reynolds number's own (validation/formulations/<key>/cavity_re100.toml:
  // ISPH's Jacobi preconditioner and smoothing length, the Lennard-Jones wall guard of Riemann SPH
  // and ISPH; each file says why).
  std::vector<Override> ov_fm = case_overrides(ctx, file, fm);
  // Riemann SPH's run without the guard is tried below.
  const bool guarded = std::any_of(ov_fm.begin(), ov_fm.end(), [](const Override& o) { return o.key == "walls.guard"; });
  std::vector<Override> unguarded = ov_fm;
  std::erase_if(unguarded, [](const Override& o) { return o.key == "walls.guard"; });
  const std::string col_u = fmt::format("u_Re{}", re), col_v = fmt::format("v_Re{}", re);
  const auto tu = read_reference_csv(ctx.data_file("ghia1982_u_vertical_centreline.csv").string());
  const auto tv = read_reference_csv(ctx.data_file("ghia1982_v_horizontal_centreline.csv").string());
  Ghia g;
  for (std::size_t i = 0; i < tu.rows(); ++i)
    if (tu.col("y")[i] > 0 && tu.col("y")[i] < 1) {
      g.y.push_back(tu.col("y")[i]);
      g.u.push_back(tu.col(col_u)[i]);
    }
  for (std::size_t i = 0; i < tv.rows(); ++i)
    if (tv.col("x")[i] > 0 && tv.col("x")[i] < 1) {
      g.x.push_back(tv.col("x")[i]);
      g.v.push_back(tv.col(col_v)[i]);
    }
  const std::vector<int> ns = ctx.quick ? std::vector<int>{20} : std::vector<int>{25, 50, 100};
  std::vector<CavityRun> res;
  std::vector<Level> levels;
  for (int n : ns) {
    ctx.note(rep.name, fmt::format("{}Re = {}: L/dp = {} ...", who, re, n));
    try {
      res.push_back(run_level(ctx, file, n, g, ov_fm));
    } catch (const std::exception& e) {  // a formulation that does not hold on this case: the others go on
      if (fm.primary()) throw;
      ctx.note(rep.name, fmt::format("{}Re = {}: L/dp = {}: {}", who, re, n, e.what()));
      std::string done;
      for (const Level& l : levels)
        done += fmt::format("{}{}: largest deviation {} of U", done.empty() ? "" : "; ", l.label, fmt_pct(l.err.linf));
      rep.text(fmt::format("### {}Re = {}\n\nCase file `validation/cases/{}`, the keys of {} changed. Formulation: {}\n\n"
                           "The run at L/dp = {} stopped: {}\n\n{}\n",
                           who, re, file, fm.name, formulation_text(load_case(ctx.case_file(file), ov_fm)), n, e.what(),
                           done.empty() ? std::string("No level completed.") : "Levels completed before it: " + done + "."));
      if (re == 100)
        rep.threshold(who + "Re = 100: largest centreline deviation from Ghia et al., finest level", "< 3 % of U",
                      fmt::format("the run at L/dp = {} stopped", n), false,
                      "see the text of this section and docs/formulations.md");
      if (fm.key == "isph") try_isph_variants(ctx, rep, file, g, fm, ov_fm);
      return;
    }
    levels.push_back(res.back().level);
    ctx.note(rep.name, fmt::format("{}Re = {}: L/dp = {}: Linf {:.3g} % of U, {:.1f} s", who, re, n, 100 * levels.back().err.linf,
                                   levels.back().wall_seconds));
  }
  rep.text(fmt::format("### {}Re = {}\n\nCase file `validation/cases/{}`{}. Formulation: {}\n", who, re, file,
                       fm.primary() ? "" : ", the keys of " + fm.name + " changed", res.back().formulation));
  if (fm.key == "isph") {
    std::string counts;
    for (const auto& r : res)
      counts += fmt::format("{}{}: {} of {}", counts.empty() ? "" : "; ", r.level.label, r.retried, r.level.steps);
    rep.text("Steps whose pressure solve converged only on a retry with the incomplete LU or GMRES (`isph.retry`): " +
             counts + ".\n");
  }
  rep.convergence_table(fmt::format("u on x = 0.5 and v on y = 0.5 against Ghia et al. at their {} interior points, "
                                    "relative to the lid speed",
                                    g.y.size() + g.x.size()),
                        levels, 2.0);
  {
    std::vector<double> umin, vmax;
    for (const auto& r : res) {
      umin.push_back(*std::min_element(r.u_line.begin(), r.u_line.end()));
      vmax.push_back(*std::max_element(r.v_line.begin(), r.v_line.end()));
    }
    if (res.size() >= 3)
      rep.gci_table({"min u on x = 0.5 (m/s)", "max v on y = 0.5 (m/s)"}, {umin, vmax}, 2.0);
    rep.text(fmt::format("Ghia et al. (their points): min u = {}, max v = {}.\n",
                         fmt_num(*std::min_element(g.u.begin(), g.u.end()), 5), fmt_num(*std::max_element(g.v.begin(), g.v.end()), 5)));
  }
  const auto dir = ctx.output_dir(rep.name);
  const std::string key = fmt::format("re{}{}", re, fm.primary() ? "" : "_" + fm.key);
  const auto gu = dir / (key + "_ghia_u.csv"), gv = dir / (key + "_ghia_v.csv");
  write_csv(gu.string(), {"y", "u"}, {g.y, g.u}, {"Ghia et al. (1982) Table I, interior points (from validation/data)"});
  write_csv(gv.string(), {"x", "v"}, {g.x, g.v}, {"Ghia et al. (1982) Table II, interior points (from validation/data)"});
  FigureSpec fu, fv, fk;
  fu.file = "cavity_" + key + "_u.png";
  fu.title = fmt::format("Cavity, {}Re = {}: u on the vertical centreline", who, re);
  fu.xlabel = "u / U";
  fu.ylabel = "y / L";
  fu.caption = fmt::format("Re = {}: u on x = 0.5 (time mean over the last tenth of the run) at each resolution, and Ghia et al.", re);
  fv.file = "cavity_" + key + "_v.png";
  fv.title = fmt::format("Cavity, {}Re = {}: v on the horizontal centreline", who, re);
  fv.xlabel = "x / L";
  fv.ylabel = "v / U";
  fv.caption = fmt::format("Re = {}: v on y = 0.5 (time mean over the last tenth of the run) at each resolution, and Ghia et al.", re);
  fk.file = "cavity_" + key + "_kinetic_energy.png";
  fk.title = fmt::format("Cavity, {}Re = {}: kinetic energy", who, re);
  fk.xlabel = "t (s)";
  fk.ylabel = "kinetic energy (J/m)";
  fk.caption = fmt::format("Re = {}: kinetic energy of the fluid against time (steady when flat).", re);
  for (const auto& r : res) {
    const int n = static_cast<int>(std::lround(L / r.level.dp));
    const auto lf = dir / fmt::format("{}_centrelines_{}.csv", key, n);
    write_csv(lf.string(), {"s", "u_on_x05", "v_on_y05"}, {r.line, r.u_line, r.v_line},
              {fmt::format("Cavity Re = {}, {}: u(0.5, s) and v(s, 0.5), time mean over the last tenth", re, r.level.label)});
    const auto kf = dir / fmt::format("{}_ke_{}.csv", key, n);
    write_csv(kf.string(), {"t", "kinetic_energy"}, {r.t, r.ke}, {fmt::format("Cavity Re = {}, {}", re, r.level.label)});
    fu.series.push_back({ctx.relative(lf), "u_on_x05", "s", "Seiche, " + r.level.label, "-"});
    fv.series.push_back({ctx.relative(lf), "s", "v_on_y05", "Seiche, " + r.level.label, "-"});
    fk.series.push_back({ctx.relative(kf), "t", "kinetic_energy", r.level.label, "-"});
  }
  fu.series.push_back({ctx.relative(gu), "u", "y", "Ghia et al. 1982", "ko"});
  fv.series.push_back({ctx.relative(gv), "x", "v", "Ghia et al. 1982", "ko"});
  rep.figure(fu);
  rep.figure(fv);
  rep.figure(fk);

  // How much of the finest level's deviation is round-off: the same run with the fluid's initial
  // positions moved by at most 1e-6 dp (geometry[].jitter), two seeds. A change of the code that
  // only reorders floating-point sums moves the result as much (full runs; not ISPH, whose finest
  // run takes half an hour).
  if (re == 100 && !ctx.quick && fm.key != "isph") {
    const int n = ns.back();
    std::string runs;
    for (int seed : {1, 2}) {
      ctx.note(rep.name, fmt::format("{}Re = 100 at L/dp = {}, initial positions jittered by 1e-6 dp (seed {}) ...", who, n, seed));
      std::vector<Override> jittered = ov_fm;
      jittered.insert(jittered.end(), {{"geometry[2].jitter", 1e-6}, {"geometry[2].seed", static_cast<long long>(seed)}});
      const CavityRun r = run_level(ctx, file, n, g, jittered);
      runs += fmt::format("{}seed {}: largest deviation {} of U, L2 {} ({} steps)", runs.empty() ? "" : "; ", seed,
                          fmt_pct_vs(r.level.err.linf, re100_bound), fmt_pct(r.level.err.l2), r.level.steps);
    }
    rep.text(fmt::format("Round-off scatter at {}: the same run with the fluid's initial positions moved by at most 1e-6 dp "
                         "(`geometry[2].jitter = 1e-6`, seeds 1 and 2): {}. Unmoved: {} of U, L2 {} ({} steps).\n",
                         levels.back().label, runs, fmt_pct_vs(levels.back().err.linf, re100_bound), fmt_pct(levels.back().err.l2),
                         levels.back().steps));
  }

  // What was tried at Re = 100: kernel, background pressure and density diffusion, each changed
  // alone at L/dp = 50 (L/dp = 20 in a quick run), beside the case file's.
  if (re == 100 && fm.primary()) {
    struct Variant {
      std::string what;
      std::vector<Override> overrides;
    };
    const std::vector<Variant> variants = {
        {"the case file (Wendland C4, h = 2 dp, p_b = 5 Pa, Molteni-Colagrossi)", {}},
        {"Wendland C2, h = 1.5 dp", {{"sph.kernel", std::string("wendland_c2")}, {"sph.h_over_dp", 1.5}}},
        {"background pressure rho0 c0^2 / gamma = 14.3 Pa", {{"fluid.background_pressure", 100.0 / 7.0}}},
        {"Antuono density diffusion", {{"sph.density_diffusion", std::string("antuono")}}}};
    const int nv = ctx.quick ? 20 : 50;
    std::vector<std::vector<std::string>> rows;
    for (const auto& v : variants) {
      ctx.note(rep.name, fmt::format("Re = 100 variant at L/dp = {}: {} ...", nv, v.what));
      try {  // a variant that does not hold is reported as such; the case goes on
        const CavityRun r = run_level(ctx, file, nv, g, v.overrides);
        rows.push_back({v.what, fmt_pct(r.level.err.l1), fmt_pct(r.level.err.l2), fmt_pct(r.level.err.linf),
                        fmt_secs(r.level.wall_seconds)});
      } catch (const std::exception& e) {
        rows.push_back({v.what, "stopped", "", std::string("the run stopped: ") + e.what(), ""});
      }
    }
    rep.text(fmt::format("What was tried at Re = 100, each change alone at L/dp = {}: errors against Ghia et al. "
                         "(relative to the lid speed).\n\n",
                         nv) +
             md_table({"variant", "L1", "L2", "Linf", "wall time"}, rows));
  }

  if (fm.key == "isph") try_isph_variants(ctx, rep, file, g, fm, ov_fm);
  if (guarded && fm.key == "riemann" && !ctx.quick && res.size() >= 2) {
    const int nt = 50;
    ctx.note(rep.name, fmt::format("{}Re = 100 at L/dp = {} without the wall guard ...", who, nt));
    const CavityRun r = run_level(ctx, file, nt, g, unguarded);
    rep.text(fmt::format("Tried: without the wall guard (walls.guard = \"none\"), {}: {} fluid particles outside the "
                         "cavity or removed at the end (with it, {}), largest centreline deviation {} of U (with it, {}), "
                         "L2 {} ({}), {}.\n",
                         r.level.label, r.escaped, res[1].escaped, fmt_pct(r.level.err.linf), fmt_pct(res[1].level.err.linf),
                         fmt_pct(r.level.err.l2), fmt_pct(res[1].level.err.l2), fmt_secs(r.level.wall_seconds)));
  }
  const Level& fl = levels.back();
  if (re == 100)
    rep.threshold(who + "Re = 100: largest centreline deviation from Ghia et al., " + fl.label, "< 3 % of U",
                  fmt_pct_vs(fl.err.linf, re100_bound), fl.err.linf < re100_bound,
                  fl.err.linf < re100_bound ? ""
                  : fm.primary()     ? "tried: resolution (the convergence table) and the variants of the table 'What was tried'"
                                     : "tried: resolution (the convergence table)");
  else
    rep.text(fmt::format("Re = 1000 is reported as it reaches (no threshold): largest deviation {} of U at {}.\n",
                         fmt_pct(fl.err.linf), fl.label));
  // The lid bounds the flow: no centreline speed above the lid's (a margin of 20 % for noise).
  double vmax = 0;
  bool finite = true;
  for (const auto& r : res)
    for (const auto* line : {&r.u_line, &r.v_line})
      for (double x : *line) {
        finite = finite && std::isfinite(x);
        vmax = std::max(vmax, std::fabs(x));
      }
  rep.sanity(fmt::format("{}Re = {}: centreline velocities finite and bounded by the lid speed, every level", who, re),
             "max |u| < 1.2 U", fmt::format("{}", fmt_num(vmax / U, 3)), finite && vmax < 1.2 * U);
  std::size_t escaped = 0;
  for (const auto& r : res) escaped += r.escaped;
  rep.sanity(fmt::format("{}Re = {}: fluid particles inside the cavity at the end, every level", who, re),
             "none more than dp/2 outside [0, L]^2 or removed", fmt::format("{} outside or removed", escaped), escaped == 0);
}

void run(const Context& ctx, CaseReport& rep) {
  rep.setup =
      "Square cavity L = 1 m, lid y = 1 sliding at U = 1 m/s along x from t = 0 (a `sliding` wall as thick as the "
      "kernel support, over the side walls), fluid at rest, no gravity; Re = U L/nu = 100 (run to t = 10 s) and 1000 (to t = 20 s). "
      "Reference: Ghia, Ghia & Shin (1982) Tables I and II (a 129 x 129 multigrid solution, not exact). "
      "Resolutions L/dp = 25, 50, 100 (a quick run: L/dp = 20 to t = 5 s). WCSPH at both Reynolds numbers, then "
      "Riemann SPH and ISPH at Re = 100, both with the Lennard-Jones wall guard of Monaghan (1994) (walls.guard, "
      "zero unless a fluid particle comes within 0.75 dp of a wall particle).";
  rep.formulation = "Given per Reynolds number below (from the resolved case settings).";
  const std::vector<Formulation> fms = pressure_formulations(ctx);
  if (ctx.runs(fms[0].key)) {
    run_re(ctx, rep, 100, fms[0]);
    run_re(ctx, rep, 1000, fms[0]);
  }
  for (std::size_t k = 1; k < fms.size(); ++k)  // the other formulations at Re = 100
    if (ctx.runs(fms[k].key)) run_re(ctx, rep, 100, fms[k]);
}

[[maybe_unused]] const bool registered = register_case({"cavity", "Lid-driven cavity, Re = 100 and 1000", 60, &run});

}  // namespace
}  // namespace seiche::validation
