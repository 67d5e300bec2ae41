// Linear wave theory for wave makers (boundaries/wave_theory.hpp) against its limits, and the
// piston wave maker's motion (boundaries/motion.hpp): velocity and acceleration are the
// derivatives of the displacement through the ramp and after it; the case reader's stroke.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seiche/boundaries/damping_zone.hpp"
#include "seiche/boundaries/motion.hpp"
#include "seiche/boundaries/wall_motion.hpp"
#include "seiche/boundaries/wave_theory.hpp"
#include "seiche/io/case_reader.hpp"
#include "tiny_case.hpp"

using namespace seiche;

namespace {
constexpr double g = 9.81, pi = std::numbers::pi;
}

TEST(WaveTheory, DispersionRelationAndItsLimits) {
  for (double h : {0.05, 0.5, 5.0, 500.0})
    for (double T : {0.5, 1.21, 4.0, 20.0}) {
      const double w = 2 * pi / T, k = wave_number(w, h, g);
      EXPECT_NEAR(g * k * std::tanh(k * h), w * w, 1e-10 * w * w) << "h " << h << " T " << T;
    }
  // Deep water (kh >> 1): k = omega^2 / g; shallow (kh << 1): k = omega / sqrt(g h).
  const double w = 2 * pi / 1.0;
  EXPECT_NEAR(wave_number(w, 100.0, g), w * w / g, 1e-9 * w * w / g);
  const double ws = 2 * pi / 100.0, hs = 0.1;
  EXPECT_NEAR(wave_number(ws, hs, g), ws / std::sqrt(g * hs), 1e-3 * ws / std::sqrt(g * hs));
  EXPECT_THROW(wave_number(0, 1, g), std::invalid_argument);
}

TEST(WaveTheory, BieselTransferFunctionsLimits) {
  // Shallow water: the piston's H/S -> kh, the bed-hinged flap's -> kh / 2; deep water: both -> 2.
  for (double kh : {1e-3, 1e-2}) {
    EXPECT_NEAR(piston_height_over_stroke(kh), kh, 1e-3 * kh);
    EXPECT_NEAR(flap_height_over_stroke(kh), kh / 2, 1e-3 * kh);
  }
  EXPECT_NEAR(piston_height_over_stroke(20.0), 2.0, 1e-3);
  EXPECT_NEAR(flap_height_over_stroke(20.0), 2.0, 0.11);  // 2 - 2/kh
  // More wave per stroke as kh grows; the flap (less water moved) below the piston.
  double last = 0;
  for (double kh = 0.1; kh < 6; kh += 0.1) {
    const double p = piston_height_over_stroke(kh);
    EXPECT_GT(p, last);
    EXPECT_LT(flap_height_over_stroke(kh), p);
    last = p;
  }
}

TEST(WaveTheory, PistonMotionDerivativesThroughTheRamp) {
  Motion<2> m;
  m.s.kind = MotionKind::PistonWave;
  m.s.amplitude[0] = 0.02;
  m.s.frequency = 1 / 1.3;
  m.s.ramp = 2.6;
  m.s.start = 0.5;
  EXPECT_EQ(m.displacement(0.4)[0], 0.0) << "at rest before the start";
  EXPECT_EQ(m.velocity(0.5)[0], 0.0) << "the ramp starts from rest";
  EXPECT_EQ(m.acceleration(0.5)[0], 0.0) << "and without a jump in acceleration";
  const double e = 1e-5;
  for (double t = 0.6; t < 6; t += 0.37) {
    const double v_fd = (m.displacement(t + e)[0] - m.displacement(t - e)[0]) / (2 * e);
    const double a_fd = (m.velocity(t + e)[0] - m.velocity(t - e)[0]) / (2 * e);
    EXPECT_NEAR(m.velocity(t)[0], v_fd, 1e-7) << "t " << t;
    EXPECT_NEAR(m.acceleration(t)[0], a_fd, 1e-6) << "t " << t;
    EXPECT_EQ(m.displacement(t)[1], 0.0);
  }
  // After the ramp, the full sinusoid.
  const double t = 4.0, w = 2 * pi * m.s.frequency;
  EXPECT_NEAR(m.displacement(t)[0], 0.02 * std::sin(w * (t - 0.5)), 1e-15);
}

