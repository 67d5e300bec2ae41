#pragma once
// A natural cubic spline through samples (t_i, y_i), t increasing: twice continuously
// differentiable, so that a wall driven by a measured or tabulated path has a continuous velocity
// and acceleration (the acceleration enters the Adami wall pressure). Before the first sample it
// holds the first value, after the last the last, both at rest. The second derivatives at the
// knots come from the tridiagonal system of the natural end conditions (M_0 = M_n = 0), solved by
// the Thomas algorithm (de Boor 1978, "A practical guide to splines", ch. IV). Boost.Math 1.74's
// interpolators are C1 (pchip, makima) or want evenly spaced samples; hence this one. Double
// precision: it sets up and moves walls on the host.

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace seiche {

struct PathSpline {
  std::vector<double> t, y, m;  // knots, values, second derivatives

  PathSpline() = default;
  PathSpline(std::vector<double> ts, std::vector<double> ys) : t(std::move(ts)), y(std::move(ys)) {
    const std::size_t n = t.size();
    if (n < 2 || y.size() != n) throw std::invalid_argument("PathSpline: needs at least two samples, one value each");
    for (std::size_t i = 1; i < n; ++i)
      if (!(t[i] > t[i - 1])) throw std::invalid_argument("PathSpline: the sample times must increase");
    m.assign(n, 0.0);
    if (n == 2) return;
    // Rows i = 1 .. n-2: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (s_i - s_{i-1}).
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
      const double rhs = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
      const double diag = 2 * (h0 + h1) - h0 * c[i - 1];
      c[i] = h1 / diag;
      d[i] = (rhs - h0 * d[i - 1]) / diag;
    }
    for (std::size_t i = n - 2; i >= 1; --i) m[i] = d[i] - c[i] * m[i + 1];
  }

  bool empty() const { return t.empty(); }
  double first_time() const { return t.front(); }
  double last_time() const { return t.back(); }

  // The value (k = 0) or its k-th time derivative (k = 1, 2) at time s.
  double operator()(double s, int k = 0) const {
    if (s <= t.front()) return k == 0 ? y.front() : 0.0;
    if (s >= t.back()) return k == 0 ? y.back() : 0.0;
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin()) - 1;
    const double h = t[i + 1] - t[i], a = (t[i + 1] - s) / h, b = (s - t[i]) / h;
    if (k == 0) return a * y[i] + b * y[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6;
    if (k == 1) return (y[i + 1] - y[i]) / h + ((1 - 3 * a * a) * m[i] + (3 * b * b - 1) * m[i + 1]) * h / 6;
    return a * m[i] + b * m[i + 1];
  }
  bool operator==(const PathSpline&) const = default;
};

}  // namespace seiche
