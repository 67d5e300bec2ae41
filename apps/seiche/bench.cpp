// `seiche bench`: the 2-D and 3-D dam-break benchmarks at three sizes each, timed over a fixed
// number of steps after a warm-up, through the same Simulation a `seiche run` uses (outputs on).

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "seiche/core/isa.hpp"
#include "seiche/geometry/build_particles.hpp"
#include "seiche/io/case_reader.hpp"
#include "seiche/run/simulation.hpp"
#include "seiche/run/threads.hpp"

namespace seiche::app {

namespace {

// Peak resident memory of this process so far, in bytes.
double peak_resident_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) * 1024.0;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Resident memory of this process, in bytes.
double resident_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE));
}

template <int D>
std::size_t particle_count(const CaseSpec& c) {
  return build_particles<D>(c).size();
}

// The case with dp scaled so that it makes about `target` particles (count ~ dp^-D); the case
// file's own dp when that is within 1% of the target (171k: DualSPHysics' dp = 0.0085 m).
CaseSpec sized_case(const std::string& path, double target) {
  CaseSpec c = read_case_file(path);
  for (int it = 0; it < 3; ++it) {
    const double n = double(c.dim == 2 ? particle_count<2>(c) : particle_count<3>(c));
    if (std::abs(n / target - 1) < 0.01) break;
    c.dp *= std::pow(n / target, 1.0 / c.dim);
    c.h = c.h_over_dp * c.dp;
  }
  return c;
}

template <int D>
BenchRow bench_one(const CaseSpec& c, const BenchOptions& o, int steps, int warmup) {
  const double rss0 = resident_bytes();
  RunOptions ro;
  ro.log = nullptr;
  ro.threads = o.threads;
  ro.device = o.device;
  ro.output_dir = (std::filesystem::temp_directory_path() / fmt::format("seiche_bench_{}_{}", ::getpid(), c.name)).string();
  Simulation<D> sim(c, ro);
  for (int i = 0; i < warmup; ++i) sim.step();
  const StageTimes before = sim.stage_times();
  const auto counts0 = sim.scheme().pair_counts();
  std::uint64_t particle_steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  for (int i = 0; i < steps; ++i) {
    particle_steps += sim.particle_count();
    sim.step();
    sim.observe_now();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - cpu0;
  const double rss = resident_bytes();
  StageTimes t = sim.stage_times();
  t.neighbor -= before.neighbor;
  t.pairs -= before.pairs;
  t.boundary -= before.boundary;
  t.integration -= before.integration;
  t.output -= before.output;
  BenchRow r;
  r.name = c.name;
  r.dim = D;
  r.particles = sim.particles().size();
  r.steps = static_cast<std::size_t>(steps);
  r.threads = omp_get_max_threads();
  r.wall_s = wall;
  r.cpu_s = cpu;
  r.particle_steps_per_s = double(particle_steps) / wall;
  r.bytes_per_particle = (rss - rss0) / double(r.particles);
  r.peak_mb = peak_resident_bytes() / 1e6;
  r.times = t;
  const auto counts1 = sim.scheme().pair_counts();
  const double np = counts1.particles - counts0.particles;
  r.candidates_per_particle = np > 0 ? (counts1.candidates - counts0.candidates) / np : 0;
  r.neighbors_per_particle = np > 0 ? (counts1.neighbors - counts0.neighbors) / np : 0;
  r.evaluations_per_particle = np > 0 ? (counts1.evaluations - counts0.evaluations) / np : 0;
  r.interactions_per_s = (counts1.neighbors - counts0.neighbors) / wall;
  std::filesystem::remove_all(ro.output_dir);
  return r;
}

}  // namespace

