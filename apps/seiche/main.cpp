// The `seiche` command: run, check, validate and document cases.

#include <fmt/format.h>
#include <unistd.h>

#include <omp.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

#include "commands.hpp"
#include "seiche/core/config.hpp"
#include "seiche/core/error.hpp"
#include "seiche/core/isa.hpp"
#include "seiche/io/case_reader.hpp"
#include "seiche/io/case_schema.hpp"
#include "seiche/parallel/comm.hpp"
#include "seiche/run/progress.hpp"
#include "seiche/device/device_wcsph.hpp"
#include "seiche/run/simulation.hpp"

namespace {

volatile std::sig_atomic_t g_signal_note = 1;  // ranks other than the root of a distributed run leave it to the root

void on_signal(int) {
  seiche::request_stop();
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C kills at once
  std::signal(SIGTERM, SIG_DFL);
  static const char note[] =
      "\nStopping: the run ends after the present step with a checkpoint (continue with --restart); a second Ctrl-C "
      "kills it at once, keeping the last checkpoint written before.\n";
  if (!g_signal_note) return;
  const ssize_t w = ::write(STDERR_FILENO, note, sizeof note - 1);  // async-signal-safe, unlike fmt
  static_cast<void>(w);
}

int run_command(const std::string& case_file, const seiche::RunOptions& opt) {
  // Ctrl-C from here on stops the run cleanly: during set-up too, where it is honoured before the
  // first step (Simulation::run).
  g_signal_note = seiche::parallel::Comm::world().root() ? 1 : 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const seiche::CaseSpec spec = seiche::read_case_file(case_file);
  const std::string dir = opt.output_dir.empty() ? spec.output_dir : opt.output_dir;
  const seiche::parallel::Comm& comm = seiche::parallel::Comm::world();
  if (!comm.root()) {  // the root alone speaks
    seiche::run_case(spec, opt);
    return 0;
  }
  fmt::print("Seiche {} ({} precision): {} ({}-D) -> {}{}\n", SEICHE_VERSION, seiche::precision_name, spec.name,
             spec.dim, dir, comm.distributed() ? fmt::format(" on {} MPI ranks", comm.size()) : std::string());
  std::fflush(stdout);
  const seiche::RunSummary s = seiche::run_case(spec, opt);
  fmt::print("Done: t = {:.6g} s in {} steps, {} wall ({:.3f} M particle-steps/s), {} particles ({} fluid), {} removed.\n",
             s.sim_time, s.steps, seiche::format_duration(s.wall_seconds),
             s.wall_seconds > 0 ? double(s.particle_steps) / s.wall_seconds / 1e6 : 0.0, s.particles,
             s.fluid_particles, s.removed);
  if (!s.decomposition.empty()) fmt::print("{}\n", s.decomposition);
  fmt::print("Results in {}/: {}.pvd (open in ParaView), probes/*.csv, checkpoint.bin\n", s.output_dir, spec.name);
  return 0;
}

}  // namespace

// A finite number above zero (not inf, nan or 1e300); CLI11's PositiveNumber names its range up
// to the largest double instead.
const CLI::Validator kPositive(
    [](std::string& v) -> std::string {
      try {
        std::size_t used = 0;
        const double x = std::stod(v, &used);
        if (used == v.size() && x > 0 && x <= 1e15) return {};
      } catch (const std::exception&) {
      }
      return "expected a finite number greater than 0 (at most 1e15), got '" + v.substr(0, 40) + "'";
    },
    "POSITIVE");

// OpenMP threads: libgomp fails inside its runtime far above the cores (10000 threads), so the
// count is bounded by a multiple of them that no run gains from exceeding.
const CLI::Validator kThreads(
    [](std::string& v) -> std::string {
      const int most = 4 * std::max(1, omp_get_num_procs());
      try {
        std::size_t used = 0;
        const long x = std::stol(v, &used);
        if (used == v.size() && x >= 1 && x <= most) return {};
      } catch (const std::exception&) {
      }
      return fmt::format("expected a thread count from 1 to {} (4 x the {} cores here), got '{}'", most, omp_get_num_procs(),
                         v.substr(0, 40));
    },
    "THREADS");

// --max-memory in GB, as bytes.
double memory_bytes(double gb) { return gb * 1e9; }

namespace {
int seiche_main(int argc, char** argv);
bool g_agreed_error = false;  // the error that ended the command was raised by every rank together
}  // namespace

// Under an MPI launcher (mpirun -n N seiche run CASE) every rank runs the same command; the root
// (rank 0) prints and writes. An error on any rank ends every rank (MPI_Abort), with the error's
// code: a rank left waiting for its peers in a collective call would never end.
int main(int argc, char** argv) {
  seiche::parallel::Comm& comm = seiche::parallel::Comm::world();
  comm.init(&argc, &argv);
  const int code = seiche_main(argc, argv);
  if (comm.distributed() && code != 0 && !g_agreed_error) {
    g_signal_note = 0;  // the SIGTERM mpirun sends the ranks as it ends them is no stop request
    std::fflush(stdout);
    std::fflush(stderr);
    comm.abort(code);
  }
  comm.finalize();
  return code;
}

