// What an ISPH step in steady state allocates: the pressure system's rows, matrix, right side,
// solution and preconditioners are kept by the scheme from step to step
// (schemes/isph_pressure.hpp), so what is left is Eigen's own: its BiCGSTAB allocates its work
// vectors on every call, and with the incomplete LU its IncompleteLUT allocates in its ordering
// and factorisation and in each of its solves. The still tank of cases/hydrostatic_2d.toml runs
// as ISPH for a few steps; then every call of malloc, calloc, realloc and the aligned allocations
// (defined below, passing on to glibc's: operator new and Eigen's allocations both end there) is
// counted in each of the next steps of the scheme (Isph::step: predictor, free surface, pressure
// solve, correction). With Jacobi every step allocates the same, at most BiCGSTAB's count; with
// the incomplete LU each step at most BiCGSTAB's and IncompleteLUT's counts for its iterations
// (the counts measured, below): nothing allocates per row or per neighbour. Not counted:
// libgomp's own, which allocates the team of every parallel region that runs on one thread (an
// `if` clause false, as in a case this small) and frees it at the region's end.
#include <gtest/gtest.h>
#include <link.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "../common/sanitizers.hpp"
#include "physics_util.hpp"
#include "seiche/run/simulation.hpp"

#if SEICHE_UNDER_SANITIZER
#define SEICHE_COUNT_ALLOCATIONS 0  // the sanitizers own malloc
#elif defined(__GLIBC__)
#define SEICHE_COUNT_ALLOCATIONS 1
#else
#define SEICHE_COUNT_ALLOCATIONS 0
#endif

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
std::uintptr_t gomp_begin = 0, gomp_end = 0;  // libgomp's code

[[maybe_unused]] inline void count(const void* caller) {  // unused where the sanitizers own malloc
  if (!counting.load(std::memory_order_relaxed)) return;
  const auto c = reinterpret_cast<std::uintptr_t>(caller);
  if (c >= gomp_begin && c < gomp_end) return;
  allocations.fetch_add(1, std::memory_order_relaxed);
}

// The address range of libgomp's loaded segments.
void find_libgomp() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        if (!info->dlpi_name || !std::strstr(info->dlpi_name, "libgomp")) return 0;
        for (int k = 0; k < info->dlpi_phnum; ++k) {
          const ElfW(Phdr)& h = info->dlpi_phdr[k];
          if (h.p_type != PT_LOAD) continue;
          const std::uintptr_t b = info->dlpi_addr + h.p_vaddr, e = b + h.p_memsz;
          if (gomp_begin == 0 || b < gomp_begin) gomp_begin = b;
          gomp_end = std::max(gomp_end, e);
        }
        return 1;
      },
      nullptr);
}

}  // namespace

#if SEICHE_COUNT_ALLOCATIONS
// glibc's allocator under its exported names: these definitions take the place of malloc and the
// others for the whole process, libstdc++'s operator new and Eigen's aligned_malloc included.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) noexcept {
  count(__builtin_return_address(0));
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) noexcept {
  count(__builtin_return_address(0));
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  count(__builtin_return_address(0));
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) noexcept {
  count(__builtin_return_address(0));
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) noexcept {
  count(__builtin_return_address(0));
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, std::size_t a, std::size_t n) noexcept {
  count(__builtin_return_address(0));
  *p = __libc_memalign(a, n);
  return *p ? 0 : 12;  // ENOMEM
}
}
#endif

using namespace seiche;
using namespace seiche::test;

