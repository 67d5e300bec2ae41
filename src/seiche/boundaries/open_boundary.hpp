#pragma once
// Open boundaries: inlet and outlet zones of buffer particles, in the manner of Tafuni, Dominguez,
// Vacondio & Crespo (2018, Comput. Methods Appl. Mech. Engrg. 342:604), DualSPHysics' open
// boundaries. A zone is a box beside the fluid, at least one kernel support deep along its normal
// (which points from the buffer into the fluid). Its particles (Kind::Buffer) take part in the
// fluid's pair terms as fluid, but their state is imposed, not integrated:
//  - a prescribed quantity is set from the case (the inlet's velocity, a number or an expression
//    of x, y, z per component; the outlet's pressure, a number or hydrostatic below a level);
//  - an extrapolated one is taken from the fluid at the particle's mirror point across the
//    boundary plane, x_g = x_b + 2 d n (d the particle's depth in the buffer), by the first-order
//    consistent kernel interpolation f(x_b) = f_g + (x_b - x_g).grad f_g, falling back to the
//    Shepard value where the fluid around x_g is too sparse for the gradient.
// Each step, after the integrator: buffer particles move with their velocity; one that crosses the
// plane into the fluid becomes fluid (at an inlet a new buffer particle takes its place one buffer
// depth behind it); one that leaves the buffer's outer end is removed; a fluid particle that
// enters an outlet buffer becomes a buffer particle (one that flows back into an inlet buffer is
// removed). The mass that crossed each way is counted for the mass balance.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "seiche/core/path_spline.hpp"
#include <vector>

#include "seiche/kernels/kernel.hpp"
#include "seiche/neighbors/cell_list.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/physics/material.hpp"

namespace seiche {

enum class OpenType : std::uint8_t { Inlet, Outlet };
enum class OpenVelocity : std::uint8_t { Prescribed, Extrapolated };
enum class OpenPressure : std::uint8_t { Prescribed, Extrapolated, Hydrostatic };

struct OpenBoundarySpec {
  OpenType type = OpenType::Inlet;
  double min[3] = {0, 0, 0}, max[3] = {0, 0, 0};  // the buffer box (m)
  double normal[3] = {0, 0, 0};                    // unit, along one axis: from the buffer into the fluid
  OpenVelocity velocity_mode = OpenVelocity::Prescribed;
  double velocity[3] = {0, 0, 0};  // prescribed components that are numbers (m/s)
  std::string velocity_expr[3];    // prescribed components given as expressions of x, y, z (else empty)
  std::string velocity_file, velocity_time;  // prescribed from a CSV time series: the file and its time column
  PathSpline velocity_series[3];   // ... each component's spline of time (uniform over the zone; empty: not from it)
  OpenPressure pressure_mode = OpenPressure::Extrapolated;
  double pressure = 0;             // prescribed pressure (Pa)
  double level = std::numeric_limits<double>::quiet_NaN();  // free surface height (m): buffer only below it
  bool operator==(const OpenBoundarySpec&) const = default;

  int axis() const {
    for (int d = 0; d < 3; ++d)
      if (normal[d] != 0) return d;
    return 0;
  }
  // The boundary plane's coordinate along the axis: the box's face on the fluid's side.
  double plane() const { return normal[axis()] > 0 ? max[axis()] : min[axis()]; }
  double depth() const { return max[axis()] - min[axis()]; }
};

// What crossed the open boundaries over a call of OpenBoundaries::advance.
struct OpenFlux {
  double inflow = 0, outflow = 0;  // mass that entered and left the fluid (kg, or kg/m in 2-D)
  std::uint64_t created = 0, removed = 0;  // buffer particles made and removed
};

template <int D>
class OpenBoundaries {
 public:
  OpenBoundaries() = default;
  // gravity: for the hydrostatic pressure; the fluid is `fluid` (material 0).
  OpenBoundaries(std::vector<OpenBoundarySpec> zones, double dp, KernelKind kernel, real h, const Material& fluid,
                 const Vec<D>& gravity);

  bool empty() const { return zones_.empty(); }
  std::size_t size() const { return zones_.size(); }
  const OpenBoundarySpec& zone(std::size_t z) const { return zones_[z]; }

  // The buffer particles of every zone at the start: the lattice of spacing dp from each box's
  // corner (dp/2 inside it), below the zone's level; ids from next_id on (advanced). Enables
  // ps.zone.
  void fill(ParticleSet<D>& ps, std::uint16_t group, std::uint32_t& next_id) const;

  // Sets the state of every buffer particle (velocity, pressure, density) from the case and the
  // fluid around it; call before the pair passes.
  void impose(const CellList<D>& cells, ParticleSet<D>& ps, double t) const;

  // Moves the buffer particles over dt and converts, creates and removes particles (see the top).
  OpenFlux advance(ParticleSet<D>& ps, double dt, std::uint32_t& next_id) const;

  // The signed distance of x from zone z's plane along its normal (> 0 in the fluid).
  real signed_distance(std::size_t z, const Vec<D>& x) const;
  // Whether x lies in zone z's box across its normal (its extent on the other axes).
  bool across(std::size_t z, const Vec<D>& x) const;

 private:
  std::vector<OpenBoundarySpec> zones_;
  double dp_ = 0;
  KernelKind kernel_ = KernelKind::WendlandC2;
  real h_ = 0;
  Material fluid_;
  Vec<D> gravity_ = Vec<D>::zero();
};

// First-order consistent kernel interpolation at a point from weighted samples: accumulate
// each neighbour's value f_j, volume V_j, kernel W_j, its offset r_j = x_j - x and the kernel's
// gradient grad W(x - x_j); then value() and gradient(). With too few or badly placed neighbours
// for a gradient (a near-singular system) the Shepard value and a zero gradient. The fields are
// interpolated together (NF of them), sharing the system.
template <int D, int NF>
struct CorrectedInterpolation {
  static constexpr int N = D + 1;
  double A[N][N] = {};  // [sum V W, sum V W r^T; sum V gW, sum V gW r^T]
  double b[NF][N] = {};
  double sum_w = 0;
  double value[NF] = {}, grad[NF][D] = {};
  bool first_order = false;

  void add(const double f[NF], double V, double W, const double r[D], const double gW[D]) {
    double row0[N], rows[D][N];
    row0[0] = V * W;
    for (int d = 0; d < D; ++d) row0[d + 1] = V * W * r[d];
    for (int e = 0; e < D; ++e) {
      rows[e][0] = V * gW[e];
      for (int d = 0; d < D; ++d) rows[e][d + 1] = V * gW[e] * r[d];
    }
    for (int c = 0; c < N; ++c) {
      A[0][c] += row0[c];
      for (int e = 0; e < D; ++e) A[e + 1][c] += rows[e][c];
    }
    for (int k = 0; k < NF; ++k) {
      b[k][0] += f[k] * V * W;
      for (int e = 0; e < D; ++e) b[k][e + 1] += f[k] * V * gW[e];
    }
    sum_w += V * W;
  }
  // Solves (h: the kernel's length, which scales the system); returns false when no neighbour
  // contributed (nothing is known there).
  bool solve(double h);
};

}  // namespace seiche
