// Conservation checks (issue item 7): the elliptical drop of Monaghan (1994) and still water.
// Drift of mass, linear momentum, angular momentum (drop) and total energy E = kinetic + potential
// + internal (elastic, of the Tait state equation; validation/conservation.hpp) over the run,
// at three resolutions; and, for the drop, its semi-axes and central pressure against the ODE
// solution (analytical_solutions.md section 5). Reported; the sanity checks bound the drifts that
// the scheme conserves exactly (mass; momentum of the free drop).
#include <fmt/format.h>

#include <cmath>

#include "seiche/io/probes.hpp"
#include "seiche/validation/analytical.hpp"
#include "seiche/validation/case_registry.hpp"
#include "seiche/validation/case_setup.hpp"
#include "seiche/validation/conservation.hpp"

namespace seiche::validation {
namespace {

constexpr double R = 1, A0 = 100;

struct Drift {
  Level level;
  double mass = 0, momentum = 0, angular = 0, energy = 0;  // relative drifts (scales in the text)
  double b = 0, b_exact = 0, a = 0, a_exact = 0, p0 = 0, p0_exact = 0;  // drop only
  std::vector<double> t, e_rel, b_series, b_exact_series;
  std::string formulation;
};

Drift run_drop(const Context& ctx, int n) {
  const CaseSpec spec = load_case(ctx.case_file("elliptical_drop_2d.toml"), {{"sph.dp", R / n}});
  Stopwatch sw;
  Simulation<2> sim(spec, run_options(ctx));
  auto& ps = sim.particles();
  const TaitEOS eos = spec.wcsph_settings<2>().materials[0].eos();
  const double p00 = spec.rho0 * A0 * A0 * R * R / 2;  // p0(0) = rho A0^2 R^2 / 2
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double x = ps.pos[i][0], y = ps.pos[i][1];
    ps.vel[i] = Vec<2>{{static_cast<real>(-A0 * x), static_cast<real>(A0 * y)}};
    ps.rho[i] = eos.density(static_cast<real>(p00 * std::max(0.0, 1 - (x * x + y * y) / (R * R)) + spec.p_background));
  }
  sim.initial_state_changed();
  Drift d;
  d.formulation = formulation_text(spec);
  d.level = level_of("R", n, spec.dp, ps.size());
  const FluidTotals<2> t0 = fluid_totals<2>(ps, spec);
  const double M = t0.mass, E0 = t0.total();
  auto semi_axes = [&](double& a, double& b) {
    a = b = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      a = std::max(a, std::fabs(double(ps.pos[i][0])));
      b = std::max(b, std::fabs(double(ps.pos[i][1])));
    }
    a += 0.5 * spec.dp;
    b += 0.5 * spec.dp;
  };
  const double dt_s = spec.end_time / 76;
  for (int k = 0; k <= 76; ++k) {
    if (k > 0) d.level.steps += advance_to(sim, k * dt_s);
    const FluidTotals<2> tt = fluid_totals<2>(ps, spec);
    double a, b;
    semi_axes(a, b);
    d.t.push_back(sim.state().time);
    d.e_rel.push_back(tt.total() / E0 - 1);
    d.b_series.push_back(b);
    d.b_exact_series.push_back(elliptical_drop(R, A0, sim.state().time).b);
  }
  const FluidTotals<2> t1 = fluid_totals<2>(ps, spec);
  d.mass = t1.mass / M - 1;
  d.momentum = std::hypot(t1.momentum[0], t1.momentum[1]) / (M * A0 * R);
  d.angular = t1.angular / (M * A0 * R * R);
  d.energy = t1.total() / E0 - 1;
  const EllipticalDropState ex = elliptical_drop(R, A0, sim.state().time);
  semi_axes(d.a, d.b);
  d.a_exact = ex.a;
  d.b_exact = ex.b;
  d.p0_exact = ex.central_pressure(spec.rho0);
  with_kernel<2>(spec.kernel, static_cast<real>(spec.h), [&](const auto& kern) {
    d.p0 = probe_pressure(sim.cells(), ps, kern, Vec<2>::zero()) - spec.p_background;
  });
  // Velocity field against u = -A x, v = A y, relative to A b (the largest speed of the exact field).
  NormAccumulator acc;
  for (std::size_t i = 0; i < ps.size(); ++i)
    acc.add(std::hypot(ps.vel[i][0] + ex.A * ps.pos[i][0], ps.vel[i][1] - ex.A * ps.pos[i][1]));
  d.level.err = acc.result(ex.A * ex.b);
  d.level.wall_seconds = sw.seconds();
  return d;
}

