// Walls with prescribed motion: a sinusoidal piston's particles follow d(t) exactly, its
// velocity and acceleration are the derivatives of d, and it sets the water moving. Particles
// that leave the domain are removed and counted, without stopping the run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <map>

#include <fmt/format.h>

#include "physics_util.hpp"
#include "seiche/boundaries/motion.hpp"
#include "seiche/run/simulation.hpp"

using namespace seiche;
using namespace seiche::test;

TEST(Motion, VelocityAndAccelerationAreDerivatives) {
  MotionSpec s;
  s.kind = MotionKind::Sinusoidal;
  s.amplitude[0] = 0.05;
  s.amplitude[1] = -0.02;
  s.frequency = 0.8;
  s.phase = 0.3;
  s.start = 0.1;
  Motion<2> m{s};
  EXPECT_EQ(m.displacement(0.05)[0], 0.0);  // at rest before the start
  EXPECT_NEAR(m.displacement(0.1)[0], 0.0, 1e-15);
  for (double t : {0.2, 0.7, 1.3}) {
    const double e = 1e-5;
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR((m.displacement(t + e)[d] - m.displacement(t - e)[d]) / (2 * e), m.velocity(t)[d], 1e-7);
      EXPECT_NEAR((m.velocity(t + e)[d] - m.velocity(t - e)[d]) / (2 * e), m.acceleration(t)[d], 1e-6);
    }
  }
  s.kind = MotionKind::Sliding;
  s.velocity[0] = 2.0;
  Motion<2> belt{s};
  EXPECT_EQ(belt.displacement(5.0)[0], 0.0);  // stays in place...
  EXPECT_EQ(belt.velocity(5.0)[0], 2.0);      // ...but its surface moves
}

namespace {
const char* kPiston = R"(
[case]
dimension = 2
end_time = 0.3
[fluid]
max_speed = 2.0
[sph]
dp = 0.02
[walls]
model = "adami"
slip = "free_slip"
[domain]
min = [-0.2, -0.1]
max = [1.2, 0.8]
[[geometry]]
shape = "box"
kind = "wall"
min = [0.0, 0.0]
max = [1.0, 0.6]
fill = "hollow"
open = ["+y", "-x"]
[[geometry]]
shape = "box"
kind = "fluid"
min = [0.0, 0.0]
max = [1.0, 0.3]
[[geometry]]           # the piston: a slab left of the water, moving in x
shape = "box"
kind = "wall"
min = [-0.06, 0.0]
max = [0.0, 0.5]
motion = { type = "sinusoidal", amplitude = [0.04, 0.0], frequency = 2.0 }
)";
}  // namespace

TEST(Motion, PistonFollowsPrescribedDisplacementAndPushesWater) {
  CaseSpec c = read_case_text(kPiston, "piston.toml");
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  auto& ps = sim.particles();
  std::map<std::uint32_t, Vec<2>> start;  // piston particles by id
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.group[i] == 2) start[ps.id[i]] = ps.pos[i];
  ASSERT_EQ(start.size(), 3u * 25u);
  const Motion<2> m{c.geometry[2].motion};
  // An eighth of the period, mid-stroke, where the piston moves at 0.7 of its top speed: the
  // particles' velocity is the prescribed one (at the quarter period below it is about zero).
  while (sim.state().time < 0.0625) sim.step();
  const double t8 = sim.state().time;
  ASSERT_GT(m.velocity(t8)[0], 0.5 * m.velocity(0.0)[0]);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.group[i] == 2) {
      EXPECT_NEAR(ps.vel[i][0], m.velocity(t8)[0], 1e-5 + 1e-5 * std::fabs(m.velocity(t8)[0]));
      EXPECT_NEAR(ps.vel[i][1], 0.0, 1e-7);
      EXPECT_NEAR(ps.pos[i][0], start.at(ps.id[i])[0] + m.displacement(t8)[0], 2e-6);
    }
  while (sim.state().time < 0.125) sim.step();  // a quarter period: the piston is at full stroke
  const double t = sim.state().time;
  double px = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.group[i] == 2) {
      const Vec<2> x0 = start.at(ps.id[i]);
      EXPECT_NEAR(ps.pos[i][0], x0[0] + m.displacement(t)[0], 2e-6);
      EXPECT_NEAR(ps.pos[i][1], x0[1], 1e-7);
      EXPECT_NEAR(ps.vel[i][0], m.velocity(t)[0], 1e-5);
    }
    if (ps.is_fluid(i)) px += ps.mass[i] * ps.vel[i][0];
  }
  EXPECT_GT(px, 0.5) << "the piston pushes the water towards +x (kg m/s per metre)";
}

TEST(Domain, EscapedParticlesAreRemovedAndCounted) {
  // Water released above a floor that is shorter than the water: the overhang falls out.
  const char* text = R"(
[case]
dimension = 2
end_time = 0.35
[fluid]
max_speed = 4.0
[sph]
dp = 0.02
[domain]
min = [-0.1, -0.2]
max = [1.1, 0.7]
[[geometry]]
shape = "box"
kind = "wall"
min = [0.0, -0.06]
max = [0.5, 0.0]
[[geometry]]
shape = "box"
kind = "fluid"
min = [0.0, 0.2]
max = [1.0, 0.4]
)";
  CaseSpec c = read_case_text(text, "fall.toml");
  RunOptions opt;
  opt.log = std::tmpfile();  // the log says when particles left, and where the first of them was
  ASSERT_NE(opt.log, nullptr);
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  std::size_t fluid0 = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) fluid0 += sim.particles().is_fluid(i);
  while (sim.state().time < 0.35) sim.step();
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) fluid += sim.particles().is_fluid(i);
  EXPECT_GT(sim.state().removed, 50u);
  EXPECT_EQ(fluid + sim.state().removed, fluid0);
  for (const auto& x : sim.particles().pos) EXPECT_GE(x[1], -0.2);

  std::string log;
  std::rewind(opt.log);
  for (int ch; (ch = std::fgetc(opt.log)) != EOF;) log += static_cast<char>(ch);
  std::fclose(opt.log);
  const std::string tag = "left the domain and were removed";
  ASSERT_NE(log.find(tag), std::string::npos) << log.substr(0, 2000);
  // Each line names the first removed particle's place, outside the domain [-0.1, 1.1] x [-0.2, 0.7]
  // (the first to leave go over the floor's left end, x < -0.1).
  const std::size_t at = log.find("the first at x = (", log.find(tag));
  ASSERT_NE(at, std::string::npos) << log.substr(0, 2000);
  double x = 0, y = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + at, "the first at x = (%lf, %lf)", &x, &y), 2) << log.substr(at, 200);
  EXPECT_TRUE(x < -0.1 || x >= 1.1 || y < -0.2 || y >= 0.7) << "x = (" << x << ", " << y << ")";
  EXPECT_GT(y, -0.2 - 0.35 * 4.0) << "a place the water can reach in the run";
  EXPECT_NE(log.find(fmt::format("({} in all)", sim.state().removed)), std::string::npos)
      << "the last line counts every particle removed";
}
