#include "seiche/run/simulation.hpp"

#include "seiche/boundaries/absorbing_paddle.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "seiche/geometry/build_particles.hpp"
#include "seiche/geometry/lattice_fill.hpp"
#include "seiche/geometry/particle_estimate.hpp"
#include "seiche/geometry/surface_probe.hpp"
#include "seiche/io/atomic_file.hpp"
#include "seiche/io/csv_table.hpp"
#include "seiche/io/lowpass.hpp"
#include "seiche/core/exact_sum.hpp"
#include "seiche/io/probes.hpp"
#include "seiche/parallel/distributed_step.hpp"
#include "seiche/parallel/isph_ranks.hpp"
#include "seiche/parallel/exact_reduce.hpp"
#include "seiche/io/vtu_writer.hpp"
#include "seiche/run/progress.hpp"
#include "seiche/run/threads.hpp"

namespace seiche {

namespace fs = std::filesystem;

namespace {

// What else a user may try when the ISPH pressure solve fails: the settings not in use (with
// isph.retry, the incomplete LU and GMRES were tried already with their defaults).
std::string pressure_solve_hint(const CaseSpec& c) {
  std::string h = "a larger isph.max_iterations or isph.tolerance";
  const PressureSolverSettings& s = c.pressure_solver;
  const std::string ilut = fmt::format("a smaller isph.ilut_drop_tolerance (now {:g}) or a larger isph.ilut_fill_factor (now {})",
                                       s.ilut_drop_tolerance, s.ilut_fill_factor);
  if (s.preconditioner == PreconditionerKind::IncompleteLU) h += ", " + ilut;
  else if (s.retry) h += ", isph.preconditioner = \"ilut\" with " + ilut;
  else h += ", isph.preconditioner = \"ilut\"";
  if (s.solver == LinearSolverKind::GMRES)
    h += fmt::format(", a longer isph.gmres_restart (now {}) or isph.solver = \"bicgstab\"", s.gmres_restart);
  else if (s.retry) h += fmt::format(", isph.solver = \"gmres\" with a longer isph.gmres_restart (now {})", s.gmres_restart);
  else h += ", isph.solver = \"gmres\"";
  if (c.ppe_laplacian == PpeLaplacian::Consistent) h += ", isph.laplacian = \"morris\"";
  return h;
}

std::atomic<bool> g_stop{false};

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <int D>
std::vector<Motion<D>> motions_of(const CaseSpec& c) {
  std::vector<Motion<D>> m;
  for (const auto& g : c.geometry) m.push_back(Motion<D>{g.motion});
  return m;
}

template <int D>
Scheme<D> make_scheme(const CaseSpec& c) {
  if (c.scheme == SchemeKind::Isph) return Scheme<D>(std::in_place_type<Isph<D>>, c.isph_settings<D>(), motions_of<D>(c));
  return Scheme<D>(std::in_place_type<Wcsph<D>>, c.wcsph_settings<D>(), motions_of<D>(c));
}

template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

const char* kind_name(std::uint8_t k) {
  switch (static_cast<Kind>(k)) {
    case Kind::Fluid: return "fluid";
    case Kind::Wall: return "wall";
    case Kind::Body: return "body";
    case Kind::Buffer: return "buffer";
  }
  return "unknown";
}

// The resolved settings a checkpoint must share with the case that restarts it: the physics,
// geometry, formulation and probes. A user may change the others between a run and its restart:
// when to stop and what to write (end time, output, the probes' sampling interval), and what the
// run's error messages advise after a failure (the time step's bounds, ISPH's linear solver).
bool may_change_on_restart(const std::string& k) {
  static const char* const keys[] = {"case.end_time", "case.description", "probes.interval", "time.cfl", "time.dt_max",
                                     "isph.solver", "isph.preconditioner", "isph.tolerance", "isph.max_iterations",
                                     "isph.retry", "isph.gmres_restart", "isph.ilut_drop_tolerance", "isph.ilut_fill_factor"};
  for (const char* key : keys)
    if (k == key) return true;
  return k.rfind("output.", 0) == 0;
}

std::vector<std::string> restart_settings(const CaseSpec& c) {
  std::vector<std::string> out;
  for (const auto& r : c.settings)
    if (!may_change_on_restart(r.key)) out.push_back(r.key + " = " + r.value);
  return out;
}

// The first output time after t of a series every `interval` from 0: k * interval with k counted,
// not a sum stepped in a loop (which never ends when the interval is below t's round-off).
double next_output_time(double t, double interval, double eps) {
  const double k = std::floor((t + eps) / interval) + 1;
  double next = k * interval;
  if (next <= t + eps) next = (k + 1) * interval;  // round-off of the product
  return next;
}

template <int D>
ParticleSet<D> build_within_memory(const CaseSpec& spec, const RunOptions& opt) {
  check_memory_estimate(spec, opt.max_memory_bytes);
  return build_particles<D>(spec);
}

template <int D>
std::string vec_text(const Vec<D>& v) {
  std::string s = "(";
  for (int d = 0; d < D; ++d) s += fmt::format("{}{:.6g}", d ? ", " : "", v[d]);
  return s + ")";
}

}  // namespace

void request_stop() { g_stop = true; }

template <int D>
Simulation<D>::Simulation(const CaseSpec& spec, const RunOptions& opt)
    : spec_(spec), opt_(opt), ps_(build_within_memory<D>(spec, opt)),
      scheme_(make_scheme<D>(spec)), shifting_(spec.shifting_settings()) {
  const char* threads = configure_threads(opt_.threads);
  if (opt_.log && opt_.write_outputs) fmt::print(opt_.log, "{}\n", threads);
  end_time_ = opt_.end_time > 0 ? opt_.end_time : spec_.end_time;
  dir_ = opt_.output_dir.empty() ? spec_.output_dir : opt_.output_dir;

  setup_open_boundaries();
  setup_bodies();
  domain_bounds<D>(spec_, ps_, lo_, hi_);
  // A block that reaches past a given domain would lose its particles there at the first step
  // (walls thinner than the kernel support, without a word): an input error instead.
  if (spec_.domain_given)
    for (std::size_t i = 0; i < ps_.size(); ++i)
      for (int d = 0; d < D; ++d) {
        const double x = ps_.pos[i][d];
        if (x >= lo_[d] && x < hi_[d]) continue;
        const bool low = x < lo_[d];
        std::size_t count = 0;
        for (std::size_t j = 0; j < ps_.size(); ++j)
          count += !(ps_.pos[j][d] >= lo_[d] && ps_.pos[j][d] < hi_[d]);
        throw InputError(spec_.place_of(low ? "domain.min" : "domain.max"),
                         fmt::format("{} particle(s) lie outside the domain along {}, e.g. one of {} at {} = {:.6g} m, {} "
                                     "domain.{}[{}] = {:.6g} m: widen the domain (walls need ceil(support/dp) layers) "
                                     "or leave out domain.min and domain.max to fit the particles",
                                     count, "xyz"[d], spec_.geometry[ps_.group[i]].key, "xyz"[d], x,
                                     low ? "below" : "at or above", low ? "min" : "max", d, low ? lo_[d] : hi_[d]));
      }
  // A probe outside the domain would sample nothing and write NaN for the whole run.
  auto check_probes = [&](const std::vector<ProbeSpec>& probes, const char* table) {
    for (std::size_t k = 0; k < probes.size(); ++k)
      for (int d = 0; d < D; ++d) {
        const double x = probes[k].position[d];
        if (x >= lo_[d] && x <= hi_[d]) continue;
        throw InputError(spec_.place_of(fmt::format("probes.{}[{}].position", table, k)),
                         fmt::format("probe \"{}\" lies outside the domain: {} = {:.6g} m, the domain spans [{:.6g}, {:.6g}] m "
                                     "along {} (domain.min/max, or the particles' extent and domain.margin)",
                                     probes[k].name, "xyz"[d], x, lo_[d], hi_[d], "xyz"[d]));
      }
  };
  check_probes(spec_.pressure_probes, "pressure");
  check_probes(spec_.level_probes, "level");
  // A pressure probe inside a wall reads the wall particles' extrapolated state, not the water's:
  // a flush sensor sits on the wall's surface (its particles' centres lie dp/2 inside it).
  sensor_points_.clear();
  for (std::size_t k = 0; k < spec_.pressure_probes.size(); ++k) {
    const ProbeSpec& probe = spec_.pressure_probes[k];
    Vec<D, double> x, normal;
    for (int d = 0; d < D; ++d) {
      x[d] = probe.position[d];
      normal[d] = probe.normal[d];
    }
    sensor_points_.push_back(sensor_points<D>(x, normal, probe.diameter, 0.25 * spec_.dp));
    if (!probe.on.empty()) continue;  // on the surface it was attached to
    const PointInGeometry at = locate_in_geometry<D>(spec_.geometry, spec_.dp, x);
    if (at.block < 0 || spec_.geometry[static_cast<std::size_t>(at.block)].kind != BlockKind::Wall ||
        at.depth <= 0.5 * spec_.dp + 1e-9 * spec_.dp)
      continue;
    throw InputError(spec_.place_of(fmt::format("probes.pressure[{}].position", k)),
                     fmt::format("probe \"{}\" lies {:.4g} m inside the wall of {}: a sensor on a wall reads at its "
                                 "surface; move the probe onto the wall's face (within dp/2 = {:.4g} m of it) or into the "
                                 "fluid",
                                 spec_.pressure_probes[k].name, at.depth,
                                 spec_.geometry[static_cast<std::size_t>(at.block)].key, 0.5 * spec_.dp));
  }
  bool periodic[D];
  for (int d = 0; d < D; ++d) periodic[d] = spec_.periodic[d];
  try {
    cells_.setup(lo_, hi_, support(), periodic, 2);  // half-support cells
  } catch (const std::invalid_argument& e) {
    throw InputError(spec_.place_of("domain.periodic"), e.what());
  }
  std::visit([&](auto& s) {
    s.prepare(ps_);
    s.set_timers(&times_);
  }, scheme_);
  // Fields every evaluation or step writes before reading: sorting them would be wasted work.
  derived_fields_ = {"vel_wall", "grad_rho"};
  if (spec_.integrator != IntegratorKind::Leapfrog) derived_fields_.insert(derived_fields_.end(), {"acc", "drho"});
  if (spec_.integrator != IntegratorKind::Verlet)
    derived_fields_.insert(derived_fields_.end(), {"pos_old", "vel_old", "rho_old"});
  if (!isph()) prepare_integrator(spec_.integrator, ps_, spec_.compensated_sums);
  if (shifting_.model != ShiftingModel::None) ps_.enable(ps_.free_surface, true);
  rs_.integrator.cfl = spec_.cfl;
  rs_.integrator.dt_max = spec_.dt_max;
  rs_.integrator.verlet_euler_every = spec_.verlet_euler_every;
  rs_.settings = restart_settings(spec_);
  writer_ = parallel::Comm::world().root();  // of a distributed run, the root alone writes
  if (opt_.write_outputs && writer_) claim_output_dir();

  if (opt_.restart) {
    RunState saved;
    try {
      read_checkpoint<D>(dir_ + "/checkpoint.bin", saved, ps_);
    } catch (const std::runtime_error& e) {
      throw InputError({"", "--restart", 0, 0}, e.what());
    }
    // A checkpoint of another case, or of this case with other physics, geometry or probes,
    // would run one case's particles under another's settings: refused, saying what differs.
    const std::vector<std::string> diff = settings_differences(saved.settings, rs_.settings);
    if (!diff.empty()) {
      std::string list;
      for (std::size_t k = 0; k < diff.size() && k < 12; ++k) list += "\n  " + diff[k];
      if (diff.size() > 12) list += fmt::format("\n  ... and {} more", diff.size() - 12);
      throw InputError({"", "--restart", 0, 0},
                       fmt::format("{}/checkpoint.bin was written for other settings than {}'s ({} differ):{}\nrestart "
                                   "with the case it was written for, or run this case without --restart",
                                   dir_, spec_.file, diff.size(), list));
    }
    for (std::size_t i = 0; i < ps_.size(); ++i)
      if (ps_.group[i] >= spec_.geometry.size())
        throw InputError({"", "--restart", 0, 0},
                         fmt::format("{}/checkpoint.bin is damaged: particle {} names geometry block {}, and the case has {}",
                                     dir_, i, ps_.group[i], spec_.geometry.size()));
    const std::size_t materials = spec_.extra_materials.size() + 1;
    for (std::size_t i = 0; i < ps_.size(); ++i)
      if (ps_.material[i] >= materials)
        throw InputError({"", "--restart", 0, 0},
                         fmt::format("{}/checkpoint.bin is damaged: particle {} has material {}, and the case has {}",
                                     dir_, i, int(ps_.material[i]), materials));
    if (!bodies_.empty()) {
      try {
        bodies_.set_state(saved.bodies);
      } catch (const std::runtime_error& e) {
        throw InputError({"", "--restart", 0, 0}, fmt::format("{}/checkpoint.bin: {}", dir_, e.what()));
      }
    }
    if (saved.paddles.size() != spec_.geometry.size())
      throw InputError({"", "--restart", 0, 0},
                       fmt::format("{}/checkpoint.bin is damaged: {} paddle corrections for {} geometry blocks", dir_,
                                   saved.paddles.size(), spec_.geometry.size()));
    saved.integrator.cfl = rs_.integrator.cfl;  // settings come from the case file
    saved.integrator.dt_max = rs_.integrator.dt_max;
    saved.integrator.verlet_euler_every = rs_.integrator.verlet_euler_every;
    rs_ = saved;
    if (opt_.log)
      fmt::print(opt_.log, "Restarted from {}/checkpoint.bin at t = {:.6g} s (step {})\n", dir_, rs_.time,
                 rs_.integrator.step);
  } else {
    rs_.next_frame = 0;
    rs_.next_probe = 0;
    rs_.next_checkpoint = spec_.checkpoint_interval;
    rs_.paddles.assign(spec_.geometry.size(), 0.0);
    std::visit([&](const auto& s) { s.move_walls(ps_, 0.0, 0.0); }, scheme_);  // wall velocities at t = 0
    remove_escaped();
    rs_.initial_mass = fluid_mass();
  }
  if (parallel::Comm::world().distributed()) {
    // Every rank built (or read) the whole set; each keeps its part and a halo two supports wide
    // (plus a particle spacing for the motion of a step), three with a turbulence model (the
    // walls' stress is the average of the fluid's, whose stress reads its velocity gradient).
    refuse_distributed();
    // ISPH's Marrone criterion flags a particle from its neighbours' indicators: its pressure
    // rows then read three passes deep too.
    const bool marrone = isph() && spec_.free_surface_criterion == FreeSurfaceCriterion::Marrone;
    const double supports = spec_.turbulence.model == TurbulenceModel::None && !marrone ? 2 : 3;
    domain_ = std::make_unique<parallel::Domain<D>>(parallel::Comm::world(), supports * support() + spec_.dp, lo_, hi_,
                                                    periodic);
    out_cells_ = cells_;
    if (Wcsph<D>* w = std::get_if<Wcsph<D>>(&scheme_)) {  // the loads on wall blocks: each rank's own particles, summed
      w->set_distribution(&domain_->halo_flags(), [this](std::vector<ExactSum>& v) { parallel::reduce_exact(domain_->comm(), v); });
      w->set_turbulence_walls(ps_);  // every wall, however far from a rank's part (the mixing length)
    }
    if (Isph<D>* i = std::get_if<Isph<D>>(&scheme_)) {
      isph_ranks_ = parallel::make_isph_ranks(*domain_);
      i->set_ranks(isph_ranks_.get());
    }
    domain_->distribute(ps_);
    domain_->rebuild(ps_, cells_, perm_, scratch_, derived_fields_);
  } else {
    sort_particles();
  }
  if (!opt_.restart) {
    // Pressures and wall states of the initial condition, for the first frame and probes; the
    // leapfrog integrator takes its first step from these rates.
    rs_.integrator.limits = std::visit([&](const auto& s) { return s.evaluate(cells_, ps_, rs_.time); }, scheme_);
    if (domain_) rs_.integrator.limits = domain_->reduce(rs_.integrator.limits, ps_);
    rs_.integrator.rates_valid = true;
    check_time_step();
  }
  setup_device();
  if (opt_.write_outputs && writer_) open_outputs();
}

template <int D>
Simulation<D>::~Simulation() = default;

template <int D>
void Simulation<D>::setup_device() {
  if (opt_.device == DeviceKind::Cpu) return;
  const char* flag = "--device";
  if (domain_)
    throw InputError({"", flag, 0, 0}, "a run on several MPI ranks runs on the CPU engine only: run it without --device, or on one rank");
  const Wcsph<D>* w = wcsph();
  const device::Refusal r = device::device_refusal(spec_, w && w->any_moving_wall(), !bodies_.empty(), !open_.empty());
  if (!r.key.empty())
    throw InputError(spec_.place_of(r.key), fmt::format("this case does not run on the device engine ({} = {}): {}; run it "
                                                        "without --device", flag, opt_.device == DeviceKind::Gpu ? "gpu" : "host-engine",
                                                        r.reason));
  try {
    device_ = std::make_unique<device::DeviceWcsph<D>>(opt_.device == DeviceKind::Gpu ? device::Backend::Cuda : device::Backend::Host,
                                                       *w, lo_, hi_);
  } catch (const std::runtime_error& e) {
    throw InputError({"", flag, 0, 0}, fmt::format("--device gpu: {}; run without --device to use the CPU engine", e.what()));
  }
  if (opt_.log && opt_.write_outputs)
    fmt::print(opt_.log, "Device engine: {} ({})\n", device_->space(),
               opt_.device == DeviceKind::Gpu ? device::cuda_summary() : "the device passes on the host's threads");
}

template <int D>
double Simulation<D>::device_step() {
  const auto t0 = Clock::now();
  if (!device_live_) {
    device_->upload(ps_);
    device_live_ = true;
  }
  const std::uint64_t removed0 = device_->removed();
  const double dt = device_->step(spec_.integrator, rs_.integrator, rs_.time);
  rs_.time += dt;
  rs_.removed += device_->removed() - removed0;
  device_newer_ = true;
  device_dt_ = dt;
  times_.integration += seconds_since(t0);
  return dt;
}

template <int D>
void Simulation<D>::sync_from_device() {
  if (!device_ || !device_newer_) return;
  const auto t0 = Clock::now();
  device_->download(ps_);
  device_newer_ = false;
  // The host's cell list for the observers (probes read it), in its own order: the engine
  // takes the set again before the next step.
  sort_particles();
  device_live_ = false;
  check_state(device_dt_);  // a device run's state is looked at when it comes back
  times_.output += seconds_since(t0);
}

template <int D>
double Simulation<D>::support() const {
  return std::visit([](const auto& s) { return double(s.settings().support()); }, scheme_);
}

template <int D>
void Simulation<D>::claim_output_dir() {
  std::error_code ec;
  fs::create_directories(dir_ + "/frames", ec);
  if (!ec) fs::create_directories(dir_ + "/probes", ec);
  const SourcePlace place = opt_.output_dir.empty() ? spec_.place_of("output.directory")
                                                    : SourcePlace{"", "-o/--output", 0, 0};
  if (ec) throw InputError(place, fmt::format("cannot create the output directory '{}': {}", dir_, ec.message()));
  {
    const std::string probe = dir_ + "/.write-test";
    std::ofstream t(probe);
    if (!t) throw InputError(place, fmt::format("cannot write to the output directory '{}'", dir_));
    t.close();
    fs::remove(probe, ec);
  }
  lock_ = std::make_unique<RunLock>(dir_);
}

template <int D>
void Simulation<D>::open_outputs() {
  std::error_code ec;
  if (!opt_.restart) {
    // A fresh run replaces what an earlier one left: its frames (which the new series would
    // list beside stale ones) and its checkpoint (which a later --restart would take).
    std::size_t stale = 0;
    for (const auto& e : fs::directory_iterator(dir_ + "/frames", ec))
      if (e.path().extension() == ".vtu" && fs::remove(e.path(), ec)) ++stale;
    fs::remove(dir_ + "/checkpoint.bin", ec);
    if (stale > 0 && opt_.log)
      fmt::print(opt_.log, "Removed {} frame(s) of an earlier run from {}/frames\n", stale, dir_);
  }
  std::vector<std::string> pnames, lnames;
  for (const auto& p : spec_.pressure_probes) pnames.push_back(p.name);
  for (const auto& p : spec_.level_probes) lnames.push_back(p.name);
  for (const auto& p : spec_.level_probes) lnames.push_back(p.name + "_wet");
  std::vector<std::string> gnames = {"kinetic_energy", "potential_energy", "mass"};
  for (int d = 0; d < D; ++d) gnames.push_back(std::string("momentum_") + "xyz"[d]);
  gnames.push_back("fluid_particles");
  gnames.push_back("removed");
  if (!open_.empty())  // the balance: mass - initial mass - (inflow - outflow), kg (kg/m in 2-D)
    for (const char* c : {"inflow_mass", "outflow_mass", "mass_imbalance", "buffer_particles"}) gnames.push_back(c);
  const std::vector<MaterialSpec> mats = spec_.materials();
  if (mats.size() > 1)  // each material's fluid mass and volume (sum of m/rho), by name
    for (const MaterialSpec& m : mats) {
      gnames.push_back("mass_" + m.name);
      gnames.push_back("volume_" + m.name);
    }

  pressure_csv_ = std::make_unique<CsvSeries>();
  level_csv_ = std::make_unique<CsvSeries>();
  global_csv_ = std::make_unique<CsvSeries>();
  const std::string pp = dir_ + "/probes/pressure.csv", lp = dir_ + "/probes/level.csv", gp = dir_ + "/probes/global.csv";
  const std::string sp = dir_ + "/probes/solver.csv";
  if (isph()) solver_csv_ = std::make_unique<CsvSeries>();
  if (!bodies_.empty()) bodies_csv_ = std::make_unique<CsvSeries>();
  const std::string bp = dir_ + "/probes/bodies.csv", fp = dir_ + "/probes/forces.csv";
  if (spec_.probe_forces) forces_csv_ = std::make_unique<CsvSeries>();
  const std::size_t nseries = 3 + (solver_csv_ ? 1 : 0) + (bodies_csv_ ? 1 : 0) + (forces_csv_ ? 1 : 0);
  const std::size_t bodies_at = 3 + (solver_csv_ ? 1 : 0), forces_at = bodies_at + (bodies_csv_ ? 1 : 0);
  if (opt_.restart) {
    if (rs_.csv_lengths.size() != nseries)
      throw InputError({"", "--restart", 0, 0}, fmt::format("{}/checkpoint.bin holds {} probe series, and this case writes {}",
                                                            dir_, rs_.csv_lengths.size(), nseries));
    try {
      pressure_csv_->resume(pp, rs_.csv_lengths[0], rs_.csv_digests[0]);
      level_csv_->resume(lp, rs_.csv_lengths[1], rs_.csv_digests[1]);
      global_csv_->resume(gp, rs_.csv_lengths[2], rs_.csv_digests[2]);
      if (solver_csv_) solver_csv_->resume(sp, rs_.csv_lengths[3], rs_.csv_digests[3]);
      if (bodies_csv_) bodies_csv_->resume(bp, rs_.csv_lengths[bodies_at], rs_.csv_digests[bodies_at]);
      if (forces_csv_) forces_csv_->resume(fp, rs_.csv_lengths[forces_at], rs_.csv_digests[forces_at]);
    } catch (const std::runtime_error& e) {
      throw InputError({"", "--restart", 0, 0}, e.what());
    }
  } else {
    pressure_csv_->create(pp, pnames);
    level_csv_->create(lp, lnames);
    global_csv_->create(gp, gnames);
    if (bodies_csv_) bodies_csv_->create(bp, bodies_.columns());
    if (forces_csv_) {  // per wall block: force, moment about its reference point, the point
      std::vector<std::string> cols;
      const char* xyz[] = {"x", "y", "z"};
      for (std::size_t g = 0; g < spec_.geometry.size(); ++g) {
        if (spec_.geometry[g].kind != BlockKind::Wall) continue;
        for (int d = 0; d < D; ++d) cols.push_back(fmt::format("g{}_f{}", g, xyz[d]));
        if (D == 2) cols.push_back(fmt::format("g{}_mz", g));
        else
          for (int d = 0; d < 3; ++d) cols.push_back(fmt::format("g{}_m{}", g, xyz[d]));
        for (int d = 0; d < D; ++d) cols.push_back(fmt::format("g{}_{}", g, xyz[d]));
      }
      forces_csv_->create(fp, cols);
    }
    if (solver_csv_)
      solver_csv_->create(sp, {"step", "dt", "iterations", "residual", "tolerance", "unknowns", "free_surface", "pinned", "retries"});
  }
  // The case as run, beside its results.
  std::ofstream(dir_ + "/case.toml") << spec_.source_text;
}

template <int D>
void Simulation<D>::sort_particles() {
  const auto t0 = Clock::now();
  cells_.bin(ps_.pos, perm_, &ps_.id);  // within a cell by identity: sums independent of the history of the order
  ps_.permute(perm_, scratch_, derived_fields_);
  times_.neighbor += seconds_since(t0);
}

template <int D>
std::uint64_t Simulation<D>::remove_escaped() {
  const std::size_t n = ps_.size();
  // Periodic wrap first, then removal of what left the domain on the other axes.
  std::size_t out = 0;
#pragma omp parallel for schedule(static) reduction(+ : out) if (n >= parallel_min_particles)
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D>& x = ps_.pos[i];
    for (int d = 0; d < D; ++d) {
      if (cells_.periodic(d)) {
        const real L = static_cast<real>(cells_.period(d)), l0 = static_cast<real>(lo_[d]);
        if (x[d] < l0) x[d] += L;
        else if (x[d] >= l0 + L) x[d] -= L;
      } else if (!(x[d] >= lo_[d] && x[d] < hi_[d])) {
        ++out;
      }
    }
  }
  if (out == 0) return 0;
  std::vector<std::uint8_t> keep(n, 1);
  std::uint64_t removed = 0;
  std::size_t first = n;  // the first particle removed, whose place the log names
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d)
      if (!cells_.periodic(d) && !(ps_.pos[i][d] >= lo_[d] && ps_.pos[i][d] < hi_[d])) keep[i] = 0;
    if (!keep[i]) {
      ++removed;
      if (first == n) first = i;
    }
  }
  if (opt_.log && !opt_.terminal && first < n) {
    std::string where;
    for (int d = 0; d < D; ++d)
      where += fmt::format("{}{:.4g}", d ? ", " : "", double(ps_.pos[first][d]));
    fmt::print(opt_.log, "t = {:.6f} s: {} particle(s) left the domain and were removed ({} in all); the first at x = ({}), u = {:.3g} m/s\n",
               rs_.time, removed, rs_.removed + removed, where, double(norm(ps_.vel[first])));
  }
  ps_.compact(keep);
  if (!domain_) rs_.removed += removed;
  return removed;
}

