// 2-D Taylor-Green vortex, Re = 100, doubly periodic (analytical_solutions.md section 3):
// kinetic-energy decay and the velocity field against the analytical solution, L/dp = 25, 50,
// 100 (ratio 2). Issue thresholds (finest level): decay rate of the kinetic energy within 2% of
// the analytical 2b = -4 nu k^2, and L2 velocity error < 2% at t = 1 (relative to the analytical
// maximum speed U e^{b}). Each pressure formulation (WCSPH as the case file sets it, with Lind
// shifting; Riemann SPH; ISPH) with the same tables and checks.
#include <fmt/format.h>

#include <cmath>

#include "seiche/validation/analytical.hpp"
#include "seiche/validation/case_registry.hpp"
#include "seiche/validation/case_setup.hpp"

namespace seiche::validation {
namespace {

constexpr const char* kFile = "taylor_green_2d.toml";

struct TgLevel {
  Level level;
  double decay_rate = 0;        // least-squares slope of ln E(t) over the samples in [0, t_end]
  double decay_rate_umax = 0;   // the same for ln max|u|
  double p_l2 = 0;              // pressure L2 error at t_end relative to rho U^2 e^{2bt} / 2 (max of the exact p - mean)
  double initial_error = 0;     // largest |u - u_exact| at t = 0 relative to U: the case file's initial field
  std::vector<double> t, E, umax;
  // Particle field at t_end (for the finest level's figure).
  std::vector<double> x, y, speed_err, p;
};

double slope(const std::vector<double>& t, const std::vector<double>& f) {
  double st = 0, sf = 0, stt = 0, stf = 0;
  const double n = double(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sf += f[i];
    stt += t[i] * t[i];
    stf += t[i] * f[i];
  }
  return (n * stf - st * sf) / (n * stt - st * st);
}

TgLevel run_level(const Context& ctx, int n, const TaylorGreen& tg, bool keep_field,
                  const std::vector<Override>& extra = {}, std::string* formulation = nullptr) {
  std::vector<Override> ov = {{"sph.dp", tg.L / n}};
  ov.insert(ov.end(), extra.begin(), extra.end());
  const CaseSpec spec = load_case(ctx.case_file(kFile), ov);
  if (formulation) *formulation = formulation_text(spec);
  Stopwatch sw;
  Simulation<2> sim(spec, run_options(ctx));
  // The initial velocity and pressure are the case file's (its fluid block's expressions).
  const auto& ps = sim.particles();
  TgLevel r;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto u = tg.velocity(ps.pos[i][0], ps.pos[i][1], 0);
    r.initial_error = std::max(r.initial_error, std::hypot(ps.vel[i][0] - u[0], ps.vel[i][1] - u[1]) / tg.U);
  }
  r.level = level_of("L", n, spec.dp, ps.size());
  const double t_end = spec.end_time, dt_sample = 0.01;
  auto sample = [&] {
    double e = 0, um = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      e += 0.5 * ps.mass[i] * double(norm2(ps.vel[i]));
      um = std::max(um, double(norm(ps.vel[i])));
    }
    r.t.push_back(sim.state().time);
    r.E.push_back(e);
    r.umax.push_back(um);
  };
  sample();
  for (int k = 1; k * dt_sample <= t_end + 1e-12; ++k) {
    r.level.steps += advance_to(sim, k * dt_sample);
    sample();
  }
  const double t = sim.state().time;
  NormAccumulator acc, pacc;
  const double scale = tg.U * std::exp(tg.decay_rate() * t);
  // The pressure is compared up to a constant: subtract each field's mean.
  double pmean = 0, pref_mean = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    pmean += ps.p[i];
    pref_mean += tg.pressure(ps.pos[i][0], ps.pos[i][1], t);
  }
  pmean /= double(ps.size());
  pref_mean /= double(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto u = tg.velocity(ps.pos[i][0], ps.pos[i][1], t);
    const double e = std::hypot(ps.vel[i][0] - u[0], ps.vel[i][1] - u[1]);
    acc.add(e);
    const double pe = (ps.p[i] - pmean) - (tg.pressure(ps.pos[i][0], ps.pos[i][1], t) - pref_mean);
    pacc.add(pe);
    if (keep_field) {
      r.x.push_back(ps.pos[i][0]);
      r.y.push_back(ps.pos[i][1]);
      r.speed_err.push_back(e / scale);
      r.p.push_back((ps.p[i] - pmean) / (0.5 * tg.rho * scale * scale));
    }
  }
  r.level.err = acc.result(scale);
  r.p_l2 = pacc.result(0.5 * tg.rho * scale * scale).l2;
  std::vector<double> lnE, lnU;
  for (std::size_t i = 0; i < r.E.size(); ++i) {
    lnE.push_back(std::log(r.E[i]));
    lnU.push_back(std::log(r.umax[i]));
  }
  r.decay_rate = slope(r.t, lnE);
  r.decay_rate_umax = slope(r.t, lnU);
  r.level.wall_seconds = sw.seconds();
  return r;
}

