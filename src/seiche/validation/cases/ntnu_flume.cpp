// The NTNU wave flume (Sundsdal et al. 2025; validation/cases/ntnu_flume_2d.toml): a flap hinged
// 0.1 m above the bed of a flume 1.0 m deep, driven by its measured stroke (a table motion), makes
// a regular wave of T = 1.210 s, H = 0.024 m (kh = 2.75); five probes 3.00 to 8.50 m from the flap
// measured it. Each probe's wave at the wave's frequency (a least-squares sinusoid over the last
// three periods of the run, when the wave is steady at every probe) against the measured one over
// the same window of the series: the height ratio and the phase difference, at h/dp = 20, 30, 40.
// The recorded stroke, read as documented, makes by Biesel's hinged-flap transfer function a wave
// of 0.0130 m where the flume measured 0.024 m at every probe; the case file scales the stroke by
// 1.85, the ratio of the two (the module recomputes it from the series and reports it).
// Thresholds (set before the runs; the issue asks for amplitude and phase without a number): at
// the finest level every probe's height within 10 % of the measured and its phase within 15
// degrees (0.04 T).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "seiche/boundaries/wave_theory.hpp"
#include "seiche/io/csv_table.hpp"
#include "seiche/io/probes.hpp"
#include "seiche/validation/case_registry.hpp"
#include "seiche/validation/case_setup.hpp"
#include "seiche/validation/wave_analysis.hpp"