template <int D>
void Simulation<D>::setup_open_boundaries() {
  rs_.next_id = ps_.size();  // the builder numbers particles 0, 1, ...
  if (spec_.open_boundaries.empty()) return;
  Wcsph<D>* w = std::get_if<Wcsph<D>>(&scheme_);
  if (!w) throw InputError(spec_.place_of("open_boundary"), "open boundaries need sph.scheme = \"wcsph\" or \"riemann\"");
  const WcsphSettings<D>& s = w->settings();
  // Nothing of the geometry may lie in a buffer: its particles would sit on the buffer's.
  for (std::size_t z = 0; z < spec_.open_boundaries.size(); ++z) {
    const OpenBoundarySpec& o = spec_.open_boundaries[z];
    const double tol = 1e-9 * spec_.dp;
    for (std::size_t i = 0; i < ps_.size(); ++i) {
      bool inside = true;
      for (int d = 0; d < D; ++d) inside = inside && ps_.pos[i][d] > o.min[d] + tol && ps_.pos[i][d] < o.max[d] - tol;
      if (inside)
        throw InputError(spec_.place_of(fmt::format("open_boundary[{}].min", z)),
                         fmt::format("{} reaches into open_boundary[{}]'s buffer box (a {} particle at {}): the buffer is "
                                     "filled with its own particles; end the block at the boundary plane",
                                     spec_.geometry[ps_.group[i]].key, z, kind_name(ps_.kind[i]), vec_text<D>(ps_.pos[i])));
    }
  }
  // Buffer particles belong to the first fluid block (their group); the zone field says which buffer.
  std::uint16_t group = 0;
  for (std::size_t b = 0; b < spec_.geometry.size(); ++b)
    if (spec_.geometry[b].kind == BlockKind::Fluid) {
      group = static_cast<std::uint16_t>(b);
      break;
    }
  open_ = OpenBoundaries<D>(spec_.open_boundaries, spec_.dp, s.kernel, s.h, s.materials[0], s.gravity);
  std::uint32_t next = static_cast<std::uint32_t>(rs_.next_id);
  open_.fill(ps_, group, next);
  rs_.next_id = next;
  w->set_open_boundaries(&open_);
}

