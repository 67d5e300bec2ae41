#pragma once
// Analysis of regular waves from level gauges (validation and tests): the sinusoid at a known
// period fitted to one gauge's series, and the incident and reflected waves separated from three
// or more gauges by the least squares of Mansard & Funke (1980), "The measurement of incident and
// reflected spectra using a least squares method", Proc. 17th Coastal Eng. Conf., 154-172 (the
// method scripts/reflection.py applies to a run's probes).

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace seiche {

// a + b cos wt + c sin wt fitted to (t, y) over [t0, t1] by least squares: the height
// 2 sqrt(b^2 + c^2) and the phase phi of H/2 cos(wt - phi). Samples that are not finite are skipped.
struct Sinusoid {
  double height = 0, phase = 0, mean = 0;
};
inline Sinusoid fit_sinusoid(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1, double period) {
  const double w = 2 * std::numbers::pi / period;
  double A[3][3] = {}, r[3] = {};
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1 || !std::isfinite(y[i])) continue;
    const double f[3] = {1, std::cos(w * t[i]), std::sin(w * t[i])};
    for (int a = 0; a < 3; ++a) {
      r[a] += f[a] * y[i];
      for (int b = 0; b < 3; ++b) A[a][b] += f[a] * f[b];
    }
  }
  for (int k = 0; k < 3; ++k)  // Gaussian elimination of the 3 x 3 normal equations
    for (int i = k + 1; i < 3; ++i) {
      const double m = A[i][k] / A[k][k];
      for (int j = k; j < 3; ++j) A[i][j] -= m * A[k][j];
      r[i] -= m * r[k];
    }
  double x[3];
  for (int i = 2; i >= 0; --i) {
    double s = r[i];
    for (int j = i + 1; j < 3; ++j) s -= A[i][j] * x[j];
    x[i] = s / A[i][i];
  }
  return {2 * std::hypot(x[1], x[2]), std::atan2(x[2], x[1]), x[0]};
}

// The incident (towards +x) and reflected wave heights at the angular frequency of `period`, wave
// number k, from gauges at x[p] with series eta[p] sampled at t, over the whole periods of the
// series: each gauge's Fourier coefficient c_p = A_I exp(-i k x_p) + A_R exp(i k x_p), solved for
// A_I and A_R by least squares.
struct IncidentReflected {
  double incident = 0, reflected = 0;
  double coefficient() const { return reflected / incident; }
};
inline IncidentReflected mansard_funke(const std::vector<double>& t, const std::vector<std::vector<double>>& eta,
                                       const std::vector<double>& x, double period, double k) {
  using C = std::complex<double>;
  const double w = 2 * std::numbers::pi / period;
  const double end = t.front() + std::floor((t.back() - t.front()) / period) * period;
  std::vector<C> c(x.size());
  for (std::size_t p = 0; p < x.size(); ++p) {
    double n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] < end && std::isfinite(eta[p][i])) {
        c[p] += eta[p][i] * std::exp(C(0, -w * t[i]));
        n += 1;
      }
    c[p] *= 2 / n;
  }
  C a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    const C e1 = std::exp(C(0, -k * x[p])), e2 = std::exp(C(0, k * x[p]));
    a11 += std::conj(e1) * e1, a12 += std::conj(e1) * e2, a22 += std::conj(e2) * e2;
    b1 += std::conj(e1) * c[p], b2 += std::conj(e2) * c[p];
  }
  const C det = a11 * a22 - a12 * std::conj(a12);
  const C AI = (b1 * a22 - a12 * b2) / det, AR = (a11 * b2 - std::conj(a12) * b1) / det;
  return {2 * std::abs(AI), 2 * std::abs(AR)};
}

}  // namespace seiche