namespace {

// What each of `steps` steps of the scheme alone allocated, and its solve's iterations, after
// `warm` ordinary steps of the run; each step's solve converges at its first attempt.
struct StepCounts {
  std::vector<long> allocations;
  std::vector<int> iterations;
};

StepCounts isph_step_allocations(const std::string& preconditioner, int warm, int steps) {
  const CaseSpec c = edited_case(source("cases/hydrostatic_2d.toml"),
                                 {{"viscosity = \"artificial\"", "viscosity = \"laminar\""},
                                  {"dp = 0.02", "dp = 0.05"},
                                  {"density_diffusion = \"fourtakas\"", "density_diffusion = \"none\"\nscheme = \"isph\""},
                                  {"[output]", "[isph]\npreconditioner = \"" + preconditioner + "\"\n\n[output]"}});
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  for (int k = 0; k < warm; ++k) sim.step();
  const Isph<2>* isph = sim.isph();
  EXPECT_NE(isph, nullptr);
  if (!isph) return {};
  find_libgomp();
  EXPECT_LT(gomp_begin, gomp_end) << "libgomp not found";
  IntegratorState st = sim.state().integrator;
  double t = sim.state().time;
  StepCounts n;
  n.allocations.reserve(static_cast<std::size_t>(steps));
  n.iterations.reserve(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    allocations = 0;
    counting = true;
    t += isph->step(st, sim.cells(), sim.particles(), t);
    counting = false;
    n.allocations.push_back(allocations.load());
    n.iterations.push_back(isph->last_solve().iterations);
    EXPECT_LT(isph->last_solve().residual, 1e-6) << "step " << k;
    EXPECT_EQ(isph->last_solve().retries, 0) << "step " << k;  // one solve a step: the counts compare
  }
  return n;
}

template <class T>
std::string listed(const std::vector<T>& v) {
  std::string s;
  for (const T n : v) s += (s.empty() ? "" : ", ") + std::to_string(n);
  return s;
}

// Measured with Eigen 3.4.0 on the tank above. Eigen's internal::bicgstab allocates 10 vectors of
// the system's size on every call (r, r0, v, p, y, z, s, t and two it does not use) and nothing
// in its iterations. With the incomplete LU, IncompleteLUT allocates 55 times in its computation
// (its ordering's copies and work arrays, the permuted copy it factorises) and once in each of
// its solves (a permutation's mask), two a BiCGSTAB iteration: 281 in the five steps. A pressure
// solve that allocated its own rows, matrix, vectors and preconditioner every step made 8,020 in
// the five steps with Jacobi and 8,311 with the incomplete LU.
constexpr long kBicgstab = 10;             // a call of Eigen's BiCGSTAB
constexpr long kIncompleteLuCompute = 55;  // IncompleteLUT::compute
constexpr long kIncompleteLuSolve = 1;     // IncompleteLUT::solve
constexpr long kIncompleteLuFiveSteps = 281;

}  // namespace

TEST(IsphAllocations, OnlyEigensBicgstabWithJacobi) {
  if (!SEICHE_COUNT_ALLOCATIONS) GTEST_SKIP() << "malloc is the sanitizer's";
  const StepCounts n = isph_step_allocations("jacobi", 5, 5);
  ASSERT_EQ(n.allocations.size(), 5u);
  std::printf("ISPH with Jacobi: allocations per step %s (BiCGSTAB iterations %s)\n", listed(n.allocations).c_str(),
              listed(n.iterations).c_str());
  for (std::size_t k = 0; k < n.allocations.size(); ++k) {
    EXPECT_EQ(n.allocations[k], n.allocations[0]) << "step " << k << ": " << listed(n.allocations);
    EXPECT_LE(n.allocations[k], kBicgstab) << "step " << k;
  }
}

TEST(IsphAllocations, OnlyEigensBicgstabAndIncompleteLU) {
  if (!SEICHE_COUNT_ALLOCATIONS) GTEST_SKIP() << "malloc is the sanitizer's";
  const StepCounts n = isph_step_allocations("ilut", 5, 5);
  ASSERT_EQ(n.allocations.size(), 5u);
  std::printf("ISPH with the incomplete LU: allocations per step %s (BiCGSTAB iterations %s)\n",
              listed(n.allocations).c_str(), listed(n.iterations).c_str());
  long total = 0;
  for (std::size_t k = 0; k < n.allocations.size(); ++k) {
    total += n.allocations[k];
    EXPECT_LE(n.allocations[k], kBicgstab + kIncompleteLuCompute + 2 * kIncompleteLuSolve * n.iterations[k])
        << "step " << k << ": " << listed(n.allocations) << " (iterations " << listed(n.iterations) << ")";
  }
  EXPECT_LE(total, kIncompleteLuFiveSteps + 5 * kBicgstab) << listed(n.allocations);
}
