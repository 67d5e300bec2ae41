#pragma once
// Contact between floating bodies, and between a body and the fixed walls ([contact]). Bullet
// (Debian's libbullet-dev; its collision detection only) finds where the shapes overlap: a body is
// the convex hull of its particles grown by dp/2 (its written surface; a concave body is taken as
// its hull), a fixed wall block its own shape (a box, the slabs of a hollow box, a disc, a
// sphere, a cylinder); Bullet's broadphase and its GJK/EPA give each contact's point, normal and
// depth. The force law is ours, the soft contact of discrete-element models (Cundall & Strack
// 1979): along the normal F_n = k delta - c_n v_n, never pulling, c_n = 2 zeta sqrt(k m) with
// zeta from the restitution e (zeta = -ln e / sqrt(pi^2 + ln^2 e)) and m the pair's reduced mass;
// across it Coulomb's friction mu F_n against the sliding, below sliding the same dashpot. The
// stiffness is per contact point (a face on a face touches at up to four); the contact's period
// 2 pi sqrt(m / k) should span twenty time steps or more (seiche check prints it).

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "seiche/boundaries/floating_body.hpp"
#include "seiche/geometry/shapes.hpp"

namespace seiche {

struct ContactSpec {
  bool on = false;
  double stiffness = 0;      // N/m per contact point (2-D: per metre of width)
  double restitution = 0.5;  // the normal velocity's ratio after and before a collision
  double friction = 0.3;     // Coulomb's coefficient mu
  bool operator==(const ContactSpec&) const = default;
};

template <int D>
class BodyContact {
 public:
  BodyContact();
  ~BodyContact();
  BodyContact(const BodyContact&) = delete;
  BodyContact& operator=(const BodyContact&) = delete;

  // The shapes: each body's hull from its particles in ps (its frame the world's at the start),
  // each fixed wall block's (walls[k] a wall block that neither moves nor floats). Throws
  // std::invalid_argument for a wall block whose shape takes no contact yet (a mesh, a bed, a
  // hollow disc, sphere or cylinder).
  void setup(const ContactSpec& spec, const std::vector<BodyState>& bodies, const ParticleSet<D>& ps,
             const std::vector<const GeometryBlock*>& walls, double dp);
  // Adds the contact forces on each body and their moments about its centre to F and T, at the
  // bodies' present positions and velocities.
  void add_forces(const std::vector<BodyState>& bodies, std::vector<std::array<double, 3>>& F,
                  std::vector<std::array<double, 3>>& T);
  // The contact points found at the last evaluation (overlapping pairs of points).
  std::size_t contacts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seiche
