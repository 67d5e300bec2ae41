#pragma once
// Linear (first-order) water-wave theory for wave makers: the dispersion relation and Biesel's
// transfer functions from a paddle's stroke to the height of the progressive wave it makes
// (Biesel & Suquet 1951; Dean & Dalrymple 1991, "Water wave mechanics for engineers and
// scientists", sec. 6.3, eqs. 6.20 and 6.21). Double precision: these set up a case.

#include <cmath>
#include <stdexcept>

namespace seiche {

// The wave number k of angular frequency omega in water of depth h under gravity g: the root of
// omega^2 = g k tanh(k h) (Newton's method from the deep- or shallow-water value, whichever is
// closer; it converges in a handful of steps for any k h).
inline double wave_number(double omega, double depth, double g) {
  if (!(omega > 0) || !(depth > 0) || !(g > 0)) throw std::invalid_argument("wave_number: omega, depth and g must be positive");
  const double deep = omega * omega / g, shallow = omega / std::sqrt(g * depth);
  double k = deep * depth > 1 ? deep : shallow;
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k * depth);
    const double f = g * k * t - omega * omega;
    const double df = g * t + g * k * depth * (1 - t * t);
    const double step = f / df;
    k -= step;
    if (std::abs(step) < 1e-14 * k) break;
  }
  return k;
}

// H / S of a piston paddle: the wave height over the stroke (twice the amplitude of the paddle's
// displacement), 2 (cosh 2kh - 1) / (sinh 2kh + 2kh); about kh in shallow water, 2 in deep water.
inline double piston_height_over_stroke(double kh) {
  return 2 * (std::cosh(2 * kh) - 1) / (std::sinh(2 * kh) + 2 * kh);
}

// H / S of a flap hinged at the bed, S its stroke at the still-water level:
// 4 sinh kh (kh sinh kh - cosh kh + 1) / (kh (sinh 2kh + 2kh)); about kh / 2 in shallow water.
inline double flap_height_over_stroke(double kh) {
  return 4 * std::sinh(kh) * (kh * std::sinh(kh) - std::cosh(kh) + 1) / (kh * (std::sinh(2 * kh) + 2 * kh));
}

// A flap hinged a height d above the bed (kd = k d < kh), its stroke S at the still-water level:
// Biesel's H/S = 4 sinh kh / (sinh 2kh + 2kh) k int f(z) cosh k(z + h) dz with the paddle's
// displacement f(z) = (z + h - d)/(h - d) above the hinge and 0 below it, which gives
// H/S = 4 sinh kh [sinh kh - (cosh kh - cosh kd) / (kh - kd)] / (sinh 2kh + 2kh);
// kd = 0 is the bed-hinged flap above, kd -> kh no paddle at all.
inline double hinged_flap_height_over_stroke(double kh, double kd) {
  return 4 * std::sinh(kh) * (std::sinh(kh) - (std::cosh(kh) - std::cosh(kd)) / (kh - kd)) / (std::sinh(2 * kh) + 2 * kh);
}

}  // namespace seiche