Drift run_still(const Context& ctx, int n) {
  const double H = 0.5, g = 9.81;
  const CaseSpec spec = load_case(ctx.case_file("hydrostatic_tank_2d.toml"), {{"sph.dp", H / n}});
  Stopwatch sw;
  Simulation<2> sim(spec, run_options(ctx));
  auto& ps = sim.particles();
  Drift d;
  d.formulation = formulation_text(spec);
  d.level = level_of("H", n, spec.dp, ps.size());
  const FluidTotals<2> t0 = fluid_totals<2>(ps, spec);
  const double M = t0.mass, E0 = t0.total(), Escale = M * g * H;  // energy drift relative to M g H
  const double dt_s = spec.end_time / 150;
  for (int k = 0; k <= 150; ++k) {
    if (k > 0) d.level.steps += advance_to(sim, k * dt_s);
    d.t.push_back(sim.state().time);
    d.e_rel.push_back((fluid_totals<2>(ps, spec).total() - E0) / Escale);
  }
  const FluidTotals<2> t1 = fluid_totals<2>(ps, spec);
  d.mass = t1.mass / M - 1;
  d.momentum = std::hypot(t1.momentum[0], t1.momentum[1]) / (M * std::sqrt(g * H));
  d.energy = (t1.total() - E0) / Escale;
  d.level.wall_seconds = sw.seconds();
  return d;
}

