// Two still layers of different fluids (cases/two_layer_tank_2d.toml): water below (rho0 = 1000,
// c0 = 30 m/s), a lighter fluid above (rho0 = 750, c0 = 40 m/s), each 0.3 m deep in a 0.6 m wide
// tank with Adami walls, dp = 0.02 m, the case's own settings. A case that needs two materials:
// with one state equation for both layers it cannot even be written. Over the last third of
// 1.5 s:
//  - the pressure along the vertical line of probes at x = 0.3 m, averaged over that time, is the
//    piecewise hydrostatic one, p = rho_u g (H - y) above the interface y_i = 0.3 m and
//    rho_u g h_u + rho_w g (y_i - y) below: L2 error over the 12 probes below 1 % of the bottom
//    pressure, and so for the particles' own pressures at the end;
//  - continuous at the interface: straight lines through the probes of each layer meet at y_i
//    within 1 % of the bottom pressure, with the slopes -rho g of their own layer (2 %);
//  - no mixing: at every step every water particle is below y_i + 2 dp and every light one above
//    y_i - 2 dp; the interface (between the two rows that started beside it) stays within dp/2;
//  - still: the mean kinetic energy below 2e-5 of M g H / 2 and the largest speed below 1 % of
//    sqrt(g H) (tests/physics/hydrostatic_test.cpp's bounds for one fluid).
// WCSPH with the case's settings; Riemann SPH (zhang_limited with
// sph.riemann_hydrostatic_correction, as for one fluid in still water: riemann_still_water_test)
// with the same checks but stillness, which it is held to against the tank filled with one fluid.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "physics_util.hpp"
#include "seiche/io/probes.hpp"
#include "seiche/run/simulation.hpp"

using namespace seiche;
using namespace seiche::test;