void run_formulation(const Context& ctx, CaseReport& rep, const TaylorGreen& tg, const Formulation& fm) {
  const double rate = 2 * tg.decay_rate();
  const std::string who = fm.primary() ? "" : fm.name + ": ";    // check names
  const std::string sfx = fm.primary() ? "" : "_" + fm.key;      // file names
  const std::vector<int> ns = ctx.quick ? std::vector<int>{25, 50} : std::vector<int>{25, 50, 100};
  std::vector<TgLevel> res;
  std::vector<Level> levels;
  std::string formulation;
  for (std::size_t k = 0; k < ns.size(); ++k) {
    ctx.note(rep.name, fmt::format("{}L/dp = {} ...", who, ns[k]));
    res.push_back(run_level(ctx, ns[k], tg, k + 1 == ns.size(), case_overrides(ctx, kFile, fm), &formulation));
    levels.push_back(res.back().level);
    ctx.note(rep.name, fmt::format("{}L/dp = {}: decay rate {:.5g} (exact {:.5g}), L2 velocity error {:.3g} %, {:.1f} s",
                                   who, ns[k], res.back().decay_rate, rate, 100 * res.back().level.err.l2,
                                   res.back().level.wall_seconds));
  }
  const double r = 2.0;
  rep.text(fmt::format("### {}\n\nFormulation: {}{}\n", fm.name, formulation,
                       fm.key == "riemann" ? " The limiter's dissipation is off here (sph.riemann_eta = 0): with the "
                                             "default eta = 3 the kinetic energy decays too fast (the table 'What else "
                                             "was tried', in a full run)."
                                           : ""));
  if (fm.primary()) rep.formulation = formulation + " c0 = 10 U.";
  rep.convergence_table("the velocity at t = 1 s (relative to the analytical maximum speed U e^{b t})", levels, r);
  std::vector<std::vector<std::string>> rows;
  for (const auto& x : res)
    rows.push_back({x.level.label, fmt_num(x.decay_rate, 5), fmt_pct((x.decay_rate - rate) / std::fabs(rate)),
                    fmt_num(x.decay_rate_umax, 5), fmt_pct((x.decay_rate_umax - rate / 2) / std::fabs(rate / 2)),
                    fmt_pct(x.p_l2)});
  rep.text(fmt::format("Decay rates: least-squares slopes of ln E(t) and ln max|u|(t) over t = 0 to 1 s (101 samples); "
                       "analytical {:.5g} and {:.5g} 1/s. Pressure: L2 error at t = 1 s of p minus its mean, relative "
                       "to rho U^2 e^(2bt)/2.\n\n",
                       rate, rate / 2) +
           md_table({"resolution", "d ln E/dt", "error", "d ln max|u|/dt", "error", "pressure L2"}, rows));
  {
    std::vector<double> v, w;
    for (const auto& x : res) {
      v.push_back(x.decay_rate);
      w.push_back(x.level.err.l2);
    }
    rep.gci_table({"kinetic-energy decay rate d ln E/dt (1/s)", "L2 velocity error at t = 1 s (relative)"}, {v, w}, r);
  }

  // What was tried (full runs): kernels, density diffusion and background pressure at L/dp = 25.
  if (!ctx.quick && fm.primary()) {
    struct Variant {
      const char* kernel;
      double h_over_dp;
      const char* diffusion;
      double p_b;
    };
    const double B = 1.0 * 10.0 * 10.0 / 7.0;  // rho0 c0^2 / gamma of the case
    const Variant variants[] = {{"wendland_c2", 1.5, "none", 0},     {"wendland_c2", 1.5, "none", B},
                                {"wendland_c2", 1.5, "antuono", 0},  {"wendland_c4", 2.0, "none", 0},
                                {"wendland_c4", 2.0, "none", B},     {"quintic_spline", 1.0, "none", 0},
                                {"quintic_spline", 1.0, "antuono", 0}, {"wendland_c4", 2.0, "antuono", 0}};
    std::vector<std::vector<std::string>> vr;
    for (const auto& v : variants) {
      ctx.note(rep.name, fmt::format("variant {} h = {} dp, diffusion {}, p_b = {:.4g}", v.kernel, v.h_over_dp, v.diffusion, v.p_b));
      const TgLevel a = run_level(ctx, 25, tg, false,
                                  {{"sph.kernel", std::string(v.kernel)}, {"sph.h_over_dp", v.h_over_dp},
                                   {"sph.density_diffusion", std::string(v.diffusion)}, {"fluid.background_pressure", v.p_b},
                                   {"shifting.model", std::string("none")}, {"shifting.coefficient", Unset{}}});
      vr.push_back({v.kernel, fmt_num(v.h_over_dp, 3), v.diffusion, fmt_num(v.p_b, 4), fmt_num(a.decay_rate, 4),
                    fmt_pct((a.decay_rate - rate) / std::fabs(rate)), fmt_pct(a.level.err.l2)});
    }
    rep.text("Without particle shifting, the formulations tried at L/dp = 25 (the case file uses the last, the best of "
             "these, with Lind shifting):\n\n" +
             md_table({"kernel", "h/dp", "density diffusion", "p_b (Pa)", "d ln E/dt", "error", "L2 velocity, t = 1 s"}, vr));
  }

  // What was tried with WCSPH about its finest level's decay rate (full runs): the shifting
  // coefficient, the sound speed, the density diffusion and the time step, each changed alone.
  if (!ctx.quick && fm.primary()) {
    struct Variant {
      std::string what;
      int n;
      std::vector<Override> overrides;
    };
    const std::vector<Variant> variants = {
        {"shifting.coefficient = 4", 50, {{"shifting.coefficient", 4.0}}},
        {"shifting.coefficient = 4", 100, {{"shifting.coefficient", 4.0}}},
        {"shifting.coefficient = 3", 50, {{"shifting.coefficient", 3.0}}},
        {"shifting.coefficient = 3", 100, {{"shifting.coefficient", 3.0}}},
        {"fluid.sound_speed = 20 (20 U)", 25, {{"fluid.sound_speed", 20.0}}},
        {"fluid.sound_speed = 20 (20 U)", 50, {{"fluid.sound_speed", 20.0}}},
        {"fluid.sound_speed = 20 (20 U)", 100, {{"fluid.sound_speed", 20.0}}},
        {"sph.delta = 0.05", 100, {{"sph.delta", 0.05}}},
        {"time.cfl = 0.1", 100, {{"time.cfl", 0.1}}},
        {"fluid.viscosity_correction = none (Morris's operator as published)", 25, {{"fluid.viscosity_correction", std::string("none")}}},
        {"fluid.viscosity_correction = none (Morris's operator as published)", 50, {{"fluid.viscosity_correction", std::string("none")}}},
        {"fluid.viscosity_correction = none (Morris's operator as published)", 100, {{"fluid.viscosity_correction", std::string("none")}}}};
    std::vector<std::vector<std::string>> vr;
    for (const auto& v : variants) {
      ctx.note(rep.name, fmt::format("variant at L/dp = {}: {} ...", v.n, v.what));
      const TgLevel a = run_level(ctx, v.n, tg, false, v.overrides);
      vr.push_back({v.what, a.level.label, fmt_num(a.decay_rate, 5), fmt_pct((a.decay_rate - rate) / std::fabs(rate)),
                    fmt_pct(a.level.err.l2), fmt_secs(a.level.wall_seconds)});
    }
    rep.text("What else was tried with WCSPH, each change alone on the case file (with shifting):\n\n" +
             md_table({"variant", "resolution", "d ln E/dt", "error", "L2 velocity, t = 1 s", "wall time"}, vr));
  }

  // What was tried for the other formulations (full runs), at L/dp = 50.
  if (!ctx.quick && !fm.primary()) {
    struct Variant {
      std::string what;
      std::vector<Override> overrides;
    };
    std::vector<Variant> variants;
    const Variant published = {"fluid.viscosity_correction = none (Morris's operator as published)",
                               {{"fluid.viscosity_correction", std::string("none")}}};
    if (fm.key == "riemann") variants = {{"the default limiter, sph.riemann_eta = 3", {{"sph.riemann_eta", 3.0}}}, published};
    if (fm.key == "isph")
      variants = {{"time.cfl = 0.1", {{"time.cfl", 0.1}}}, {"time.cfl = 0.2", {{"time.cfl", 0.2}}},
                  {"no shifting", {{"shifting.model", std::string("none")}, {"shifting.coefficient", Unset{}}}}, published};
    std::vector<std::vector<std::string>> vr;
    for (const auto& v : variants) {
      ctx.note(rep.name, fmt::format("{}variant at L/dp = 50: {} ...", who, v.what));
      std::vector<Override> ov = case_overrides(ctx, kFile, fm);
      ov.insert(ov.end(), v.overrides.begin(), v.overrides.end());
      try {
        const TgLevel a = run_level(ctx, 50, tg, false, ov);
        vr.push_back({v.what, fmt_num(a.decay_rate, 5), fmt_pct((a.decay_rate - rate) / std::fabs(rate)),
                      fmt_pct(a.level.err.l2), fmt_secs(a.level.wall_seconds)});
      } catch (const std::exception& e) {
        vr.push_back({v.what, "stopped", "", e.what(), ""});
      }
    }
    if (!vr.empty())
      rep.text(fmt::format("What else was tried with {} at L/dp = 50:\n\n", fm.name) +
               md_table({"variant", "d ln E/dt", "error", "L2 velocity, t = 1 s", "wall time"}, vr));
  }
  const auto dir = ctx.output_dir(rep.name);
  FigureSpec fe;
  fe.file = "taylor_green_energy" + sfx + ".png";
  fe.title = "Taylor-Green vortex, Re = 100, " + fm.name + ": kinetic energy";
  fe.xlabel = "t (s)";
  fe.ylabel = "E(t) / E(0)";
  fe.logy = true;
  fe.caption = "Kinetic energy against time at each resolution and the analytical decay exp(2bt).";
  for (const auto& x : res) {
    std::vector<double> e, ex;
    for (std::size_t i = 0; i < x.t.size(); ++i) {
      e.push_back(x.E[i] / x.E[0]);
      ex.push_back(std::exp(rate * x.t[i]));
    }
    const auto f = dir / fmt::format("energy{}_{}.csv", sfx, static_cast<int>(std::lround(tg.L / x.level.dp)));
    write_csv(f.string(), {"t", "E_over_E0", "exact", "max_speed"}, {x.t, e, ex, x.umax},
              {"Taylor-Green vortex, " + x.level.label + ": kinetic energy / E(0) and max |u| (m/s)"});
    fe.series.push_back({ctx.relative(f), "t", "E_over_E0", "SPH, " + x.level.label, "-"});
    if (&x == &res.back()) fe.series.push_back({ctx.relative(f), "t", "exact", "analytical", "k--"});
  }
  rep.figure(fe);
  const TgLevel& fine = res.back();
  const auto ff = dir / ("field_t1" + sfx + ".csv");
  write_csv(ff.string(), {"x", "y", "velocity_error", "pressure"}, {fine.x, fine.y, fine.speed_err, fine.p},
            {"Taylor-Green vortex, " + fine.level.label + ", t = 1 s: |u - u_exact| / (U e^{bt}) and (p - mean p) / (rho U^2 e^{2bt} / 2)"});
  FigureSpec fp;
  fp.file = "taylor_green_pressure" + sfx + ".png";
  fp.kind = "scatter";
  fp.csv = ctx.relative(ff);
  fp.x = "x";
  fp.y = "y";
  fp.c = "pressure";
  fp.clabel = "(p - mean) / (rho U(t)^2 / 2)";
  fp.cmap = "RdBu_r";
  fp.equal_aspect = true;
  fp.marker_size = 3;
  fp.title = "Taylor-Green, " + fm.name + ", " + fine.level.label + ", t = 1 s: pressure (noise included)";
  fp.xlabel = "x (m)";
  fp.ylabel = "y (m)";
  fp.caption = "Particle pressure at t = 1 s (exact: -(cos 2kx + cos 2ky)/2 in these units), particles at their positions.";
  rep.figure(fp);
  FigureSpec fv = fp;
  fv.file = "taylor_green_velocity_error" + sfx + ".png";
  fv.c = "velocity_error";
  fv.clabel = "|u - u_exact| / U(t)";
  fv.cmap = "viridis";
  fv.title = "Taylor-Green, " + fm.name + ", " + fine.level.label + ", t = 1 s: velocity error";
  fv.caption = "Velocity error of each particle at t = 1 s, relative to the analytical maximum speed.";
  rep.figure(fv);

  const double rate_err = std::fabs(fine.decay_rate - rate) / std::fabs(rate);
  const std::string tried = ctx.quick ? "" : fm.primary() ? "tried: the kernels, density diffusion and background pressures "
                                                           "of the table 'Formulations tried' without shifting; the "
                                                           "shifting coefficient, sound speed, density diffusion and "
                                                           "time step of the table 'What else was tried'"
                                                         : "tried: resolution (the table above)";
  rep.threshold(who + "kinetic-energy decay rate, " + fine.level.label, "within 2 % of 2b", fmt_pct_vs((fine.decay_rate - rate) / std::fabs(rate), 0.02),
                rate_err < 0.02, rate_err < 0.02 ? "" : tried);
  rep.threshold(who + "L2 velocity error at t = 1 s, " + fine.level.label, "< 2 % of U e^{b}", fmt_pct_vs(fine.level.err.l2, 0.02),
                fine.level.err.l2 < 0.02, fine.level.err.l2 < 0.02 ? "" : tried);
  double initial = 0;
  for (const auto& x : res) initial = std::max(initial, x.initial_error);
  rep.sanity(who + "the case file's initial velocity is the analytical one at t = 0, every level", "max |u - u_exact| < 1e-5 U",
             fmt_num(initial, 3), initial < 1e-5);
  bool finite = true;
  for (const auto& x : res) finite = finite && std::isfinite(x.level.err.l2) && std::isfinite(x.decay_rate);
  rep.sanity(who + "errors and decay rates finite at every level", "finite", finite ? "yes" : "no", finite);
  const bool decays = fine.E.back() < fine.E.front();
  rep.sanity(who + "kinetic energy decays", "E(1) < E(0)", fmt::format("E(1)/E(0) = {}", fmt_num(fine.E.back() / fine.E.front(), 4)), decays);
}

