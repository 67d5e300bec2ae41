#pragma once
// The execution policy: how a pass's loops run. Every loop over particles of the WCSPH and
// Riemann SPH passes and of the integrators goes through Exec::for_each_index (or reduce_max), and
// the pair passes' loop over tiles of cells through Exec::for_each_task (neighbors/
// neighbor_loop.hpp), so that the policy
// decides where and how the iterations run and the bodies stay as they are: the bodies call the
// header pair and particle functions (SEICHE_HD, e.g. schemes/wcsph_pair.hpp), which a device
// policy's kernels would call the same way. HostOpenMp, the one policy today, runs the
// iterations on OpenMP threads, on one thread below a size (the `if` clause) where a parallel
// region costs more than it gains. (ISPH, shifting and the cell list's sort still write their
// OpenMP loops themselves.)

#include <algorithm>
#include <cstddef>

#include <omp.h>

#include "seiche/core/config.hpp"

namespace seiche {

struct HostOpenMp {
  static int max_threads() { return omp_get_max_threads(); }
  static int thread() { return omp_get_thread_num(); }

  // f(i) for i in [0, n), statically scheduled (each thread a contiguous block), in parallel from
  // `parallel_from` iterations.
  template <class F>
  static void for_each_index(std::size_t n, std::size_t parallel_from, F&& f) {
#pragma omp parallel for schedule(static) if (n >= parallel_from)
    for (std::size_t i = 0; i < n; ++i) f(i);
  }

  // The largest of `init` and f(i) over [0, n).
  template <class F>
  static real reduce_max(std::size_t n, std::size_t parallel_from, real init, F&& f) {
    real m = init;
#pragma omp parallel for schedule(static) reduction(max : m) if (n >= parallel_from)
    for (std::size_t i = 0; i < n; ++i) {
      m = std::max(m, static_cast<real>(f(i)));
    }
    return m;
  }

  // g(t) for t in [0, n), one task at a time per thread, handed out as threads become free (tiles
  // of cells differ in their particle counts).
  template <class G>
  static void for_each_task(int n, bool parallel, G&& g) {
#pragma omp parallel for schedule(dynamic, 1) if (parallel)
    for (int t = 0; t < n; ++t) g(t);
  }
};

// The policy this build runs.
using Exec = HostOpenMp;

}  // namespace seiche
