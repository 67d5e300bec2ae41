#pragma once
// The case builder: geometry blocks -> particles with their initial state.

#include "seiche/geometry/lattice_fill.hpp"
#include "seiche/io/case_spec.hpp"
#include "seiche/particles/particle_set.hpp"

namespace seiche {

// Fills the lattice and gives each particle its kind, material, mass, density, pressure and
// velocity. Fluid starts hydrostatic (when asked: initial_hydrostatic_pressure), with the density of its
// own material's state equation at that pressure and mass rho dp^D; walls at their material's
// rho0 and background pressure, mass rho0 dp^D. Throws InputError when no fluid particle results.
template <int D>
ParticleSet<D> build_particles(const CaseSpec& c);

// The hydrostatic pressure of each fluid point of the lattice (NaN elsewhere): in the point's
// vertical column (the lattice points with its indices across gravity), the run of fluid points
// above it without a gap has its free surface half a spacing above its top point, at the
// background pressure of that point's material; the pressure grows by each layer's own rho0 g
// per depth, so that it is continuous from layer to layer (p = rho_u g (H - z) in an upper layer,
// rho_u g h_u + rho_l g (z_i - z) below the interface z_i). Points of other blocks above count
// with their weight whether or not their block starts hydrostatic. With gravity along no lattice
// axis, each block lies under its own highest point; without gravity, the background pressure.
template <int D>
std::vector<double> initial_hydrostatic_pressure(const CaseSpec& c, const FilledLattice<D>& lat);

// The computational domain: as given, or the particles' bounding box grown by the margin.
template <int D>
void domain_bounds(const CaseSpec& c, const ParticleSet<D>& ps, Vec<D, double>& lo, Vec<D, double>& hi);

}  // namespace seiche