namespace {

// The messages of a rank other than the root name it.
std::string rank_prefix() {
  const seiche::parallel::Comm& comm = seiche::parallel::Comm::world();
  return comm.distributed() && !comm.root() ? fmt::format("rank {}: ", comm.rank()) : std::string();
}

int seiche_main(int argc, char** argv) {
  if (const std::string m = seiche::isa_mismatch(); !m.empty()) {
    std::fprintf(stderr, "error: %s\n", m.c_str());
    return 1;
  }
  CLI::App app{"Seiche: smoothed particle hydrodynamics for free-surface flows"};
  // A function: what CUDA sees is asked only when --version is given.
  app.set_version_flag("--version", std::function<std::string()>([] {
                         return std::string("seiche ") + SEICHE_VERSION + " (" + seiche::precision_name + " precision, OpenMP, " +
                                (seiche::parallel::built_with_mpi() ? "MPI with Zoltan's RCB and hypre" : "no MPI") +
                                ", built for " + seiche::compiled_isa() + "; this processor: " + seiche::cpu_isa() + ")\n" +
                                seiche::device::cuda_summary();
                       }));
  app.require_subcommand(1);

  std::string case_file;
  seiche::RunOptions opt;
  auto* run = app.add_subcommand("run", "Run a case");
  run->add_option("case", case_file, "Case file (TOML)")->required();
  run->add_option("-o,--output", opt.output_dir, "Output directory (default: output.directory of the case)");
  run->add_option("--threads", opt.threads, "OpenMP threads (default: all cores)")->check(kThreads);
  double max_memory_gb = 0;
  run->add_option("--max-memory", max_memory_gb,
                  "Refuse a case whose estimated memory exceeds this many GB (default: the machine's memory)")
      ->check(kPositive);
  run->add_flag("--restart", opt.restart, "Continue from the checkpoint in the output directory");
  run->add_option("--end-time", opt.end_time, "Pause at the first step at or past this simulated time instead of ending at case.end_time (s); "
                  "--restart continues the run as if it had never paused")
      ->check(kPositive);
  bool quiet = false;
  run->add_flag("-q,--quiet", quiet, "No progress output");
  std::string run_device = "cpu", bench_device = "cpu";
  run->add_option("--device", run_device, "Where the steps run: cpu (default) or gpu (a CUDA device; WCSPH and Riemann SPH, docs/user-guide.md)")
      ->check(CLI::IsMember({"cpu", "gpu"}));

  std::string check_file;
  auto* check = app.add_subcommand("check", "Validate a case and show what it would run");
  check->add_option("case", check_file, "Case file (TOML)")->required();
  seiche::app::CheckOptions check_opt;
  check->add_option("--max-memory", max_memory_gb,
                    "Refuse a case whose estimated memory exceeds this many GB (default: the machine's memory)")
      ->check(kPositive);
  check->add_flag("-v,--verbose", check_opt.verbose, "Also list the cells and every resolved setting with its origin");
  check->add_option("--threads", check_opt.threads, "OpenMP threads of the timed steps and the wall-time estimate")
      ->check(kThreads);
  check->add_flag("--build", check_opt.build,
                  "Build the particles even when the estimate is above 4 million (exact counts, time step, cells)");

  seiche::app::BenchOptions bench_opt;
  std::vector<std::string> bench_sizes;
  auto* bench = app.add_subcommand("bench", "Time the 2-D and 3-D dam-break benchmarks");
  bench->add_option("--threads", bench_opt.threads, "OpenMP threads (default: all cores)")->check(kThreads);
  bench->add_option("--size", bench_sizes, "Target particle counts, e.g. 50k 200k 1M (default: 3 sizes per dimension)");
  bench->add_option("--dim", bench_opt.dim, "Only this dimension (2 or 3)")->check(CLI::IsMember({2, 3}));
  bench->add_option("--steps", bench_opt.steps, "Timed steps per size (default: 40 in 3-D, 200 in 2-D)")
      ->check(kPositive);
  bench->add_option("--json", bench_opt.json, "Also write the table as JSON to this file");
  bench->add_option("--repeat", bench_opt.repeat, "Runs per size; the median run is reported (default 1)")
      ->check(kPositive);
  bench->add_option("--cases", bench_opt.source_dir, "Directory holding cases/ (default: the source tree)");
  bench->add_option("--device", bench_device, "Where the steps run: cpu (default) or gpu")->check(CLI::IsMember({"cpu", "gpu"}));

  std::string topic;
  auto* doc = app.add_subcommand("doc", "Print generated documentation");
  doc->add_option("topic", topic, "case-reference")->required()->check(CLI::IsMember({"case-reference"}));

  seiche::app::ValidateOptions vopt;
  auto* val = app.add_subcommand("validate", "Run the validation cases and write the report (validation/report/)");
  val->add_option("names", vopt.names, "Cases to run (default: all; --list shows them)");
  val->add_flag("--quick", vopt.quick, "Coarse resolutions only (minutes)");
  val->add_flag("--list", vopt.list, "List the cases and exit");
  val->add_option("-o,--output", vopt.output, "Report folder (default: validation/report in the source tree)");
  val->add_option("--root", vopt.root, "Validation folder with cases/ and data/ (default: the source tree's)");
  val->add_option("--threads", vopt.threads, "OpenMP threads (default: all cores)")->check(kThreads);
  bool no_plots = false;
  val->add_flag("--no-plots", no_plots, "Do not make the figures");
  val->add_flag("--strict", vopt.strict, "Exit with 1 when a threshold is missed (full runs)");
  val->add_option("--formulation", vopt.formulations,
                  "Run only these pressure formulations in the cases that compare several (hydrostatic, taylor_green, "
                  "cavity, dam_break_lobovsky; pressure_noise keeps WCSPH, its reference); the other cases run as usual. "
                  "dbc: dam_break_lobovsky's WCSPH with DualSPHysics' walls (dynamic boundaries), read as DualSPHysics reads")
      ->check(CLI::IsMember({"wcsph", "riemann", "isph", "dbc"}));
  val->add_option("--level-budget", vopt.level_budget_minutes,
                  "Minutes one resolution level of a formulation beside the case file's may be expected to take "
                  "(dam_break_lobovsky; default 30): a finer level estimated above it is left out, which the report says")
      ->check(kPositive);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; a bad command line exits 2, as a bad case file does (CLI11's
    // own codes, 105 and up, would tell a script nothing it can rely on).
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (*run) {
      opt.terminal = ::isatty(STDOUT_FILENO) != 0;
      if (quiet || !seiche::parallel::Comm::world().root()) opt.log = nullptr;
      opt.max_memory_bytes = memory_bytes(max_memory_gb);
      opt.device = run_device == "gpu" ? seiche::DeviceKind::Gpu : seiche::DeviceKind::Cpu;
      return run_command(case_file, opt);
    }
    if (seiche::parallel::Comm::world().distributed() && (*bench || *val || *doc))
      throw seiche::InputError({"", *bench ? "bench" : *val ? "validate" : "doc", 0, 0},
                               "runs as one process: only `run` and `check` take several MPI ranks; start it without mpirun");
    if (*bench) {
      for (const auto& s : bench_sizes) {
        double mult = 1;
        std::string num = s;
        if (!s.empty() && (s.back() == 'k' || s.back() == 'K')) mult = 1e3, num.pop_back();
        else if (!s.empty() && s.back() == 'M') mult = 1e6, num.pop_back();
        try {
          bench_opt.sizes.push_back(std::stod(num) * mult);
        } catch (const std::exception&) {
          throw seiche::InputError({"", "--size", 0, 0}, "expected a particle count such as 50000, 200k or 1M, got '" + s + "'");
        }
      }
      if (bench_opt.source_dir.empty()) bench_opt.source_dir = SEICHE_SOURCE_DIR;
      bench_opt.device = bench_device == "gpu" ? seiche::DeviceKind::Gpu : seiche::DeviceKind::Cpu;
      seiche::app::run_bench(bench_opt, stdout);
      return 0;
    }
    if (*check) {
      check_opt.max_memory_bytes = memory_bytes(max_memory_gb);
      return seiche::app::check_case(seiche::read_case_file(check_file), check_opt, stdout);
    }
    if (*val) {
      vopt.plots = !no_plots;
      vopt.command_line = "seiche";
      for (int i = 1; i < argc; ++i) vopt.command_line += std::string(" ") + argv[i];
      return seiche::app::validate(vopt);
    }
    if (*doc) {
      fmt::print("{}", seiche::case_reference_markdown());
      return 0;
    }
  } catch (const seiche::InputError& e) {
    fmt::print(stderr, "{}{}\n", rank_prefix(), e.what());
    return 2;
  } catch (const seiche::AgreedRunError& e) {
    g_agreed_error = true;
    std::fflush(stdout);
    if (seiche::parallel::Comm::world().root()) fmt::print(stderr, "\nerror: {}\n", e.what());
    return 3;
  } catch (const seiche::RunError& e) {
    std::fflush(stdout);
    fmt::print(stderr, "\n{}error: {}\n", rank_prefix(), e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    fmt::print(stderr, "\n{}error: {}\n", rank_prefix(), e.what());
    return 1;
  }
  return 0;
}

}  // namespace
