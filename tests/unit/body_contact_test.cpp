// Contact between floating bodies and with fixed walls (boundaries/body_contact.hpp, Bullet's
// collision detection with a spring-dashpot and Coulomb's friction), without fluid: a box dropped
// on a floor bounces with the restitution asked and comes to rest on several contact points, sunk
// by less than its weight over one point's stiffness; a box sliding on the floor stops after v0^2 / (2 mu g); two
// bodies meeting head-on keep their momentum and part with the restitution asked; a wall shape
// that takes no contact is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "seiche/boundaries/body_contact.hpp"
#include "seiche/boundaries/floating_body.hpp"

using namespace seiche;

namespace {

// Boxes of nx x ny (x nz) wall particles of spacing dp, the k-th in group k + 1 with its lower
// corner at corner[k].
template <int D>
ParticleSet<D> boxes(const std::vector<std::array<double, 3>>& corner, int nx, int ny, int nz, double dp) {
  ParticleSet<D> ps;
  for (std::size_t b = 0; b < corner.size(); ++b)
    for (int k = 0; k < (D == 3 ? nz : 1); ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          Vec<D> x;
          x[0] = static_cast<real>(corner[b][0] + (i + 0.5) * dp);
          x[1] = static_cast<real>(corner[b][1] + (j + 0.5) * dp);
          if constexpr (D == 3) x[2] = static_cast<real>(corner[b][2] + (k + 0.5) * dp);
          ps.push_back(x, Vec<D>::zero(), 1000, 0, 1, Kind::Wall, static_cast<std::uint16_t>(b + 1));
        }
  return ps;
}

GeometryBlock floor_block(int dim) {  // a solid floor below y = 0 (2-D) or z = 0 (3-D)
  GeometryBlock g;
  g.kind = BlockKind::Wall;
  g.key = "geometry[0]";
  for (int d = 0; d < 3; ++d) g.min[d] = -1, g.max[d] = 1;
  g.max[dim - 1] = 0;
  return g;
}

template <int D>
FloatingBodies<D> bodies_with_contact(const ParticleSet<D>& ps, std::size_t count, double mass, double dp, double g,
                                      const ContactSpec& spec, const std::vector<const GeometryBlock*>& walls) {
  FloatingBodies<D> fb;
  std::vector<std::uint16_t> groups;
  std::vector<BodySpec> specs;
  std::vector<std::array<double, 3>> cells;
  for (std::size_t k = 0; k < count; ++k) {
    groups.push_back(static_cast<std::uint16_t>(k + 1));
    BodySpec s;
    s.floating = true;
    s.mass = mass;
    if (D == 2) s.fixed = {"rotation"};
    specs.push_back(s);
    cells.push_back({dp, dp, D == 3 ? dp : 0.0});
  }
  Vec<D> gv = Vec<D>::zero();
  gv[D - 1] = static_cast<real>(-g);
  fb.setup(groups, specs, cells, gv, ps);
  fb.set_contact(spec, walls, dp, ps);
  return fb;
}

template <int D>
void step(FloatingBodies<D>& fb, ParticleSet<D>& ps, double dt) {
  static std::vector<Vec<D>> none;
  none.assign(ps.size(), Vec<D>::zero());
  fb.move(ps, dt);
  fb.gather_forces(ps, none);
  fb.advance(dt);
}

ContactSpec contact(double k, double e, double mu) {
  ContactSpec c;
  c.on = true;
  c.stiffness = k;
  c.restitution = e;
  c.friction = mu;
  return c;
}

}  // namespace

TEST(BodyContact, DroppedBoxBouncesAndRestsOnTheFloor) {
  // A 2-D box 0.1 m wide, 2 kg/m, its bottom 0.05 m above the floor: it lands at sqrt(2 g 0.05),
  // leaves at e times that, and at rest sits M g / (n k) into the floor.
  const double dp = 0.01, M = 2, g = 9.81, k = 2e5, e = 0.6;
  auto ps = boxes<2>({{-0.05, 0.05, 0.0}}, 10, 10, 1, dp);
  const GeometryBlock floor = floor_block(2);
  FloatingBodies<2> fb = bodies_with_contact<2>(ps, 1, M, dp, g, contact(k, e, 0.3), {&floor});
  const double dt = 2e-5, impact = std::sqrt(2 * g * 0.05);
  double lowest_v = 0, rebound = 0;
  bool landed = false;
  for (int n = 0; n < 100000; ++n) {  // 2 s
    step(fb, ps, dt);
    const double v = fb.body(0).v[1];
    if (!landed && fb.contacts() > 0) landed = true;
    if (landed && rebound == 0) lowest_v = std::min(lowest_v, v);
    if (landed && fb.contacts() == 0 && rebound == 0) rebound = v;  // the first moment it leaves the floor
  }
  EXPECT_NEAR(-lowest_v, impact, 0.01 * impact) << "it lands at sqrt(2 g h)";
  EXPECT_NEAR(rebound / impact, e, 0.1 * e) << "and leaves at e times that";
  const BodyState& b = fb.body(0);
  EXPECT_LT(std::fabs(b.v[1]), 1e-3) << "at rest after 2 s";
  // Its surface (the hull grown by dp/2) rests in the floor, by less than one point's M g / k
  // (its contact points share the weight).
  const double sink = -(b.c[1] - 0.05);
  ASSERT_GT(fb.contacts(), 1u) << "a face rests on several points";
  EXPECT_GT(sink, 0.0);
  EXPECT_LT(sink, M * g / k);
  EXPECT_NEAR(b.c[0], 0.0, 1e-9) << "straight down";
}

