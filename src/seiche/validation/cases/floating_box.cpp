// Archimedes (floating bodies, boundaries/floating_body.hpp): a box of density 500 kg/m^3 floats
// with half its height under water. 2-D (validation/cases/floating_box_2d.toml: 0.4 x 0.2 m) at
// H/dp = 10, 20, 40 (H the box's height) and 3-D (floating_box_3d.toml: 0.3 x 0.3 x 0.12 m) at
// H/dp = 6; each starts at the equilibrium, at rest, from the hydrostatic fill (which does not
// know the box is there, so it bobs first). Over the last second: the mean height of its centre
// against the equilibrium, the fluid's mean vertical force against its weight, its largest tilt
// and the rms of its velocity. Threshold (issue): the equilibrium within 1 % of the box's height
// at the finest level, 2-D and 3-D.
#include <fmt/format.h>

#include <cmath>

#include "seiche/validation/case_registry.hpp"
#include "seiche/validation/case_setup.hpp"

namespace seiche::validation {
namespace {

struct Settled {
  double centre = 0, force_over_weight = 0, tilt = 0, rms_speed = 0, wall_seconds = 0;
  std::size_t particles = 0, steps = 0;
};

template <int D>
Settled settle(const Context& ctx, const std::string& file, double dp, double end, double from) {
  const CaseSpec spec = load_case(ctx.case_file(file), {{"sph.dp", dp}, {"case.end_time", end}});
  Stopwatch sw;
  Simulation<D> sim(spec, run_options(ctx));
  Settled s;
  s.particles = sim.particles().size();
  double n = 0, v2 = 0;
  while (sim.state().time < end) {
    sim.step();
    ++s.steps;
    const BodyState& b = sim.bodies().body(0);
    // The tilt: the angle between the body's vertical axis and the world's (its orientation's).
    const double qx = b.q[1], qy = b.q[2], qz = b.q[3];
    const double tilt = D == 2 ? std::fabs(2 * std::atan2(qz, b.q[0])) : std::acos(std::min(1.0, 1 - 2 * (qx * qx + qy * qy)));
    s.tilt = std::max(s.tilt, tilt);
    if (sim.state().time < from) continue;
    s.centre += b.c[D - 1];
    s.force_over_weight += b.force[D - 1] / (b.mass * 9.81);
    for (int d = 0; d < D; ++d) v2 += b.v[d] * b.v[d];
    n += 1;
  }
  s.centre /= n;
  s.force_over_weight /= n;
  s.rms_speed = std::sqrt(v2 / n);
  s.wall_seconds = sw.seconds();
  return s;
}

void run(const Context& ctx, CaseReport& rep) {
  rep.setup =
      "A box of density 500 kg/m^3 floating in still water, which by Archimedes carries it with half its height under "
      "water. 2-D (`validation/cases/floating_box_2d.toml`): 0.4 m wide, 0.2 m high, in water 0.4 m deep, its centre's "
      "equilibrium 0.4 m above the bed; 3-D (`floating_box_3d.toml`): 0.3 x 0.3 m, 0.12 m high, water 0.3 m deep, "
      "equilibrium 0.3 m. Both are stable upright (metacentric heights 0.083 and 0.095 m). Each starts at its "
      "equilibrium, at rest, from the hydrostatic fill, which does not know the box is there (the columns under it "
      "start as if their surface were its bottom): the box first bobs, then settles. Compared over the last second "
      "of 3 s (2-D) or 2 s (3-D). 2-D at H/dp = 10, 20, 40, 3-D at H/dp = 6 (the cost of a finer 3-D level).";
  rep.formulation = "WCSPH as in the case files: Wendland C2, h = 1.5 dp, Fourtakas density diffusion (delta = 0.1), "
                    "artificial viscosity alpha = 0.05, Adami free-slip walls; the body's particles are Adami wall "
                    "particles, its force the reaction to their pair terms with the fluid, advanced after each step.";
  struct Level {
    int dim;
    double dp, H, equilibrium, end, from;
    std::string file;
  };
  std::vector<Level> levels = {{2, 0.02, 0.2, 0.4, 3.0, 2.0, "floating_box_2d.toml"}};
  if (!ctx.quick) {
    levels.push_back({2, 0.01, 0.2, 0.4, 3.0, 2.0, "floating_box_2d.toml"});
    levels.push_back({2, 0.005, 0.2, 0.4, 3.0, 2.0, "floating_box_2d.toml"});
    levels.push_back({3, 0.02, 0.12, 0.3, 2.0, 1.0, "floating_box_3d.toml"});
  }
  std::vector<std::vector<std::string>> rows;
  std::vector<double> err2, dp2;
  double err3 = std::nan("");
  for (const Level& l : levels) {
    ctx.note(rep.name, fmt::format("{}-D, H/dp = {:.0f} ...", l.dim, l.H / l.dp));
    const Settled s = l.dim == 2 ? settle<2>(ctx, l.file, l.dp, l.end, l.from) : settle<3>(ctx, l.file, l.dp, l.end, l.from);
    const double e = (s.centre - l.equilibrium) / l.H;
    if (l.dim == 2) {
      err2.push_back(e);
      dp2.push_back(l.dp);
    } else {
      err3 = e;
    }
    rows.push_back({fmt::format("{}-D", l.dim), fmt::format("H/dp = {:.0f}", l.H / l.dp), std::to_string(s.particles),
                    fmt_num(s.centre, 6), fmt_pct(e), fmt_num(s.force_over_weight, 5), fmt_num(s.tilt, 3),
                    fmt_num(s.rms_speed, 3), std::to_string(s.steps), fmt_secs(s.wall_seconds)});
    ctx.note(rep.name, fmt::format("{}-D, H/dp = {:.0f}: centre {:.5f} m ({:+.2f} % of H), {:.1f} s", l.dim, l.H / l.dp,
                                   s.centre, 100 * e, s.wall_seconds));
  }
  rep.text("Over the last second: the mean height of the box's centre and its offset from the equilibrium (relative "
           "to the box's height H), the fluid's mean vertical force over the weight, the largest tilt over the run and "
           "the rms speed:\n\n" +
           md_table({"case", "resolution", "particles", "centre (m)", "offset / H", "force / weight", "largest tilt (rad)",
                     "rms speed (m/s)", "steps", "wall time"},
                    rows));
  const auto dir = ctx.output_dir(rep.name);
  std::vector<double> abs_err;
  for (double e : err2) abs_err.push_back(std::fabs(e));
  write_csv((dir / "offsets_2d.csv").string(), {"dp", "offset_over_H"}, {dp2, abs_err},
            {"2-D floating box: |mean centre height - equilibrium| / H over the last second"});
  const double fine2 = std::fabs(err2.back());
  rep.threshold(fmt::format("2-D: equilibrium height, H/dp = {:.0f}", 0.2 / dp2.back()), "within 1 % of the box's height",
                fmt_pct_vs(fine2, 0.01), fine2 < 0.01);
  if (!ctx.quick)
    rep.threshold("3-D: equilibrium height, H/dp = 6", "within 1 % of the box's height", fmt_pct_vs(std::fabs(err3), 0.01),
                  std::fabs(err3) < 0.01);
  bool finite = true;
  for (double e : err2) finite = finite && std::isfinite(e);
  rep.sanity("2-D: the box settled at every level (finite offsets)", "finite", finite ? "yes" : "no", finite);
}

[[maybe_unused]] const bool registered = register_case({"floating_box", "Floating box: Archimedes, 2-D and 3-D", 15, &run});

}  // namespace
}  // namespace seiche::validation
