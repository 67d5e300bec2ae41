// Open boundaries (boundaries/open_boundary.hpp): the first-order interpolation that extrapolates
// the fluid's state into the buffers, the state each buffer particle takes, what crosses the
// boundaries in a step (conversion, creation, removal, the mass counted), and the case reader's
// refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "seiche/boundaries/open_boundary.hpp"
#include "seiche/core/error.hpp"
#include "seiche/io/case_reader.hpp"
#include "seiche/neighbors/cell_list.hpp"
#include "tiny_case.hpp"

using namespace seiche;

namespace {

// f = 3 + 2 x - 5 y sampled on a lattice of spacing dp over the points with x >= x_min.
CorrectedInterpolation<2, 1> interpolate_linear(double x0, double y0, double dp, double x_min, double h) {
  CorrectedInterpolation<2, 1> ci;
  const double support = 2 * h;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      const double xj = (i + 0.5) * dp, yj = (j + 0.5) * dp;
      if (xj < x_min) continue;
      const double rx = xj - x0, ry = yj - y0, r = std::hypot(rx, ry);
      if (r >= support) continue;
      const double q = r / h, W = (1 - q / 2) * (1 - q / 2) * (1 - q / 2) * (1 - q / 2) * (2 * q + 1);  // Wendland C2 shape
      const double dWdr = -5 * q * (1 - q / 2) * (1 - q / 2) * (1 - q / 2) / h;
      const double F = r > 0 ? dWdr / r : 0;
      const double f[1] = {3 + 2 * xj - 5 * yj};
      const double rr[2] = {rx, ry}, gW[2] = {-rx * F, -ry * F};
      ci.add(f, dp * dp, W, rr, gW);
    }
  return ci;
}

}  // namespace

TEST(OpenBoundary, CorrectedInterpolationIsExactForLinearFields) {
  const double dp = 0.1, h = 0.13;
  for (double x_min : {-1.0, 0.0}) {  // a full neighbourhood, then a one-sided one (the point at the edge)
    SCOPED_TRACE(x_min);
    CorrectedInterpolation<2, 1> ci = interpolate_linear(0.03, 0.02, dp, x_min, h);
    ASSERT_TRUE(ci.solve(h));
    EXPECT_TRUE(ci.first_order);
    EXPECT_NEAR(ci.value[0], 3 + 2 * 0.03 - 5 * 0.02, 1e-10);
    EXPECT_NEAR(ci.grad[0][0], 2.0, 1e-9);
    EXPECT_NEAR(ci.grad[0][1], -5.0, 1e-9);
  }
}

TEST(OpenBoundary, CorrectedInterpolationFallsBackToShepard) {
  CorrectedInterpolation<2, 1> none;
  EXPECT_FALSE(none.solve(0.1));  // nothing around: nothing known
  CorrectedInterpolation<2, 1> one;
  const double f[1] = {7.0}, r[2] = {0.05, 0.0}, gW[2] = {-1.0, 0.0};
  one.add(f, 0.01, 2.0, r, gW);
  ASSERT_TRUE(one.solve(0.1));
  EXPECT_FALSE(one.first_order);  // one neighbour spans no gradient
  EXPECT_DOUBLE_EQ(one.value[0], 7.0);
  EXPECT_EQ(one.grad[0][0], 0.0);
}

namespace {

OpenBoundarySpec zone(OpenType t, double x0, double x1, double nx) {
  OpenBoundarySpec s;
  s.type = t;
  s.min[0] = x0;
  s.max[0] = x1;
  s.min[1] = 0;
  s.max[1] = 1;
  s.normal[0] = nx;
  s.velocity_mode = t == OpenType::Inlet ? OpenVelocity::Prescribed : OpenVelocity::Extrapolated;
  s.pressure_mode = t == OpenType::Inlet ? OpenPressure::Extrapolated : OpenPressure::Prescribed;
  return s;
}

Material water() {
  Material m;
  m.rho0 = 1000;
  m.c0 = 10;
  return m;
}

}  // namespace