void run(const Context& ctx, CaseReport& rep) {
  rep.setup =
      "(a) Elliptical drop (Monaghan 1994): a circle R = 1 m, rho = 1 kg/m^3, no gravity, no walls, starting with "
      "u = A0 (-x, y), A0 = 100 1/s, and the pressure p0 (1 - r^2/R^2), p0 = rho A0^2 R^2/2, run to t = 0.0076 s; "
      "reference: the ODEs of analytical_solutions.md section 5, integrated by RK4 (dt = 1e-7 s). R/dp = 20, 40, 80. "
      "(b) Still water: the 2-D hydrostatic tank (1 m wide, H = 0.5 m, Adami walls) for 1.5 s; H/dp = 10, 20, 40. "
      "Total energy E = kinetic + potential + internal, the internal energy of the Tait state equation "
      "e(rho) = int p/rho^2 drho (conserved by the inviscid equations; artificial viscosity and density diffusion "
      "dissipate it).";
  const std::vector<int> nd = ctx.quick ? std::vector<int>{20, 40} : std::vector<int>{20, 40, 80};
  const std::vector<int> nw = ctx.quick ? std::vector<int>{10, 20} : std::vector<int>{10, 20, 40};
  std::vector<Drift> drop, still;
  for (int n : nd) {
    ctx.note(rep.name, fmt::format("elliptical drop: R/dp = {} ...", n));
    drop.push_back(run_drop(ctx, n));
  }
  for (int n : nw) {
    ctx.note(rep.name, fmt::format("still water: H/dp = {} ...", n));
    still.push_back(run_still(ctx, n));
  }
  rep.formulation = "Drop: " + drop.back().formulation + " Still water: " + still.back().formulation;

  std::vector<Level> lv;
  std::vector<std::vector<std::string>> rows;
  for (const auto& d : drop) {
    lv.push_back(d.level);
    rows.push_back({d.level.label, fmt_num(d.b, 5), fmt_pct((d.b - d.b_exact) / d.b_exact), fmt_num(d.a, 5),
                    fmt_pct((d.a - d.a_exact) / d.a_exact), fmt_num(d.p0, 5), fmt_pct((d.p0 - d.p0_exact) / d.p0_exact)});
  }
  rep.text("### Elliptical drop\n");
  rep.convergence_table("the velocity field against u = -A x, v = A y at the end, relative to A b", lv, 2.0);
  rep.text(fmt::format("Semi-axes (largest |y| and |x| of a particle plus dp/2) and central pressure at t = {:.4g} s; "
                       "exact b = {:.5g} m, a = {:.5g} m, p0 = {:.5g} Pa:\n\n",
                       drop.back().t.back(), drop.back().b_exact, drop.back().a_exact, drop.back().p0_exact) +
           md_table({"resolution", "b (m)", "error", "a (m)", "error", "p0 (Pa)", "error"}, rows));
  if (drop.size() >= 3) {
    std::vector<double> b;
    for (const auto& d : drop) b.push_back(d.b);
    rep.gci_table({"semi-major axis b at the end (m)"}, {b}, 2.0);
  }
  rows.clear();
  for (const auto& d : drop)
    rows.push_back({d.level.label, fmt::format("{:.2e}", d.mass), fmt::format("{:.2e}", d.momentum),
                    fmt::format("{:.2e}", d.angular), fmt_pct(d.energy)});
  rep.text("Drift over the run (drop): mass m/m0 - 1; linear momentum |P|/(M A0 R); angular momentum L/(M A0 R^2); "
           "total energy E/E0 - 1:\n\n" +
           md_table({"resolution", "mass", "momentum", "angular momentum", "energy"}, rows));
  rows.clear();
  for (const auto& d : still)
    rows.push_back({d.level.label, fmt::format("{:.2e}", d.mass), fmt::format("{:.2e}", d.momentum), fmt_pct(d.energy)});
  rep.text("### Still water\n\nDrift over the run: mass m/m0 - 1; momentum of the fluid |P|/(M sqrt(g H)) (walls exert "
           "forces, so it is not conserved, but it should stay near zero); total energy (E - E0)/(M g H):\n\n" +
           md_table({"resolution", "mass", "momentum", "energy"}, rows));

  const auto dir = ctx.output_dir(rep.name);
  FigureSpec fb, fe;
  fb.file = "elliptical_drop_semi_axis.png";
  fb.title = "Elliptical drop: semi-major axis";
  fb.xlabel = "t (s)";
  fb.ylabel = "b (m)";
  fb.caption = "Semi-major axis of the drop against time at each resolution and the ODE solution.";
  fe.file = "conservation_energy.png";
  fe.title = "Energy drift";
  fe.xlabel = "t / t_end";
  fe.ylabel = "energy drift";
  fe.caption = "Total-energy drift: drop (E/E0 - 1) and still water ((E - E0)/(M g H)) against time scaled by each run's end.";
  for (const auto& d : drop) {
    const auto f = dir / fmt::format("drop_{}.csv", static_cast<int>(std::lround(R / d.level.dp)));
    std::vector<double> ts;
    for (double t : d.t) ts.push_back(t / d.t.back());
    write_csv(f.string(), {"t", "t_scaled", "b", "b_exact", "energy_drift"}, {d.t, ts, d.b_series, d.b_exact_series, d.e_rel},
              {"Elliptical drop, " + d.level.label});
    fb.series.push_back({ctx.relative(f), "t", "b", "Seiche, " + d.level.label, "-"});
    if (&d == &drop.back()) fb.series.push_back({ctx.relative(f), "t", "b_exact", "ODE (Monaghan 1994)", "k--"});
    fe.series.push_back({ctx.relative(f), "t_scaled", "energy_drift", "drop, " + d.level.label, "-"});
  }
  for (const auto& d : still) {
    const auto f = dir / fmt::format("still_{}.csv", static_cast<int>(std::lround(0.5 / d.level.dp)));
    std::vector<double> ts;
    for (double t : d.t) ts.push_back(t / d.t.back());
    write_csv(f.string(), {"t", "t_scaled", "energy_drift"}, {d.t, ts, d.e_rel}, {"Still water, " + d.level.label});
    fe.series.push_back({ctx.relative(f), "t_scaled", "energy_drift", "still water, " + d.level.label, "--"});
  }
  rep.figure(fb);
  rep.figure(fe);

  double mass = 0, mom = 0, smass = 0;
  bool finite = true;
  for (const auto& d : drop) {
    mass = std::max(mass, std::fabs(d.mass));
    mom = std::max(mom, d.momentum);
    finite = finite && std::isfinite(d.energy) && std::isfinite(d.b);
  }
  for (const auto& d : still) {
    smass = std::max(smass, std::fabs(d.mass));
    finite = finite && std::isfinite(d.energy);
  }
  rep.sanity("drop: mass drift, every level", "< 1e-6", fmt::format("{:.1e}", mass), mass < 1e-6);
  rep.sanity("drop: linear momentum |P|/(M A0 R), every level", "< 1e-3", fmt::format("{:.1e}", mom), mom < 1e-3);
  rep.sanity("still water: mass drift, every level", "< 1e-6", fmt::format("{:.1e}", smass), smass < 1e-6);
  rep.sanity("drifts and semi-axes finite", "yes", finite ? "yes" : "no", finite);
  rep.sanity("drop: velocity L2 falls from " + drop[0].level.label + " to " + drop[1].level.label, "e2 < e1",
             fmt::format("{} -> {}", fmt_pct(drop[0].level.err.l2), fmt_pct(drop[1].level.err.l2)),
             drop[1].level.err.l2 < drop[0].level.err.l2);
  const double eb = std::fabs(drop.back().b - drop.back().b_exact) / drop.back().b_exact;
  rep.sanity("drop: semi-major axis at the end within 10 % of the ODE", "< 10 %", fmt_pct(eb), eb < 0.10);
}

[[maybe_unused]] const bool registered = register_case({"conservation", "Conservation: elliptical drop and still water", 80, &run});

}  // namespace
}  // namespace seiche::validation