template <int D>
void Simulation<D>::setup_bodies() {
  if (Wcsph<D>* w = std::get_if<Wcsph<D>>(&scheme_); w && spec_.probe_forces) {  // every wall block's load
    std::vector<char> flags(spec_.geometry.size(), 0);
    for (std::size_t g = 0; g < spec_.geometry.size(); ++g) flags[g] = spec_.geometry[g].kind == BlockKind::Wall;
    w->set_reported_blocks(std::move(flags));
  }
  std::vector<std::uint16_t> groups;
  std::vector<BodySpec> specs;
  std::vector<std::array<double, 3>> cells;  // each body's cell of its block's lattice
  for (std::size_t b = 0; b < spec_.geometry.size(); ++b)
    if (spec_.geometry[b].body.floating) {
      groups.push_back(static_cast<std::uint16_t>(b));
      specs.push_back(spec_.geometry[b].body);
      const BlockLattice<D> L = block_lattice<D>(spec_.geometry[b], spec_.dp);
      std::array<double, 3> side = {0, 0, 0};
      for (int d = 0; d < D; ++d) side[static_cast<std::size_t>(d)] = L.spacing[d];
      cells.push_back(side);
    }
  if (groups.empty()) return;
  Wcsph<D>* w = std::get_if<Wcsph<D>>(&scheme_);
  if (!w) throw InputError(spec_.place_of("sph.scheme"), "floating bodies need sph.scheme = \"wcsph\"");
  try {
    bodies_.setup(groups, specs, cells, w->settings().gravity, ps_, spec_.springs);
  } catch (const std::invalid_argument& e) {
    throw InputError(spec_.place_of(fmt::format("geometry[{}].body", groups[0])), e.what());
  }
  if (spec_.contact.on) {  // the fixed wall blocks' shapes: neither moving nor floating
    std::vector<const GeometryBlock*> walls;
    for (const GeometryBlock& g : spec_.geometry)
      if (g.kind == BlockKind::Wall && !g.body.floating && g.motion.kind == MotionKind::None) walls.push_back(&g);
    try {
      bodies_.set_contact(spec_.contact, walls, spec_.dp, ps_);
    } catch (const std::invalid_argument& e) {
      throw InputError(spec_.place_of("contact.stiffness"), e.what());
    }
  }
  w->set_bodies(&bodies_);
}

