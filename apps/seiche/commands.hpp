#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "seiche/core/timers.hpp"
#include "seiche/device/device_wcsph.hpp"
#include "seiche/io/case_spec.hpp"

namespace seiche::app {

// `seiche check`: particle counts, h, c0, initial dt, memory estimate, every resolved setting.
struct CheckOptions {
  bool build = false;           // build the particles however many the estimate says
  double max_memory_bytes = 0;  // refuse above this estimate; 0: the machine's memory
  bool verbose = false;         // the cells and every resolved setting too
  int threads = 0;              // for the calibration steps; 0: OpenMP's default
};
int check_case(const CaseSpec& spec, const CheckOptions& opt, std::FILE* out);

struct BenchOptions {
  int threads = 0;
  int dim = 0;                 // 0: both
  int steps = 0;               // 0: the default of each dimension
  int repeat = 1;              // runs per size; the median is reported
  std::vector<double> sizes;   // target particle counts; empty: the defaults
  std::string json;            // write the table as JSON here
  std::string source_dir;      // where cases/ is
  DeviceKind device = DeviceKind::Cpu;  // where the steps run (--device)
};

struct BenchRow {
  std::string name;
  int dim = 0;
  std::size_t particles = 0, steps = 0;
  int threads = 0;
  double wall_s = 0, cpu_s = 0, particle_steps_per_s = 0, bytes_per_particle = 0, peak_mb = 0;
  double candidates_per_particle = 0, neighbors_per_particle = 0, evaluations_per_particle = 0, interactions_per_s = 0;
  int repeats = 1;
  double min_rate = 0, max_rate = 0;
  StageTimes times;
};

// `seiche bench`: prints the table (and writes JSON when asked).
std::vector<BenchRow> run_bench(const BenchOptions& o, std::FILE* out);

// `seiche validate`: the validation cases and their report.
struct ValidateOptions {
  std::vector<std::string> names;  // cases to run; empty: all
  bool quick = false;              // coarse resolutions only
  bool list = false;               // list the cases and exit
  bool plots = true;               // make the figures (validation/plot.py)
  bool strict = false;             // a missed threshold also fails (full runs)
  int threads = 0;
  std::string output;              // report folder (default: <root>/report)
  std::string root;                // validation folder with cases/ and data/ (default: the source tree's)
  std::string command_line;        // as typed, for the report
  std::vector<std::string> formulations;  // pressure formulations to run in the cases that compare them; empty: all
  double level_budget_minutes = 30;  // Context::level_budget_seconds, in minutes
};
int validate(const ValidateOptions& opt);

}  // namespace seiche::app
