// A regular wave in a 2-D flume (validation/cases/regular_waves_2d.toml): a piston paddle makes a
// wave of H = 0.02 m in water 0.4 m deep at kh = 1 and 2 (the period from the dispersion relation;
// kh = 0.5, which the issue also asks for, is left out for its cost, see run()), in a flume six wavelengths long with a damping zone over its last 1.5 L. After the
// wave has passed the farthest gauge and the paddle's ramp is over, over four periods: the wave
// height (the first harmonic's, a least-squares sinusoid) at 2 L and 4 L from the paddle against
// the target, the period (zero up-crossings), the decay per wavelength between the two, and the
// reflection coefficient (Mansard & Funke 1980, three gauges at 1.25 L, 1.35 L and 1.6 L), with the
// damping zone and, at the coarsest level, without it. h/dp = 10, 14, 20 (ratio sqrt 2).
// Issue thresholds (finest level): the height within 5 % of the target at 2 L and 4 L, the period
// within 1 %, the reflection coefficient below 5 % with the zone.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "seiche/boundaries/wave_theory.hpp"
#include "seiche/io/probes.hpp"
#include "seiche/validation/case_registry.hpp"
#include "seiche/validation/case_setup.hpp"
#include "seiche/validation/wave_analysis.hpp"

namespace seiche::validation {
namespace {

constexpr double depth = 0.4, H = 0.02, g = 9.81;
constexpr const char* kFile = "regular_waves_2d.toml";

struct Wave {
  double kh, k, T, L, cg;
};
Wave wave_of(double kh) {
  Wave w;
  w.kh = kh;
  w.k = kh / depth;
  w.T = 2 * std::numbers::pi / std::sqrt(g * w.k * std::tanh(kh));
  w.L = 2 * std::numbers::pi / w.k;
  w.cg = 0.5 * (w.L / w.T) * (1 + 2 * kh / std::sinh(2 * kh));
  return w;
}

struct Result {
  Level level;
  double h2 = 0, h4 = 0, period = 0, kr = 0, incident = 0;
};

Result run_level(const Context& ctx, const Wave& w, int n, bool zone) {
  const double dp = depth / n, length = 6 * w.L, wall = 4 * dp;
  // With the zone: the front past 4 L, the ramp (2 T) and 2 T more, then 4 periods. Without it: the
  // end wall's reflection past the reflection gauges (back from 6 L to 1.25 L) instead of the front.
  const double travel = zone ? 4 * w.L : (6 + 4.75) * w.L;
  const double t_end = travel / w.cg + 4 * w.T + 4 * w.T;
  std::vector<Override> o = {{"sph.dp", dp},
                             {"case.end_time", t_end},
                             {"domain.max", std::vector<double>{length + 0.5, 0.9}},
                             {"geometry[0].max", std::vector<double>{length, 0.7}},
                             {"geometry[1].min", std::vector<double>{-wall, 0.0}},
                             {"geometry[1].motion.period", w.T},
                             {"geometry[2].max", std::vector<double>{length, depth}},
                             {"damping[0].min", std::vector<double>{length - 1.5 * w.L, -0.1}},
                             {"damping[0].max", std::vector<double>{length, 0.8}},
                             {"probes", Unset{}}};
  if (!zone) o.push_back({"damping", Unset{}});
  const CaseSpec spec = load_case(ctx.case_file(kFile), o);
  Stopwatch sw;
  Simulation<2> sim(spec, run_options(ctx));
  Result r;
  r.level = level_of("h", n, dp, sim.particles().size());
  const std::vector<double> xs = {2 * w.L, 4 * w.L, 1.25 * w.L, 1.35 * w.L, 1.6 * w.L};
  const double t0 = t_end - 4 * w.T;
  std::vector<double> t;
  std::vector<std::vector<double>> eta(xs.size());
  const Vec<2> up{real(0), real(1)};
  while (sim.state().time < t0) {
    sim.step();
    ++r.level.steps;
  }
  for (double next = t0; next <= t_end + 1e-9; next += w.T / 50) {
    while (sim.state().time < next) {
      sim.step();
      ++r.level.steps;
    }
    t.push_back(sim.state().time);
    with_kernel<2>(spec.kernel, static_cast<real>(spec.h), [&](const auto& kern) {
      for (std::size_t p = 0; p < xs.size(); ++p)
        eta[p].push_back(probe_level(sim.cells(), sim.particles(), kern, Vec<2>{real(xs[p]), real(0.2)}, up, static_cast<real>(dp), 0.0) -
                         depth);
      return 0;
    });
  }
  r.level.wall_seconds = sw.seconds();
  r.h2 = fit_sinusoid(t, eta[0], t0, t_end, w.T).height;
  r.h4 = fit_sinusoid(t, eta[1], t0, t_end, w.T).height;
  // The period: zero up-crossings of the level about its mean at 2 L, first to last.
  const double mean = fit_sinusoid(t, eta[0], t0, t_end, w.T).mean;
  std::vector<double> ups;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    if (eta[0][i] < mean && eta[0][i + 1] >= mean)
      ups.push_back(t[i] + (t[i + 1] - t[i]) * (mean - eta[0][i]) / (eta[0][i + 1] - eta[0][i]));
  r.period = ups.size() >= 2 ? (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1) : std::nan("");
  const IncidentReflected ir = mansard_funke(t, {eta[2], eta[3], eta[4]}, {xs[2], xs[3], xs[4]}, w.T, w.k);
  r.kr = ir.coefficient();
  r.incident = ir.incident;
  return r;
}

void run(const Context& ctx, CaseReport& rep) {
  rep.setup =
      "A piston paddle makes a regular wave of H = 0.02 m in water h = 0.4 m deep (`validation/cases/regular_waves_2d.toml`) "
      "at kh = 1 and 2 (T = 1.454 and 0.914 s; L = 2.51 and 1.26 m; H/L = 0.008 and 0.016, Ursell numbers "
      "H L^2 / h^3 = 2.0 and 0.5), its stroke by Biesel's first-order transfer function, ramped over two "
      "periods. The flume is six wavelengths long with a damping zone over its last 1.5 L. Over four periods after "
      "the wave front has passed 4 L and the ramp two periods more: the first harmonic's height at 2 L and 4 L from "
      "the paddle (a least-squares sinusoid), the period (zero up-crossings at 2 L), the decay per wavelength between "
      "them, and the reflection coefficient K_r by least squares over three gauges at 1.25, 1.35 and 1.6 L (Mansard "
      "& Funke 1980; the same method as `scripts/reflection.py`); without the damping zone at the coarsest level, "
      "after the end wall's reflection has come back past those gauges. "
      "h/dp = 10, 14, 20 (H/dp = 0.5 to 1). kh = 0.5 (T = 2.64 s, L = 5.03 m) is not run yet: its flume of six "
      "wavelengths (30 m) and its 32 s make h/dp = 20 about an hour on two cores.";
  rep.formulation = "WCSPH as in the case file: Wendland C2, h = 1.5 dp, Fourtakas density diffusion (delta = 0.1), "
                    "artificial viscosity alpha = 0.02, Adami free-slip walls; the paddle without active absorption.";
  // kh = 0.5 is not run: its flume (six wavelengths of 5 m) and its time (about 32 s) make h/dp = 20
  // about an hour on two cores, more than the rest of this case (docs/validation.md says so).
  std::vector<double> khs = {1.0, 2.0};
  std::vector<int> levels = {10, 14, 20};
  if (ctx.quick) khs = {2.0}, levels = {10};
  std::vector<std::vector<std::string>> rows;
  double worst_h = 0, worst_T = 0, worst_kr = 0;
  bool finite = true;
  std::vector<std::vector<std::string>> without;
  for (double kh : khs) {
    const Wave w = wave_of(kh);
    for (int n : levels) {
      ctx.note(rep.name, fmt::format("kh = {}, h/dp = {} ...", kh, n));
      const Result r = run_level(ctx, w, n, true);
      const double e2 = r.h2 / H - 1, e4 = r.h4 / H - 1, eT = r.period / w.T - 1;
      const double decay = (r.h2 - r.h4) / (2 * r.h2);
      finite = finite && std::isfinite(e2) && std::isfinite(e4) && std::isfinite(eT);
      if (n == levels.back()) {
        worst_h = std::max({worst_h, std::fabs(e2), std::fabs(e4)});
        worst_T = std::max(worst_T, std::fabs(eT));
        worst_kr = std::max(worst_kr, r.kr);
      }
      rows.push_back({fmt::format("kh = {:g}", kh), r.level.label, std::to_string(r.level.particles),
                      fmt::format("{:.5f} m ({:+.1f} %)", r.h2, 100 * e2), fmt::format("{:.5f} m ({:+.1f} %)", r.h4, 100 * e4),
                      fmt::format("{:.4f} s ({:+.2f} %)", r.period, 100 * eT), fmt_pct(decay), fmt_pct(r.kr),
                      std::to_string(r.level.steps), fmt_secs(r.level.wall_seconds)});
      ctx.note(rep.name, fmt::format("kh = {}, h/dp = {}: H(2L) {:+.1f} %, H(4L) {:+.1f} %, T {:+.2f} %, K_r {:.1f} %, {:.0f} s", kh,
                                     n, 100 * e2, 100 * e4, 100 * eT, 100 * r.kr, r.level.wall_seconds));
    }
    if (ctx.quick) continue;  // the run without the zone: full runs only
    const Result open = run_level(ctx, w, levels.front(), false);
    without.push_back({fmt::format("kh = {:g}", kh), open.level.label, fmt_pct(open.kr), fmt::format("{:.5f} m", open.incident)});
  }
  rep.text("Wave height at 2 L and 4 L against the target H = 0.02 m, the period against the paddle's, the decay per "
           "wavelength between 2 L and 4 L, and the reflection coefficient, with the damping zone:\n\n" +
           md_table({"wave", "resolution", "particles", "H at 2 L", "H at 4 L", "period", "decay per L", "K_r", "steps",
                     "wall time"},
                    rows));
  if (!without.empty())
    rep.text("Without the damping zone (the end wall reflects), at the coarsest level, over four periods after the end "
             "wall's reflection has passed the reflection gauges: the reflection coefficient and the incident height the "
             "same gauges separate:\n\n" +
             md_table({"wave", "resolution", "K_r", "incident H"}, without));
  const std::string at = fmt::format("h/dp = {}", levels.back());
  rep.threshold("wave height at 2 L and 4 L, every kh, " + at, "within 5 % of the target", fmt_pct_vs(worst_h, 0.05),
                worst_h < 0.05);
  rep.threshold("period at 2 L, every kh, " + at, "within 1 % of the paddle's", fmt_pct_vs(worst_T, 0.01), worst_T < 0.01);
  rep.threshold("reflection coefficient with the damping zone, every kh, " + at, "< 5 %", fmt_pct_vs(worst_kr, 0.05),
                worst_kr < 0.05);
  rep.sanity("a wave at every gauge, every level", "finite heights and periods", finite ? "yes" : "no", finite);
}

[[maybe_unused]] const bool registered = register_case({"regular_waves", "Regular waves in a flume: kh = 1 and 2", 31, &run});

}  // namespace
}  // namespace seiche::validation