template <int D>
void Simulation<D>::pass_open_boundaries(double dt) {
  if (open_.empty()) return;
  const auto t0 = Clock::now();
  std::uint32_t next = static_cast<std::uint32_t>(rs_.next_id);
  const OpenFlux f = open_.advance(ps_, dt, next);
  rs_.next_id = next;
  rs_.inflow_mass += f.inflow;
  rs_.outflow_mass += f.outflow;
  times_.boundary += seconds_since(t0);
}

template <int D>
double Simulation<D>::fluid_mass() const {
  double mass = 0;  // in a fixed order (independent of the thread count)
  for (std::size_t i = 0; i < ps_.size(); ++i)
    if (ps_.is_fluid(i)) mass += ps_.mass[i];
  return mass;
}

template <int D>
void Simulation<D>::check_state(double dt) const {
  std::string reason = unstable_reason(dt);
  if (domain_) reason = domain_->comm().first_message(reason);  // every rank stops, with the first rank's reason
  if (reason.empty()) return;
  throw AgreedRunError(fmt::format("the run became unstable at step {}, t = {:.6g} s: {}. {}; a smaller time.cfl or sph.dp may help.",
                             rs_.integrator.step, rs_.time, reason, checkpoint_note()));
}

template <int D>
std::string Simulation<D>::unstable_reason(double dt) const {
  std::vector<double> c0;  // each material's
  for (const auto& m : spec_.materials()) c0.push_back(m.c0);
  const std::size_t n = ps_.size();
  // The first bad particle (lowest index), found in parallel.
  std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n >= parallel_min_particles)
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = all_finite(ps_.pos[i]) && all_finite(ps_.vel[i]) && std::isfinite(ps_.rho[i]) && ps_.rho[i] > 0 &&
                    (!ps_.is_fluid(i) || norm(ps_.vel[i]) <= c0[ps_.material[i]]);
    if (!ok && (!domain_ || domain_->owned(i))) bad = std::min(bad, i);  // a halo copy is its owner's to judge
  }
  const char* what = "";
  if (bad < n) {
    if (!all_finite(ps_.pos[bad])) what = "a non-finite position";
    else if (!all_finite(ps_.vel[bad])) what = "a non-finite velocity";
    else if (!std::isfinite(ps_.rho[bad]) || !(ps_.rho[bad] > 0)) what = "a non-finite or non-positive density";
    else if (isph())  // no sound speed in ISPH's model: c0 is only the bound of a sane flow here
      what = "a speed above c0 (ten times fluid.max_speed unless fluid.sound_speed is given), far beyond the flow's "
             "speed scale: the run is blowing up";
    else what = "a speed above the sound speed c0 of its material (the weakly compressible model no longer holds)";
  }
  std::string reason;
  if (!(dt > 0) || !std::isfinite(dt)) reason = fmt::format("the time step is {} s", dt);
  if (bad < n) {
    reason = fmt::format("{} particle {} (id {}) has {}: x = {}, u = {}, rho = {:.6g}", kind_name(ps_.kind[bad]), bad,
                         ps_.id[bad], what, vec_text<D>(ps_.pos[bad]), vec_text<D>(ps_.vel[bad]), ps_.rho[bad]);
  }
  return reason;
}

