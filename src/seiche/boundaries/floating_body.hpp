#pragma once
// Floating bodies: a wall block whose motion is not prescribed but follows from the forces of the
// fluid and gravity (geometry[].body). Its particles are wall particles to the fluid (the case's
// wall model, Adami or dynamic); the scheme sums, for each body particle k, the reaction to what
// k does to its fluid neighbours, F_k = -sum_a m_a (du_a/dt due to k) (the pair terms of WCSPH,
// so that momentum is exchanged exactly), and the body moves as a rigid body under
// F = sum F_k + M g and T = sum (x_k - c) x F_k: its velocity and angular momentum advance by an
// explicit step after each time step, the particles move rigidly with that velocity and angular
// velocity during the next (as DualSPHysics couples its floating bodies). Degrees of freedom can
// be held fixed, or the body hinged: it turns about a fixed point (2-D) or a fixed axis (3-D), its
// angular acceleration from the moment about the hinge over the inertia about it. Linear springs
// with dashpots ([[spring]]) tie points of a body to fixed anchors (a sway-restrained model, a
// mooring): F = -(k (L - L0) + c dL/dt) along the line, at the point. 3-D rotation with a unit
// quaternion; 2-D rotation about z.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "seiche/particles/particle_set.hpp"

namespace seiche {

// What a case says of a body (geometry[].body).
struct BodySpec {
  bool floating = false;
  double density = 0;  // kg/m^3: mass = density x the particles' volume (count x dp^D); or
  double mass = 0;     // kg (kg/m in 2-D), when given
  std::vector<std::string> fixed;  // "x", "y", "z" (translation), "rotation" (all rotation)
  bool hinged = false;             // turns about `hinge` (a point, m), in 3-D about `hinge_axis` through it
  double hinge[3] = {0, 0, 0}, hinge_axis[3] = {0, 0, 1};
  bool operator==(const BodySpec&) const = default;
};

// A spring between a point of a floating body and a fixed anchor ([[spring]]).
struct SpringSpec {
  long long block = -1;                  // the body's geometry index
  double point[3] = {0, 0, 0};           // on the body, where it is written (m)
  double anchor[3] = {0, 0, 0};          // fixed (m)
  double stiffness = 0;                  // N/m (2-D: per metre of width)
  double rest_length = -1;               // m; negative: the length at the start
  double damping = 0;                    // N s/m: the dashpot along the line
  bool operator==(const SpringSpec&) const = default;
};

struct BodyState {
  std::uint16_t group = 0;  // its geometry block
  double mass = 0;
  double inertia[3][3] = {};  // about the centre of mass, in the body's frame (2-D: [2][2] alone)
  double c[3] = {}, v[3] = {}, w[3] = {};  // centre of mass, velocity, angular velocity (world frame)
  double q[4] = {1, 0, 0, 0};              // orientation (w, x, y, z): body frame to world
  double force[3] = {}, torque[3] = {};    // the fluid's on the body at the last evaluation
  bool fix[6] = {};                        // x, y, z, rotation about x, y, z
  double accel[3] = {};                    // the centre's acceleration at the last advance (the Adami walls' extrapolation)
  bool hinged = false;
  double pivot[3] = {}, axis[3] = {0, 0, 1};  // the hinge's point and unit axis
};

// A spring's state at the bodies' present positions: its length, rate and tension (N; positive
// pulling the point toward the anchor).
struct SpringState {
  double length = 0, rate = 0, tension = 0;
};

template <int D>
class BodyContact;  // boundaries/body_contact.hpp
struct ContactSpec;
struct GeometryBlock;

template <int D>
class FloatingBodies {
 public:
  // The bodies of the blocks with body.floating, from their particles in ps: mass from the
  // density (or given), centre of mass and inertia of the particles as equal masses, each with
  // the inertia of its cell of the block's lattice (cells[k]: its sides along x, y, z).
  // Springs tie bodies of these blocks to anchors (their points where the blocks are written).
  void setup(const std::vector<std::uint16_t>& groups, const std::vector<BodySpec>& specs,
             const std::vector<std::array<double, 3>>& cells, const Vec<D>& gravity, const ParticleSet<D>& ps,
             const std::vector<SpringSpec>& springs = {});
  bool empty() const { return bodies_.empty(); }
  std::size_t size() const { return bodies_.size(); }
  const BodyState& body(std::size_t b) const { return bodies_[b]; }
  // Index of the body of geometry block g, or -1.
  int body_of(std::uint16_t g) const { return g < index_.size() ? index_[g] : -1; }
  const std::vector<int>& index() const { return index_; }

  // Moves the body particles rigidly over dt with each body's velocity and angular velocity, and
  // sets their velocities; advances the bodies' centres and orientations with them.
  void move(ParticleSet<D>& ps, double dt);
  // Sums the per-particle forces (in particle order, whatever the thread count) into each body's
  // force and torque.
  void gather_forces(const ParticleSet<D>& ps, const std::vector<Vec<D>>& particle_force);
  // Advances velocity and angular velocity over dt under the last forces and gravity.
  void advance(double dt);

  // Contact between the bodies and with the fixed wall blocks (boundaries/body_contact.hpp), after
  // setup; throws std::invalid_argument for a wall shape that takes none.
  void set_contact(const ContactSpec& spec, const std::vector<const GeometryBlock*>& walls, double dp, const ParticleSet<D>& ps);
  // The contact points at the last advance.
  std::size_t contacts() const;

  std::size_t springs() const { return springs_.size(); }
  SpringState spring(std::size_t k) const;

  // The state as numbers (checkpoints) and back.
  std::vector<double> state() const;
  void set_state(const std::vector<double>& s);
  // CSV column names and one row of values (probes/bodies.csv).
  std::vector<std::string> columns() const;
  std::vector<double> row() const;

 private:
  struct Spring {
    std::size_t body = 0;
    double r0[3] = {};  // the point from the centre of mass, in the body's frame
    double anchor[3] = {}, k = 0, rest = 0, c = 0;
  };
  // The point of spring s in the world and its velocity.
  void spring_point(const Spring& s, double x[3], double u[3]) const;
  std::vector<BodyState> bodies_;
  std::vector<Spring> springs_;
  std::shared_ptr<BodyContact<D>> contact_;
  std::vector<int> index_;  // geometry block -> body, -1 for none
  double gravity_[3] = {};
};

}  // namespace seiche