TEST(OpenBoundary, AdvanceConvertsCreatesAndRemoves) {
  const double dp = 0.1;
  const OpenBoundaries<2> ob({zone(OpenType::Inlet, -0.3, 0.0, 1.0), zone(OpenType::Outlet, 2.0, 2.3, -1.0)}, dp,
                             KernelKind::WendlandC2, real(0.13), water(), Vec<2>::zero());
  ParticleSet<2> ps;
  auto add = [&](double x, double y, double u, Kind k, int z) {
    ps.push_back(Vec<2>{{real(x), real(y)}}, Vec<2>{{real(u), 0}}, 1000, 0, real(10.0 + ps.size()), k, 0);
    ps.zone.push_back(static_cast<std::uint8_t>(z));
  };
  add(-0.01, 0.5, 1.0, Kind::Buffer, 1);  // 0: crosses the inlet plane -> fluid, a new buffer particle behind
  add(-0.2, 0.5, 1.0, Kind::Buffer, 1);   // 1: stays in the inlet buffer
  add(2.01, 0.5, 0.0, Kind::Fluid, 0);    // 2: has entered the outlet buffer -> buffer
  add(2.29, 0.5, 1.0, Kind::Buffer, 2);   // 3: leaves the outlet buffer's far end -> removed
  add(-0.05, 0.5, 0.0, Kind::Fluid, 0);   // 4: flowed back into the inlet buffer -> removed
  add(1.0, 0.5, 0.0, Kind::Fluid, 0);     // 5: in the channel, untouched
  add(2.1, 0.5, 0.0, Kind::Buffer, 2);    // 6: moved back into the fluid? no: stays (u = 0)
  add(-0.1, 0.5, 0.0, Kind::Wall, 0);     // 7: a wall particle in the box is not the boundary's
  std::uint32_t next = 100;
  const OpenFlux f = ob.advance(ps, 0.02, next);
  EXPECT_EQ(f.created, 1u);
  EXPECT_EQ(f.removed, 1u);  // the buffer particle 3 (the fluid particle 4 is counted as outflow)
  EXPECT_DOUBLE_EQ(f.inflow, 10.0);  // particle 0's mass
  EXPECT_DOUBLE_EQ(f.outflow, 12.0 + 14.0);  // particles 2 and 4
  EXPECT_EQ(next, 101u);
  ASSERT_EQ(ps.size(), 7u);  // 8 + 1 created - 3 and 4 removed
  auto find = [&](std::uint32_t id) {
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.id[i] == id) return i;
    ADD_FAILURE() << "no particle " << id;
    return std::size_t(0);
  };
  EXPECT_TRUE(ps.is_fluid(find(0)));
  EXPECT_EQ(ps.zone[find(0)], 0);
  EXPECT_NEAR(ps.pos[find(0)][0], 0.01, 1e-6);
  const std::size_t c = find(100);
  EXPECT_EQ(ps.kind[c], std::uint8_t(Kind::Buffer));
  EXPECT_EQ(ps.zone[c], 1);
  EXPECT_NEAR(ps.pos[c][0], 0.01 - 0.3, 1e-6);  // one buffer depth behind
  EXPECT_NEAR(ps.pos[find(1)][0], -0.18, 1e-6);
  EXPECT_EQ(ps.kind[find(2)], std::uint8_t(Kind::Buffer));
  EXPECT_EQ(ps.zone[find(2)], 2);
  EXPECT_TRUE(ps.is_fluid(find(5)));
  EXPECT_EQ(ps.kind[find(6)], std::uint8_t(Kind::Buffer));
  EXPECT_TRUE(ps.is_wall(find(7)));
}

