// The particle count estimated from the blocks' volumes, before anything is built, is within a
// few percent of the count the lattice makes, for every shipped case and validation case.
#include <gtest/gtest.h>

#include <filesystem>

#include "seiche/geometry/build_particles.hpp"
#include "seiche/geometry/particle_estimate.hpp"
#include "seiche/io/case_reader.hpp"

using namespace seiche;

namespace {
template <int D>
std::size_t built(const CaseSpec& c) {
  return build_particles<D>(c).size();
}
}  // namespace

TEST(ParticleEstimate, WithinAFewPercentOfTheLatticeForShippedCases) {
  std::size_t cases = 0;
  for (const char* folder : {"cases", "validation/cases"})
    for (const auto& e : std::filesystem::directory_iterator(std::string(SEICHE_SOURCE_DIR) + "/" + folder)) {
      if (e.path().extension() != ".toml") continue;
      SCOPED_TRACE(e.path().string());
      const CaseSpec c = read_case_file(e.path().string());
      const double n = double(c.dim == 2 ? built<2>(c) : built<3>(c));
      const ParticleEstimate est = estimate_particles(c);
      // Overlapping blocks count twice in the estimate (it errs on the side of more memory).
      EXPECT_GT(est.particles, 0.93 * n);
      EXPECT_LT(est.particles, 1.25 * n);
      ++cases;
    }
  EXPECT_GE(cases, 10u);
}

TEST(ParticleEstimate, RefusesAboveTheLimitNamingTheKey) {
  const CaseSpec c = read_case_file(std::string(SEICHE_SOURCE_DIR) + "/cases/dam_break_3d.toml");
  EXPECT_NO_THROW(check_memory_estimate(c, 1e9));
  try {
    check_memory_estimate(c, 1e5);
    FAIL() << "a 35k-particle case fits in 100 kB";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().key, "sph.dp");
    EXPECT_NE(e.message().find("more than --max-memory"), std::string::npos) << e.message();
  }
  EXPECT_GT(physical_memory_bytes(), 1e8);
}
