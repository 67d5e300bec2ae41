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

}  // namespace
}  // namespace seiche