namespace {

constexpr double g = 9.81, H = 0.6, yi = 0.3, rho_w = 1000, rho_u = 750, dp = 0.02;
constexpr int kProbes = 12;  // y = 0, 0.05, ..., 0.55

double exact(double y) { return y > yi ? rho_u * g * (H - y) : rho_u * g * (H - yi) + rho_w * g * (yi - y); }

// Least-squares line p = a + b y through the probes with indices [k0, k1].
void fit(const double* y, const double* p, int k0, int k1, double& a, double& b) {
  double sy = 0, sp = 0, syy = 0, syp = 0;
  const int n = k1 - k0 + 1;
  for (int k = k0; k <= k1; ++k) {
    sy += y[k];
    sp += p[k];
    syy += y[k] * y[k];
    syp += y[k] * p[k];
  }
  b = (n * syp - sy * sp) / (n * syy - sy * sy);
  a = (sp - b * sy) / n;
}

// What a run of the tank gives over the last third of its end time.
struct Figures {
  double p[kProbes];      // the probes' mean pressures
  double l2 = 0;          // their L2 error against the piecewise profile, over the bottom pressure
  double l2_particles = 0;  // the same of the fluid particles' own pressures at the end
  double jump = 0;        // the lines through each layer's probes at y_i, apart, over the bottom pressure
  double slope_lower = 0, slope_upper = 0;  // those lines' slopes over -rho g of their layer
  double water_top = -1, light_bottom = 1;  // the highest water and lowest light particle over the run
  double drift = 0;       // the largest distance of the interface rows' midline from y_i
  double ke = 0;          // mean kinetic energy over M g H / 2
  double vmax = 0;        // the largest fluid speed at the end
  std::size_t removed = 0;
  double seconds = 0;
};

Figures run_tank(const CaseSpec& c) {
  Figures f;
  const auto t0 = std::chrono::steady_clock::now();
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  const double t_end = c.end_time, p_bottom = exact(0);
  WendlandC2<2> kern(static_cast<real>(c.h));
  double y[kProbes], p_sum[kProbes] = {};
  for (int k = 0; k < kProbes; ++k) y[k] = 0.05 * k;
  // The particles that started in the rows beside the interface, by id; the lower layer's by material
  // (or, with one material, by where they started).
  const auto& ps0 = sim.particles();
  std::vector<std::int8_t> row(ps0.size(), 0), lower(ps0.size(), 0);
  double fluid_mass = 0;
  for (std::size_t i = 0; i < ps0.size(); ++i) {
    if (!ps0.is_fluid(i)) continue;
    lower[ps0.id[i]] = ps0.pos[i][1] < yi ? 1 : 0;
    if (std::fabs(ps0.pos[i][1] - yi) < dp) row[ps0.id[i]] = lower[ps0.id[i]] ? -1 : 1;
    fluid_mass += ps0.mass[i];
  }
  double ke_sum = 0;
  int samples = 0;
  while (sim.state().time < t_end) {
    sim.step();
    const auto& ps = sim.particles();
    double ytw = 0, ybl = 0;
    int ntw = 0, nbl = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.is_fluid(i)) continue;
      const double yy = ps.pos[i][1];
      if (lower[ps.id[i]]) f.water_top = std::max(f.water_top, yy);
      else f.light_bottom = std::min(f.light_bottom, yy);
      if (row[ps.id[i]] < 0) ytw += yy, ++ntw;
      if (row[ps.id[i]] > 0) ybl += yy, ++nbl;
    }
    f.drift = std::max(f.drift, std::fabs(0.5 * (ytw / ntw + ybl / nbl) - yi));
    if (sim.state().time > t_end * 2 / 3) {  // the last third
      for (int k = 0; k < kProbes; ++k)
        p_sum[k] += probe_pressure(sim.cells(), ps, kern, Vec<2>{{real(0.3), real(y[k])}});
      ke_sum += fluid_kinetic_energy(ps);
      ++samples;
    }
  }
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(samples, 100);
  const auto& ps = sim.particles();
  for (int k = 0; k < kProbes; ++k) {
    f.p[k] = p_sum[k] / samples;
    f.l2 += (f.p[k] - exact(y[k])) * (f.p[k] - exact(y[k]));
  }
  f.l2 = std::sqrt(f.l2 / kProbes) / p_bottom;
  // Continuity: the lines through each layer's probes (off the floor and the interface) at y_i.
  double a_lo, b_lo, a_up, b_up;
  fit(y, f.p, 1, 5, a_lo, b_lo);   // y = 0.05 ... 0.25
  fit(y, f.p, 7, 11, a_up, b_up);  // y = 0.35 ... 0.55
  f.jump = ((a_lo + b_lo * yi) - (a_up + b_up * yi)) / p_bottom;
  f.slope_lower = -b_lo / (rho_w * g);
  f.slope_upper = -b_up / (rho_u * g);
  std::size_t nf = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.is_fluid(i)) continue;
    const double e = ps.p[i] - exact(ps.pos[i][1]);
    f.l2_particles += e * e;
    ++nf;
    f.vmax = std::max(f.vmax, double(norm(ps.vel[i])));
  }
  f.l2_particles = std::sqrt(f.l2_particles / double(nf)) / p_bottom;
  f.ke = ke_sum / samples / (0.5 * fluid_mass * g * H);
  f.removed = sim.state().removed;
  return f;
}

