// The Lennard-Jones wall guard (boundaries/wall_guard.hpp, Monaghan 1994): zero at and beyond r0,
// repulsive inside it and growing as (r0/r)^12, along the line between the particles; and, on the
// lattice, zero for every fluid particle on its side of a wall, non-zero for one passing into it.
#include <gtest/gtest.h>

#include <cmath>

#include "seiche/boundaries/wall_guard.hpp"

namespace seiche {
namespace {

TEST(WallGuard, ZeroBeyondItsRadiusAndRepulsiveInside) {
  const real r0 = real(0.0075), D = real(1.0);
  const Vec<2> far{{real(0.0075), 0}};
  EXPECT_EQ(norm(lennard_jones_wall_acceleration<2>(far, norm2(far), D, r0)), real(0));  // r = r0
  const Vec<2> beyond{{real(0.006), real(0.006)}};
  EXPECT_EQ(norm(lennard_jones_wall_acceleration<2>(beyond, norm2(beyond), D, r0)), real(0));
  // r = r0 / 2: D (2^12 - 2^4) / r along dx.
  const Vec<2> dx{{real(0.003), real(0.00225)}};  // |dx| = 0.00375
  const Vec<2> f = lennard_jones_wall_acceleration<2>(dx, norm2(dx), D, r0);
  const double expect = (4096.0 - 16.0) / 0.00375;
  EXPECT_NEAR(norm(f), expect, 1e-4 * expect);
  EXPECT_GT(dot(f, dx), 0);                                                 // away from the wall particle
  EXPECT_NEAR(f[0] * dx[1] - f[1] * dx[0], 0.0, 1e-5 * expect * 0.00375);  // along dx
  // Closer still it grows as (r0/r)^12 / r: a quarter of the distance, about 4^13 times as hard.
  const Vec<2> dq = dx * real(0.25);
  const double ratio = norm(lennard_jones_wall_acceleration<2>(dq, norm2(dq), D, r0)) / norm(f);
  EXPECT_NEAR(ratio, (std::pow(8.0, 12) - std::pow(8.0, 4)) / (4096.0 - 16.0) * 4, 1e-3 * ratio);
}

TEST(WallGuard, SilentOnTheLatticeAndActingOnAParticlePassingIntoTheWall) {
  // A wall row at y = -dp/2 (lattice points at (i + 1/2) dp), the fluid's first row at y = +dp/2.
  const real dp = real(0.01), r0 = real(kGuardRadius) * dp;
  auto guard_at = [&](real x, real y) {
    Vec<2> f = Vec<2>::zero();
    for (int i = -5; i <= 5; ++i)
      for (int layer = 0; layer < 3; ++layer) {
        const Vec<2> dx{{x - (real(i) + real(0.5)) * dp, y + (real(layer) + real(0.5)) * dp}};
        f += lennard_jones_wall_acceleration<2>(dx, norm2(dx), real(1), r0);
      }
    return f;
  };
  for (int k = 0; k <= 10; ++k) {  // along the first fluid row, and just over dp/4 above the wall surface
    EXPECT_EQ(norm(guard_at(real(k) * dp / 10, real(0.5) * dp)), real(0)) << "x = " << k * dp / 10;
    // 0.26 dp over the wall surface: 0.76 dp from the wall particle under x = dp/2, just beyond r0, and further from the rest
    EXPECT_EQ(norm(guard_at(real(k) * dp / 10, real(0.26) * dp)), real(0)) << "x = " << k * dp / 10;
  }
  // Between two wall particles of the top layer, at the surface, and half way into the layer: pushed back up.
  EXPECT_GT(guard_at(0, 0)[1], 0);
  EXPECT_GT(guard_at(0, real(-0.25) * dp)[1], guard_at(0, 0)[1]);
  EXPECT_NEAR(guard_at(0, real(-0.25) * dp)[0], 0, 1e-6 * guard_at(0, real(-0.25) * dp)[1]);  // symmetric: straight up
}

// isph.guard_limit: the guard's velocity change over a step is at most 2 |u| + sqrt(D), the force
// keeping its direction; a force under the limit is left as it is.
TEST(WallGuard, StepLimitBoundsTheVelocityChangeToABounce) {
  const real D = real(11.76), dt = real(4e-4);  // the dam break's D (max_speed^2) and an ISPH step
  const Vec<2> u{{real(-6.5), real(0)}};        // a particle flying at a wall on its left
  const Vec<2> weak{{real(100), real(50)}};     // |f| dt = 0.045 m/s
  const Vec<2> w = guard_step_limited<2>(weak, u, D, dt);
  EXPECT_EQ(w[0], weak[0]);
  EXPECT_EQ(w[1], weak[1]);
  // Half-way into r0 of a wall particle the force is about (2^12 - 2^4) D / r: 1e7 m/s^2, 4,000 m/s in one step.
  const real dp = real(0.01), r0 = real(kGuardRadius) * dp;
  const Vec<2> dx{{real(0.5) * r0, real(0)}};
  const Vec<2> strong = lennard_jones_wall_acceleration<2>(dx, norm2(dx), D, r0);
  ASSERT_GT(norm(strong) * dt, real(1000));
  const Vec<2> s = guard_step_limited<2>(strong, u, D, dt);
  EXPECT_NEAR(norm(s) * dt, 2 * 6.5 + std::sqrt(11.76), 1e-4) << "the bounce's 2 |u|, plus sqrt(D)";
  EXPECT_GT(s[0], 0);  // still away from the wall
  EXPECT_NEAR(s[1], 0, 1e-6);
  // At rest inside the range: pushed out at most at sqrt(D) over the step.
  const Vec<2> r = guard_step_limited<2>(strong, Vec<2>::zero(), D, dt);
  EXPECT_NEAR(norm(r) * dt, std::sqrt(11.76), 1e-4);
}

}  // namespace
}  // namespace seiche
