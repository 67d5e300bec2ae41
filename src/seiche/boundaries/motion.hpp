#pragma once
// Prescribed motion of a wall block: displacement d(t) from its initial position, its
// velocity and acceleration. Translation only. A sliding wall keeps its place but its surface
// moves with a constant velocity (a lid or a belt: the driven lid of a cavity, Couette flow).

#include <cmath>
#include <numbers>

#include "seiche/core/vec.hpp"

namespace seiche {

enum class MotionKind { None, Linear, Sinusoidal, Sliding };

struct MotionSpec {
  MotionKind kind = MotionKind::None;
  double velocity[3] = {0, 0, 0};   // linear, sliding: constant velocity, m/s
  double amplitude[3] = {0, 0, 0};  // sinusoidal: amplitude vector, m
  double frequency = 0;             // Hz
  double phase = 0;                 // rad
  double start = 0;                 // s: at rest before this time
  bool operator==(const MotionSpec&) const = default;
};

// d(t) = A [sin(w (t - t0) + phi) - sin(phi)] (sinusoidal), v (t - t0) (linear), for t >= t0.
template <int D>
struct Motion {
  MotionSpec s;

  bool moving() const { return s.kind != MotionKind::None; }

  Vec<D, double> displacement(double t) const {
    Vec<D, double> d = Vec<D, double>::zero();
    const double tau = t - s.start;
    if (tau <= 0) return d;
    if (s.kind == MotionKind::Linear) {
      for (int i = 0; i < D; ++i) d[i] = s.velocity[i] * tau;
    } else if (s.kind == MotionKind::Sinusoidal) {
      const double w = 2 * std::numbers::pi * s.frequency;
      const double f = std::sin(w * tau + s.phase) - std::sin(s.phase);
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
    } else if (s.kind == MotionKind::Sinusoidal) {
      const double w = 2 * std::numbers::pi * s.frequency;
      const double f = w * std::cos(w * tau + s.phase);
      for (int i = 0; i < D; ++i) v[i] = s.amplitude[i] * f;
    }
    return v;
  }
  Vec<D, double> acceleration(double t) const {
    Vec<D, double> a = Vec<D, double>::zero();
    const double tau = t - s.start;
    if (tau < 0 || s.kind != MotionKind::Sinusoidal) return a;
    const double w = 2 * std::numbers::pi * s.frequency;
    const double f = -w * w * std::sin(w * tau + s.phase);
    for (int i = 0; i < D; ++i) a[i] = s.amplitude[i] * f;
    return a;
  }
};

}  // namespace seiche
