// libFuzzer target: the case reader, seiche::read_case_text (io/case_reader.hpp), on arbitrary text.
//
// The expected outcome for bad input is a seiche::InputError. A finding is anything else: another
// exception type escaping the reader, a crash, a sanitizer report (ASan, UBSan), a hang (libFuzzer's
// -timeout) or a huge allocation (-rss_limit_mb / -malloc_limit_mb); and, for a case that the reader
// accepts, a resolved value outside what the schema (io/case_schema.cpp) allows or a derived value
// that is not a finite positive number (check_spec below): the reader promises the rest of the
// program a case whose every setting is valid. An accepted case is also given to the particle-count
// and memory estimate (geometry/particle_estimate.hpp) that `seiche run` and `seiche check` apply
// before building anything: it may refuse the case with an InputError, and a case it lets through
// must have a finite, non-negative estimate. Nothing is built or run: each input stays fast.
// docs/fuzzing.md says how to build, run and extend this.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "seiche/core/error.hpp"
#include "seiche/geometry/particle_estimate.hpp"
#include "seiche/io/case_reader.hpp"
#include "seiche/io/case_spec.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "\ncase_reader_fuzzer: FINDING: %s: %s\n", what, detail.c_str());
  std::fflush(stderr);
  std::abort();
}

void finite_positive(double v, const char* name) {
  if (!(std::isfinite(v) && v > 0)) finding("accepted case with a bad value", std::string(name) + " = " + std::to_string(v));
}

void at_least(long long v, long long lo, const char* name) {
  if (v < lo) finding("accepted case with a bad value", std::string(name) + " = " + std::to_string(v));
}

// What every accepted case must satisfy: the schema's bounds, read back from the resolved spec
// (the reader converts integers to int and derives some values from others).
void check_spec(const seiche::CaseSpec& c) {
  if (c.dim != 2 && c.dim != 3) finding("accepted case with a bad value", "dim = " + std::to_string(c.dim));
  finite_positive(c.end_time, "end_time");
  finite_positive(c.rho0, "rho0");
  finite_positive(c.c0, "c0 (fluid.sound_speed, or 10 x fluid.max_speed)");
  finite_positive(c.dp, "dp");
  finite_positive(c.h, "h (sph.h_over_dp x sph.dp)");
  finite_positive(c.cfl, "cfl");
  finite_positive(c.frame_interval, "frame_interval");
  finite_positive(c.checkpoint_interval, "checkpoint_interval");
  finite_positive(c.log_interval, "log_interval");
  finite_positive(c.probe_interval, "probe_interval");
  at_least(c.filter_every, 0, "sph.density_filter_every");
  if (c.scheme == seiche::SchemeKind::Isph) {
    at_least(c.pressure_solver.max_iterations, 1, "isph.max_iterations");
    at_least(c.pressure_solver.gmres_restart, 1, "isph.gmres_restart");
    at_least(c.pressure_solver.ilut_fill_factor, 1, "isph.ilut_fill_factor");
  } else {
    at_least(c.verlet_euler_every, 1, "time.verlet_euler_every");
  }
  if (c.walls == seiche::WallKind::Repulsive) {
    finite_positive(c.repulsion_k, "walls.repulsion_k");
    at_least(c.repulsion_beta, 1, "walls.repulsion_beta");
  }
  if (c.guard_strength != 0) finite_positive(c.guard_strength, "walls.guard_strength");
  if (c.geometry.empty()) finding("accepted case with a bad value", "no geometry blocks");
  for (const auto& g : c.geometry)
    if (g.fill == seiche::Fill::Hollow) at_least(g.layers, 1, (g.key + ".layers").c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  seiche::CaseSpec spec;
  try {
    spec = seiche::read_case_text(text, "fuzz.toml");
  } catch (const seiche::InputError&) {
    return 0;  // a mistake in the case, reported as the reader promises
  } catch (const std::exception& e) {
    finding("exception other than seiche::InputError escaped read_case_text",
            std::string(typeid(e).name()) + ": " + e.what());
  }
  check_spec(spec);
  // The estimate, with a fixed memory limit (8 GB) so that a finding does not depend on the machine.
  try {
    seiche::check_memory_estimate(spec, 8e9);
  } catch (const seiche::InputError&) {
    return 0;  // too many particles or too much memory for a run: refused as it should be
  } catch (const std::exception& e) {
    finding("exception other than seiche::InputError escaped check_memory_estimate",
            std::string(typeid(e).name()) + ": " + e.what());
  }
  const seiche::ParticleEstimate est = seiche::estimate_particles(spec);
  // (The estimate is approximate, e.g. a container's wall can come out slightly negative: only a
  // count that is not a number, infinite or below zero in total means that the guard was bypassed.)
  if (!(std::isfinite(est.particles) && est.particles >= 0 && std::isfinite(est.fluid) && est.fluid >= 0 &&
        std::isfinite(est.bytes_per_particle) && est.bytes_per_particle > 0))
    finding("check_memory_estimate let through a bad estimate",
            "particles " + std::to_string(est.particles) + ", fluid " + std::to_string(est.fluid) + ", bytes per particle " +
                std::to_string(est.bytes_per_particle));
  return 0;
}