template <int D>
std::string Simulation<D>::checkpoint_note() const {
  const std::string ckpt = dir_ + "/checkpoint.bin";
  return opt_.write_outputs && fs::exists(ckpt) ? fmt::format("The last good checkpoint, {}, is kept", ckpt)
                                                : std::string("No checkpoint was written yet");
}

template <int D>
void Simulation<D>::initial_state_changed() {
  std::visit([&](const auto& s) {
    s.move_walls(ps_, rs_.time, rs_.time);
    rs_.integrator.limits = s.evaluate(cells_, ps_, rs_.time);
  }, scheme_);
  rs_.integrator.rates_valid = true;
}

template <int D>
void Simulation<D>::check_time_step() const {
  double dt = std::visit(overloaded{[&](const Wcsph<D>& s) { return s.time_step(rs_.integrator.limits, spec_.cfl); },
                                    [&](const Isph<D>& s) { return s.time_step(ps_, rs_.integrator.limits, spec_.cfl); }},
                         scheme_);
  if (spec_.dt_max > 0) dt = std::min(dt, spec_.dt_max);
  // What no run can take: a step that is not a positive number, or more steps than a machine
  // could take in a lifetime (a sound speed, density or force beyond the arithmetic).
  const double steps = end_time_ / dt;
  if (std::isfinite(dt) && dt > 0 && steps <= 1e12) return;
  throw InputError(spec_.place_of("fluid.sound_speed"),
                   fmt::format("the initial time step is {:.6g} s ({:.3g} steps to the end time {:g} s), from c0 = {:g} m/s, "
                               "h = {:g} m and the initial state's accelerations: no run can take it; check fluid.sound_speed "
                               "(or fluid.max_speed), fluid.density, physics.gravity and sph.dp",
                               dt, steps, end_time_, spec_.largest_sound_speed(), spec_.h));
}

template <int D>
double Simulation<D>::initial_time_step() {
  double dt = std::visit(overloaded{[&](const Wcsph<D>& s) {
                                      TimeStepLimits lim = s.evaluate(cells_, ps_, rs_.time);
                                      if (domain_) lim = domain_->reduce(lim, ps_);
                                      return s.time_step(lim, spec_.cfl);
                                    },
                                    [&](const Isph<D>& s) {
                                      return s.time_step(ps_, rs_.integrator.limits, spec_.cfl);
                                    }},
                         scheme_);
  if (spec_.dt_max > 0) dt = std::min(dt, spec_.dt_max);
  return dt;
}

template <int D>
double Simulation<D>::step() {
  if (domain_) return distributed_step();
  if (device_) return device_step();
  const Wcsph<D>* wcsph = std::get_if<Wcsph<D>>(&scheme_);
  if (wcsph && spec_.filter_every > 0 && rs_.integrator.step > 0 &&
      rs_.integrator.step % static_cast<std::uint64_t>(spec_.filter_every) == 0)
    wcsph->density_filter(cells_, ps_);
  // The scheme times its own passes; the rest of the step is the integrator's arithmetic.
  const double inside0 = times_.pairs + times_.boundary + times_.integration;
  const auto t0 = Clock::now();
  set_absorbing_paddles();
  double dt = 0;
  if (wcsph) {
    dt = integrate_step(spec_.integrator, rs_.integrator, *wcsph, cells_, ps_, rs_.time);
  } else {
    try {
      dt = std::get<Isph<D>>(scheme_).step(rs_.integrator, cells_, ps_, rs_.time);
    } catch (const RunError& e) {  // the pressure solve did not converge
      throw RunError(fmt::format("{}. {}; {} may help.", e.what(), checkpoint_note(), pressure_solve_hint(spec_)));
    }
  }
  rs_.time += dt;
  for (std::size_t g = 0; g < paddle_v_.size(); ++g) rs_.paddles[g] += paddle_v_[g] * dt;
  times_.integration += seconds_since(t0) - (times_.pairs + times_.boundary + times_.integration - inside0);
  bodies_.advance(dt);  // floating bodies: velocities from the forces of the step's last evaluation
  if (wcsph) {
    ScopedTimer timer(&times_.pairs);
    wcsph->end_step(cells_, ps_, dt);  // k-epsilon's k and eps
  }
  if (shifting_.model != ShiftingModel::None) {
    ScopedTimer timer(&times_.pairs);
    shift_particles(cells_, ps_, shifting_, dt);
  }
  apply_damping(spec_.damping, ps_, dt);
  pass_open_boundaries(dt);
  if (solver_csv_) log_solve(dt);
  check_state(dt);
  const auto t1 = Clock::now();
  remove_escaped();
  times_.neighbor += seconds_since(t1);
  sort_particles();
  return dt;
}

// A step on one rank of a distributed run: as step() for what a distributed run may hold, the halo
// brought up to date before each pass that reads neighbours, the particles moved to their new
// ranks at the end.
template <int D>
double Simulation<D>::distributed_step() {
  const Wcsph<D>* wcsph = std::get_if<Wcsph<D>>(&scheme_);
  if (wcsph && spec_.filter_every > 0 && rs_.integrator.step > 0 &&
      rs_.integrator.step % static_cast<std::uint64_t>(spec_.filter_every) == 0) {
    wcsph->density_filter(cells_, ps_);
    domain_->touched();
  }
  const double inside0 = times_.pairs + times_.boundary + times_.integration;
  const auto t0 = Clock::now();
  double dt = 0;
  if (wcsph) {
    dt = parallel::integrate_distributed_step(spec_.integrator, rs_.integrator, *wcsph, *domain_, cells_, ps_, rs_.time);
  } else {
    try {  // the scheme refreshes the halo between its passes (set_ranks)
      dt = std::get<Isph<D>>(scheme_).step(rs_.integrator, cells_, ps_, rs_.time);
    } catch (const AgreedRunError& e) {  // the pressure solve did not converge, on every rank alike
      throw AgreedRunError(fmt::format("{}. {}; {} may help.", e.what(), checkpoint_note(), pressure_solve_hint(spec_)));
    }
  }
  rs_.time += dt;
  times_.integration += seconds_since(t0) - (times_.pairs + times_.boundary + times_.integration - inside0);
  if (wcsph && spec_.turbulence.model == TurbulenceModel::KEpsilon) {
    ScopedTimer timer(&times_.pairs);
    domain_->refresh(ps_);
    wcsph->end_step(cells_, ps_, dt);  // k-epsilon's k and eps
  }
  if (shifting_.model != ShiftingModel::None) {
    ScopedTimer timer(&times_.pairs);
    domain_->refresh(ps_);
    shift_particles(cells_, ps_, shifting_, dt);
  }
  apply_damping(spec_.damping, ps_, dt);
  if (solver_csv_) log_solve(dt);
  check_state(dt);
  const auto t1 = Clock::now();
  domain_->drop_halos(ps_);
  rs_.removed += domain_->comm().sum(remove_escaped());
  domain_->rebuild(ps_, cells_, perm_, scratch_, derived_fields_);
  times_.neighbor += seconds_since(t1);
  return dt;
}