TEST(OpenBoundary, ImposeExtrapolatesAndPrescribes) {
  // Fluid on x in (0, 1) with p = 50 - 20 x and u = (1 + y, 0.5 y); an inlet buffer on x < 0 with
  // a prescribed velocity expression and an outlet buffer on x > 1 with a prescribed pressure.
  const double dp = 0.05;
  const real h = real(1.3 * dp);
  OpenBoundarySpec in = zone(OpenType::Inlet, -0.15, 0.0, 1.0);
  in.velocity_expr[0] = "2 * y";
  in.velocity[1] = 0.25;
  OpenBoundarySpec out = zone(OpenType::Outlet, 1.0, 1.15, -1.0);
  out.pressure = 3.0;
  const Material m = water();
  const OpenBoundaries<2> ob({in, out}, dp, KernelKind::WendlandC2, h, m, Vec<2>::zero());
  ParticleSet<2> ps;
  for (int i = -3; i < 23; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = (i + 0.5) * dp, y = (j + 0.5) * dp;
      const bool buffer = x < 0 || x > 1;
      const double p = 50 - 20 * x;
      ps.push_back(Vec<2>{{real(x), real(y)}}, buffer ? Vec<2>::zero() : Vec<2>{{real(1 + y), real(0.5 * y)}},
                   m.eos().density(real(p)), real(p), real(m.rho0 * dp * dp), buffer ? Kind::Buffer : Kind::Fluid, 0);
      ps.zone.push_back(static_cast<std::uint8_t>(buffer ? (x < 0 ? 1 : 2) : 0));
      if (buffer) ps.p.back() = 0;
    }
  CellList<2> cells;
  const bool periodic[2] = {false, false};
  cells.setup(Vec<2, double>{{-0.2, -0.1}}, Vec<2, double>{{1.2, 1.1}}, 2 * double(h), periodic, 2);
  std::vector<std::uint32_t> perm;
  cells.bin(ps.pos, perm);
  ParticleSet<2>::PermuteScratch scratch;
  ps.permute(perm, scratch);
  ob.impose(cells, ps, 0.0);
  int checked = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.kind[i] != std::uint8_t(Kind::Buffer)) continue;
    const double x = ps.pos[i][0], y = ps.pos[i][1];
    if (y < 0.15 || y > 0.85) continue;  // away from the lattice's edges, where the mirror point has fluid on all sides
    if (x < 0) {  // inlet: prescribed velocity, extrapolated pressure (exact for a linear field)
      EXPECT_NEAR(ps.vel[i][0], 2 * y, 1e-5);
      EXPECT_NEAR(ps.vel[i][1], 0.25, 1e-6);
      EXPECT_NEAR(ps.p[i], 50 - 20 * x, 2e-3) << x << " " << y;
    } else {  // outlet: prescribed pressure, extrapolated velocity
      EXPECT_NEAR(ps.p[i], 3.0, 1e-6);
      EXPECT_NEAR(ps.vel[i][0], 1 + y, 1e-4) << x << " " << y;
      EXPECT_NEAR(ps.vel[i][1], 0.5 * y, 1e-4);
    }
    EXPECT_NEAR(ps.rho[i], m.eos().density(ps.p[i]), 1e-3);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

namespace {

const std::string kOpenCase = seiche::test::kTinyCase + R"(
[domain]
min = [-0.3, -0.1]
max = [1.0, 0.6]

[[open_boundary]]
type = "inlet"
min = [-0.2, 0.0]
max = [0.0, 0.5]
normal = [1.0, 0.0]
velocity = [0.5, 0.0]
)";

