#include "seiche/geometry/shapes.hpp"

#include <algorithm>
#include <cmath>

namespace seiche {

namespace {
bool has_open(const GeometryBlock& g, const char* face) {
  return std::find(g.open.begin(), g.open.end(), face) != g.open.end();
}
}  // namespace

template <int D>
double signed_distance(const GeometryBlock& g, const Vec<D, double>& x) {
  switch (g.shape) {
    case ShapeKind::Box: {
      // Chebyshev (max-norm) distance: exact inside, and outside it keeps the corners of
      // wall shells square, so a tank's corners are filled.
      double q = -1e300;
      for (int d = 0; d < D; ++d) {
        const double c = 0.5 * (g.min[d] + g.max[d]), e = 0.5 * (g.max[d] - g.min[d]);
        q = std::max(q, std::fabs(x[d] - c) - e);
      }
      return q;
    }
    case ShapeKind::Sphere: {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (x[d] - g.center[d]) * (x[d] - g.center[d]);
      return std::sqrt(r2) - g.radius;
    }
    case ShapeKind::Cylinder: {
      // Capped cylinder from `start` to `end`: distances along and across the axis.
      double axis[3], len2 = 0;
      for (int d = 0; d < D; ++d) {
        axis[d] = g.end[d] - g.start[d];
        len2 += axis[d] * axis[d];
      }
      const double len = std::sqrt(len2);
      double s = 0;
      for (int d = 0; d < D; ++d) s += (x[d] - g.start[d]) * axis[d] / len;
      double radial2 = 0;
      for (int d = 0; d < D; ++d) {
        const double perp = x[d] - g.start[d] - s * axis[d] / len;
        radial2 += perp * perp;
      }
      const double qr = std::sqrt(radial2) - g.radius;
      const double qa = std::fabs(s - 0.5 * len) - 0.5 * len;
      return std::max(qr, qa);  // keeps the rims of cylindrical wall shells square
    }
    case ShapeKind::Mesh: {
      if constexpr (D == 3) {
        const double p[3] = {x[0], x[1], x[2]};
        return g.mesh->signed_distance(p);
      }
      break;  // the reader takes meshes in 3-D only
    }
    case ShapeKind::HeightMap: {
      // Below the surface z(x[, y]) (the last axis is vertical), above `bottom`, within the data's
      // horizontal extent: there the distance to the plane of the local slope (negative below the
      // surface), elsewhere outside. Only the surface counts as a face, so that a hollow bed is
      // its layers under the surface (no shell along its bottom and sides).
      const HeightMap& H = *g.heights;
      const double v = x[D - 1];
      bool within = v >= g.bottom && x[0] >= H.x_min() && x[0] <= H.x_max();
      if constexpr (D == 3) within = within && x[1] >= H.y_min() && x[1] <= H.y_max();
      if (!within) return 1e300;
      double slope = 0;
      const double h = H.height(x[0], D == 3 ? x[1] : 0.0, &slope);
      return (v - h) / std::sqrt(1 + slope * slope);
    }
  }
  return 1e300;
}

template <int D>
bool beyond_open_face(const GeometryBlock& g, const Vec<D, double>& x) {
  if (g.open.empty()) return false;
  if (g.shape == ShapeKind::Box) {
    static const char* lo_names[3] = {"-x", "-y", "-z"};
    static const char* hi_names[3] = {"+x", "+y", "+z"};
    for (int d = 0; d < D; ++d) {
      if (x[d] < g.min[d] && has_open(g, lo_names[d])) return true;
      if (x[d] > g.max[d] && has_open(g, hi_names[d])) return true;
    }
    return false;
  }
  if (g.shape == ShapeKind::Cylinder) {
    double axis[3], len2 = 0, s = 0;
    for (int d = 0; d < D; ++d) {
      axis[d] = g.end[d] - g.start[d];
      len2 += axis[d] * axis[d];
    }
    for (int d = 0; d < D; ++d) s += (x[d] - g.start[d]) * axis[d];
    s /= std::sqrt(len2);
    if (s < 0 && has_open(g, "start")) return true;
    if (s > std::sqrt(len2) && has_open(g, "end")) return true;
  }
  return false;
}

template <int D>
void shape_bounds(const GeometryBlock& g, double margin, Vec<D, double>& lo, Vec<D, double>& hi) {
  for (int d = 0; d < D; ++d) {
    switch (g.shape) {
      case ShapeKind::Box:
        lo[d] = g.min[d];
        hi[d] = g.max[d];
        break;
      case ShapeKind::Sphere:
        lo[d] = g.center[d] - g.radius;
        hi[d] = g.center[d] + g.radius;
        break;
      case ShapeKind::Cylinder:
        lo[d] = std::min(g.start[d], g.end[d]) - g.radius;
        hi[d] = std::max(g.start[d], g.end[d]) + g.radius;
        break;
      case ShapeKind::Mesh: {
        double mlo[3], mhi[3];
        g.mesh->bounds(mlo, mhi);
        lo[d] = mlo[d];
        hi[d] = mhi[d];
        break;
      }
      case ShapeKind::HeightMap: {
        const HeightMap& H = *g.heights;
        if (d == D - 1) {
          lo[d] = g.bottom;
          hi[d] = H.z_max();
        } else {
          lo[d] = d == 0 ? H.x_min() : H.y_min();
          hi[d] = d == 0 ? H.x_max() : H.y_max();
        }
        break;
      }
    }
    lo[d] -= margin;
    hi[d] += margin;
  }
}

template double signed_distance<2>(const GeometryBlock&, const Vec<2, double>&);
template double signed_distance<3>(const GeometryBlock&, const Vec<3, double>&);
template bool beyond_open_face<2>(const GeometryBlock&, const Vec<2, double>&);
template bool beyond_open_face<3>(const GeometryBlock&, const Vec<3, double>&);
template void shape_bounds<2>(const GeometryBlock&, double, Vec<2, double>&, Vec<2, double>&);
template void shape_bounds<3>(const GeometryBlock&, double, Vec<3, double>&, Vec<3, double>&);

}  // namespace seiche