void run(const Context& ctx, CaseReport& rep) {
  TaylorGreen tg;
  tg.L = 1;
  tg.U = 1;
  tg.nu = 0.01;
  tg.rho = 1;
  rep.setup = fmt::format(
      "Doubly periodic square L = 1 m, U = 1 m/s, nu = 0.01 m^2/s (Re = 100), rho = 1 kg/m^3; particles on a "
      "lattice with the analytical velocity and pressure (density from the state equation; the case file's velocity and "
      "pressure expressions) at t = 0, run to t = 1 s. "
      "Analytical kinetic-energy decay rate 2b = -4 nu k^2 = {:.5g} 1/s. Case file "
      "`validation/cases/taylor_green_2d.toml`; resolutions L/dp = 25, 50, 100. Each pressure formulation in turn: "
      "WCSPH as the case file sets it, then Riemann SPH and ISPH (the case with the keys each needs changed; the "
      "shifting of the case file kept).",
      2 * tg.decay_rate());
  // Riemann SPH without the limiter's dissipation: validation/formulations/riemann/taylor_green_2d.toml.
  for (const Formulation& fm : pressure_formulations(ctx)) {
    if (!ctx.runs(fm.key)) continue;
    run_formulation(ctx, rep, tg, fm);
  }
}

[[maybe_unused]] const bool registered = register_case({"taylor_green", "2-D Taylor-Green vortex, Re = 100", 20, &run});

}  // namespace
}  // namespace seiche::validation