// The checks of the header on the figures of a two-material run; `still` the stillness bounds.
Figures check_layers(const CaseSpec& c, const char* what, bool still) {
  SCOPED_TRACE(what);
  EXPECT_EQ(c.materials().size(), 2u);
  const Figures f = run_tank(c);
  for (int k = 0; k < kProbes; ++k)
    std::printf("  y = %.2f m: p = %7.1f Pa, piecewise hydrostatic %7.1f Pa (%+.2f %% of the bottom pressure)\n", 0.05 * k,
                f.p[k], exact(0.05 * k), 100 * (f.p[k] - exact(0.05 * k)) / exact(0));
  std::printf("%s: probe L2 error %.3f %% of the bottom pressure %.1f Pa; particles' L2 %.3f %%; lines through the layers "
              "meet at y_i %.3f %% apart, slopes %.4f and %.4f of -rho g; highest water particle %.4f m, lowest light "
              "%.4f m (y_i = 0.3 m, dp = 0.02 m), interface drift up to %.4f m; mean kinetic energy %.3g of M g H / 2, "
              "largest speed %.3g m/s; %.1f s\n",
              what, 100 * f.l2, exact(0), 100 * f.l2_particles, 100 * f.jump, f.slope_lower, f.slope_upper, f.water_top,
              f.light_bottom, f.drift, f.ke, f.vmax, f.seconds);
  EXPECT_LT(f.l2, 0.01) << "probe L2 error";
  EXPECT_LT(f.l2_particles, 0.01) << "particles' L2 error";
  EXPECT_LT(std::fabs(f.jump), 0.01) << "pressure jump at the interface";
  EXPECT_NEAR(f.slope_lower, 1.0, 0.02) << "the lower layer's gradient";
  EXPECT_NEAR(f.slope_upper, 1.0, 0.02) << "the upper layer's gradient";
  EXPECT_LT(f.water_top, yi + 2 * dp) << "a water particle rose into the light layer";
  EXPECT_GT(f.light_bottom, yi - 2 * dp) << "a light particle sank into the water";
  EXPECT_LT(f.drift, 0.5 * dp) << "the interface moved";
  if (still) {
    EXPECT_LT(f.ke, 2e-5) << "residual kinetic energy";
    EXPECT_LT(f.vmax, 0.01 * std::sqrt(g * H)) << "residual speed";
  }
  EXPECT_EQ(f.removed, 0u);
  return f;
}

}  // namespace

TEST(TwoLayers, StillTankIsPiecewiseHydrostaticWcsph) {
  check_layers(read_case_file(source("cases/two_layer_tank_2d.toml")), "WCSPH", true);
}

// Riemann SPH's low-dissipation solver leaves still water with a residual motion above the
// bounds WCSPH meets whatever the materials (one fluid in this tank: a largest speed of 0.030
// m/s at 1.5 s); the two layers are checked against the same tank filled with one fluid instead:
// no more motion than it has, within half as much again.
TEST(TwoLayers, StillTankIsPiecewiseHydrostaticRiemann) {
  const std::vector<std::pair<std::string, std::string>> riemann = {
      {"viscosity = \"artificial\"", "viscosity = \"none\""},
      {"density_diffusion = \"fourtakas\"", "scheme = \"riemann\"\nriemann_hydrostatic_correction = true"}};
  const CaseSpec c = edited_case(source("cases/two_layer_tank_2d.toml"), riemann);
  ASSERT_EQ(c.scheme, SchemeKind::Riemann);
  const Figures two = check_layers(c, "Riemann SPH", false);
  // The same tank, both layers water (one material: the single-material pass).
  auto one_fluid = riemann;
  one_fluid.push_back({"material = \"light\"\n", ""});
  one_fluid.push_back({"[[materials]]           # material 1: the upper layer\nname = \"light\"\ndensity = 750.0\n"
                       "sound_speed = 40.0\nalpha = 0.02\n", ""});
  const CaseSpec c1 = edited_case(source("cases/two_layer_tank_2d.toml"), one_fluid);
  ASSERT_EQ(c1.materials().size(), 1u);
  const Figures one = run_tank(c1);
  std::printf("Riemann SPH, the tank of one fluid: mean kinetic energy %.3g of M g H / 2, largest speed %.3g m/s\n", one.ke,
              one.vmax);
  EXPECT_LT(two.ke, 1.5 * one.ke) << "residual kinetic energy against one fluid's";
  EXPECT_LT(two.vmax, 1.5 * one.vmax) << "residual speed against one fluid's";
}