// What a run over several ranks does not do yet, refused before it starts (every rank reads the
// same case and refuses alike).
template <int D>
void Simulation<D>::refuse_distributed() const {
  const int ranks = parallel::Comm::world().size();
  auto refuse = [&](const std::string& key, const std::string& what) {
    throw InputError(spec_.place_of(key), fmt::format("{} runs on one MPI rank only, and this run has {}: {}; run it "
                                                      "without mpirun (or with -n 1)",
                                                      what, ranks, "its distributed form is not built yet"));
  };
  if (!open_.empty()) refuse("open_boundary", "a case with open boundaries");
  if (!bodies_.empty()) refuse("geometry", "a case with floating bodies");
  for (std::size_t g = 0; g < spec_.geometry.size(); ++g)  // its correction comes from a gauge's level
    if (spec_.geometry[g].motion.absorbing)
      refuse(fmt::format("geometry[{}].motion.absorption", g), "an absorbing wave maker");
  const bool walls_move = std::visit([](const auto& s) { return s.any_moving_wall(); }, scheme_);
  if (spec_.turbulence.model == TurbulenceModel::MixingLength && walls_move)
    refuse("turbulence.model", "the mixing-length model beside moving walls, whose wall distance looks at every wall particle at every step,");
}

// An output of the whole particle set: on one rank, the set itself; on several, every rank's
// owned particles gathered on the root (by identity, then sorted by cell as a run sorts them),
// the output written there, the root's own part put back.
template <int D>
template <class F>
void Simulation<D>::on_whole_set(F&& f, const std::vector<std::uint8_t>* pick) {
  if (!domain_) {
    f();
    return;
  }
  ParticleSet<D> whole = domain_->gather(ps_, pick);
  if (!writer_) return;
  std::swap(ps_, whole);
  std::swap(cells_, out_cells_);
  struct Restore {
    Simulation& s;
    ParticleSet<D>& part;
    ~Restore() {
      std::swap(s.ps_, part);
      std::swap(s.cells_, s.out_cells_);
    }
  } restore{*this, whole};
  cells_.bin(ps_.pos, out_perm_, &ps_.id);
  ps_.permute(out_perm_, scratch_);
  f();
}

// The probes alone read only the particles near them: within 1.1 supports of a sensor's point or
// of a level gauge's line (the probes' sums then see exactly the particles they see in the whole
// set, in the same order).
template <int D>
template <class F>
void Simulation<D>::on_probe_set(F&& f) {
  if (!domain_) {
    f();
    return;
  }
  const real reach = static_cast<real>(1.1 * support()), r2 = reach * reach;
  const Vec<D> up = gauge_up();
  std::vector<Vec<D>> points, lines;
  for (const auto& sensor : sensor_points_)
    for (const Vec<D, double>& x : sensor) points.push_back(x.template cast<real>());
  for (const auto& p : spec_.level_probes) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = static_cast<real>(p.position[d]);
    lines.push_back(x);
  }
  auto apart = [&](const Vec<D>& a, const Vec<D>& b) {  // the nearest image across periodic axes
    Vec<D> d = a - b;
    for (int k = 0; k < D; ++k)
      if (cells_.periodic(k)) {
        const real L = static_cast<real>(cells_.period(k));
        d[k] -= L * std::round(d[k] / L);
      }
    return d;
  };
  std::vector<std::uint8_t> pick(ps_.size(), 0);
  for (std::size_t i = 0; i < ps_.size(); ++i) {
    for (const Vec<D>& x : points)
      if (norm2(apart(ps_.pos[i], x)) < r2) pick[i] = 1;
    for (const Vec<D>& x : lines) {
      const Vec<D> d = apart(ps_.pos[i], x);
      if (norm2(d - up * dot(d, up)) < r2) pick[i] = 1;
    }
  }
  on_whole_set(std::forward<F>(f), &pick);
}

// Absorbing paddles (boundaries/absorbing_paddle.hpp): each one's correction velocity over the
// step about to be taken, from the level its gauge reads now (the gauge moves with the paddle).
template <int D>
void Simulation<D>::set_absorbing_paddles() {
  paddle_v_.clear();
  for (std::size_t g = 0; g < spec_.geometry.size(); ++g) {
    const MotionSpec& m = spec_.geometry[g].motion;
    if (!m.absorbing) continue;
    paddle_v_.resize(spec_.geometry.size(), 0.0);
    const Motion<D> own{m};
    const double x_c = rs_.paddles[g];
    Vec<D> gauge, up = Vec<D>::zero();
    for (int d = 0; d < D; ++d) gauge[d] = static_cast<real>(m.absorb_gauge[d]);
    gauge[0] = static_cast<real>(m.absorb_gauge[0] + own.own_translation(rs_.time, 0)[0] + x_c);
    up[D - 1] = 1;
    const double level = with_kernel<D>(spec_.kernel, static_cast<real>(spec_.h), [&](const auto& kern) {
      return probe_level(cells_, ps_, kern, gauge, up, static_cast<real>(spec_.dp), 0.0);
    });
    double g_abs = 0;
    for (int d = 0; d < D; ++d) g_abs += spec_.gravity[d] * spec_.gravity[d];
    const double bed = m.absorb_gauge[D - 1] - 0.5 * m.water_depth;
    paddle_v_[g] = absorbing_velocity(own, level - bed - m.water_depth, rs_.time, x_c, std::sqrt(g_abs));
    std::visit([&](auto& s) { s.set_paddle_correction(g, rs_.time, x_c, paddle_v_[g]); }, scheme_);
  }
}

template <int D>
void Simulation<D>::log_solve(double dt) {
  const PressureSolveStats& s = isph()->last_solve();
  solver_csv_->row(rs_.time, {double(rs_.integrator.step), dt, double(s.iterations), s.residual,
                              spec_.pressure_solver.tolerance, double(s.unknowns), double(s.surface), double(s.pinned),
                              double(s.retries)});
  if (s.retries > 0 && opt_.log && !opt_.terminal)
    fmt::print(opt_.log, "t = {:.6f} s: the pressure solve of step {} converged on retry {} (isph.retry; probes/solver.csv)\n",
               rs_.time, rs_.integrator.step, s.retries);
}

template <int D>
void Simulation<D>::write_frame() {
  const std::string name = fmt::format("{}_{:06d}.vtu", spec_.name, rs_.frame_index);
  write_vtu<D>(dir_ + "/frames/" + name, ps_, rs_.time);
  rs_.frames.push_back({rs_.time, "frames/" + name});
  write_pvd(dir_ + "/" + spec_.name + ".pvd", rs_.frames);
  ++rs_.frame_index;
}

// A frame in pieces (output.frame_pieces, several ranks): each rank writes its own particles as
// frames/<name>_<n>/<rank>.vtu, the root the .pvtu that lists them once all are written.
template <int D>
void Simulation<D>::write_frame_pieces() {
  const parallel::Comm& comm = domain_->comm();
  const std::string name = fmt::format("{}_{:06d}", spec_.name, rs_.frame_index);
  const std::string folder = dir_ + "/frames/" + name;
  if (writer_) fs::create_directories(folder);
  comm.barrier();
  const ParticleSet<D> mine = domain_->owned_copy(ps_);
  write_vtu<D>(fmt::format("{}/{:04d}.vtu", folder, comm.rank()), mine, rs_.time);
  comm.barrier();  // every piece is on disk before the root lists it
  if (writer_) {
    std::vector<std::string> pieces;
    for (int r = 0; r < comm.size(); ++r) pieces.push_back(fmt::format("{}/{:04d}.vtu", name, r));
    write_pvtu<D>(folder + ".pvtu", mine, pieces);
    rs_.frames.push_back({rs_.time, "frames/" + name + ".pvtu"});
    write_pvd(dir_ + "/" + spec_.name + ".pvd", rs_.frames);
  }
  ++rs_.frame_index;
}

