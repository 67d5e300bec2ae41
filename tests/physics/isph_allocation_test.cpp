// An ISPH step in steady state allocates nothing: the pressure system's rows, matrix, vectors,
// preconditioner and BiCGSTAB's vectors are kept by the scheme from step to step
// (schemes/isph_pressure.hpp). The still tank of cases/hydrostatic_2d.toml runs as ISPH for a
// few steps; then every call of malloc, calloc, realloc and the aligned allocations (defined
// below, passing on to glibc's: operator new and Eigen's allocations both end there) is counted
// over the next steps of the scheme (Isph::step: predictor, free surface, pressure solve,
// correction). Not counted: libgomp's own, which allocates the team of every parallel region
// that runs on one thread (an `if` clause false, as in a case this small) and frees it at the
// region's end. With the incomplete LU, Eigen's IncompleteLUT allocates inside its ordering,
// its factorisation and its solves: a bound, the count measured.
#include <gtest/gtest.h>
#include <link.h>
#include <omp.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "physics_util.hpp"
#include "seiche/run/simulation.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define SEICHE_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(SEICHE_SANITIZED)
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

inline void count(const void* caller) {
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

// Allocations during `steps` steps of the scheme alone, after `warm` ordinary steps of the run.
long isph_step_allocations(const std::string& preconditioner, int warm, int steps) {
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
  if (!isph) return -1;
  find_libgomp();
  EXPECT_LT(gomp_begin, gomp_end) << "libgomp not found";
  IntegratorState st = sim.state().integrator;
  double t = sim.state().time;
  allocations = 0;
  counting = true;
  for (int k = 0; k < steps; ++k) t += isph->step(st, sim.cells(), sim.particles(), t);
  counting = false;
  EXPECT_LT(isph->last_solve().residual, 1e-6);
  return allocations.load();
}

}  // namespace

TEST(IsphAllocations, NoneInSteadyState) {
  if (!SEICHE_COUNT_ALLOCATIONS) GTEST_SKIP() << "malloc is the sanitizer's";
  const long n = isph_step_allocations("jacobi", 5, 5);
  std::printf("ISPH with Jacobi: %ld allocations in 5 steps\n", n);
  EXPECT_EQ(n, 0);
}

TEST(IsphAllocations, OnlyEigensIncompleteLU) {
  if (!SEICHE_COUNT_ALLOCATIONS) GTEST_SKIP() << "malloc is the sanitizer's";
  const long n = isph_step_allocations("ilut", 5, 5);
  std::printf("ISPH with the incomplete LU: %ld allocations in 5 steps\n", n);
  // Measured with Eigen 3.4.0: 281, all in IncompleteLUT (its ordering's copies and work arrays,
  // the permuted copy it factorises, a mask in each solve). A pressure solve that allocated its
  // own buffers every step made 8,311 here (8,020 with Jacobi).
  EXPECT_LE(n, 281);
}
