// Pressure noise and cost of the formulations (issue 5): WCSPH, Riemann SPH and ISPH on the
// still-water tank and the Lobovsky dam break. The noise of a probe's series p_i (sampled at a
// fixed interval longer than any formulation's time step, so that every sample is a new step)
// is the standard deviation of p_i about its centred 20-sample moving mean, relative to
// rho0 g H: on the tank the floor probe over the second half of the run, on the dam break
// sensor 1 over the plateau t* = 6.5 to 7.15. Also the wall time per simulated second of the
// dam break, and its pressure field side by side. Issue: ISPH and Riemann SPH must show less
// noise than plain WCSPH.
#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "seiche/io/probes.hpp"
#include "seiche/validation/case_registry.hpp"
#include "seiche/validation/case_setup.hpp"

namespace seiche::validation {
namespace {

constexpr double g = 9.81;
constexpr int window = 20;

// sqrt(mean (p_i - m_i)^2), m_i the mean of the 20 samples centred on i (where it fits).
double noise_about_moving_mean(const std::vector<double>& p) {
  const int n = static_cast<int>(p.size()), half = window / 2;
  double s2 = 0;
  int count = 0;
  for (int i = half; i + window - half <= n; ++i) {
    double m = 0;
    for (int j = i - half; j < i - half + window; ++j) m += p[j];
    m /= window;
    s2 += (p[i] - m) * (p[i] - m);
    ++count;
  }
  return count > 0 ? std::sqrt(s2 / count) : std::numeric_limits<double>::quiet_NaN();
}

struct ProbeRun {
  std::vector<double> t, p;  // the probe series (t in s, p in rho0 g H)
  std::size_t steps = 0, particles = 0;
  double wall_seconds = 0, simulated = 0;
  std::string formulation, error;  // error: why the run stopped, if it did
  std::vector<double> snap_x, snap_y, snap_p;  // fluid pressure field at t_snap (p in rho0 g H)
};

// Runs `file` with the overrides, sampling probe 0 of the case every dt_sample; keeps the
// pressure field at t_snap (when > 0).
ProbeRun run_probe(const Context& ctx, const std::string& file, std::vector<Override> ov, double H, double dt_sample,
                   double t_snap) {
  const CaseSpec spec = load_case(ctx.case_file(file), ov);
  ProbeRun r;
  r.formulation = formulation_text(spec);
  Stopwatch sw;
  Simulation<2> sim(spec, run_options(ctx));
  r.particles = sim.particles().size();
  const double rho_g_H = spec.rho0 * g * H;
  const auto& q = spec.pressure_probes.at(0).position;
  const Vec<2> at{{real(q[0]), real(q[1])}};
  double next = dt_sample;
  bool snapped = !(t_snap > 0);
  try {
    while (sim.state().time < spec.end_time) {
      sim.step();
      ++r.steps;
      const double t = sim.state().time;
      if (t >= next) {
        const auto& ps = sim.particles();
        with_kernel<2>(spec.kernel, static_cast<real>(spec.h), [&](const auto& kern) {
          r.t.push_back(t);
          r.p.push_back(probe_pressure(sim.cells(), ps, kern, at) / rho_g_H);
        });
        while (next <= t) next += dt_sample;
      }
      if (!snapped && t >= t_snap) {
        const auto& ps = sim.particles();
        for (std::size_t i = 0; i < ps.size(); ++i) {
          if (!ps.is_fluid(i)) continue;
          r.snap_x.push_back(ps.pos[i][0]);
          r.snap_y.push_back(ps.pos[i][1]);
          r.snap_p.push_back(ps.p[i] / rho_g_H);
        }
        snapped = true;
      }
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.simulated = sim.state().time;
  r.wall_seconds = sw.seconds();
  return r;
}

// The noise of the samples with t in [t0, t1]; NaN when the run did not get to t1 (a run that
// stopped after the window has its noise measured).
double window_noise(const ProbeRun& r, double t0, double t1) {
  if (r.t.empty() || (!r.error.empty() && r.t.back() < t1)) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> p;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= t0 && r.t[i] <= t1) p.push_back(std::isfinite(r.p[i]) ? r.p[i] : 0.0);
  return p.size() >= 2 * window ? noise_about_moving_mean(p) : std::numeric_limits<double>::quiet_NaN();
}

// A table cell: the noise, "stopped" when the run did not cover the window, and a run that
// stopped after it said so (t_unit: the time unit's factor, t* per s or 1).
std::string noise_cell(const ProbeRun& r, double noise, double t_unit) {
  if (!std::isfinite(noise)) return "stopped";
  if (r.error.empty()) return fmt_pct(noise);
  return fmt::format("{} (stopped after the window, at {} = {:.2f})", fmt_pct(noise), t_unit == 1.0 ? "t" : "t*",
                     r.simulated * t_unit);
}

void run(const Context& ctx, CaseReport& rep) {
  const double H_tank = 0.5, H_dam = 0.3, tstar = std::sqrt(g / H_dam);
  const int n_tank = ctx.quick ? 20 : 40, n_dam = ctx.quick ? 30 : 60;
  const double dt_tank = 5e-3, dt_dam = 1e-3;  // sampling: longer than any formulation's step
  rep.setup = fmt::format(
      "(a) The 2-D still-water tank of the hydrostatic case (`validation/cases/hydrostatic_tank_2d.toml`, Adami walls, "
      "H = 0.5 m, H/dp = {}), 1.5 s; its probe 0 on the floor in the middle, sampled every {} ms; noise over t = 0.75 to "
      "1.5 s. (b) The Lobovsky dam break (`validation/cases/dam_break_lobovsky_2d.toml`, H = 0.3 m, H/dp = {}) to t* = 8; "
      "sensor 1, sampled every {} ms; noise over the plateau t* = 6.5 to 7.15. Noise: the standard deviation of the "
      "series about its centred {}-sample moving mean, in per cent of rho0 g H. The sampling interval is longer than "
      "every formulation's time step, so that each sample comes from a new step. Each formulation as the other cases "
      "run it: the case file's WCSPH, Riemann SPH, ISPH (with Lind shifting).",
      n_tank, dt_tank * 1e3, n_dam, dt_dam * 1e3, window);
  rep.formulation = "WCSPH, Riemann SPH and ISPH; each row names its formulation below.";
  struct Row {
    Formulation fm;
    ProbeRun tank, dam;
    double tank_noise = 0, dam_noise = 0;
  };
  std::vector<Row> rows;
  for (const Formulation& fm : pressure_formulations(ctx)) {
    if (!fm.primary() && !ctx.runs(fm.key)) continue;  // WCSPH always: the others are compared with it
    Row r{fm, {}, {}, 0, 0};
    ctx.note(rep.name, fm.name + ": still-water tank ...");
    std::vector<Override> ot = case_overrides(ctx, "hydrostatic_tank_2d.toml", fm);
    ot.push_back({"sph.dp", H_tank / n_tank});
    r.tank = run_probe(ctx, "hydrostatic_tank_2d.toml", ot, H_tank, dt_tank, 0);
    r.tank_noise = window_noise(r.tank, 0.75, 1.5);
    ctx.note(rep.name, fm.name + ": dam break ...");
    std::vector<Override> od = case_overrides(ctx, "dam_break_lobovsky_2d.toml", fm);
    od.push_back({"sph.dp", H_dam / n_dam});
    r.dam = run_probe(ctx, "dam_break_lobovsky_2d.toml", od, H_dam, dt_dam, 6.0 / tstar);
    r.dam_noise = window_noise(r.dam, 6.5 / tstar, 7.15 / tstar);
    ctx.note(rep.name, fmt::format("{}: noise {} (tank), {} (dam break), dam break {} for {:.3g} s{}", fm.name,
                                   fmt_pct(r.tank_noise), fmt_pct(r.dam_noise), fmt_secs(r.dam.wall_seconds), r.dam.simulated,
                                   r.dam.error.empty() ? "" : ": " + r.dam.error));
    rows.push_back(std::move(r));
  }

  std::vector<std::vector<std::string>> t;
  for (const auto& r : rows) {
    const double per_s = r.dam.wall_seconds / std::max(r.dam.simulated, 1e-12);
    t.push_back({fmt::format("H/dp = {} (tank), {} (dam break)", n_tank, n_dam), r.fm.name,
                 noise_cell(r.tank, r.tank_noise, 1.0), noise_cell(r.dam, r.dam_noise, tstar),
                 fmt::format("{} steps, {}", r.dam.steps, fmt_secs(r.dam.wall_seconds)),
                 r.dam.error.empty() ? fmt_secs(per_s)
                                     : fmt::format("{} (stopped at t* = {:.2f})", fmt_secs(per_s), r.dam.simulated * tstar),
                 fmt_num(r.dam.simulated / std::max<double>(double(r.dam.steps), 1.0), 3)});
  }
  rep.text(fmt::format("Noise of the probe pressure about its {}-sample moving mean (per cent of rho0 g H), and the cost of "
                       "the dam break on {} thread(s):\n\n",
                       window, ctx.threads > 0 ? fmt::format("{}", ctx.threads) : std::string("the default")) +
           md_table({"resolution", "formulation", "noise, still tank (floor probe)", "noise, dam-break plateau (sensor 1)",
                     "dam break: steps, wall time", "wall time per simulated second", "mean time step (s)"},
                    t));
  for (const auto& r : rows)
    rep.text(fmt::format("- {}: {}{}\n", r.fm.name, r.dam.formulation,
                         r.dam.error.empty() ? "" : fmt::format(" The dam break stopped at t = {:.4g} s: {}", r.dam.simulated, r.dam.error)));

  const auto dir = ctx.output_dir(rep.name);
  FigureSpec ft, fd;
  ft.file = "noise_tank_probe.png";
  ft.title = fmt::format("Still-water tank, H/dp = {}: floor probe", n_tank);
  ft.xlabel = "t (s)";
  ft.ylabel = "p / (rho0 g H)";
  ft.caption = fmt::format("Floor probe of the still tank, every {} ms, each formulation (noise included).", dt_tank * 1e3);
  fd.file = "noise_dam_break_sensor1.png";
  fd.title = fmt::format("Lobovsky dam break, H/dp = {}: sensor 1", n_dam);
  fd.xlabel = "t* = t sqrt(g/H)";
  fd.ylabel = "p / (rho0 g H)";
  fd.xmin = 2;
  fd.caption = fmt::format("Sensor 1 of the dam break, every {} ms, each formulation (noise included); the noise is "
                           "measured over t* = 6.5 to 7.15.",
                           dt_dam * 1e3);
  for (const auto& r : rows) {
    const auto tf = dir / ("tank_" + r.fm.key + ".csv");
    write_csv(tf.string(), {"t", "p"}, {r.tank.t, r.tank.p}, {r.fm.name + ": still tank, floor probe, p / (rho0 g H)"});
    ft.series.push_back({ctx.relative(tf), "t", "p", r.fm.name, "-"});
    std::vector<double> ts;
    for (double x : r.dam.t) ts.push_back(x * tstar);
    const auto df = dir / ("dam_break_" + r.fm.key + ".csv");
    write_csv(df.string(), {"t_star", "p"}, {ts, r.dam.p}, {r.fm.name + ": dam break, sensor 1, p / (rho0 g H)"});
    fd.series.push_back({ctx.relative(df), "t_star", "p", r.fm.name, "-"});
    if (r.dam.snap_x.empty()) continue;
    const auto sf = dir / ("field_" + r.fm.key + ".csv");
    write_csv(sf.string(), {"x", "y", "p_over_rho_g_H"}, {r.dam.snap_x, r.dam.snap_y, r.dam.snap_p},
              {r.fm.name + ": dam break at t* = 6, fluid particle pressure / (rho0 g H)"});
    FigureSpec f;
    f.file = "noise_field_" + r.fm.key + ".png";
    f.kind = "scatter";
    f.csv = ctx.relative(sf);
    f.x = "x";
    f.y = "y";
    f.c = "p_over_rho_g_H";
    f.clabel = "p / (rho g H)";
    f.vmin = 0;
    f.vmax = 2;
    f.equal_aspect = true;
    f.marker_size = 1;
    f.title = fmt::format("{}, H/dp = {}, t* = 6: particle pressure", r.fm.name, n_dam);
    f.xlabel = "x (m)";
    f.ylabel = "y (m)";
    f.caption = fmt::format("{}: the pressure of every fluid particle at t* = 6 (H/dp = {}), unfiltered, on the colour "
                            "scale of the other formulations' (0-2 rho g H).",
                            r.fm.name, n_dam);
    rep.figure(f);
  }
  rep.figure(ft);
  rep.figure(fd);

  const Row& w = rows.front();
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const Row& r = rows[k];
    for (int c = 0; c < 2; ++c) {
      const double mine = c == 0 ? r.tank_noise : r.dam_noise, base = c == 0 ? w.tank_noise : w.dam_noise;
      const bool pass = std::isfinite(mine) && mine < base;
      rep.threshold(fmt::format("{}: probe noise below WCSPH's, {}", r.fm.name, c == 0 ? "still tank" : "dam-break plateau"),
                    "noise < WCSPH's", fmt::format("{} vs {}", std::isfinite(mine) ? fmt_pct(mine) : "the run stopped", fmt_pct(base)),
                    pass, pass ? "" : "see the table and docs/formulations.md");
    }
  }
  const bool wcsph_ok = w.tank.error.empty() && w.dam.error.empty() && std::isfinite(w.tank_noise) && std::isfinite(w.dam_noise);
  rep.sanity("WCSPH runs both cases and its noise is measured", "finite", wcsph_ok ? "yes" : "no", wcsph_ok);
}

[[maybe_unused]] const bool registered =
    register_case({"pressure_noise", "Pressure noise and cost of the formulations", 55, &run});

}  // namespace
}  // namespace seiche::validation