std::vector<BenchRow> run_bench(const BenchOptions& o, std::FILE* out) {
  const char* threads = configure_threads(o.threads);
  std::vector<BenchRow> rows;
  const char* bind = std::getenv("OMP_PROC_BIND");
  const char* places = std::getenv("OMP_PLACES");
  fmt::print(out, "Seiche {} benchmark, {} precision, built for {}, {} (OMP_PROC_BIND={}, OMP_PLACES={})\n", SEICHE_VERSION,
             precision_name, compiled_isa(), threads, bind ? bind : "(unset)", places ? places : "(unset)");
  if (o.device == DeviceKind::Gpu) fmt::print(out, "Steps on the device engine: {}\n", device::cuda_summary());
  fmt::print(out, "{:<20} {:>3} {:>9} {:>6} {:>8} {:>8} {:>12} {:>7} {:>7} {:>6} {:>6} {:>6} {:>6} {:>6}\n", "case", "dim",
             "particles", "steps", "wall s", "cpu s", "p-steps/s", "B/part", "peakMB", "neigh", "pairs", "bound", "integ", "output");
  for (int dim : {3, 2}) {
    if (o.dim != 0 && o.dim != dim) continue;
    const std::string file = o.source_dir + (dim == 3 ? "/cases/bench_dam_break_3d.toml" : "/cases/bench_dam_break_2d.toml");
    std::vector<double> sizes = o.sizes;
    if (sizes.empty()) sizes = dim == 3 ? std::vector<double>{5e4, 2e5, 1e6} : std::vector<double>{2e4, 8e4, 3.2e5};
    for (double target : sizes) {
      const CaseSpec c = sized_case(file, target);
      const int steps = o.steps > 0 ? o.steps : (dim == 3 ? 40 : 200);
      // Shared machines vary from run to run: with --repeat, the run of median speed is reported.
      std::vector<BenchRow> runs;
      for (int k = 0; k < std::max(1, o.repeat); ++k)
        runs.push_back(dim == 3 ? bench_one<3>(c, o, steps, 5) : bench_one<2>(c, o, steps, 20));
      std::sort(runs.begin(), runs.end(),
                [](const BenchRow& a, const BenchRow& b) { return a.particle_steps_per_s < b.particle_steps_per_s; });
      BenchRow r = runs[runs.size() / 2];
      r.repeats = static_cast<int>(runs.size());
      r.min_rate = runs.front().particle_steps_per_s;
      r.max_rate = runs.back().particle_steps_per_s;
      const double T = r.times.total() > 0 ? r.times.total() : 1;
      fmt::print(out, "{:<20} {:>3} {:>9} {:>6} {:>8.2f} {:>8.2f} {:>12.4g} {:>7.0f} {:>7.0f} {:>5.1f}% {:>5.1f}% {:>5.1f}% {:>5.1f}% {:>5.1f}%\n",
                 r.name, r.dim, r.particles, r.steps, r.wall_s, r.cpu_s, r.particle_steps_per_s, r.bytes_per_particle, r.peak_mb,
                 100 * r.times.neighbor / T, 100 * r.times.pairs / T, 100 * r.times.boundary / T,
                 100 * r.times.integration / T, 100 * r.times.output / T);
      std::fflush(out);
      rows.push_back(r);
    }
  }
  for (const auto& r : rows)
    fmt::print(out, "{} {}-D, {} particles: {:.0f} neighbours in the support and {:.0f} candidates tested per particle "
                    "({:.2f} candidates per neighbour), {:.0f} pair evaluations per particle (a pair evaluated once for "
                    "both counts once), {:.1f} M pair interactions/s\n",
               r.name, r.dim, r.particles, r.neighbors_per_particle, r.candidates_per_particle,
               r.candidates_per_particle / std::max(r.neighbors_per_particle, 1.0), r.evaluations_per_particle,
               r.interactions_per_s / 1e6);
  fmt::print(out, "cpu s: processor time of all threads (wall s x threads when nothing else runs);\n"
                  "p-steps/s: particle-steps per second; B/part: resident memory added by the run per particle;\n"
                  "peakMB: the process's peak resident memory so far (set-up included);\n"
                  "shares of the stage-timed wall time: neighbour search (binning, sorting), pair passes, boundary\n"
                  "update, integration (state equation, integrator updates), output (frames, probes, checkpoints).\n");
  if (!o.json.empty()) {
    std::ofstream j(o.json);
    j << "[\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      j << fmt::format(
          "  {{\"case\": \"{}\", \"dim\": {}, \"particles\": {}, \"steps\": {}, \"threads\": {}, \"wall_s\": {:.6g}, "
          "\"particle_steps_per_s\": {:.6g}, \"bytes_per_particle\": {:.1f}, \"peak_mb\": {:.1f}, \"cpu_s\": {:.6g}, \"neighbors_per_particle\": {:.1f}, \"candidates_per_particle\": {:.1f}, \"evaluations_per_particle\": {:.1f}, \"repeats\": {}, \"min_rate\": {:.6g}, \"max_rate\": {:.6g},  \"precision\": \"{}\", \"isa\": \"{}\", "
          "\"share\": {{\"neighbor\": {:.4f}, \"pairs\": {:.4f}, \"boundary\": {:.4f}, \"integration\": {:.4f}, \"output\": {:.4f}}}}}{}\n",
          r.name, r.dim, r.particles, r.steps, r.threads, r.wall_s, r.particle_steps_per_s, r.bytes_per_particle,
          r.peak_mb, r.cpu_s, r.neighbors_per_particle, r.candidates_per_particle, r.evaluations_per_particle, r.repeats, r.min_rate, r.max_rate,
          precision_name, compiled_isa(), r.times.neighbor / r.times.total(), r.times.pairs / r.times.total(),
          r.times.boundary / r.times.total(), r.times.integration / r.times.total(), r.times.output / r.times.total(),
          i + 1 < rows.size() ? "," : "");
    }
    j << "]\n";
    fmt::print(out, "wrote {}\n", o.json);
  }
  return rows;
}

}  // namespace seiche::app