TEST(BodyContact, SlidingBoxStopsByCoulombsFriction) {
  // A 3-D box resting on the floor pushed at 0.5 m/s along x: it decelerates at mu g and stops
  // after v0^2 / (2 mu g) (friction held at mu F_n while it slides).
  const double dp = 0.01, M = 1, g = 9.81, k = 1e5, mu = 0.4, v0 = 0.5;
  auto ps = boxes<3>({{-0.05, -0.05, 0.0}}, 10, 10, 10, dp);
  const GeometryBlock floor = floor_block(3);
  FloatingBodies<3> fb = bodies_with_contact<3>(ps, 1, M, dp, g, contact(k, 0.3, mu), {&floor});
  const double dt = 2e-5;
  for (int n = 0; n < 10000; ++n) step(fb, ps, dt);  // settle on the floor
  std::vector<double> state = fb.state();
  state[3] = v0;  // v_x
  fb.set_state(state);
  const double x0 = fb.body(0).c[0];
  for (int n = 0; n < 50000; ++n) step(fb, ps, dt);  // 1 s: it stops after 0.064 s
  const double travel = fb.body(0).c[0] - x0, want = v0 * v0 / (2 * mu * g);
  EXPECT_NEAR(travel, want, 0.05 * want);
  EXPECT_LT(std::fabs(fb.body(0).v[0]), 1e-3);
  for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(fb.body(0).w[d]), 0.05) << "it slides, barely tipping";
}

TEST(BodyContact, HeadOnCollisionKeepsMomentum) {
  // Two 3-D boxes without gravity, 1 kg and 3 kg, meeting at 1 m/s and -0.2 m/s: their momentum
  // is kept, and they part at e times their approach speed.
  const double dp = 0.01, e = 0.8;
  auto ps = boxes<3>({{-0.15, 0.0, 0.0}, {0.05, 0.0, 0.0}}, 10, 10, 10, dp);
  FloatingBodies<3> fb;
  BodySpec a, b;
  a.floating = b.floating = true;
  a.mass = 1;
  b.mass = 3;
  fb.setup({1, 2}, {a, b}, {{dp, dp, dp}, {dp, dp, dp}}, Vec<3>::zero(), ps);
  fb.set_contact(contact(1e5, e, 0.0), {}, dp, ps);
  std::vector<double> s = fb.state();
  s[3] = 1.0;        // body 1's v_x
  s[22 + 3] = -0.2;  // body 2's
  fb.set_state(s);
  for (int n = 0; n < 20000; ++n) step(fb, ps, 2e-5);
  const double v1 = fb.body(0).v[0], v2 = fb.body(1).v[0];
  EXPECT_NEAR(1 * v1 + 3 * v2, 1 * 1.0 + 3 * -0.2, 1e-9);
  EXPECT_NEAR((v2 - v1) / 1.2, e, 0.1 * e) << "within 10 %: the count of touching points changes through the impact";
  EXPECT_EQ(fb.contacts(), 0u) << "apart again";
}

TEST(BodyContact, RefusesAWallShapeItDoesNotTake) {
  const double dp = 0.01;
  auto ps = boxes<2>({{0.0, 0.0, 0.0}}, 4, 4, 1, dp);
  GeometryBlock ring;
  ring.kind = BlockKind::Wall;
  ring.shape = ShapeKind::Sphere;
  ring.fill = Fill::Hollow;
  ring.radius = 1;
  ring.key = "geometry[0]";
  FloatingBodies<2> fb;
  BodySpec s;
  s.floating = true;
  s.mass = 1;
  fb.setup({1}, {s}, {{dp, dp, 0.0}}, Vec<2>::zero(), ps);
  try {
    fb.set_contact(contact(1e4, 0.5, 0.3), {&ring}, dp, ps);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("geometry[0]: contact takes fixed wall blocks that are boxes"), std::string::npos) << e.what();
  }
}
