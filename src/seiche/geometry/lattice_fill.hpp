#pragma once
// Fills geometry blocks onto one lattice of spacing dp, points at (i + 1/2) dp. Blocks are
// applied in order and a later block overrides an earlier one where they overlap; a "void"
// block clears what it covers.

#include <vector>

#include "seiche/geometry/shapes.hpp"

namespace seiche {

template <int D>
struct FilledLattice {
  std::vector<Vec<D, double>> x;  // lattice points that hold a particle, in lattice order
  std::vector<int> block;         // the block that owns each point
};

// Which lattice points a block covers: solid blocks their inside, hollow blocks `layers`
// lattice layers outside (containers) or inside (shells) their surface.
template <int D>
bool block_covers(const GeometryBlock& g, double dp, const Vec<D, double>& x);

// Where a point lies in the filled geometry: the last block that covers it (later blocks override
// earlier ones) and how deep inside that block's material it is, the distance to the nearest
// surface of the material (a hollow shell's inner and outer faces; an open face is no surface).
// block = -1 where no block covers the point.
struct PointInGeometry {
  int block = -1;
  double depth = 0;
};
template <int D>
PointInGeometry locate_in_geometry(const std::vector<GeometryBlock>& blocks, double dp, const Vec<D, double>& x);

template <int D>
FilledLattice<D> fill_lattice(const std::vector<GeometryBlock>& blocks, double dp);

}  // namespace seiche