std::string open_error(const std::string& from, const std::string& to) {
  std::string text = kOpenCase;
  const auto p = text.find(from);
  if (p == std::string::npos) return "no '" + from + "' in the case";
  text.replace(p, from.size(), to);
  try {
    read_case_text(text, "open.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(OpenBoundary, CaseReaderTakesAZone) {
  const CaseSpec c = read_case_text(kOpenCase, "open.toml");
  ASSERT_EQ(c.open_boundaries.size(), 1u);
  const OpenBoundarySpec& o = c.open_boundaries[0];
  EXPECT_EQ(o.type, OpenType::Inlet);
  EXPECT_EQ(o.velocity_mode, OpenVelocity::Prescribed);
  EXPECT_EQ(o.pressure_mode, OpenPressure::Extrapolated);
  EXPECT_DOUBLE_EQ(o.velocity[0], 0.5);
  EXPECT_EQ(o.axis(), 0);
  EXPECT_DOUBLE_EQ(o.plane(), 0.0);
  EXPECT_NEAR(o.depth(), 0.2, 1e-12);
  EXPECT_FALSE(std::isfinite(o.level));
}

TEST(OpenBoundary, CaseReaderRefusals) {
  struct Refusal {
    const char *from, *to, *says;
  };
  const Refusal refusals[] = {
      {"min = [-0.2, 0.0]", "min = [-0.05, 0.0]", "open_boundary[0].max"},  // the key named
      {"min = [-0.2, 0.0]", "min = [-0.05, 0.0]", "less than the kernel support"},
      {"min = [-0.2, 0.0]", "min = [-0.225, 0.0]", "not a whole number of particle spacings"},
      {"normal = [1.0, 0.0]", "normal = [0.7, 0.7]", "unit vector along one axis"},
      {"velocity = [0.5, 0.0]", "velocity = [-0.5, 0.0]", "must point into the fluid"},
      {"velocity = [0.5, 0.0]\n", "", "missing required key"},
      {"velocity = [0.5, 0.0]", "velocity = [0.5, 0.0]\npressure_mode = \"hydrostatic\"", "give level"},
      {"dp = 0.05\n", "dp = 0.05\nscheme = \"isph\"\n", "open boundaries need sph.scheme"},
      {"min = [-0.3, -0.1]", "min = [-0.1, -0.1]", "reaches outside the domain"},
      {"velocity = [0.5, 0.0]", "velocity = [0.5, 0.0]\npressure = 2.0", "applies to pressure_mode = \"prescribed\" only"},
  };
  for (const Refusal& r : refusals) {
    const std::string e = open_error(r.from, r.to);
    EXPECT_NE(e.find(r.says), std::string::npos) << r.to << ": " << e;
  }
}

TEST(OpenBoundary, InflowVelocityFromATimeSeries) {
  // u(t) from a CSV: 0 at t = 0, 0.5 m/s from t = 1 s; v held at 0.
  const std::string file = test::write_temp_file("inflow.csv", "# inflow\nt,u\n0,0\n0.5,0.25\n1,0.5\n2,0.5\n");
  std::string text = kOpenCase;
  text.replace(text.find("velocity = [0.5, 0.0]"), 21,
               "velocity_file = \"" + file + "\"\nvelocity_time = \"t\"\nvelocity_columns = [\"u\", \"\"]");
  const CaseSpec c = read_case_text(text, "open.toml");
  const OpenBoundarySpec& o = c.open_boundaries[0];
  EXPECT_NEAR(o.velocity_series[0](0.5), 0.25, 1e-12);
  EXPECT_NEAR(o.velocity_series[0](3.0), 0.5, 1e-12) << "the last row's after it";
  EXPECT_EQ(o.velocity_series[1](0.7), 0.0);
  // A buffer particle takes the series' value at the time of the evaluation.
  const double dp = 0.05;
  const OpenBoundaries<2> ob({o}, dp, KernelKind::WendlandC2, real(1.5 * dp), water(), Vec<2>::zero());
  ParticleSet<2> ps;
  ps.push_back(Vec<2>{{real(-0.1), real(0.2)}}, Vec<2>::zero(), 1000, 0, real(1000 * dp * dp), Kind::Buffer, 0);
  ps.zone.push_back(1);
  CellList<2> cells;
  const bool periodic[2] = {false, false};
  cells.setup(Vec<2, double>{{-0.3, -0.1}}, Vec<2, double>{{1.0, 0.6}}, 3 * dp, periodic, 2);
  std::vector<std::uint32_t> perm;
  cells.bin(ps.pos, perm);
  for (double t : {0.25, 0.75, 1.5}) {
    ob.impose(cells, ps, t);
    EXPECT_NEAR(ps.vel[0][0], o.velocity_series[0](t), 1e-6) << t;
    EXPECT_EQ(ps.vel[0][1], real(0));
  }
  // Refusals: both velocity and the file; a column count that is not the dimension.
  std::string both = text;
  both.replace(both.find("velocity_time"), 13, "velocity = [0.5, 0.0]\nvelocity_time");
  EXPECT_THROW(read_case_text(both, "open.toml"), InputError);
  std::string one = text;
  one.replace(one.find("[\"u\", \"\"]"), 9, "[\"u\"]");
  EXPECT_THROW(read_case_text(one, "open.toml"), InputError);
}