TEST(WaveTheory, CaseReaderSetsTheStrokeAndRefusesABreakingWave) {
  const std::string paddle =
      test::paddle_block("{ type = \"piston_wave\", wave_height = 0.05, period = 1.5, water_depth = 0.4 }");
  const CaseSpec c = read_case_text(test::kTinyCase + paddle, "flume.toml");
  const MotionSpec& s = c.geometry[1].motion;
  EXPECT_EQ(s.kind, MotionKind::PistonWave);
  const double k = wave_number(2 * pi / 1.5, 0.4, 9.81);
  EXPECT_NEAR(2 * s.amplitude[0] * piston_height_over_stroke(k * 0.4), 0.05, 1e-12) << "stroke S = H / (H/S)";
  EXPECT_DOUBLE_EQ(s.frequency, 1 / 1.5);
  EXPECT_DOUBLE_EQ(s.ramp, 3.0) << "two periods by default";
  std::string steep = test::kTinyCase + paddle;
  steep.replace(steep.find("wave_height = 0.05"), 18, "wave_height = 0.30");
  try {
    read_case_text(steep, "flume.toml");
    ADD_FAILURE() << "a breaking wave was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("Miche"), std::string::npos) << err.what();
  }
}

TEST(WaveTheory, DampingZoneRelaxesTheFluidAlongItsRamp) {
  DampingZone z;
  z.min[0] = 5, z.max[0] = 7, z.min[1] = -1, z.max[1] = 1, z.strength = 10;
  const double dt = 0.01;
  EXPECT_EQ(damping_factor<2>(z, Vec<2>{real(4.9), real(0)}, dt), real(1)) << "before the zone";
  EXPECT_EQ(damping_factor<2>(z, Vec<2>{real(5), real(0)}, dt), real(1)) << "its start: s = 0";
  EXPECT_FLOAT_EQ(damping_factor<2>(z, Vec<2>{real(6), real(0)}, dt), real(1 - 0.01 * 10 * 0.25));
  EXPECT_FLOAT_EQ(damping_factor<2>(z, Vec<2>{real(7), real(0)}, dt), real(0.9));
  EXPECT_EQ(damping_factor<2>(z, Vec<2>{real(6), real(1.5)}, dt), real(1)) << "above the box";
  EXPECT_EQ(damping_factor<2>(z, Vec<2>{real(7), real(0)}, 1.0), real(0)) << "never reversed";
  ParticleSet<2> ps;
  for (Kind k : {Kind::Fluid, Kind::Wall}) ps.push_back(Vec<2>{real(7), real(0)}, Vec<2>{real(1), real(-2)}, 1000, 0, 1, k, 0);
  apply_damping<2>({z}, ps, dt);
  EXPECT_FLOAT_EQ(ps.vel[0][0], 0.9f);
  EXPECT_FLOAT_EQ(ps.vel[0][1], -1.8f);
  EXPECT_EQ(ps.vel[1][0], real(1)) << "walls are not damped";
}

TEST(WaveTheory, CaseReaderTakesDampingZones) {
  const std::string zone = "\n[[damping]]\nmin = [0.3, 0.0]\nmax = [0.5, 0.6]\n";
  const CaseSpec c = read_case_text(test::kTinyCase + zone, "flume.toml");
  ASSERT_EQ(c.damping.size(), 1u);
  EXPECT_DOUBLE_EQ(c.damping[0].strength, 10.0) << "the declared default";
  EXPECT_DOUBLE_EQ(c.damping[0].max[0], 0.5);
  EXPECT_THROW(read_case_text(test::kTinyCase + "\n[[damping]]\nmin = [0.5, 0.0]\nmax = [0.3, 0.6]\n", "f.toml"), InputError);
  EXPECT_THROW(read_case_text(test::kTinyCase + "\n[[damping]]\nmin = [0.3, 0.0]\n", "f.toml"), InputError) << "max is required";
}