// Water beyond an open face of a container (above the top of a tank's walls) may spill over the
// walls: said once per block, with what to change.
template <int D>
void Simulation<D>::warn_overtopping() {
  overtop_warned_.resize(spec_.geometry.size(), 0);
  for (std::size_t b = 0; b < spec_.geometry.size(); ++b) {
    const GeometryBlock& g = spec_.geometry[b];
    if (overtop_warned_[b] || g.kind != BlockKind::Wall || g.shape != ShapeKind::Box || g.fill != Fill::Hollow ||
        g.side != Side::Outside)
      continue;
    for (const std::string& face : g.open) {
      const int a = face[1] - 'x';
      const bool plus = face[0] == '+';
      std::size_t count = 0;
      double reach = plus ? -1e300 : 1e300;
      for (std::size_t i = 0; i < ps_.size(); ++i) {
        if (!ps_.is_fluid(i) || !owned(i)) continue;
        const double x = ps_.pos[i][a];
        if (plus ? x > g.max[a] : x < g.min[a]) {
          ++count;
          reach = plus ? std::max(reach, x) : std::min(reach, x);
        }
      }
      if (domain_) {  // over the ranks: every rank decides alike
        count = domain_->comm().sum(static_cast<std::uint64_t>(count));
        reach = plus ? domain_->comm().max(reach) : domain_->comm().min(reach);
      }
      if (count == 0) continue;
      overtop_warned_[b] = 1;
      if (opt_.log)
        fmt::print(opt_.log, "{}t = {:.6f} s: warning: {} fluid particle(s) beyond the open face {} of {} ({} = {:.4g} m, the "
                   "top of its walls), the farthest at {:.4g} m: water may spill over the walls (raise {}.{} or widen the "
                   "domain if it should stay in the tank)\n",
                   opt_.terminal ? "\n" : "", rs_.time, count, face, g.key, "xyz"[a], plus ? g.max[a] : g.min[a], reach, g.key,
                   plus ? "max" : "min");
      break;
    }
  }
}

template <int D>
Vec<D> Simulation<D>::gauge_up() const {
  Vec<D> up = Vec<D>::zero();
  double g = 0;
  for (int d = 0; d < D; ++d) g += spec_.gravity[d] * spec_.gravity[d];
  g = std::sqrt(g);
  if (g > 0)
    for (int d = 0; d < D; ++d) up[d] = static_cast<real>(-spec_.gravity[d] / g);
  else
    up[D - 1] = 1;
  return up;
}

template <int D>
std::vector<double> Simulation<D>::global_series() {
  warn_overtopping();
  const std::size_t nmat = spec_.extra_materials.size() + 1;
  // Kinetic and potential energy, mass, momentum, then each material's mass and volume.
  std::vector<ExactSum> sum(3 + D + (nmat > 1 ? 2 * nmat : 0));
  std::uint64_t nf = 0, nb = 0;
  for (std::size_t i = 0; i < ps_.size(); ++i) {
    if (!owned(i)) continue;
    nb += ps_.kind[i] == static_cast<std::uint8_t>(Kind::Buffer);
    if (!ps_.is_fluid(i)) continue;
    const double m = ps_.mass[i];
    sum[0].add(0.5 * m * double(norm2(ps_.vel[i])));
    double gx = 0;
    for (int d = 0; d < D; ++d) {
      gx += spec_.gravity[d] * ps_.pos[i][d];
      sum[3 + std::size_t(d)].add(m * ps_.vel[i][d]);
    }
    sum[1].add(-m * gx);
    sum[2].add(m);
    if (nmat > 1) {
      sum[3 + D + 2 * std::size_t(ps_.material[i])].add(m);
      sum[3 + D + 2 * std::size_t(ps_.material[i]) + 1].add(double(ps_.mass[i]) / ps_.rho[i]);
    }
    ++nf;
  }
  if (domain_) {  // the ranks' accumulators add exactly
    parallel::reduce_exact(domain_->comm(), sum);
    nf = domain_->comm().sum(nf);
    nb = domain_->comm().sum(nb);
  }
  const double mass = sum[2].value();
  std::vector<double> gv = {sum[0].value(), sum[1].value(), mass};
  for (int d = 0; d < D; ++d) gv.push_back(sum[3 + std::size_t(d)].value());
  gv.push_back(double(nf));
  gv.push_back(double(rs_.removed));
  if (!open_.empty()) {
    gv.push_back(rs_.inflow_mass);
    gv.push_back(rs_.outflow_mass);
    gv.push_back(mass - rs_.initial_mass - (rs_.inflow_mass - rs_.outflow_mass));
    gv.push_back(double(nb));
  }
  if (nmat > 1)
    for (std::size_t k = 0; k < 2 * nmat; ++k) gv.push_back(sum[3 + D + k].value());
  return gv;
}

template <int D>
void Simulation<D>::sample_probes(const std::vector<double>& gv) {
  const Vec<D> up = gauge_up();
  double floor_h = 1e300;
  {
    // The lowest corner of the domain along `up`.
    for (int corner = 0; corner < (1 << D); ++corner) {
      double h = 0;
      for (int d = 0; d < D; ++d) h += up[d] * ((corner >> d) & 1 ? hi_[d] : lo_[d]);
      floor_h = std::min(floor_h, h);
    }
  }
  std::vector<double> pv, lv;
  with_kernel<D>(spec_.kernel, static_cast<real>(spec_.h), [&](const auto& kern) {
    for (std::size_t k = 0; k < spec_.pressure_probes.size(); ++k) {
      const ProbeSpec& p = spec_.pressure_probes[k];
      // A point, or the mean over a sensor's face (a dry point of a partly wet face at the
      // fluid's background pressure, the air's).
      double sum = 0;
      std::size_t wet = 0;
      for (const Vec<D, double>& at : sensor_points_[k]) {
        const double v = probe_pressure(cells_, ps_, kern, at.template cast<real>(), spec_.walls != WallKind::Repulsive && !p.fluid_only);
        if (std::isnan(v)) {
          sum += spec_.p_background;
        } else {
          sum += v;
          ++wet;
        }
      }
      pv.push_back(wet ? sum / double(sensor_points_[k].size()) : std::numeric_limits<double>::quiet_NaN());
    }
    for (const auto& p : spec_.level_probes) {
      Vec<D> x;
      for (int d = 0; d < D; ++d) x[d] = static_cast<real>(p.position[d]);
      lv.push_back(probe_level(cells_, ps_, kern, x, up, static_cast<real>(spec_.dp), floor_h, p.surface, p.material));
    }
    for (const auto& p : spec_.level_probes) {  // how wet each line is: the columns <name>_wet
      Vec<D> x;
      for (int d = 0; d < D; ++d) x[d] = static_cast<real>(p.position[d]);
      lv.push_back(probe_wetness(cells_, ps_, kern, x, up, static_cast<real>(spec_.dp), floor_h, p.material));
    }
  });
  pressure_csv_->row(rs_.time, pv);
  level_csv_->row(rs_.time, lv);
  global_csv_->row(rs_.time, gv);
  if (bodies_csv_) bodies_csv_->row(rs_.time, bodies_.row());
  if (forces_csv_) {
    const auto& loads = std::get<Wcsph<D>>(scheme_).block_loads();
    std::vector<double> v;
    for (std::size_t g = 0; g < spec_.geometry.size(); ++g) {
      if (spec_.geometry[g].kind != BlockKind::Wall) continue;
      const typename Wcsph<D>::BlockLoad l = g < loads.size() ? loads[g] : typename Wcsph<D>::BlockLoad{};
      for (int d = 0; d < D; ++d) v.push_back(l.force[d]);
      if (D == 2) v.push_back(l.moment[2]);
      else
        for (int d = 0; d < 3; ++d) v.push_back(l.moment[d]);
      for (int d = 0; d < D; ++d) v.push_back(l.point[d]);
    }
    forces_csv_->row(rs_.time, v);
  }
}

template <int D>
void Simulation<D>::write_checkpoint_now() {
  pressure_csv_->flush();
  level_csv_->flush();
  global_csv_->flush();
  rs_.csv_lengths = {pressure_csv_->length(), level_csv_->length(), global_csv_->length()};
  rs_.csv_digests = {pressure_csv_->digest(), level_csv_->digest(), global_csv_->digest()};
  if (solver_csv_) {
    solver_csv_->flush();
    rs_.csv_lengths.push_back(solver_csv_->length());
    rs_.csv_digests.push_back(solver_csv_->digest());
  }
  for (CsvSeries* c : {bodies_csv_.get(), forces_csv_.get()})
    if (c) {
      c->flush();
      rs_.csv_lengths.push_back(c->length());
      rs_.csv_digests.push_back(c->digest());
    }
  rs_.bodies = bodies_.state();
  write_checkpoint<D>(dir_ + "/checkpoint.bin", rs_, ps_);
  write_derived_series();
}

