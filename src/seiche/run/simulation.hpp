#pragma once
// The run loop: sort particles by cell -> integrate one step (which evaluates the scheme) ->
// shifting (optional) -> periodic wrap and removal of escaped particles -> state check ->
// observers (frames, probes, checkpoints, progress). Each arrow is a call with plain data.
// The scheme is WCSPH (classic or Riemann pair terms) under a rate integrator, or ISPH with
// its own projection step: one of a std::variant, chosen by sph.scheme.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "seiche/core/timers.hpp"
#include "seiche/device/device_wcsph.hpp"
#include "seiche/io/case_spec.hpp"
#include "seiche/io/checkpoint.hpp"
#include "seiche/io/csv_series.hpp"
#include "seiche/neighbors/cell_list.hpp"
#include "seiche/parallel/domain.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/run/run_lock.hpp"
#include "seiche/schemes/isph.hpp"
#include "seiche/schemes/shifting.hpp"
#include "seiche/schemes/wcsph.hpp"

namespace seiche {

struct RunOptions {
  std::string output_dir;      // overrides output.directory when not empty
  int threads = 0;             // 0: OpenMP's default
  bool restart = false;        // continue from the checkpoint in the output directory
  std::FILE* log = stdout;     // nullptr: silent
  bool terminal = false;       // progress rewritten in place
  double end_time = 0;         // overrides case.end_time when > 0
  bool write_outputs = true;   // frames, probes and checkpoints (off for benchmarks)
  double max_memory_bytes = 0; // refuse a case estimated above this; 0: the machine's memory
  DeviceKind device = DeviceKind::Cpu;
};

struct RunSummary {
  double wall_seconds = 0;
  double sim_time = 0;
  std::uint64_t steps = 0;
  std::uint64_t particle_steps = 0;
  std::size_t particles = 0, fluid_particles = 0;
  std::uint64_t removed = 0;
  std::string output_dir;
  std::string decomposition;  // a distributed run's ranks and cuts (empty for one process)
};

template <int D>
using Scheme = std::variant<Wcsph<D>, Isph<D>>;

template <int D>
class Simulation {
 public:
  Simulation(const CaseSpec& spec, const RunOptions& opt);
  ~Simulation();

  // Runs to the end time (or a stop request) and returns what was done.
  RunSummary run();

  // Advances one step, with the sort before it and the checks after it; no observers.
  double step();
  // The observers a run calls after each step (frames, probes, checkpoints when due).
  void observe_now() { observe(Final::No); }

  // The particles (of a device run: copied back from the device first; a change made through
  // this reference is taken to the device before the next step).
  ParticleSet<D>& particles() {
    sync_from_device();
    device_live_ = false;
    return ps_;
  }
  // How many particles the run holds now (without copying a device's state back).
  std::size_t particle_count() const { return device_ ? device_->size() : ps_.size(); }
  // The device engine's memory space ("cuda", "host"), or nullptr on the CPU engine.
  const char* device_space() const { return device_ ? device_->space() : nullptr; }
  const CellList<D>& cells() const { return cells_; }
  // WCSPH and Riemann SPH; std::bad_variant_access for ISPH (see isph()).
  const Wcsph<D>& scheme() const { return std::get<Wcsph<D>>(scheme_); }  // WCSPH and Riemann SPH runs only
  const Wcsph<D>* wcsph() const { return std::get_if<Wcsph<D>>(&scheme_); }
  const Isph<D>* isph() const { return std::get_if<Isph<D>>(&scheme_); }
  double support() const;
  const RunState& state() const { return rs_; }
  const FloatingBodies<D>& bodies() const { return bodies_; }
  const StageTimes& stage_times() const { return times_; }
  const std::string& output_dir() const { return dir_; }

  // The time step the scheme would take now (for `seiche check`; over every rank of a distributed run).
  double initial_time_step();
  // Of a distributed run: whether particle i of this rank's set is its own (not a halo copy), and
  // the decomposition over the ranks (collective; none for one process).
  bool owned(std::size_t i) const { return !domain_ || domain_->owned(i); }
  std::optional<parallel::DecompositionStats> decomposition() const {
    if (!domain_) return std::nullopt;
    return domain_->stats();
  }

  // Call after changing the particles' initial state by hand (an analytic velocity field, say)
  // and before run(): re-evaluates pressures, wall states and rates at the present time.
  void initial_state_changed();