namespace seiche::validation {
namespace {

constexpr double T = 1.210, depth = 1.0, shift = -13.5, window_periods = 3;
constexpr const char* kFile = "ntnu_flume_2d.toml";
constexpr const char* kData = "sundsdal2025_flapflume_calibrated_wave_T1p210_H0p024_1041_1.csv";
const char* const kProbes[] = {"WP_1 [m]", "WP_2 [m]", "WP_3 [m]", "WP_4 [m]", "WP_6 [m]"};

Sinusoid fit(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1) {
  return fit_sinusoid(t, y, t0, t1, T);
}

double wrapped_degrees(double radians) { return std::remainder(radians, 2 * std::numbers::pi) * 180 / std::numbers::pi; }

struct Run {
  Level level;
  std::vector<double> t;
  std::vector<std::vector<double>> eta;  // per probe
  std::vector<double> x;                 // the probes' positions
};

Run run_level(const Context& ctx, int n) {
  const double dp = depth / n, wall = 4 * dp;  // the flap and the wall below the hinge: four layers at any dp
  const CaseSpec spec = load_case(ctx.case_file(kFile), {{"sph.dp", dp},
                                                         {"geometry[1].min", std::vector<double>{-wall, 0.0}},
                                                         {"geometry[2].min", std::vector<double>{-wall, 0.1}}});
  Stopwatch sw;
  Simulation<2> sim(spec, run_options(ctx));
  Run r;
  r.level = level_of("h", n, dp, sim.particles().size());
  r.eta.resize(spec.level_probes.size());
  for (const auto& p : spec.level_probes) r.x.push_back(p.position[0]);
  const Vec<2> up{real(0), real(1)};
  for (double next = 0; next <= spec.end_time + 1e-9; next += 0.01) {
    while (sim.state().time < next) {
      sim.step();
      ++r.level.steps;
    }
    r.t.push_back(sim.state().time);
    with_kernel<2>(spec.kernel, static_cast<real>(spec.h), [&](const auto& kern) {
      for (std::size_t k = 0; k < spec.level_probes.size(); ++k) {
        const Vec<2> x{static_cast<real>(spec.level_probes[k].position[0]), static_cast<real>(spec.level_probes[k].position[1])};
        r.eta[k].push_back(probe_level(sim.cells(), sim.particles(), kern, x, up, static_cast<real>(dp), 0.0) - depth);
      }
      return 0;
    });
  }
  r.level.wall_seconds = sw.seconds();
  return r;
}

void run(const Context& ctx, CaseReport& rep) {
  rep.setup =
      "The NTNU wave flume of Sundsdal et al. (2025) (`validation/cases/ntnu_flume_2d.toml`; the series in "
      "`validation/data/`): 13.63 m long, water 1.0 m deep, a flap hinged 0.1 m above the bed driven by its measured "
      "stroke (the horizontal displacement 1.5 m above the hinge, a table motion through a natural cubic spline), for a "
      "regular wave of T = 1.210 s and H = 0.024 m (kh = 2.75, L = 2.285 m), with five probes at 3.00, 4.95, 5.20, "
      "5.50 and 8.50 m from the flap. The run starts 0.44 s before the paddle (time_shift = -13.5 s of the series) and "
      "ends when the wave has been steady at the farthest probe for three periods (t = 18.8 s, 32.3 s of the series); "
      "the flume's perforated beach is a damping zone over its last 2.3 m. Each probe's wave at the paddle's frequency "
      "(a least-squares sinusoid over those last three periods) against the measured one over the same window. "
      "h/dp = 20, 30, 40 (H/dp = 0.48 to 0.96).";
  rep.formulation = "WCSPH: Wendland C2, h = 1.5 dp, Fourtakas density diffusion (delta = 0.1), artificial viscosity "
                    "alpha = 0.02, Adami free-slip walls; the flap's wall particles turn about the hinge with the "
                    "measured angle, their acceleration from the spline enters the wall pressure.";
  const CsvTable data = read_csv_table(ctx.data_file(kData).string());
  std::vector<double> tm = data.columns[data.column("Time [s]")];
  for (double& t : tm) t += shift;
  std::vector<int> levels = {20, 30, 40};
  if (ctx.quick) levels = {16};  // the coarsest whose wall layers (3 dp) fit the case's domain below the bed (0.2 m)
  const double t1 = 18.8, t0 = t1 - window_periods * T;
  std::vector<Sinusoid> measured;
  for (const char* p : kProbes) measured.push_back(fit(tm, data.columns[data.column(p)], t0, t1));
  // The recorded stroke 1.5 m above the hinge, over the same window (its steady part), at the
  // still-water level 0.9 m above the hinge, and the wave linear theory makes of it.
  const double omega = 2 * std::numbers::pi / T, kw = wave_number(omega, depth, 9.81), hinge = 0.1;
  const double stroke = fit(tm, data.columns[data.column("WM_Position [m]")], t0, t1).height * (depth - hinge) / 1.5;
  const double linear_H = hinged_flap_height_over_stroke(kw * depth, kw * hinge) * stroke;
  double mean_measured = 0;
  for (const Sinusoid& m : measured) mean_measured += m.height / static_cast<double>(measured.size());
  const double scale = std::fabs(load_case(ctx.case_file(kFile)).geometry[2].motion.scale);
  rep.text(fmt::format(
      "The paddle's input. The recorded stroke is {:.4f} m peak to peak 1.5 m above the hinge over the window, {:.4f} m at "
      "the still-water level; Biesel's transfer function of a flap hinged 0.1 m above the bed (H/S = {:.3f} at kh = {:.3f}, "
      "kd = {:.3f}) makes of it a wave of {:.4f} m, where the flume measured {:.4f} m (the mean of the five probes). The "
      "series' documentation does not explain the factor {:.3f} (its lever arm, or the lab's \"calibrated amplification\" "
      "of the signal, are the candidates); the case file drives the flap with the stroke times {:.3f}, the factor rounded, so "
      "that the comparison below is of the wave's propagation (its height along the flume and its phase), not of the "
      "paddle's calibration. With the stroke as recorded (`scale = -1.0` in the case file) the computed heights are those "
      "below divided by that factor.",
      fit(tm, data.columns[data.column("WM_Position [m]")], t0, t1).height, stroke,
      hinged_flap_height_over_stroke(kw * depth, kw * hinge), kw * depth, kw * hinge, linear_H, mean_measured,
      mean_measured / linear_H, scale));
  rep.sanity("the case's stroke factor against the series' (linear theory)", "within 1 %",
             fmt_pct(scale / (mean_measured / linear_H) - 1), std::fabs(scale / (mean_measured / linear_H) - 1) < 0.01);
  std::vector<std::vector<std::string>> rows;
  std::vector<Run> runs;
  double worst_height = 0, worst_phase = 0;
  for (int n : levels) {
    ctx.note(rep.name, fmt::format("h/dp = {} ...", n));
    Run r = run_level(ctx, n);
    worst_height = worst_phase = 0;
    std::vector<std::string> row = {r.level.label, std::to_string(r.level.particles)};
    for (std::size_t k = 0; k < measured.size(); ++k) {
      const Sinusoid s = fit(r.t, r.eta[k], t0, t1);
      const double ratio = s.height / measured[k].height, dphi = wrapped_degrees(s.phase - measured[k].phase);
      worst_height = std::max(worst_height, std::fabs(ratio - 1));
      worst_phase = std::max(worst_phase, std::fabs(dphi));
      row.push_back(fmt::format("{:.4f} ({:+.1f} %, {:+.1f} deg)", s.height, 100 * (ratio - 1), dphi));
    }
    row.push_back(std::to_string(r.level.steps));
    row.push_back(fmt_secs(r.level.wall_seconds));
    rows.push_back(row);
    ctx.note(rep.name, fmt::format("h/dp = {}: worst height {:.1f} %, worst phase {:.1f} deg, {:.0f} s", n, 100 * worst_height,
                                   worst_phase, r.level.wall_seconds));
    runs.push_back(std::move(r));
  }
  std::vector<std::string> head = {"resolution", "particles"};
  std::vector<std::string> mrow = {"measured", "-"};
  for (std::size_t k = 0; k < measured.size(); ++k) {
    head.push_back(fmt::format("x = {:.2f} m: H (m)", runs.back().x[k]));
    mrow.push_back(fmt::format("{:.4f}", measured[k].height));
  }
  head.push_back("steps");
  head.push_back("wall time");
  mrow.push_back("-");
  mrow.push_back("-");
  rows.push_back(mrow);
  rep.text(fmt::format("Wave height at each probe over t = {:.2f} to {:.2f} s (the series' {:.2f} to {:.2f} s), with its "
                       "difference from the measured height and its phase against the measured wave:\n\n",
                       t0, t1, t0 - shift, t1 - shift) +
           md_table(head, rows));

  // The gauges against the measurements, for the figure: the finest level.
  const auto dir = ctx.output_dir(rep.name);
  const Run& fine = runs.back();
  for (std::size_t k = 0; k < measured.size(); ++k) {
    std::vector<double> tt, me;
    for (std::size_t i = 0; i < tm.size(); ++i)
      if (tm[i] >= 0 && tm[i] <= t1) {
        tt.push_back(tm[i]);
        me.push_back(data.columns[data.column(kProbes[k])][i]);
      }
    const auto pm = dir / fmt::format("measured_{}.csv", k + 1);
    write_csv(pm.string(), {"t", "eta"}, {tt, me}, {fmt::format("measured {} (Sundsdal et al. 2025), t of the run", kProbes[k])});
    const auto pc = dir / fmt::format("gauge_{}.csv", k + 1);
    write_csv(pc.string(), {"t", "eta"}, {fine.t, fine.eta[k]}, {fmt::format("Seiche, {}, probe at x = {} m", fine.level.label, fine.x[k])});
    FigureSpec f;
    f.file = fmt::format("ntnu_flume_probe{}.png", k + 1);
    f.title = fmt::format("NTNU flume: probe at x = {:.2f} m", fine.x[k]);
    f.xlabel = "t (s)";
    f.ylabel = "eta (m)";
    f.caption = fmt::format("Free surface at x = {:.2f} m: measured and computed ({}); the checks use t = {:.2f} to {:.2f} s.",
                            fine.x[k], fine.level.label, t0, t1);
    f.series.push_back({ctx.relative(pm), "t", "eta", "measured", "-", "k"});
    f.series.push_back({ctx.relative(pc), "t", "eta", "Seiche, " + fine.level.label, "-", "C0"});
    f.xmin = 0;
    f.xmax = t1;
    rep.figure(f);
  }
  const std::string at = fine.level.label;
  rep.threshold("wave height at every probe, " + at, "within 10 % of the measured", fmt_pct_vs(worst_height, 0.10),
                worst_height < 0.10);
  rep.threshold("phase at every probe, " + at, "within 15 degrees of the measured", fmt_num_vs(worst_phase, 15.0) + " deg",
                worst_phase < 15.0);
  bool wave = true;
  for (std::size_t k = 0; k < measured.size(); ++k) wave = wave && fit(fine.t, fine.eta[k], t0, t1).height > 0.1 * measured[k].height;
  rep.sanity("a wave reached every probe", "height > 0.1 of the measured", wave ? "yes" : "no", wave);
}

[[maybe_unused]] const bool registered = register_case({"ntnu_flume", "NTNU wave flume: a flap driven by its measured stroke", 32, &run});

}  // namespace
}  // namespace seiche::validation