// What is derived from the written series, rewritten from them at each checkpoint (so that it is
// the same after a restart as after an uninterrupted run): probes/pressure_filtered.csv, the
// pressure probes with a cutoff, low-pass filtered; probes/arrivals.csv, when water first reached
// each level gauge's line and when it first read a level.
template <int D>
void Simulation<D>::write_derived_series() {
  auto write = [&](const std::string& path, const std::string& text) {
    AtomicFileWriter out(path);
    out.write(text);
    out.commit(false);
  };
  std::vector<std::size_t> which;
  for (std::size_t k = 0; k < spec_.pressure_probes.size(); ++k)
    if (spec_.pressure_probes[k].cutoff > 0) which.push_back(k);
  if (!which.empty()) {
    try {
      const CsvTable t = read_csv_table(dir_ + "/probes/pressure.csv", true);
      std::vector<std::vector<double>> cols;
      std::string text = "time";
      for (std::size_t k : which) {
        const ProbeSpec& p = spec_.pressure_probes[k];
        text += "," + p.name;
        cols.push_back(lowpass_zero_phase(t.columns[t.column(p.name)], p.cutoff, 1.0 / spec_.probe_interval));
      }
      text += "\n";
      for (std::size_t r = 0; r < t.rows(); ++r) {
        text += fmt::format("{:.9g}", t.columns[0][r]);
        for (const auto& c : cols) text += std::isfinite(c[r]) ? fmt::format(",{:.9g}", c[r]) : std::string(",nan");
        text += "\n";
      }
      write(dir_ + "/probes/pressure_filtered.csv", text);
    } catch (const CsvTableError& e) {  // no sample yet, or what the log should say
      if (opt_.log && std::string(e.what()).find("holds no rows") == std::string::npos)
        fmt::print(opt_.log, "warning: probes/pressure_filtered.csv not written: {}\n", e.what());
    }
  }
  if (!spec_.level_probes.empty()) {
    try {
      const CsvTable t = read_csv_table(dir_ + "/probes/level.csv", true);
      std::string text = "gauge,water_arrives,level_arrives\n";
      for (const ProbeSpec& p : spec_.level_probes) {
        const auto &level = t.columns[t.column(p.name)], &wet = t.columns[t.column(p.name + "_wet")];
        double water = std::numeric_limits<double>::quiet_NaN(), surface = water;
        for (std::size_t r = 0; r < t.rows(); ++r) {
          if (std::isnan(water) && wet[r] > 0) water = t.columns[0][r];
          if (std::isnan(surface) && std::isfinite(level[r])) surface = t.columns[0][r];
        }
        auto cell = [](double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string("nan"); };
        text += p.name + "," + cell(water) + "," + cell(surface) + "\n";
      }
      write(dir_ + "/probes/arrivals.csv", text);
    } catch (const CsvTableError& e) {
      if (opt_.log && std::string(e.what()).find("holds no rows") == std::string::npos)
        fmt::print(opt_.log, "warning: probes/arrivals.csv not written: {}\n", e.what());
    }
  }
}

template <int D>
void Simulation<D>::observe(Final final) {
  if (!opt_.write_outputs) return;
  const auto t0 = Clock::now();
  const double eps = 1e-9 * end_time_;
  // A stopped run writes only its checkpoint: a frame at the stop time would not be in the
  // series of a run that was never stopped, and its restart would not match that run.
  const bool at_end = final == Final::End, stopped = final == Final::Stopped;
  std::vector<char> due = {
      !stopped && (rs_.time >= rs_.next_frame - eps || (at_end && (rs_.frames.empty() || rs_.frames.back().time < rs_.time))),
      !stopped && rs_.time >= rs_.next_probe - eps, rs_.time >= rs_.next_checkpoint - eps || final != Final::No};
  if (domain_) domain_->comm().broadcast(due);  // the root's outputs decide: every rank gathers for them
  if (due[0]) rs_.next_frame = next_output_time(rs_.time, spec_.frame_interval, eps);
  if (due[1]) rs_.next_probe = next_output_time(rs_.time, spec_.probe_interval, eps);
  if (due[2] && rs_.time >= rs_.next_checkpoint - eps)
    rs_.next_checkpoint = next_output_time(rs_.time, spec_.checkpoint_interval, eps);
  if (due[0] || due[1] || due[2]) sync_from_device();
  std::vector<double> global;
  if (due[1]) global = global_series();
  if (due[0] && domain_ && spec_.frame_pieces) {  // each rank its piece: the frame is not gathered
    write_frame_pieces();
    due[0] = 0;
  }
  if (due[0] || due[2])
    on_whole_set([&] {
      if (due[0]) write_frame();
      if (due[1]) sample_probes(global);
      if (due[2]) write_checkpoint_now();
    });
  else if (due[1])
    on_probe_set([&] { sample_probes(global); });
  times_.output += seconds_since(t0);
}

template <int D>
RunSummary Simulation<D>::run() {
  // A stop asked for during set-up (Ctrl-C while the particles were built) is honoured here.
  if (domain_ ? domain_->comm().any(g_stop) : bool(g_stop))
    throw AgreedRunError(fmt::format("stopped on request during set-up, before the first step{}",
                               opt_.restart ? "; the checkpoint is unchanged" : ""));
  RunSummary sum;
  sum.output_dir = dir_;
  const double t_start = rs_.time;
  Progress progress(opt_.log, opt_.terminal, spec_.log_interval, t_start, end_time_);
  const auto wall0 = Clock::now();
  std::uint64_t particle_steps = 0;
  if (!opt_.restart) observe(Final::No);
  double dt = 0;
  const double eps = 1e-12 * end_time_;
  bool stopped = false;
  while (rs_.time < end_time_ - eps) {
    if (domain_ ? domain_->comm().any(g_stop) : bool(g_stop)) {  // a stop on any rank stops every rank
      stopped = true;
      break;
    }
    const std::size_t n = domain_ ? domain_->global_count() : device_ ? device_->size() : ps_.size();
    // The last step ends at case.end_time, not up to a step past it. A pause at --end-time
    // stops at the first step at or past it instead, with the steps of an unpaused run, so that
    // its --restart continues exactly as if it had never stopped.
    if (!(opt_.end_time > 0)) {
      const double left = end_time_ - rs_.time;
      rs_.integrator.dt_max = spec_.dt_max > 0 ? std::min(spec_.dt_max, left) : left;
    }
    dt = step();
    particle_steps += n;
    ++sum.steps;
    observe(Final::No);
    progress.update(rs_.time, rs_.integrator.step, dt, particle_steps,
                    domain_ ? domain_->global_count() : device_ ? device_->size() : ps_.size());
  }
  rs_.integrator.dt_max = spec_.dt_max;
  observe(stopped ? Final::Stopped : Final::End);
  sync_from_device();
  progress.finish();
  if (domain_) {
    const parallel::DecompositionStats st = domain_->stats();
    sum.decomposition = fmt::format("Ranks: {}, the domain cut {} time(s) (re-balanced when a rank carried 10 % above the "
                                    "mean); at the end {} to {} particles per rank, {} halo copies ({:.1f} % of the particles); "
                                    "the halo's traffic {:.1f} kB in {:.1f} messages per step and rank, {:.1f} collective calls per step",
                                    domain_->comm().size(), st.balances, st.owned_min, st.owned_max, st.halo_total,
                                    100.0 * double(st.halo_total) / double(std::max<std::uint64_t>(st.owned_total, 1)),
                                    st.bytes_per_step / 1e3, st.messages_per_step, st.collectives_per_step);
  }
  sum.wall_seconds = seconds_since(wall0);
  sum.sim_time = rs_.time;
  sum.particle_steps = particle_steps;
  sum.particles = domain_ ? domain_->global_count() : ps_.size();
  for (std::size_t i = 0; i < ps_.size(); ++i) sum.fluid_particles += ps_.is_fluid(i) && (!domain_ || domain_->owned(i));
  if (domain_) sum.fluid_particles = domain_->comm().sum(static_cast<std::uint64_t>(sum.fluid_particles));
  sum.removed = rs_.removed;
  if (stopped)
    throw AgreedRunError(fmt::format("stopped on request at t = {:.6g} s (step {}); a checkpoint was written: continue with --restart",
                               rs_.time, rs_.integrator.step));
  return sum;
}

RunSummary run_case(const CaseSpec& spec, const RunOptions& opt) {
  if (spec.dim == 2) {
    Simulation<2> sim(spec, opt);
    return sim.run();
  }
  Simulation<3> sim(spec, opt);
  return sim.run();
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace seiche
