#pragma once
// Linear (first-order) water-wave theory for wave makers: the dispersion relation and Biesel's
// transfer functions from a paddle's stroke to the height of the progressive wave it makes
// (Biesel & Suquet 1951; Dean & Dalrymple 1991, "Water wave mechanics for engineers and
// scientists", sec. 6.3, eqs. 6.20 and 6.21). Double precision: these set up a case.

#include <cmath>
#include <numbers>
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

// Second order, piston (Madsen 1971, "On the generation of long waves", J. Geophys. Res. 76(36),
// in the form of Altomare et al. 2017, Coast. Eng. 127, eq. 6): the amplitude X2 of the paddle's
// second harmonic, x(t) = S/2 sin(wt) + X2 sin(2wt), that cancels the free second-harmonic wave a
// purely sinusoidal stroke also makes: X2 = H^2 / (32 h) (3 cosh kh / sinh^3 kh - 2 / m1), m1 = H/S
// of the first order. Valid for Ursell numbers H L^2 / h^3 below 8 pi^2 / 3.
inline double piston_second_order_amplitude(double H, double depth, double kh) {
  const double sh = std::sinh(kh);
  return H * H / (32 * depth) * (3 * std::cosh(kh) / (sh * sh * sh) - 2 / piston_height_over_stroke(kh));
}
inline constexpr double madsen_ursell_limit = 8 * std::numbers::pi * std::numbers::pi / 3;

// A wave spectrum: JONSWAP (Hasselmann et al. 1973) with peak enhancement gamma, Pierson-Moskowitz
// at gamma = 1: S(f) = a f^-5 exp(-5/4 (fp/f)^4) gamma^exp(-(f - fp)^2 / (2 sigma^2 fp^2)),
// sigma = 0.07 below the peak and 0.09 above it, the scale a set so that 4 sqrt(m0) = Hs. The
// shape before scaling, m^2 s:
inline double jonswap_shape(double f, double fp, double gamma) {
  if (!(f > 0)) return 0;
  const double sigma = f <= fp ? 0.07 : 0.09, r = fp / f;
  return std::pow(f, -5.0) * std::exp(-1.25 * r * r * r * r) * std::pow(gamma, std::exp(-(f - fp) * (f - fp) / (2 * sigma * sigma * fp * fp)));
}

}  // namespace seiche
