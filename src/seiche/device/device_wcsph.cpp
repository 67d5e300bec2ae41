#include "seiche/device/device_wcsph.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "seiche/device/cuda_probe.hpp"
#include "seiche/device/host_space.hpp"
#include "seiche/integrators/integrator_steps.hpp"
#include "seiche/io/case_spec.hpp"
#include "seiche/schemes/riemann_rates.hpp"
#include "seiche/schemes/wcsph.hpp"

namespace seiche::device {

Refusal device_refusal(const CaseSpec& c, bool moving_walls, bool bodies, bool open) {
  auto no = [](std::string key, std::string what) { return Refusal{std::move(key), std::move(what)}; };
  if (c.scheme == SchemeKind::Isph) return no("sph.scheme", "ISPH runs on the CPU only (the device engine runs WCSPH and Riemann SPH)");
  if (c.scheme == SchemeKind::Riemann && c.riemann_solver != RiemannSolverKind::ZhangLimited)
    return no("sph.riemann_solver", "Parshikov and Medin's solver runs on the CPU only; \"zhang_limited\" runs on the device");
  if (c.density != DensityKind::Continuity) return no("sph.density", "summation density runs on the CPU only");
  if (c.diffusion == DiffusionKind::Antuono)
    return no("sph.density_diffusion", "Antuono's diffusion (its density-gradient pass) runs on the CPU only; \"molteni\" and \"fourtakas\" run on the device");
  if (c.filter_every > 0) return no("sph.density_filter_every", "the Shepard filter runs on the CPU only");
  if (!c.extra_materials.empty()) return no("materials", "more than one material runs on the CPU only");
  if (!c.surface_tension.empty()) return no("surface_tension", "surface tension runs on the CPU only");
  if (c.turbulence.model != TurbulenceModel::None) return no("turbulence.model", "turbulence models run on the CPU only");
  if (c.shifting != ShiftingModel::None) return no("shifting.model", "particle shifting runs on the CPU only");
  if (c.compensated_sums) return no("time.compensated_sums", "compensated sums run on the CPU only");
  if (c.walls == WallKind::Adami && c.no_slip && c.ghost_velocity != GhostVelocity::Mean)
    return no("walls.ghost_velocity", "the extrapolated ghost velocity runs on the CPU only");
  if (c.guard_strength > 0) return no("walls.guard", "the wall guard runs on the CPU only");
  for (int d = 0; d < c.dim; ++d)
    if (c.periodic[d]) return no("domain.periodic", "periodic axes run on the CPU only");
  if (!c.damping.empty()) return no("damping", "damping zones run on the CPU only");
  if (open) return no("open_boundary", "open boundaries run on the CPU only");
  if (bodies) return no("geometry", "floating bodies run on the CPU only");
  if (moving_walls) return no("geometry", "moving walls run on the CPU only");
  if (c.probe_forces) return no("probes.forces", "the loads on wall blocks are summed on the CPU only");
  return {};
}

namespace {

// The engine's view of a particle set's arrays (the first n).
template <int D>
HostArrays<D> arrays_of(ParticleSet<D>& h, std::size_t n) {
  HostArrays<D> a;
  a.n = n;
  a.pos = h.pos.data();
  a.vel = h.vel.data();
  a.vel_old = h.vel_old.data();
  a.pos_old = h.pos_old.empty() ? nullptr : h.pos_old.data();
  a.acc = h.acc.data();
  a.rho = h.rho.data();
  a.rho_old = h.rho_old.data();
  a.p = h.p.data();
  a.drho = h.drho.data();
  a.mass = h.mass.data();
  a.kind = h.kind.data();
  a.id = h.id.data();
  return a;
}

}  // namespace

template <int D>
std::unique_ptr<EngineBase<D>> make_host_engine(const EngineSettings<D>& s) {
  return std::make_unique<Engine<D, HostSpace>>(s);
}

template <int D>
DeviceWcsph<D>::DeviceWcsph(Backend b, const Wcsph<D>& scheme, const Vec<D, double>& lo, const Vec<D, double>& hi)
    : scheme_(scheme) {
  const WcsphSettings<D>& w = scheme.settings();
  EngineSettings<D> s;
  s.kernel = w.kernel;
  s.h = w.h;
  s.support = w.support();
  s.k = scheme.pair_constants(0);
  s.eos = w.materials[0].eos();
  s.gravity = w.gravity;
  s.adami = w.walls == WallKind::Adami;
  s.repulsive = w.walls == WallKind::Repulsive;
  s.ghost = s.adami && w.no_slip;
  s.laminar = w.viscosity == ViscosityKind::Laminar;
  s.riemann = w.pairs == PairModel::Riemann;
  s.rk = riemann_constants(w);
  s.repulsion_k_over_beta = w.repulsion_k / w.repulsion_beta;
  s.lo = lo;
  s.hi = hi;
  engine_ = b == Backend::Cuda ? make_cuda_engine<D>(s) : make_host_engine<D>(s);
}

template <int D>
DeviceWcsph<D>::~DeviceWcsph() = default;

template <int D>
void DeviceWcsph<D>::upload(const ParticleSet<D>& ps) {
  if (ps.vel_old.size() != ps.size() || ps.rho_old.size() != ps.size())
    throw std::logic_error("DeviceWcsph::upload: the integrator's fields are not allocated (prepare_integrator)");
  ParticleSet<D>& h = host_;
  h = ps;  // a copy the engine reads; its arrays are the download's
  HostArrays<D> a = arrays_of(h, h.size());
  engine_->upload(a);
}

template <int D>
double DeviceWcsph<D>::step(IntegratorKind kind, IntegratorState& st, double t) {
  (void)t;  // the device runs no time-dependent boundary yet (device_refusal)
  double dt = 0;
  if (kind == IntegratorKind::Verlet) {
    dt = integrator_steps::limited_dt(st, scheme_, engine_->evaluate());
    const bool euler = st.verlet_euler_every <= 1 || st.step % static_cast<std::uint64_t>(st.verlet_euler_every) == 0;
    const real rdt = static_cast<real>(dt), half_dt2 = static_cast<real>(0.5 * dt * dt);
    engine_->verlet(euler, euler ? rdt : real(2) * rdt, rdt, half_dt2);
  } else if (kind == IntegratorKind::Symplectic) {
    dt = integrator_steps::limited_dt(st, scheme_, engine_->evaluate());
    const real h2 = static_cast<real>(0.5 * dt), rdt = static_cast<real>(dt);
    engine_->predict(h2);
    engine_->evaluate();
    engine_->correct(h2, rdt);
  } else {  // leapfrog: the rates at the present state are those of the last evaluation
    if (!st.rates_valid) {
      st.limits = engine_->evaluate();
      st.rates_valid = true;
    }
    dt = integrator_steps::limited_dt(st, scheme_, st.limits);
    const real h2 = static_cast<real>(0.5 * dt), rdt = static_cast<real>(dt);
    engine_->leapfrog_first(h2, rdt);
    st.limits = engine_->evaluate();
    engine_->leapfrog_second(h2);
  }
  ++st.step;
  removed_ += engine_->sort();
  return dt;
}

template <int D>
void DeviceWcsph<D>::download(ParticleSet<D>& ps) {
  const std::size_t n = engine_->size();
  ParticleSet<D>& h = host_;
  std::vector<std::uint32_t> origin(n);
  HostArrays<D> a = arrays_of(h, n);
  a.origin = origin.data();
  engine_->download(a);  // into the first n of host_'s arrays, which are at least that long
  // The fields the device does not hold, from the set as last uploaded, in the device's order.
  typename ParticleSet<D>::PermuteScratch scratch;
  ps.permute(origin, scratch,
             {"pos", "vel", "vel_old", "pos_old", "acc", "rho", "rho_old", "p", "drho", "mass", "kind", "id"});
  auto take = [n](auto& dst, const auto& src) {
    if (dst.empty()) return;
    dst.assign(src.begin(), src.begin() + static_cast<std::ptrdiff_t>(n));
  };
  take(ps.pos, h.pos);
  take(ps.vel, h.vel);
  take(ps.vel_old, h.vel_old);
  take(ps.pos_old, h.pos_old);
  take(ps.acc, h.acc);
  take(ps.rho, h.rho);
  take(ps.rho_old, h.rho_old);
  take(ps.p, h.p);
  take(ps.drho, h.drho);
  take(ps.mass, h.mass);
  take(ps.kind, h.kind);
  take(ps.id, h.id);
}

template std::unique_ptr<EngineBase<2>> make_host_engine<2>(const EngineSettings<2>&);
template std::unique_ptr<EngineBase<3>> make_host_engine<3>(const EngineSettings<3>&);
template class DeviceWcsph<2>;
template class DeviceWcsph<3>;

#if defined(SEICHE_HAVE_CUDA)
CudaInfo cuda_info() {
  const CudaProbe p = cuda_probe();
  CudaInfo c;
  c.built = true;
  c.runtime = fmt::format("{}.{}", p.runtime / 1000, (p.runtime % 1000) / 10);
  c.devices = p.devices;
  if (p.devices > 0) c.name = fmt::format("{} (compute capability {}.{})", p.name, p.major, p.minor);
  c.error = p.error;
  return c;
}

template <int D>
std::unique_ptr<EngineBase<D>> make_cuda_engine(const EngineSettings<D>& s) {
  return make_cuda_engine_checked<D>(s);
}
template std::unique_ptr<EngineBase<2>> make_cuda_engine<2>(const EngineSettings<2>&);
template std::unique_ptr<EngineBase<3>> make_cuda_engine<3>(const EngineSettings<3>&);
#else
CudaInfo cuda_info() {
  CudaInfo c;
  c.error = "this build has no CUDA (configured without it: nvcc not found, -DSEICHE_CUDA=OFF, or a double-precision or clang build)";
  return c;
}

template <int D>
std::unique_ptr<EngineBase<D>> make_cuda_engine(const EngineSettings<D>&) {
  throw std::runtime_error(cuda_info().error);
}
template std::unique_ptr<EngineBase<2>> make_cuda_engine<2>(const EngineSettings<2>&);
template std::unique_ptr<EngineBase<3>> make_cuda_engine<3>(const EngineSettings<3>&);
#endif

std::string cuda_summary() {
  const CudaInfo c = cuda_info();
  if (!c.built) return "CUDA: not built in";
  if (c.devices == 0) return fmt::format("CUDA: built in (runtime {}, code for sm_90 and compute_90 PTX); no device: {}", c.runtime, c.error);
  return fmt::format("CUDA: built in (runtime {}, code for sm_90 and compute_90 PTX); device 0 of {}: {}", c.runtime, c.devices, c.name);
}

}  // namespace seiche::device
