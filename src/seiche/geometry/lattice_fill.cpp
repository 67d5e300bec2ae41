#include "seiche/geometry/lattice_fill.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace seiche {

template <int D>
bool block_covers(const GeometryBlock& g, double dp, const Vec<D, double>& x) {
  const double s = signed_distance<D>(g, x);
  const double tol = 1e-9 * dp;
  if (g.fill == Fill::Solid) return s < -tol;
  const double thickness = g.layers * dp;
  if (g.side == Side::Inside) return s < -tol && s >= -thickness - tol;
  return s > tol && s <= thickness + tol && !beyond_open_face<D>(g, x);
}

template <int D>
PointInGeometry locate_in_geometry(const std::vector<GeometryBlock>& blocks, double dp, const Vec<D, double>& x) {
  PointInGeometry out;
  for (std::size_t k = blocks.size(); k-- > 0;) {
    const GeometryBlock& g = blocks[k];
    if (!block_covers<D>(g, dp, x)) continue;
    const double s = signed_distance<D>(g, x), thickness = g.layers * dp;
    out.block = static_cast<int>(k);
    if (g.fill == Fill::Solid) out.depth = -s;
    else if (g.side == Side::Inside) out.depth = std::min(-s, thickness + s);
    else out.depth = std::min(s, thickness - s);
    return out;
  }
  return out;
}

template <int D>
FilledLattice<D> fill_lattice(const std::vector<GeometryBlock>& blocks, double dp) {
  FilledLattice<D> out;
  if (blocks.empty()) return out;
  auto margin = [&](const GeometryBlock& g) {
    return (g.fill == Fill::Hollow && g.side == Side::Outside) ? (g.layers + 1) * dp : dp;
  };
  // Integer lattice range covering every block.
  std::int64_t ilo[D], ihi[D];
  for (int d = 0; d < D; ++d) {
    ilo[d] = INT64_MAX;
    ihi[d] = INT64_MIN;
  }
  for (const auto& g : blocks) {
    Vec<D, double> lo, hi;
    shape_bounds<D>(g, margin(g), lo, hi);
    for (int d = 0; d < D; ++d) {
      ilo[d] = std::min<std::int64_t>(ilo[d], static_cast<std::int64_t>(std::floor(lo[d] / dp - 0.5)));
      ihi[d] = std::max<std::int64_t>(ihi[d], static_cast<std::int64_t>(std::ceil(hi[d] / dp - 0.5)));
    }
  }
  std::int64_t n[D], total = 1;
  for (int d = 0; d < D; ++d) {
    n[d] = ihi[d] - ilo[d] + 1;
    total *= n[d];
  }
  if (total > (std::int64_t(1) << 32))
    throw std::runtime_error("geometry: the lattice around the blocks has more than 2^32 points; "
                             "is dp much smaller than intended?");
  std::vector<std::int32_t> owner(static_cast<std::size_t>(total), -1);

  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const GeometryBlock& g = blocks[b];
    Vec<D, double> lo, hi;
    shape_bounds<D>(g, margin(g), lo, hi);
    std::int64_t a0[D], a1[D];
    for (int d = 0; d < D; ++d) {
      a0[d] = std::max(ilo[d], static_cast<std::int64_t>(std::floor(lo[d] / dp - 0.5)));
      a1[d] = std::min(ihi[d], static_cast<std::int64_t>(std::ceil(hi[d] / dp - 0.5)));
    }
    const std::int64_t nz = D == 3 ? a1[D - 1] - a0[D - 1] + 1 : 1;
#pragma omp parallel for schedule(static)
    for (std::int64_t kz = 0; kz < nz; ++kz) {
      std::int64_t i[3] = {0, 0, 0};
      if constexpr (D == 3) i[2] = a0[2] + kz;
      for (i[1] = a0[1]; i[1] <= a1[1]; ++i[1])
        for (i[0] = a0[0]; i[0] <= a1[0]; ++i[0]) {
          Vec<D, double> x;
          std::int64_t lin = 0, stride = 1;
          for (int d = 0; d < D; ++d) {
            x[d] = (static_cast<double>(i[d]) + 0.5) * dp;
            lin += (i[d] - ilo[d]) * stride;
            stride *= n[d];
          }
          if (!block_covers<D>(g, dp, x)) continue;
          owner[static_cast<std::size_t>(lin)] = g.kind == BlockKind::Void ? -1 : static_cast<std::int32_t>(b);
        }
    }
  }
  for (std::int64_t lin = 0; lin < total; ++lin) {
    const std::int32_t b = owner[static_cast<std::size_t>(lin)];
    if (b < 0) continue;
    Vec<D, double> x;
    std::int64_t rest = lin;
    for (int d = 0; d < D; ++d) {
      x[d] = (static_cast<double>(rest % n[d] + ilo[d]) + 0.5) * dp;
      rest /= n[d];
    }
    out.x.push_back(x);
    out.block.push_back(b);
  }
  return out;
}

template bool block_covers<2>(const GeometryBlock&, double, const Vec<2, double>&);
template bool block_covers<3>(const GeometryBlock&, double, const Vec<3, double>&);
template FilledLattice<2> fill_lattice<2>(const std::vector<GeometryBlock>&, double);
template FilledLattice<3> fill_lattice<3>(const std::vector<GeometryBlock>&, double);
template PointInGeometry locate_in_geometry<2>(const std::vector<GeometryBlock>&, double, const Vec<2, double>&);
template PointInGeometry locate_in_geometry<3>(const std::vector<GeometryBlock>&, double, const Vec<3, double>&);

}  // namespace seiche