TEST(WaveTheory, HingedFlapTransferFunction) {
  for (double kh : {0.3, 1.0, 2.5}) {
    SCOPED_TRACE(kh);
    EXPECT_NEAR(hinged_flap_height_over_stroke(kh, 0.0), flap_height_over_stroke(kh), 1e-12);  // hinged at the bed
    // Biesel's integral by the midpoint rule: 4 sinh kh / (sinh 2kh + 2kh) k int f(z) cosh k(z + h) dz.
    const double h = 1.0, k = kh / h, d = 0.3;
    double integral = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double u = (i + 0.5) * h / n;  // z + h
      const double f = u > d ? (u - d) / (h - d) : 0.0;
      integral += f * std::cosh(k * u) * h / n;
    }
    const double expected = 4 * std::sinh(kh) / (std::sinh(2 * kh) + 2 * kh) * k * integral;
    EXPECT_NEAR(hinged_flap_height_over_stroke(kh, k * d), expected, 1e-8);
    EXPECT_LT(hinged_flap_height_over_stroke(kh, k * d), flap_height_over_stroke(kh));  // a raised hinge makes less wave
  }
}

TEST(WaveTheory, RotationAboutAHingeMovesWallsRigidly) {
  // A flap of two wall particles turning about z through (1, 0) by theta(t) = 0.2 sin(2 pi t).
  Motion<2> m;
  m.s.kind = MotionKind::Rotation;
  m.s.center[0] = 1.0;
  m.s.angle = 0.2;
  m.s.frequency = 1.0;
  ParticleSet<2> ps;
  ps.push_back(Vec<2>{{real(1), real(0.5)}}, Vec<2>::zero(), 1000, 0, 1, Kind::Wall, 0);
  ps.push_back(Vec<2>{{real(1), real(1.0)}}, Vec<2>::zero(), 1000, 0, 1, Kind::Wall, 0);
  ps.push_back(Vec<2>{{real(2), real(1.0)}}, Vec<2>::zero(), 1000, 0, 1, Kind::Fluid, 0);
  const double t = 0.1, theta = 0.2 * std::sin(2 * pi * t), rate = 0.2 * 2 * pi * std::cos(2 * pi * t);
  EXPECT_NEAR(m.angle(t), theta, 1e-12);
  EXPECT_NEAR(m.angular_velocity(t), rate, 1e-12);
  EXPECT_NEAR(m.angular_acceleration(t), -0.2 * 4 * pi * pi * std::sin(2 * pi * t), 1e-9);
  for (int k = 0; k < 10; ++k) move_wall_blocks<2>({m}, ps, 0.01 * k, 0.01 * (k + 1));
  // Counter-clockwise about z: the point 1 m above the hinge moves to -x.
  EXPECT_NEAR(ps.pos[1][0], 1 - std::sin(theta), 1e-6);
  EXPECT_NEAR(ps.pos[1][1], std::cos(theta), 1e-6);
  EXPECT_NEAR(ps.pos[0][0], 1 - 0.5 * std::sin(theta), 1e-6);
  EXPECT_NEAR(ps.vel[1][0], -rate * std::cos(theta), 1e-5);  // w z x r
  EXPECT_NEAR(ps.vel[1][1], -rate * std::sin(theta), 1e-5);
  EXPECT_EQ(ps.pos[2][0], 2);  // fluid is not the block's
}

TEST(WaveTheory, CaseReaderSetsTheFlapAngle) {
  const std::string flap = test::paddle_block(
      "{ type = \"flap_wave\", center = [-0.1, 0.0], wave_height = 0.04, period = 1.5, water_depth = 0.4, hinge_height = 0.1 }");
  const CaseSpec c = read_case_text(test::kTinyCase + flap, "flume.toml");
  const MotionSpec& s = c.geometry[1].motion;
  EXPECT_EQ(s.kind, MotionKind::FlapWave);
  const double k = wave_number(2 * pi / 1.5, 0.4, 9.81);
  const double stroke = 0.04 / hinged_flap_height_over_stroke(k * 0.4, k * 0.1);
  EXPECT_NEAR(s.angle, std::atan(0.5 * stroke / 0.3), 1e-12);
  EXPECT_DOUBLE_EQ(s.center[0], -0.1);
  std::string bad = test::kTinyCase + flap;
  bad.replace(bad.find("hinge_height = 0.1"), 18, "hinge_height = 0.5");
  try {
    read_case_text(bad, "flume.toml");
    ADD_FAILURE() << "a hinge above the water was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("below the still-water level"), std::string::npos) << err.what();
  }
}
