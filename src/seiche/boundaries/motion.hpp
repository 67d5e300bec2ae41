#pragma once
// Prescribed motion of a wall block: displacement d(t) from its initial position, its
// velocity and acceleration; or a rotation by theta(t) about an axis through `center` (a gate, a
// flap wave maker), its angular velocity and acceleration. A sliding wall keeps its place but its surface
// moves with a constant velocity (a lid or a belt: the driven lid of a cavity, Couette flow). A
// piston wave maker is a sinusoidal translation along x whose amplitude grows from zero over
// `ramp` seconds (a half-cosine ramp, so that the paddle starts without a jump in velocity or
// acceleration); the case reader sets its amplitude from the wave it is to make
// (boundaries/wave_theory.hpp).

#include <cmath>
#include <numbers>

#include "seiche/core/vec.hpp"

namespace seiche {

enum class MotionKind { None, Linear, Sinusoidal, Sliding, PistonWave, Rotation, FlapWave };

struct MotionSpec {
  MotionKind kind = MotionKind::None;
  double velocity[3] = {0, 0, 0};   // linear, sliding: constant velocity, m/s
  double amplitude[3] = {0, 0, 0};  // sinusoidal: amplitude vector, m
  double frequency = 0;             // Hz
  double phase = 0;                 // rad
  double start = 0;                 // s: at rest before this time
  double ramp = 0;                  // s: piston wave, the time over which the amplitude grows to its own
  double wave_height = 0, period = 0, water_depth = 0;  // piston and flap wave: the target wave (m, s, m)
  double center[3] = {0, 0, 0};     // rotation, flap wave: a point of the axis (the hinge), m
  double axis[3] = {0, 0, 1};       // rotation, flap wave: the axis (unit; 2-D: z)
  double angle = 0;                 // rotation: amplitude of theta(t) = angle [sin(w (t - t0) + phase) - sin(phase)], rad
  double hinge_height = 0;          // flap wave: the hinge's height above the bed, m
  bool operator==(const MotionSpec&) const = default;
};

// d(t) = A [sin(w (t - t0) + phi) - sin(phi)] (sinusoidal), v (t - t0) (linear), for t >= t0.
template <int D>
struct Motion {
  MotionSpec s;

  bool moving() const { return s.kind != MotionKind::None; }

  // The ramp r(tau) of a piston wave and its first two derivatives: 1 - cos from 0 to 1 over
  // `ramp` seconds, then 1.
  void ramp_of(double tau, double& r, double& dr, double& ddr) const {
    if ((s.kind != MotionKind::PistonWave && s.kind != MotionKind::FlapWave) || tau >= s.ramp) {
      r = 1, dr = 0, ddr = 0;
      return;
    }
    const double a = std::numbers::pi / s.ramp;
    r = 0.5 * (1 - std::cos(a * tau));
    dr = 0.5 * a * std::sin(a * tau);
    ddr = 0.5 * a * a * std::cos(a * tau);
  }
  bool oscillates() const { return s.kind == MotionKind::Sinusoidal || s.kind == MotionKind::PistonWave; }
  bool rotates() const { return s.kind == MotionKind::Rotation || s.kind == MotionKind::FlapWave; }

  // The ramped sinusoid r(tau) [sin(w tau + phi) - sin(phi)] (k = 0) and its first two time
  // derivatives (k = 1, 2), 0 before the start.
  double sinusoid(double t, int k) const {
    const double tau = t - s.start;
    if (tau <= 0) return 0;
    double r, dr, ddr;
    ramp_of(tau, r, dr, ddr);
    const double w = 2 * std::numbers::pi * s.frequency;
    const double sn = std::sin(w * tau + s.phase), cs = std::cos(w * tau + s.phase), base = sn - std::sin(s.phase);
    if (k == 0) return r * base;
    if (k == 1) return r * w * cs + dr * base;
    return -r * w * w * sn + 2 * dr * w * cs + ddr * base;
  }
  // Rotation: the angle theta(t) from the start (rad) and its rates.
  double angle(double t) const { return rotates() ? s.angle * sinusoid(t, 0) : 0; }
  double angular_velocity(double t) const { return rotates() ? s.angle * sinusoid(t, 1) : 0; }
  double angular_acceleration(double t) const { return rotates() ? s.angle * sinusoid(t, 2) : 0; }

  Vec<D, double> displacement(double t) const {
    Vec<D, double> d = Vec<D, double>::zero();
    const double tau = t - s.start;
    if (tau <= 0) return d;
    if (s.kind == MotionKind::Linear) {
      for (int i = 0; i < D; ++i) d[i] = s.velocity[i] * tau;
    } else if (oscillates()) {
      double r, dr, ddr;
      ramp_of(tau, r, dr, ddr);
      const double w = 2 * std::numbers::pi * s.frequency;
      const double f = r * (std::sin(w * tau + s.phase) - std::sin(s.phase));
      for (int i = 0; i < D; ++i) d[i] = s.amplitude[i] * f;
    }
    return d;
  }
  Vec<D, double> velocity(double t) const {
    Vec<D, double> v = Vec<D, double>::zero();
    const double tau = t - s.start;
    if (tau < 0) return v;
    if (s.kind == MotionKind::Linear || s.kind == MotionKind::Sliding) {
      for (int i = 0; i < D; ++i) v[i] = s.velocity[i];
    } else if (oscillates()) {
      double r, dr, ddr;
      ramp_of(tau, r, dr, ddr);
      const double w = 2 * std::numbers::pi * s.frequency;
      const double f = r * w * std::cos(w * tau + s.phase) + dr * (std::sin(w * tau + s.phase) - std::sin(s.phase));
      for (int i = 0; i < D; ++i) v[i] = s.amplitude[i] * f;
    }
    return v;
  }
  Vec<D, double> acceleration(double t) const {
    Vec<D, double> a = Vec<D, double>::zero();
    const double tau = t - s.start;
    if (tau < 0 || !oscillates()) return a;
    double r, dr, ddr;
    ramp_of(tau, r, dr, ddr);
    const double w = 2 * std::numbers::pi * s.frequency;
    const double sn = std::sin(w * tau + s.phase), cs = std::cos(w * tau + s.phase);
    const double f = -r * w * w * sn + 2 * dr * w * cs + ddr * (sn - std::sin(s.phase));
    for (int i = 0; i < D; ++i) a[i] = s.amplitude[i] * f;
    return a;
  }
};

}  // namespace seiche