 private:
  void sort_particles();
  void setup_device();        // RunOptions::device: the refusals, and the engine
  double device_step();       // step() of a device run
  void sync_from_device();    // the device's state into ps_ when it is newer
  std::uint64_t remove_escaped();  // returns how many left the domain (one rank: added to the run's count)
  void setup_open_boundaries();
  void setup_bodies();  // the zones' buffers at the start, and the checks of their place
  void pass_open_boundaries(double dt);  // after a step: what crossed them
  double fluid_mass() const;
  void check_state(double dt) const;
  std::string unstable_reason(double dt) const;  // empty while the state is sane
  // A distributed run (parallel/domain.hpp): what it cannot do yet is refused; its step; the
  // whole particle set on the root for an output `f` (every rank calls it).
  void refuse_distributed() const;
  double distributed_step();
  template <class F>
  void on_whole_set(F&& f, const std::vector<std::uint8_t>* pick = nullptr);
  template <class F>
  void on_probe_set(F&& f);  // as on_whole_set, with only the particles the probes read
  void check_time_step() const;  // InputError when the initial step cannot run
  enum class Final { No, End, Stopped };  // an ordinary step, the run's end, a stop on request
  void observe(Final final);
  void write_frame();
  void write_frame_pieces();  // output.frame_pieces on several ranks (collective)
  // The global series' values (energies, mass, momentum, counts; over every rank, summed exactly
  // so that the order of the particles does not enter), and the probes' row with them.
  std::vector<double> global_series();
  void sample_probes(const std::vector<double>& global);
  Vec<D> gauge_up() const;  // the level gauges' direction (against gravity)
  void write_checkpoint_now();
  void write_derived_series();
  void warn_overtopping();
  void claim_output_dir();
  void open_outputs();
  std::string checkpoint_note() const;
  void log_solve(double dt);
  void set_absorbing_paddles();

  CaseSpec spec_;
  RunOptions opt_;
  ParticleSet<D> ps_;
  CellList<D> cells_;
  Scheme<D> scheme_;
  ShiftingSettings shifting_;
  OpenBoundaries<D> open_;
  FloatingBodies<D> bodies_;
  RunState rs_;
  Vec<D, double> lo_{}, hi_{};
  double end_time_ = 0;
  std::string dir_;
  std::vector<std::uint32_t> perm_;
  typename ParticleSet<D>::PermuteScratch scratch_;
  std::vector<std::string_view> derived_fields_;  // recomputed before use: not carried through the sort
  std::unique_ptr<CsvSeries> pressure_csv_, level_csv_, global_csv_;
  std::unique_ptr<CsvSeries> solver_csv_;  // ISPH: one row per pressure solve
  std::unique_ptr<CsvSeries> bodies_csv_;  // floating bodies: probes/bodies.csv
  std::unique_ptr<CsvSeries> forces_csv_;  // probes.forces: probes/forces.csv
  StageTimes times_;
  std::vector<std::vector<Vec<D, double>>> sensor_points_;
  std::vector<char> overtop_warned_;  // per block: water beyond its open face was reported  // each pressure probe's points (a sensor's face)
  std::vector<double> paddle_v_;  // absorbing paddles: each block's correction velocity over the present step
  std::unique_ptr<RunLock> lock_;  // the output directory, for this run alone
  // A run over several MPI ranks: this rank's part and halo; the root writes every output, of the
  // whole set gathered from the ranks (sorted into out_cells_).
  std::unique_ptr<parallel::Domain<D>> domain_;
  std::unique_ptr<IsphRanks<D>> isph_ranks_;  // ISPH's solve over the ranks (parallel/isph_ranks.hpp)
  bool writer_ = true;
  CellList<D> out_cells_;
  // A device run: the engine; whether it holds ps_ as it is (else it is uploaded before the next
  // step) and whether its state is newer than ps_ (downloaded before an output reads ps_).
  std::unique_ptr<device::DeviceWcsph<D>> device_;
  bool device_live_ = false, device_newer_ = false;
  double device_dt_ = 0;  // the last step's
  std::vector<std::uint32_t> out_perm_;
};

// Builds and runs the case in its dimension.
RunSummary run_case(const CaseSpec& spec, const RunOptions& opt);

// Asks a running simulation to stop after the present step (and write a checkpoint);
// installed for SIGINT and SIGTERM by the command-line tool.
void request_stop();

}  // namespace seiche
