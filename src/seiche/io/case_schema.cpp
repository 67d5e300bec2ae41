#include "seiche/io/case_schema.hpp"

#include <fmt/format.h>

#include <map>
#include <regex>
#include <stdexcept>
#include <type_traits>

#include "seiche/boundaries/damping_zone.hpp"
#include "seiche/boundaries/open_boundary.hpp"
#include "seiche/io/case_spec.hpp"

namespace seiche {

std::string key_value_text(const KeyValue& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<long long>(&v)) return fmt::format("{}", *i);
  if (const auto* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  if (const auto* t = std::get_if<std::string>(&v)) return "\"" + *t + "\"";
  return "";
}

std::string KeySpec::default_doc() const {
  if (!default_text.empty()) return default_text;
  if (const auto* t = std::get_if<std::string>(&default_value)) return t->empty() ? "\"\"" : *t;  // a choice's name, unquoted
  static const std::regex exponent("e([-+])0+([0-9])");  // 1e-06 as 1e-6
  return std::regex_replace(key_value_text(default_value), exponent, "e$1$2");
}

namespace {

// A declared value as the type of the member it lands in (integers and numbers convert).
template <class T>
T value_as(const KeyValue& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return std::get<bool>(v);
  } else if constexpr (std::is_arithmetic_v<T>) {
    if (const auto* i = std::get_if<long long>(&v)) return static_cast<T>(*i);
    return static_cast<T>(std::get<double>(v));
  } else {
    return std::get<std::string>(v);
  }
}

template <class Target>
constexpr auto landing_member() {
  if constexpr (std::is_same_v<Target, CaseSpec>) return &KeySpec::to_case;
  else if constexpr (std::is_same_v<Target, MaterialSpec>) return &KeySpec::to_material;
  else if constexpr (std::is_same_v<Target, GeometryBlock>) return &KeySpec::to_block;
  else if constexpr (std::is_same_v<Target, DampingZone>) return &KeySpec::to_damping;
  else if constexpr (std::is_same_v<Target, SpringSpec>) return &KeySpec::to_spring;
  else if constexpr (std::is_same_v<Target, OpenBoundarySpec>) return &KeySpec::to_open;
  else return &KeySpec::to_probe;
}

// The key's value lands in what `access` returns of its target (a member, or a member's member).
template <class Target, class Access>
KeySpec lands_at(KeySpec k, Access access) {
  k.*landing_member<Target>() = [access](Target& t, const KeyValue& v) {
    auto& member = access(t);
    member = value_as<std::remove_reference_t<decltype(member)>>(v);
  };
  return k;
}
template <class Target, class T>
KeySpec lands(KeySpec k, T Target::*m) {
  return lands_at<Target>(std::move(k), [m](Target& t) -> T& { return t.*m; });
}

// A key with choices lands as the value of its choice: `values` in the order of k.choices.
template <class Target, class E, class Access>
KeySpec one_of_at(KeySpec k, std::initializer_list<E> choice_values, Access access) {
  std::vector<E> values(choice_values);
  if (values.size() != k.choices.size()) throw std::logic_error("schema: " + k.path + " has a value per choice");
  k.*landing_member<Target>() = [access, values, names = k.choices](Target& t, const KeyValue& v) {
    const std::string& name = std::get<std::string>(v);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) {
        access(t) = values[i];
        return;
      }
    throw std::logic_error("schema: \"" + name + "\" is not a choice");
  };
  return k;
}
template <class Target, class E>
KeySpec one_of(KeySpec k, std::initializer_list<E> values, E Target::*m) {
  return one_of_at<Target>(std::move(k), values, [m](Target& t) -> E& { return t.*m; });
}

// The key's default, one constant (a Real key's integer literal is taken as a number).
KeySpec defaults_to(KeySpec k, KeyValue v) {
  if (k.type == ValueType::Real)
    if (const auto* i = std::get_if<long long>(&v)) v = static_cast<double>(*i);
  k.default_value = std::move(v);
  return k;
}
// Another key's default, declared earlier ([[materials]] take [fluid]'s).
KeyValue default_of(const std::vector<KeySpec>& s, const std::string& path) {
  for (const auto& k : s)
    if (k.path == path) return k.default_value;
  throw std::logic_error("schema: no key " + path + " before this one");
}

KeySpec key(std::string path, ValueType t, std::string def, std::string unit, std::string doc) {
  KeySpec k;
  k.path = std::move(path);
  k.type = t;
  k.default_text = std::move(def);
  k.unit = std::move(unit);
  k.doc = std::move(doc);
  return k;
}
KeySpec required(KeySpec k) {
  k.required = true;
  return k;
}
KeySpec choices(KeySpec k, std::vector<std::string> c) {
  k.choices = std::move(c);
  return k;
}
KeySpec positive(KeySpec k) {
  k.greater_than = 0.0;
  return k;
}
KeySpec nonnegative(KeySpec k) {
  k.at_least = 0.0;
  return k;
}
KeySpec range(KeySpec k, double lo, double hi) {
  k.at_least = lo;
  k.at_most = hi;
  return k;
}
KeySpec at_most(KeySpec k, double hi) {
  k.at_most = hi;
  return k;
}
KeySpec per_dim(KeySpec k) {
  k.dimension_sized = true;
  return k;
}

using VT = ValueType;

std::vector<KeySpec> make_schema() {
  std::vector<KeySpec> s;
  // [case]
  s.push_back(lands(key("case.name", VT::String, "file name without .toml", "",
                  "Name of the case; names the output series."), &CaseSpec::name));
  s.push_back(lands(defaults_to(key("case.description", VT::String, "", "", "Free text, printed by `seiche check`."), std::string()), &CaseSpec::description));
  s.push_back(lands(required(range(key("case.dimension", VT::Integer, "", "-", "Space dimension: 2 or 3."), 2, 3)), &CaseSpec::dim));
  s.push_back(lands(required(at_most(positive(key("case.end_time", VT::Real, "", "s", "Simulated time at which the run stops.")), 1e9)), &CaseSpec::end_time));
  // [fluid]
  s.push_back(lands(defaults_to(key("fluid.name", VT::String, "", "",
                  "Name of the [fluid] material, material 0 of the material table: a geometry block names it with "
                  "`material` (the default of every block)."), std::string("water")), &CaseSpec::fluid_name));
  s.push_back(lands(defaults_to(at_most(positive(key("fluid.density", VT::Real, "", "kg/m^3", "Reference density rho0 of the state equation.")), 1e5), 1000.0), &CaseSpec::rho0));
  s.push_back(range(key("fluid.sound_speed", VT::Real, "10 x fluid.max_speed", "m/s",
                        "Numerical speed of sound c0. Give it, or give fluid.max_speed."), 1e-3, 1e6));
  s.push_back(range(key("fluid.max_speed", VT::Real, "", "m/s",
                           "Largest flow speed expected; sets c0 = 10 x max_speed so that the Mach number stays below 0.1. "
                           "For a dam break of height H: 2 sqrt(g H), the front speed of the shallow-water (Ritter) solution, "
                           "the fastest water of the collapse (sqrt(2 g H), a fall from H, is 30 % lower and would let the front "
                           "reach Mach 0.14); for still water of depth H: sqrt(2 g H)."), 1e-4, 1e5));
  s.push_back(lands(defaults_to(range(key("fluid.gamma", VT::Real, "", "-", "Exponent gamma of the Tait state equation (seed eq. 13)."), 1, 10), 7.0), &CaseSpec::gamma));
  s.push_back(lands(defaults_to(range(key("fluid.background_pressure", VT::Real, "", "Pa",
                        "Background pressure p_b added by the state equation: p = B[(rho/rho0)^gamma - 1] + p_b."), -1e10, 1e10), 0.0), &CaseSpec::p_background));
  s.push_back(one_of(choices(key("fluid.viscosity", VT::String, "`artificial` (wcsph), `none` (riemann), `laminar` (isph)", "",
                          "Viscosity model: `artificial` (Monaghan 1992), `laminar` (Morris et al. 1997, seed eq. 10) or `none`. "
                          "Riemann SPH needs none (its solver dissipates) but takes either on top. ISPH takes any: its `artificial` is "
                          "WCSPH's pair term in the predictor, with c0 as the speed scale of the dissipation only (laminar "
                          "equivalent alpha c0 h / (2 (D + 2)), which vanishes with h)."),
                      {"artificial", "laminar", "none"}), {ViscosityKind::Artificial, ViscosityKind::Laminar, ViscosityKind::None}, &CaseSpec::viscosity));
  s.push_back(lands(defaults_to(nonnegative(key("fluid.alpha", VT::Real, "", "-",
                              "Coefficient alpha of the artificial viscosity.")), 0.01), &CaseSpec::alpha));
  s.back().at_most = 10.0;
  s.push_back(lands(defaults_to(nonnegative(key("fluid.kinematic_viscosity", VT::Real, "", "m^2/s",
                              "Kinematic viscosity nu of the laminar model.")), 1e-6), &CaseSpec::nu));
  s.back().at_most = 1e3;
  s.push_back(one_of(defaults_to(choices(key("fluid.viscosity_correction", VT::String, "", "",
                          "Laminar model: `lattice` divides the Morris operator by its lattice moment M (kernel, h/dp, "
                          "dimension; physics/viscosity_laminar.hpp), which eta^2 = 0.01 h^2 and the kernel's discrete "
                          "moments make 0.981 for Wendland C4 at h = 2 dp: the viscosity is then nu, not 1.9 % less at "
                          "every resolution. `none`: the operator as published."),
                      {"none", "lattice"}), std::string("none")), {false, true}, &CaseSpec::viscosity_lattice_correction));
  // [[materials]]
  s.push_back(key("materials", VT::TableArray, "", "",
                  "Further materials, e.g. a second fluid: each table one row of the material table after [fluid] "
                  "(material 0), with [fluid]'s keys for the state equation and the viscosity coefficients. A "
                  "geometry block takes one by naming it (`geometry[].material`); every material must be named "
                  "by a block. A pair of particles of two materials takes each particle's own coefficients "
                  "(docs/formulations.md, \"Two or more materials\"); density diffusion acts between "
                  "particles of one material only. The viscosity model and its correction (fluid.viscosity, "
                  "fluid.viscosity_correction) are [fluid]'s for every material. WCSPH and Riemann SPH; ISPH and "
                  "particle shifting take one material."));
  s.push_back(lands(required(key("materials[].name", VT::String, "", "",
                           "Name by which geometry blocks take this material (`geometry[].material`); unlike every "
                           "other material's and fluid.name.")), &MaterialSpec::name));
  s.push_back(lands(defaults_to(at_most(positive(key("materials[].density", VT::Real, "", "kg/m^3",
                                   "Reference density rho0 of the material's state equation.")), 1e5), default_of(s, "fluid.density")), &MaterialSpec::rho0));
  s.push_back(range(key("materials[].sound_speed", VT::Real, "10 x max_speed", "m/s",
                        "Numerical speed of sound c0 of the material. Give it, or give max_speed. The time step "
                        "follows the largest c0 of the materials."), 1e-3, 1e6));
  s.push_back(range(key("materials[].max_speed", VT::Real, "", "m/s",
                        "Largest flow speed expected in the material; sets its c0 = 10 x max_speed."), 1e-4, 1e5));
  s.push_back(lands(defaults_to(range(key("materials[].gamma", VT::Real, "", "-", "Exponent gamma of the material's Tait state equation."), 1, 10), default_of(s, "fluid.gamma")), &MaterialSpec::gamma));
  s.push_back(lands(defaults_to(range(key("materials[].background_pressure", VT::Real, "", "Pa",
                        "Background pressure p_b of the material's state equation; the free surface of a column "
                        "starts at that of its top layer's material."), -1e10, 1e10), default_of(s, "fluid.background_pressure")), &MaterialSpec::p_background));
  s.push_back(lands(defaults_to(nonnegative(key("materials[].alpha", VT::Real, "", "-",
                              "Coefficient alpha of the artificial viscosity (a pair of two materials takes the "
                              "mean of their alpha and the mean of their c0).")), default_of(s, "fluid.alpha")), &MaterialSpec::alpha));
  s.back().at_most = 10.0;
  s.push_back(lands(defaults_to(nonnegative(key("materials[].kinematic_viscosity", VT::Real, "", "m^2/s",
                              "Kinematic viscosity nu of the laminar model (mu = rho nu on each side of a pair).")), default_of(s, "fluid.kinematic_viscosity")), &MaterialSpec::nu));
  s.back().at_most = 1e3;
  // [physics]
  s.push_back(range(per_dim(key("physics.gravity", VT::RealArray, "[0, -9.81] in 2-D, [0, 0, -9.81] in 3-D", "m/s^2",
                                "Body force per unit mass.")), -1e4, 1e4));
  // [sph]
  s.push_back(lands(required(at_most(positive(key("sph.dp", VT::Real, "", "m", "Initial particle spacing: each geometry block is filled on a lattice of its own fitted to its bounds, (i + 1/2) times a spacing within dp / (2 L) of dp along a side of length L, so that the block fills exactly its written extent.")), 1e4)), &CaseSpec::dp));
  s.push_back(one_of(defaults_to(choices(key("sph.kernel", VT::String, "", "",
                          "Smoothing kernel: `wendland_c2`, `wendland_c4` (support 2h), `cubic_spline` (2h), `quintic_spline` (3h)."),
                      {"wendland_c2", "wendland_c4", "cubic_spline", "quintic_spline"}), std::string("wendland_c2")), {KernelKind::WendlandC2, KernelKind::WendlandC4, KernelKind::CubicSpline, KernelKind::QuinticSpline}, &CaseSpec::kernel));
  s.push_back(lands(defaults_to(range(key("sph.h_over_dp", VT::Real, "", "-", "Smoothing length h as a multiple of dp."), 0.5, 4), 1.5), &CaseSpec::h_over_dp));
  s.push_back(one_of(defaults_to(choices(key("sph.density", VT::String, "", "",
                          "How density evolves: `continuity` (seed eq. 12c) or `summation` (seed eq. 3)."),
                      {"continuity", "summation"}), std::string("continuity")), {DensityKind::Continuity, DensityKind::Summation}, &CaseSpec::density));
  s.push_back(one_of(choices(key("sph.density_diffusion", VT::String, "`fourtakas` (wcsph), `none` (riemann, isph)", "",
                          "Density diffusion term (seed eq. 19): `molteni` (Molteni & Colagrossi 2009), `antuono` "
                          "(Antuono et al. 2012, renormalised gradient), `fourtakas` (Fourtakas et al. 2019, hydrostatic part removed) or `none`. "
                          "WCSPH only: Riemann SPH diffuses density through its solver, ISPH keeps it constant."),
                      {"none", "molteni", "antuono", "fourtakas"}), {DiffusionKind::None, DiffusionKind::Molteni, DiffusionKind::Antuono, DiffusionKind::Fourtakas}, &CaseSpec::diffusion));
  s.push_back(lands(defaults_to(range(key("sph.delta", VT::Real, "", "-", "Coefficient delta of the density diffusion term."), 0, 1), 0.1), &CaseSpec::delta));
  s.push_back(lands(defaults_to(nonnegative(key("sph.density_filter_every", VT::Integer, "", "steps",
                              "Apply the Shepard density filter (seed eq. 18) every N steps; 0 turns it off.")), 0LL), &CaseSpec::filter_every));
  s.back().at_most = 1e9;
  s.push_back(one_of(defaults_to(choices(key("sph.scheme", VT::String, "", "",
                          "Formulation: `wcsph` (weakly compressible SPH, seed eqs. 11-13), `riemann` (weakly compressible with "
                          "the pressure and velocity of each pair from a Riemann solver, seed eqs. 20-21; Zhang, Hu & Adams 2017) "
                          "or `isph` (incompressible SPH, projection method, seed eqs. 22-23; Cummins & Rudman 1999, Lind et al. 2012)."),
                      {"wcsph", "riemann", "isph"}), std::string("wcsph")), {SchemeKind::Wcsph, SchemeKind::Riemann, SchemeKind::Isph}, &CaseSpec::scheme));
  s.push_back(one_of(defaults_to(choices(key("sph.riemann_solver", VT::String, "", "",
                          "Riemann SPH: `zhang_limited` (linearised acoustic solver with the low-dissipation limiter of "
                          "Zhang, Hu & Adams 2017, J. Comput. Phys. 335:605) or `parshikov_medin` (acoustic contact solution "
                          "with each side's impedance rho c, Parshikov & Medin 2002, J. Comput. Phys. 180:358)."),
                      {"zhang_limited", "parshikov_medin"}), std::string("zhang_limited")), {RiemannSolverKind::ZhangLimited, RiemannSolverKind::ParshikovMedin}, &CaseSpec::riemann_solver));
  s.push_back(lands(defaults_to(nonnegative(key("sph.riemann_eta", VT::Real, "", "-",
                              "Riemann SPH, `zhang_limited`: eta of the limiter beta = min(eta max(U_L - U_R, 0), c0) "
                              "(Zhang et al. 2017, eq. 11); 0 removes the dissipation.")), 3.0), &CaseSpec::riemann_eta));
  s.push_back(lands(defaults_to(key("sph.riemann_hydrostatic_correction", VT::Boolean, "", "",
                  "Riemann SPH: take the pressure jump P_L - P_R of the star velocity U* (the solver's density "
                  "diffusion) without its hydrostatic part rho0 g.(x_a - x_b), as Fourtakas et al. (2019) do for "
                  "delta-SPH's diffusion. In still water the whole jump is hydrostatic and, where the kernel "
                  "is cut by the free surface, its sum drives a slow flow that the low-dissipation solver does not "
                  "damp (docs/formulations.md). Zero without gravity. false: the solver as Zhang et al. (2017) "
                  "publish it."), false), &CaseSpec::riemann_hydrostatic_correction));
  // [isph]
  s.push_back(one_of_at<CaseSpec>(defaults_to(choices(key("isph.solver", VT::String, "", "",
                          "Krylov solver of the pressure Poisson equation (seed eq. 22c): `bicgstab` (Eigen's BiCGSTAB) or `gmres` (restarted GMRES)."),
                      {"bicgstab", "gmres"}), std::string("bicgstab")), {LinearSolverKind::BiCGSTAB, LinearSolverKind::GMRES}, [](CaseSpec& t) -> auto& { return t.pressure_solver.solver; }));
  s.push_back(one_of_at<CaseSpec>(defaults_to(choices(key("isph.preconditioner", VT::String, "", "",
                          "Preconditioner: `ilut` (incomplete LU with threshold, Saad 1994; its factorisation and triangular solves run on one "
                          "thread) or `jacobi` (diagonal: more iterations, each on every thread; in 2-D on 2 threads the faster of "
                          "the two, but BiCGSTAB with it broke down in the cavity at L/dp = 50, docs/performance.md)."),
                      {"ilut", "jacobi"}), std::string("ilut")), {PreconditionerKind::IncompleteLU, PreconditionerKind::Jacobi}, [](CaseSpec& t) -> auto& { return t.pressure_solver.preconditioner; }));
  s.push_back(one_of(defaults_to(choices(key("isph.laplacian", VT::String, "", "",
                          "Laplacian of the pressure Poisson equation: `morris` (seed eq. 10 as it stands) or `consistent` "
                          "(seed eq. 10 minus its linear part by the renormalised gradient, exact for linear fields where the "
                          "support is cut, at the free surface; Schwaiger 2008, Fatehi & Manzari 2011). With `morris` a "
                          "hydrostatic column's top layers drift (docs/formulations.md)."),
                      {"consistent", "morris"}), std::string("consistent")), {PpeLaplacian::Consistent, PpeLaplacian::Morris}, &CaseSpec::ppe_laplacian));
  s.push_back(one_of(defaults_to(choices(key("isph.surface_condition", VT::String, "", "",
                          "The free surface of the pressure equation: `dirichlet` (p = 0 on the particles the free-surface "
                          "criterion flags, Lind et al. 2012) or `missing_volume` (every fluid particle an unknown, the part "
                          "of its support that no particle fills taken as air at p = 0, and no divergence source on the "
                          "flagged particles: a particle flagged inside the water takes about its neighbours' pressure instead "
                          "of being a p = 0 pocket; docs/formulations.md)."),
                      {"dirichlet", "missing_volume"}), std::string("dirichlet")), {PpeSurface::Dirichlet, PpeSurface::MissingVolume}, &CaseSpec::ppe_surface));
  s.push_back(lands(defaults_to(key("isph.gradient_min_eigenvalue", VT::Real, "", "-",
                  "The correction step's pressure gradient is renormalised (Bonet & Lok 1999) only where the smallest "
                  "eigenvalue of the renormalisation matrix is at least this, and taken as it stands elsewhere: 1 inside "
                  "the water, about 0.5 on a straight surface's top layer, less on a thin jet, a splash or a particle "
                  "that left the water, where the renormalisation multiplies the gradient by its inverse. 0: "
                  "renormalised everywhere (docs/formulations.md measures 0.1, 0.25 and 0.5 on the dam break)."), 0.0), &CaseSpec::isph_gradient_min_eigenvalue));
  s.back().at_least = 0.0;
  s.back().at_most = 0.99;
  s.push_back(one_of(defaults_to(choices(key("isph.position_update", VT::String, "", "",
                          "The position at the end of a step: `average` (seed eq. 22e, r^{n+1} = r^n + dt (u^n + u^{n+1}) / 2) "
                          "or `corrected` (r^{n+1} = r^n + dt u^{n+1}, the corrected, divergence-free velocity alone; on the "
                          "dam break it carries ISPH further, docs/formulations.md)."),
                      {"average", "corrected"}), std::string("average")), {IsphPositionUpdate::Average, IsphPositionUpdate::Corrected}, &CaseSpec::isph_position_update));
  s.push_back(lands_at<CaseSpec>(defaults_to(key("isph.tolerance", VT::Real, "", "-",
                  "Relative residual |A p - b| / |b| at which the pressure solve stops."), 1e-6), [](CaseSpec& t) -> auto& { return t.pressure_solver.tolerance; }));
  s.back().greater_than = 0.0;
  s.back().at_most = 0.1;
  s.push_back(lands_at<CaseSpec>(defaults_to(key("isph.max_iterations", VT::Integer, "", "-",
                  "Iterations after which a solve counts as failed (isph.retry; when the last retry fails too, the run stops with the step, residual and iterations, and the last checkpoint is kept)."), 1000LL), [](CaseSpec& t) -> auto& { return t.pressure_solver.max_iterations; }));
  s.back().at_least = 1.0;
  s.back().at_most = 1e7;
  s.push_back(lands(defaults_to(key("isph.guard_limit", VT::Boolean, "", "",
                  "With walls.guard = \"lennard_jones\": the guard's velocity change over a step is at most 2 |u| + "
                  "sqrt(D), an elastic bounce's, so that a particle that enters its range within one of ISPH's long "
                  "steps is not thrown out at many times its speed (docs/formulations.md)."), false), &CaseSpec::isph_guard_limit));
  s.push_back(lands_at<CaseSpec>(defaults_to(key("isph.retry", VT::Boolean, "", "",
                  "A solve that does not converge within isph.max_iterations, or whose BiCGSTAB breaks down, is solved "
                  "again from the same initial guess with the settings not in use, one change at a time: the incomplete LU "
                  "(its default drop tolerance and fill) in place of Jacobi, then GMRES in place of BiCGSTAB. Each step's "
                  "retries are counted in probes/solver.csv. false: the first failure stops the run."), true), [](CaseSpec& t) -> auto& { return t.pressure_solver.retry; }));
  s.push_back(lands_at<CaseSpec>(defaults_to(range(key("isph.gmres_restart", VT::Integer, "", "-", "GMRES: Krylov vectors kept before a restart."), 1, 1e4), 30LL), [](CaseSpec& t) -> auto& { return t.pressure_solver.gmres_restart; }));
  s.push_back(lands_at<CaseSpec>(defaults_to(key("isph.ilut_drop_tolerance", VT::Real, "", "-",
                  "ILUT: entries of the factors smaller than this times their row's norm are dropped. Smaller: a "
                  "closer factorisation, fewer iterations, more time per step (docs/performance.md)."), 1e-4), [](CaseSpec& t) -> auto& { return t.pressure_solver.ilut_drop_tolerance; }));
  s.back().greater_than = 0.0;
  s.back().at_most = 0.5;
  s.push_back(lands_at<CaseSpec>(defaults_to(key("isph.ilut_fill_factor", VT::Integer, "", "-",
                  "ILUT: the most nonzeros each row of L and of U keeps, as a multiple of the matrix row's."), 10LL), [](CaseSpec& t) -> auto& { return t.pressure_solver.ilut_fill_factor; }));
  s.back().at_least = 1.0;
  s.back().at_most = 1000.0;
  // [free_surface]
  s.push_back(one_of(defaults_to(choices(key("free_surface.criterion", VT::String, "", "",
                          "How ISPH and shifting find free-surface particles: `divergence` (div r below the threshold, Lind et al. 2012) "
                          "or `eigenvalue` (smallest eigenvalue of the renormalisation matrix below the threshold, Doring 2005; "
                          "the first step of Marrone et al. 2010) or `marrone` (Marrone et al. 2010 in full: the eigenvalue, and "
                          "between 0.2 and the threshold a scan of the region along the surface normal for neighbours, walls "
                          "included)."),
                      {"divergence", "eigenvalue", "marrone"}), std::string("divergence")), {FreeSurfaceCriterion::Divergence, FreeSurfaceCriterion::Eigenvalue, FreeSurfaceCriterion::Marrone}, &CaseSpec::free_surface_criterion));
  s.push_back(lands(positive(key("free_surface.threshold", VT::Real, "1.5 (2-D) or 2.4 (3-D) for `divergence`, 0.75 for `eigenvalue` and `marrone`", "-",
                           "A fluid particle is at the free surface where its indicator is below this (inside the fluid div r = D, lambda = 1; "
                           "on a lattice's top layer at h = 1.5 dp about 1.24 (2-D) or 2.0 (3-D), and 0.5).")), &CaseSpec::free_surface_threshold));
  // [shifting]
  s.push_back(one_of(defaults_to(choices(key("shifting.model", VT::String, "", "",
                          "Particle shifting after each step: `none` or `lind` (Fickian shifting of Lind et al. 2012, seed eq. 24, "
                          "delta r = -D grad C, no shift across the free surface; velocity and density follow by a Taylor correction). "
                          "With wcsph, riemann and isph."),
                      {"none", "lind"}), std::string("none")), {ShiftingModel::None, ShiftingModel::Lind}, &CaseSpec::shifting));
  s.push_back(lands(defaults_to(range(key("shifting.coefficient", VT::Real, "", "-",
                        "A in the diffusion coefficient D = A h |u| dt of the shift (Skillen et al. 2013; 1 to 6 is usual)."),
                    0, 10), 2.0), &CaseSpec::shifting_coefficient));
  // [turbulence]
  s.push_back(one_of_at<CaseSpec>(defaults_to(choices(key("turbulence.model", VT::String, "", "",
                          "A turbulence model, its stress added to the laminar viscosity's (docs/formulations.md, \"Turbulence\"): "
                          "`none`, `sps` (the sub-particle-scale stress of Dalrymple & Rogers 2006: Smagorinsky's eddy viscosity "
                          "(C_s dp)^2 |S| in a stress tensor, a large-eddy simulation in 3-D) or `mixing_length` (Prandtl's eddy "
                          "viscosity l^2 |S|, l = kappa y with van Driest's damping, y the distance to the nearest wall, its "
                          "stress 2 nu_t S in the same divergence) or `k_epsilon` (the standard k-epsilon model, Launder & "
                          "Spalding 1974, Violeau & Issa 2007: k and epsilon transported by each particle, nu_t = C_mu k^2/eps; "
                          "with turbulence.wall_function = \"spalding\"). With sph.scheme = \"wcsph\" or \"riemann\", "
                          "fluid.viscosity = \"laminar\" and one material."),
                      {"none", "sps", "mixing_length", "k_epsilon"}), std::string("none")),
                     {TurbulenceModel::None, TurbulenceModel::Sps, TurbulenceModel::MixingLength, TurbulenceModel::KEpsilon},
                     [](CaseSpec& t) -> auto& { return t.turbulence.model; }));
  s.push_back(lands_at<CaseSpec>(defaults_to(range(key("turbulence.smagorinsky", VT::Real, "", "-",
                          "SPS: Smagorinsky's constant C_s (Dalrymple & Rogers 2006 take 0.12)."), 0, 1), 0.12),
                      [](CaseSpec& t) -> auto& { return t.turbulence.smagorinsky; }));
  s.back().greater_than = 0.0;
  s.push_back(lands_at<CaseSpec>(defaults_to(range(key("turbulence.blin", VT::Real, "", "-",
                          "SPS: the constant C_I of the isotropic part -2/3 C_I dp^2 |S|^2 of the stress (Blin et al. 2003; 0.0066)."), 0, 1), 0.0066),
                      [](CaseSpec& t) -> auto& { return t.turbulence.blin; }));
  s.push_back(lands_at<CaseSpec>(defaults_to(range(key("turbulence.kappa", VT::Real, "", "-",
                          "Von Karman's constant: the mixing length's l = kappa y, and the wall function's law of the wall."), 0, 1), 0.41),
                      [](CaseSpec& t) -> auto& { return t.turbulence.kappa; }));
  s.back().greater_than = 0.0;
  s.push_back(lands_at<CaseSpec>(defaults_to(range(key("turbulence.van_driest", VT::Real, "", "-",
                          "Mixing length: A+ of van Driest's damping 1 - exp(-y+/A+), y+ from the local friction velocity "
                          "sqrt((nu + nu_t)|S|); 0: no damping."), 0, 1000), 26.0),
                      [](CaseSpec& t) -> auto& { return t.turbulence.van_driest; }));
  s.push_back(lands_at<CaseSpec>(positive(key("turbulence.max_length", VT::Real, "no limit", "m",
                          "Mixing length: the largest mixing length l_max (Escudier: 0.09 times a boundary layer's thickness, "
                          "a channel's half height).")),
                      [](CaseSpec& t) -> auto& { return t.turbulence.max_length; }));
  s.push_back(lands_at<CaseSpec>(positive(key("turbulence.initial_k", VT::Real, "", "m^2/s^2",
                          "k-epsilon: the fluid's turbulent kinetic energy k at the start (e.g. 1.5 (I U)^2 for a turbulence "
                          "intensity I of a speed U).")),
                      [](CaseSpec& t) -> auto& { return t.turbulence.initial_k; }));
  s.push_back(lands_at<CaseSpec>(positive(key("turbulence.initial_epsilon", VT::Real, "", "m^2/s^3",
                          "k-epsilon: its dissipation rate epsilon at the start (e.g. C_mu^0.75 k^1.5 / l for a length scale l "
                          "of the large eddies).")),
                      [](CaseSpec& t) -> auto& { return t.turbulence.initial_epsilon; }));
  s.push_back(one_of_at<CaseSpec>(defaults_to(choices(key("turbulence.wall_function", VT::String, "", "",
                          "How the walls take their shear: `none` (from the no-slip wall condition: the wall layer resolved, "
                          "y+ of the first particles about 1) or `spalding` (Spalding's 1961 law of the wall for the fluid beside "
                          "each wall particle, through the sublayer, buffer and log layers, carried as the wall particles' shear "
                          "stress; needs walls.slip = \"free_slip\", which the law replaces)."),
                      {"none", "spalding"}), std::string("none")),
                     {WallFunction::None, WallFunction::Spalding},
                     [](CaseSpec& t) -> auto& { return t.turbulence.wall_function; }));
  s.push_back(lands_at<CaseSpec>(defaults_to(range(key("turbulence.log_law_b", VT::Real, "", "-",
                          "Wall function: B of the law of the wall u+ = ln(y+)/kappa + B (with turbulence.kappa)."), 0, 20), 5.2),
                      [](CaseSpec& t) -> auto& { return t.turbulence.log_law_b; }));
  // [time]
  s.push_back(one_of(defaults_to(choices(key("time.integrator", VT::String, "", "",
                          "Time integration: `symplectic` (position-Verlet predictor-corrector, two evaluations a step), "
                          "`leapfrog` (kick-drift-kick, seed eq. 14) or `verlet` (Monaghan 1992, Euler every N steps)."),
                      {"symplectic", "leapfrog", "verlet"}), std::string("symplectic")), {IntegratorKind::Symplectic, IntegratorKind::Leapfrog, IntegratorKind::Verlet}, &CaseSpec::integrator));
  s.push_back(lands(key("time.cfl", VT::Real, "0.2 (wcsph, riemann), 0.05 (isph)", "-",
                  "CFL number of the adaptive time step (seed eq. 38). ISPH: C of dt = C h / |u|max, smaller by default: "
                  "larger values leave the Taylor-Green vortex unstable or its decay too slow (`seiche validate "
                  "taylor_green`, the variants of its ISPH section; docs/formulations.md)."), &CaseSpec::cfl));
  s.back().greater_than = 0.0;
  s.back().at_most = 1.0;
  s.push_back(lands(defaults_to(range(key("time.verlet_euler_every", VT::Integer, "", "steps", "Verlet: take an Euler step every N steps."), 1, 1e9), 40LL), &CaseSpec::verlet_euler_every));
  s.push_back(lands(at_most(positive(key("time.dt_max", VT::Real, "no limit", "s", "Upper bound of the time step.")), 1e9), &CaseSpec::dt_max));
  s.push_back(lands(defaults_to(key("time.compensated_sums", VT::Boolean, "", "",
                  "WCSPH and Riemann SPH: each density and position update a compensated (Kahan) sum, so that "
                  "a slow flow's increments below half a unit in the last place (in single precision 3e-5 kg/m^3 "
                  "of a density of 1000, 3e-8 m of a position of 0.5 m) add up instead of being rounded away; "
                  "1 + D more numbers per particle (2 + D with Verlet)."), false), &CaseSpec::compensated_sums));
  // [contact]
  s.push_back(lands_at<CaseSpec>(at_most(positive(key("contact.stiffness", VT::Real, "", "N/m (2-D: N/m per m)",
                  "Contact between floating bodies and with the fixed wall blocks (boundaries/body_contact.hpp): the "
                  "[contact] table turns it on. Stiffness k of the normal spring per contact point, F_n = k delta - c_n "
                  "v_n; the contact's period 2 pi sqrt(m / k) should span twenty time steps or more (seiche check prints "
                  "it). Bullet finds the contacts.")), 1e15), [](CaseSpec& c) -> auto& { return c.contact.stiffness; }));
  s.push_back(lands_at<CaseSpec>(defaults_to(range(key("contact.restitution", VT::Real, "", "-",
                  "The normal velocity's ratio after and before a collision (sets the normal dashpot)."), 0.01, 1.0), 0.5),
                  [](CaseSpec& c) -> auto& { return c.contact.restitution; }));
  s.push_back(lands_at<CaseSpec>(defaults_to(at_most(nonnegative(key("contact.friction", VT::Real, "", "-",
                  "Coulomb's friction coefficient mu of the tangential force, at most mu F_n.")), 100.0), 0.3),
                  [](CaseSpec& c) -> auto& { return c.contact.friction; }));
  // [walls]
  s.push_back(one_of(defaults_to(choices(key("walls.model", VT::String, "", "",
                          "Wall condition for wall particles: `adami` (dummy particles, Adami et al. 2012), "
                          "`dynamic` (dynamic boundary particles, Crespo et al. 2007) or `repulsive` (boundary "
                          "particles that only push the fluid, Monaghan & Kajtar 2009; WCSPH and Riemann SPH, "
                          "continuity density)."),
                      {"adami", "dynamic", "repulsive"}), std::string("adami")), {WallKind::Adami, WallKind::Dynamic, WallKind::Repulsive}, &CaseSpec::walls));
  s.push_back(one_of(defaults_to(choices(key("walls.slip", VT::String, "", "",
                          "`no_slip` or `free_slip` (walls exert no viscous force)."),
                      {"no_slip", "free_slip"}), std::string("no_slip")), {true, false}, &CaseSpec::no_slip));
  s.push_back(one_of(defaults_to(choices(key("walls.ghost_velocity", VT::String, "", "",
                          "No-slip `adami` walls: the velocity a wall particle shows the viscous term. `mean`: twice "
                          "the wall's velocity minus the fluid's kernel-weighted mean (Adami et al. 2012, eq. 22-23); "
                          "`extrapolated`: the linear profile through the wall's velocity at the wall surface and the "
                          "fluid's mean at its centroid, read at the wall particle's depth (Morris et al. 1997's "
                          "extrapolation across the wall)."),
                      {"mean", "extrapolated"}), std::string("mean")), {GhostVelocity::Mean, GhostVelocity::Extrapolated}, &CaseSpec::ghost_velocity));
  s.push_back(lands(positive(key("walls.repulsion_k", VT::Real, "sound_speed^2 / 400 (fluid.max_speed^2 / 4)", "m^2/s^2",
                           "`repulsive` walls: K of Monaghan & Kajtar (2009), eq. 3.1, the strength of the wall "
                           "force (they take g D for still water of depth D). The wall's push is bounded (about "
                           "5.6 K / dp against a straight wall), so with K too small the fluid passes through where "
                           "it presses hard; with K larger the fluid keeps a wider gap from the wall and is thrown "
                           "off it at the start. The default, g H / 2 for max_speed = sqrt(2 g H), is the middle of "
                           "the range that held the still tank and the dam break (docs/boundaries.md).")), &CaseSpec::repulsion_k));
  s.push_back(lands(defaults_to(key("walls.repulsion_beta", VT::Integer, "", "-",
                  "`repulsive` walls: beta of Monaghan & Kajtar (2009), the fluid's spacing dp over the wall "
                  "particles': each wall block becomes one layer of wall particles at spacing dp / beta along "
                  "its surface (solid blocks inside it, hollow ones on the fluid's side). At beta = 1 the "
                  "force along a straight wall varies by 2 %, at 2 by 0.2 % (h = 2 dp)."), 2LL), &CaseSpec::repulsion_beta));
  s.back().at_least = 1.0;
  s.back().at_most = 16.0;
  s.push_back(one_of(defaults_to(choices(key("walls.guard", VT::String, "", "",
                          "`adami` and `dynamic` walls: `lennard_jones` adds the short-range boundary force of "
                          "Monaghan (1994), D [(r0/r)^12 - (r0/r)^4] r / r^2 within r0 = 0.75 dp of each wall "
                          "particle, a guard against fluid passing into the wall; zero for fluid on its side of "
                          "the wall surface (at least dp from every wall particle on the lattice)."),
                      {"none", "lennard_jones"}), std::string("none")), {false, true}, &CaseSpec::wall_guard));
  s.push_back(lands(positive(key("walls.guard_strength", VT::Real, "sound_speed^2 / 100 (fluid.max_speed^2)", "m^2/s^2",
                           "With walls.guard = \"lennard_jones\": D of Monaghan (1994), the guard's strength (he "
                           "takes it of the order of the square of the largest speed).")), &CaseSpec::guard_strength));
  // [domain]
  s.push_back(per_dim(key("domain.min", VT::RealArray, "bounding box of the particles, grown by domain.margin", "m",
                          "Lower corner of the computational domain: it must hold every particle the geometry makes (an error names any outside); particles that leave it during the run are removed.")));
  s.push_back(per_dim(key("domain.max", VT::RealArray, "bounding box of the particles, grown by domain.margin", "m",
                          "Upper corner of the computational domain.")));
  s.push_back(lands(defaults_to(nonnegative(key("domain.margin", VT::Real, "", "-",
                              "When min/max are not given: growth of the particles' bounding box on each side, as a fraction of its size.")), 0.1), &CaseSpec::domain_margin));
  s.push_back(choices(key("domain.periodic", VT::StringArray, "[]", "",
                          "Periodic axes, e.g. [\"x\"]; domain.min and domain.max must then be given."),
                      {"x", "y", "z"}));
  // [[geometry]]
  s.push_back(key("geometry", VT::TableArray, "", "",
                  "Geometry blocks, filled in order, each on its own lattice fitted to its bounds (anchored at their lower corner, the spacing along each axis the extent over the whole number of spacings nearest dp: a box's faces land where they are written and it fills its written volume at any dp); later blocks override earlier ones where they overlap, taking the earlier blocks' particles in their material and within 3/4 dp of their particles (a void: what it covers)."));
  s.push_back(one_of(required(choices(key("geometry[].shape", VT::String, "", "",
                                   "`box`, `disc` (2-D), `sphere` (3-D), `cylinder` (3-D), `mesh` (3-D: a closed triangle mesh from a file) "
                                   "or `heightmap` (a bed: what lies below heights from a file)."),
                               {"box", "disc", "sphere", "cylinder", "mesh", "heightmap"})), {ShapeKind::Box, ShapeKind::Sphere, ShapeKind::Sphere, ShapeKind::Cylinder, ShapeKind::Mesh, ShapeKind::HeightMap}, &GeometryBlock::shape));
  s.push_back(lands(key("geometry[].name", VT::String, "", "",
                  "A name for the block, by which a probe's `on` attaches to its faces (letters, digits, `_` and `-`; "
                  "unique)."), &GeometryBlock::name));
  s.push_back(one_of(required(choices(key("geometry[].kind", VT::String, "", "",
                                   "`fluid`, `wall` (wall particles) or `void` (removes what earlier blocks put there)."),
                               {"fluid", "wall", "void"})), {BlockKind::Fluid, BlockKind::Wall, BlockKind::Void}, &GeometryBlock::kind));
  s.push_back(per_dim(key("geometry[].min", VT::RealArray, "", "m", "Box: lower corner.")));
  s.push_back(per_dim(key("geometry[].max", VT::RealArray, "", "m", "Box: upper corner.")));
  s.push_back(per_dim(key("geometry[].center", VT::RealArray, "", "m", "Disc, sphere: centre.")));
  s.push_back(lands(positive(key("geometry[].radius", VT::Real, "", "m", "Disc, sphere, cylinder: radius.")), &GeometryBlock::radius));
  s.push_back(per_dim(key("geometry[].start", VT::RealArray, "", "m", "Cylinder: centre of the first end face.")));
  s.push_back(per_dim(key("geometry[].end", VT::RealArray, "", "m", "Cylinder: centre of the second end face.")));
  s.push_back(lands(key("geometry[].file", VT::String, "", "",
                  "Mesh: the file, relative to the case file: STL (ASCII or binary), OBJ, OFF or PLY, in the units `scale` "
                  "turns into metres; a closed surface of triangles with outward normals (docs/user-guide.md, \"Meshes\"). "
                  "Heightmap: in 2-D a CSV profile of x, z pairs (m), in 3-D an ESRI ASCII grid (.asc) of heights z(x, y) "
                  "(docs/user-guide.md, \"Beds from heights\")."),
                  &GeometryBlock::mesh_file));
  s.push_back(lands(key("geometry[].bottom", VT::Real, "the lowest height less the kernel support", "m",
                  "Heightmap: the shape's lowest height (it is what lies between `bottom` and the surface)."),
                  &GeometryBlock::bottom));
  s.push_back(lands_at<GeometryBlock>(defaults_to(at_most(positive(key("geometry[].scale", VT::Real, "", "-",
                  "Mesh: factor from the file's units to metres (0.001 for a file in millimetres), applied first.")), 1e6), 1.0),
                  [](GeometryBlock& g) -> auto& { return g.mesh_transform.scale; }));
  s.push_back(per_dim(key("geometry[].rotate", VT::RealArray, "[0, 0, 0]", "degrees",
                  "Mesh: rotations about the x, y and z axes through the origin, in that order, after the scale.")));
  s.push_back(per_dim(key("geometry[].translate", VT::RealArray, "[0, 0, 0]", "m", "Mesh: translation, applied last.")));
  s.push_back(lands(defaults_to(key("geometry[].repair", VT::Boolean, "", "",
                  "Mesh: reverse the normals of a surface that is inside out, and orient triangles that disagree, instead "
                  "of refusing the file."), false), &GeometryBlock::mesh_repair));
  s.push_back(one_of(defaults_to(choices(key("geometry[].fill", VT::String, "", "",
                          "`solid` fills the shape; `hollow` makes a shell of `layers` lattice layers."),
                      {"solid", "hollow"}), std::string("solid")), {Fill::Solid, Fill::Hollow}, &GeometryBlock::fill));
  s.push_back(lands(key("geometry[].layers", VT::Integer, "enough to cover the kernel support (ceil(support/dp))", "-",
                  "Hollow blocks: shell thickness in lattice layers."), &GeometryBlock::layers));
  s.back().at_least = 1.0;
  s.back().at_most = 1000.0;
  s.push_back(one_of(defaults_to(choices(key("geometry[].side", VT::String, "", "",
                          "Hollow blocks: shell `outside` the surface (a container whose inner faces are the shape's faces) or `inside` it."),
                      {"outside", "inside"}), std::string("outside")), {Side::Outside, Side::Inside}, &GeometryBlock::side));
  s.push_back(choices(key("geometry[].open", VT::StringArray, "[]", "",
                          "Hollow blocks: faces left open, e.g. [\"+y\"] for a 2-D tank open at the top; cylinders: \"start\", \"end\"."),
                      {"-x", "+x", "-y", "+y", "-z", "+z", "start", "end"}));
  s.push_back(per_dim(key("geometry[].velocity", VT::ExpressionArray, "zero", "m/s",
                          "Fluid blocks: initial velocity, each component a number or an expression of the position x, y, z "
                          "(m), e.g. [\"-cos(2*pi*x)*sin(2*pi*y)\", \"sin(2*pi*x)*cos(2*pi*y)\"] (the muparser syntax: "
                          "+ - * / ^, pi, sin, cos, exp, sqrt, abs, min, max, ...).")));
  s.push_back(key("geometry[].pressure", VT::Expression, "none (see hydrostatic)", "Pa",
                  "Fluid blocks: initial pressure above fluid.background_pressure, a number or an expression of x, y, z "
                  "(density from the state equation); in place of the hydrostatic pressure, so hydrostatic is then false."));
  s.push_back(key("geometry[].material", VT::String, "fluid.name (the [fluid] material)", "",
                  "Fluid and wall blocks: the material of the block's particles, fluid.name or the name of one of "
                  "the [[materials]]: their reference density, state equation and viscosity coefficients. A wall's "
                  "density follows from its extrapolated pressure by its own material's state equation."));
  s.push_back(lands(key("geometry[].hydrostatic", VT::Boolean, "true (false when pressure is given)", "",
                  "Fluid blocks: start from hydrostatic pressure (density from the particle's material's state "
                  "equation): at each particle, the weight of the fluid above it in its vertical column of the "
                  "block's lattice, up to the free surface half a spacing above the column's top particle (a "
                  "box's written top), each layer with its own material's density, whichever block it belongs "
                  "to: fluid of another block just above a column's top adds its pressure (so layered blocks "
                  "start with the piecewise hydrostatic pressure, continuous from layer to layer). A gap in the "
                  "column (a wall, a void) ends it. With gravity along no axis, each block lies under its own "
                  "highest particle."), &GeometryBlock::hydrostatic));
  s.push_back(lands(defaults_to(nonnegative(key("geometry[].jitter", VT::Real, "", "dp",
                              "Fluid blocks: each particle is moved off its lattice site by a random amount of at most "
                              "jitter dp along each axis (uniform, the same for a given seed on every machine and thread "
                              "count). A tiny jitter (1e-6) measures how far a result depends on round-off: runs that differ "
                              "only in the seed differ as runs on different commits or compilers may (the cavity section of "
                              "docs/validation.md measures its scatter so).")), 0.0), &GeometryBlock::jitter));
  s.back().at_most = 0.25;
  s.push_back(lands(defaults_to(range(key("geometry[].seed", VT::Integer, "", "-", "Fluid blocks with a jitter: its random seed."), 0, 2147483647), 1LL), &GeometryBlock::seed));
  s.push_back(one_of_at<GeometryBlock>(defaults_to(choices(key("geometry[].motion.type", VT::String, "", "",
                          "Wall blocks: prescribed motion: `none`, `linear` (translation at constant velocity), `sinusoidal` "
                          "(d(t) = A [sin(2 pi f (t - t0) + phase) - sin(phase)]), `sliding` (the wall stays in place but "
                          "its surface moves at `velocity`: a driven lid, a belt) or `piston_wave` (a piston wave maker: "
                          "the block moves along x with the stroke that makes a regular wave of `wave_height` and "
                          "`period` in `water_depth`, by first-order theory, its amplitude ramped up over `ramp`), `rotation` "
                          "(theta(t) = angle [sin(2 pi f (t - t0) + phase) - sin(phase)] about `axis` through `center`) or "
                          "`flap_wave` (a flap wave maker hinged at `center`, `hinge_height` above the bed: the rotation "
                          "whose stroke at the still-water level makes the regular wave, by first-order theory), "
                          "`solitary_wave` (a piston on Goring's path for a solitary wave of `wave_height` in "
                          "`water_depth`), `table` (a path and angles from a CSV time series: `file`, `time`, "
                          "`x`, `y`, `z` or `vx`, `vy`, `vz`, and `theta`, `stroke` or `omega`, or `roll`, `pitch`, `yaw`) "
                          "or `expression` (the same as expressions of t: `x`, `y`, `z`, `theta` or `roll`, `pitch`, `yaw`)."),
                      {"none", "linear", "sinusoidal", "sliding", "piston_wave", "rotation", "flap_wave", "solitary_wave", "table", "expression"}), std::string("none")), {MotionKind::None, MotionKind::Linear, MotionKind::Sinusoidal, MotionKind::Sliding, MotionKind::PistonWave, MotionKind::Rotation, MotionKind::FlapWave, MotionKind::SolitaryWave, MotionKind::Table, MotionKind::Expression}, [](GeometryBlock& t) -> auto& { return t.motion.kind; }));
  s.push_back(per_dim(key("geometry[].motion.center", VT::RealArray, "", "m", "Rotation and flap wave: a point of the axis (the hinge); "
                  "table and expression: the point the block turns about, carried by its path.")));
  s.push_back(per_dim(key("geometry[].motion.axis", VT::RealArray, "[0, 0, 1] (2-D: z)", "-",
                  "Rotation and flap wave, 3-D: the axis' direction (right-handed: a positive angle turns counter-clockwise "
                  "seen from its tip).")));
  s.push_back(lands_at<GeometryBlock>(range(key("geometry[].motion.angle", VT::Real, "", "degrees",
                  "Rotation: amplitude of theta(t)."), -360, 360), [](GeometryBlock& t) -> auto& { return t.motion.angle; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(at_most(nonnegative(key("geometry[].motion.hinge_height", VT::Real, "", "m",
                  "Flap wave: the hinge's height above the bed (0: hinged at the bed).")), 1e4), 0.0),
                  [](GeometryBlock& t) -> auto& { return t.motion.hinge_height; }));
  s.push_back(per_dim(key("geometry[].motion.velocity", VT::RealArray, "zero", "m/s", "Linear and sliding motion: velocity.")));
  s.push_back(per_dim(key("geometry[].motion.amplitude", VT::RealArray, "zero", "m", "Sinusoidal motion: amplitude vector A.")));
  s.push_back(lands_at<GeometryBlock>(at_most(positive(key("geometry[].motion.frequency", VT::Real, "", "Hz", "Sinusoidal motion: frequency f.")), 1e6), [](GeometryBlock& t) -> auto& { return t.motion.frequency; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(key("geometry[].motion.phase", VT::Real, "", "rad", "Sinusoidal motion: phase."), 0.0), [](GeometryBlock& t) -> auto& { return t.motion.phase; }));
  s.push_back(lands_at<GeometryBlock>(at_most(positive(key("geometry[].motion.wave_height", VT::Real, "", "m",
                  "Piston wave maker: height H of the regular wave to make. The paddle moves along x with the "
                  "stroke S = H / (H/S) of Biesel's first-order transfer function, H/S = 2 (cosh 2kh - 1) / "
                  "(sinh 2kh + 2kh) (Dean & Dalrymple 1991, eq. 6.20), k from the dispersion relation "
                  "omega^2 = g k tanh kh; `seiche check` shows the stroke and the wavelength. Refused above the "
                  "breaking limit H/L = 0.142 tanh kh (Miche 1944).")), 1e3),
                  [](GeometryBlock& t) -> auto& { return t.motion.wave_height; }));
  s.push_back(lands_at<GeometryBlock>(at_most(positive(key("geometry[].motion.period", VT::Real, "", "s",
                  "Piston wave maker: period T of the wave.")), 1e4),
                  [](GeometryBlock& t) -> auto& { return t.motion.period; }));
  s.push_back(lands_at<GeometryBlock>(at_most(positive(key("geometry[].motion.water_depth", VT::Real, "", "m",
                  "Piston wave maker: still-water depth h in front of the paddle.")), 1e4),
                  [](GeometryBlock& t) -> auto& { return t.motion.water_depth; }));
  s.push_back(lands_at<GeometryBlock>(at_most(nonnegative(key("geometry[].motion.ramp", VT::Real, "2 periods", "s",
                  "Piston wave maker: the time over which the paddle's amplitude grows from zero to its own "
                  "(a half-cosine ramp: no jump in the paddle's velocity or acceleration).")), 1e6),
                  [](GeometryBlock& t) -> auto& { return t.motion.ramp; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(nonnegative(key("geometry[].motion.start", VT::Real, "", "s", "Time t0 at which the motion starts.")), 0.0), [](GeometryBlock& t) -> auto& { return t.motion.start; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(range(key("geometry[].motion.order", VT::Integer, "", "-",
                  "Piston wave maker: 1 (first-order theory) or 2 (the stroke's second harmonic of Madsen 1971, which "
                  "cancels the free second-harmonic wave a sinusoidal stroke also makes; refused above the Ursell "
                  "number H L^2 / h^3 = 8 pi^2 / 3)."), 1, 2), 1LL),
                  [](GeometryBlock& t) -> auto& { return t.motion.order; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(key("geometry[].motion.absorption", VT::Boolean, "", "",
                  "Piston wave maker: active absorption (Schaffer & Klopman 2000, shallow-water form): the paddle adds "
                  "-sqrt(g/h) (eta - eta_target) to its velocity, eta read one kernel support in front of its wet (+x) "
                  "face, so that waves reflected back to it are absorbed instead of building up."), false),
                  [](GeometryBlock& t) -> auto& { return t.motion.absorbing; }));
  s.push_back(one_of_at<GeometryBlock>(choices(key("geometry[].motion.spectrum", VT::String, "", "",
                          "Piston and flap wave makers: irregular waves from this spectrum in place of a regular wave: "
                          "`jonswap` or `pierson_moskowitz`, of `significant_height` and `peak_period`, as `components` "
                          "harmonics over 0.5 to 3 times the peak frequency with random phases from `seed`, each given "
                          "its stroke by the paddle's first-order transfer function."),
                      {"jonswap", "pierson_moskowitz"}), {WaveSpectrum::Jonswap, WaveSpectrum::PiersonMoskowitz},
                      [](GeometryBlock& t) -> auto& { return t.motion.spectrum; }));
  s.push_back(lands_at<GeometryBlock>(at_most(positive(key("geometry[].motion.significant_height", VT::Real, "", "m",
                  "Irregular waves: the significant wave height Hs = 4 sqrt(m0).")), 1e3),
                  [](GeometryBlock& t) -> auto& { return t.motion.significant_height; }));
  s.push_back(lands_at<GeometryBlock>(at_most(positive(key("geometry[].motion.peak_period", VT::Real, "", "s",
                  "Irregular waves: the spectrum's peak period Tp.")), 1e4),
                  [](GeometryBlock& t) -> auto& { return t.motion.peak_period; }));
  s.push_back(lands_at<GeometryBlock>(range(key("geometry[].motion.gamma", VT::Real, "3.3 (jonswap)", "-",
                  "JONSWAP: the peak enhancement factor (1: Pierson-Moskowitz)."), 1, 20),
                  [](GeometryBlock& t) -> auto& { return t.motion.gamma; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(range(key("geometry[].motion.seed", VT::Integer, "", "-",
                  "Irregular waves: the seed of the random phases (the same series on every machine)."), 0, 2147483647), 1LL),
                  [](GeometryBlock& t) -> auto& { return t.motion.seed; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(range(key("geometry[].motion.components", VT::Integer, "", "-",
                  "Irregular waves: the number of harmonics (the series repeats after components / (2.5 fp) s)."), 16, 20000), 200LL),
                  [](GeometryBlock& t) -> auto& { return t.motion.components; }));
  s.push_back(lands_at<GeometryBlock>(key("geometry[].motion.file", VT::String, "", "",
                  "Table motion: a CSV file (beside the case file when relative) of samples over time, with a header "
                  "row naming its columns; '#' lines are comments. The block follows natural cubic splines through "
                  "the samples (continuous velocity and acceleration), from where it is written at the first row's "
                  "time, at rest before the first row and after the last."),
                  [](GeometryBlock& t) -> auto& { return t.motion.file; }));
  s.push_back(lands_at<GeometryBlock>(key("geometry[].motion.time", VT::String, "", "",
                  "Table motion: the header of the time column (s)."),
                  [](GeometryBlock& t) -> auto& { return t.motion.time_column; }));
  s.push_back(lands_at<GeometryBlock>(key("geometry[].motion.x", VT::String, "", "",
                  "Table motion: the header of the column of x positions (m); the block moves by their change from the "
                  "first row. Expression motion: x(t) (m), an expression of t (s), e.g. \"0.05*sin(2*pi*0.8*t)\"; the block "
                  "moves by x(t) - x(0). Sampled every 0.1 ms (or end_time / 200,000) into the same splines as a table."),
                  [](GeometryBlock& t) -> auto& { return t.motion.path_column[0]; }));
  s.push_back(lands_at<GeometryBlock>(key("geometry[].motion.y", VT::String, "", "", "Table motion: the column of y positions (m); "
                  "expression motion: y(t)."),
                  [](GeometryBlock& t) -> auto& { return t.motion.path_column[1]; }));
  s.push_back(lands_at<GeometryBlock>(key("geometry[].motion.z", VT::String, "", "", "Table motion, 3-D: the column of z positions "
                  "(m); expression motion: z(t)."),
                  [](GeometryBlock& t) -> auto& { return t.motion.path_column[2]; }));
  const char* rate_keys[3] = {"geometry[].motion.vx", "geometry[].motion.vy", "geometry[].motion.vz"};
  for (int d = 0; d < 3; ++d) {
    KeySpec v = key(rate_keys[d], VT::String, "", "",
                      fmt::format("Table motion{}: the column of {} velocities (m/s), in place of {}: the path is their "
                                  "integral from the first row (exact over their spline).", d == 2 ? ", 3-D" : "",
                                  "xyz"[d], "xyz"[d]));
    s.push_back(lands_at<GeometryBlock>(std::move(v), [d](GeometryBlock& t) -> auto& { return t.motion.rate_column[d]; }));
  }
  s.push_back(lands_at<GeometryBlock>(key("geometry[].motion.theta", VT::String, "", "",
                  "Table motion: the column of angles (degrees) about `axis` through `center`, the centre carried by the "
                  "x, y, z path. Expression motion: theta(t) (degrees)."),
                  [](GeometryBlock& t) -> auto& { return t.motion.angle_column; }));
  s.push_back(lands_at<GeometryBlock>(key("geometry[].motion.omega", VT::String, "", "",
                  "Table motion: the column of angular velocities (degrees/s) about `axis` through `center`, in place of "
                  "theta: the angle is their integral from the first row."),
                  [](GeometryBlock& t) -> auto& { return t.motion.angle_rate_column; }));
  const char* euler_keys[3] = {"geometry[].motion.roll", "geometry[].motion.pitch", "geometry[].motion.yaw"};
  for (int d = 0; d < 3; ++d) {
    KeySpec v = key(euler_keys[d], VT::String, "", "",
                      fmt::format("Table and expression motion, 3-D: the {} angle (degrees) about {} through `center` "
                                  "(a column, or an expression of t); the rotation is Rz(yaw) Ry(pitch) Rx(roll), each "
                                  "angle from its value at the start, in place of theta and axis.",
                                  d == 0 ? "roll" : d == 1 ? "pitch" : "yaw", "xyz"[d]));
    s.push_back(lands_at<GeometryBlock>(std::move(v), [d](GeometryBlock& t) -> auto& { return t.motion.euler_column[d]; }));
  }
  s.push_back(lands_at<GeometryBlock>(key("geometry[].motion.stroke", VT::String, "", "",
                  "Table motion of a flap: the column of its stroke (m), the displacement of the point `stroke_height` "
                  "from the hinge; the angle is asin(stroke / stroke_height)."),
                  [](GeometryBlock& t) -> auto& { return t.motion.stroke_column; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(range(key("geometry[].motion.time_shift", VT::Real, "", "s",
                  "Table motion: added to the table's times (a row at time t acts at t + time_shift): a measured "
                  "series whose paddle starts late starts the run sooner."), -1e6, 1e6), 0.0),
                  [](GeometryBlock& t) -> auto& { return t.motion.time_shift; }));
  s.push_back(lands_at<GeometryBlock>(defaults_to(range(key("geometry[].motion.scale", VT::Real, "", "-",
                  "Table motion: multiplies the x, y, z, theta and stroke columns (a unit, or -1 for a series measured "
                  "the other way)."), -1e6, 1e6), 1.0),
                  [](GeometryBlock& t) -> auto& { return t.motion.scale; }));
  s.push_back(lands_at<GeometryBlock>(at_most(positive(key("geometry[].motion.stroke_height", VT::Real, "", "m",
                  "Table motion of a flap: how far from the hinge the stroke column is measured.")), 1e4),
                  [](GeometryBlock& t) -> auto& { return t.motion.stroke_height; }));
  s.push_back(lands_at<GeometryBlock>(range(key("geometry[].body.density", VT::Real, "", "kg/m^3",
                  "Wall blocks: a floating body of this density (solid blocks): its mass is the density times the "
                  "volume of its particles (count x dp^D); it moves as a rigid body under the fluid's force and "
                  "gravity (boundaries/floating_body.hpp). WCSPH with Adami or dynamic walls."), 1e-3, 1e6),
                  [](GeometryBlock& t) -> auto& { return t.body.density; }));
  s.push_back(lands_at<GeometryBlock>(at_most(positive(key("geometry[].body.mass", VT::Real, "", "kg (kg/m in 2-D)",
                  "Wall blocks: a floating body of this mass, in place of body.density.")), 1e12),
                  [](GeometryBlock& t) -> auto& { return t.body.mass; }));
  s.push_back(choices(key("geometry[].body.fixed", VT::StringArray, "[]", "",
                  "Floating body: degrees of freedom held fixed: `x`, `y`, `z` (translation along an axis), `rotation`."),
                  {"x", "y", "z", "rotation"}));
  s.push_back(per_dim(key("geometry[].body.hinge", VT::RealArray, "", "m",
                  "Floating body: a fixed hinge, the point it turns about (2-D: about z; 3-D: about hinge_axis); its "
                  "angular acceleration is the moment about the hinge over its inertia about the hinge (a flap, a gate, a "
                  "pendulum).")));
  s.push_back(per_dim(key("geometry[].body.hinge_axis", VT::RealArray, "", "-",
                  "Floating body, 3-D, with a hinge: the hinge's axis (any length but zero).")));
  // [[spring]]
  s.push_back(key("spring", VT::TableArray, "", "",
                  "Linear springs with dashpots between a point of a floating body and a fixed anchor "
                  "(boundaries/floating_body.hpp): the force -(stiffness (L - rest_length) + damping dL/dt) along the "
                  "line acts at the point, which moves with the body (a sway-restrained model, a taut mooring). Each "
                  "spring's length and tension in probes/bodies.csv."));
  s.push_back(lands(required(range(key("spring[].block", VT::Integer, "", "-",
                  "The floating body: its index among the [[geometry]] tables (from 0, as g<index> in probes/forces.csv)."),
                  0, 65535)), &SpringSpec::block));
  s.push_back(required(per_dim(key("spring[].point", VT::RealArray, "", "m", "The spring's end on the body, where the body is written."))));
  s.push_back(required(per_dim(key("spring[].anchor", VT::RealArray, "", "m", "The spring's fixed end."))));
  s.push_back(lands(required(at_most(nonnegative(key("spring[].stiffness", VT::Real, "", "N/m (2-D: N/m per m)",
                  "The spring's stiffness k.")), 1e12)), &SpringSpec::stiffness));
  s.push_back(lands(at_most(nonnegative(key("spring[].rest_length", VT::Real, "its length at the start", "m",
                  "The length at which the spring pulls nothing.")), 1e6), &SpringSpec::rest_length));
  s.push_back(lands(defaults_to(at_most(nonnegative(key("spring[].damping", VT::Real, "", "N s/m (2-D: per m)",
                  "The dashpot's coefficient c along the line.")), 1e12), 0.0), &SpringSpec::damping));
  // [[surface_tension]]
  s.push_back(key("surface_tension", VT::TableArray, "", "",
                  "Surface tension between two materials (docs/formulations.md, \"Surface tension\"): the continuum "
                  "surface force sigma kappa grad c / rho of the interface's colour gradient and curvature (Brackbill et "
                  "al. 1992; the curvature of Adami, Hu & Adams 2010), one row per pair; the time step keeps to the "
                  "capillary bound. WCSPH and Riemann SPH. Walls take no part (no contact angle)."));
  s.push_back(required(key("surface_tension[].between", VT::StringArray, "", "",
                           "The two materials of the interface, by name: [\"water\", \"air\"].")));
  s.push_back(required(at_most(positive(key("surface_tension[].coefficient", VT::Real, "", "N/m",
                                            "Surface tension sigma of the interface (water-air: 0.0728 at 20 C).")), 1e6)));
  // [[damping]]
  s.push_back(key("damping", VT::TableArray, "", "",
                  "Damping zones (boundaries/damping_zone.hpp): in each box the fluid's velocity is relaxed "
                  "toward rest over every step, by the factor max(0, 1 - dt strength s^2) with s from 0 at the "
                  "box's min x to 1 at its max x, so that waves die out there instead of being reflected by "
                  "the end wall (DualSPHysics' damping zones, Altomare et al. 2017). A zone one or two "
                  "wavelengths long at the far end of a flume."));
  s.push_back(required(per_dim(key("damping[].min", VT::RealArray, "", "m", "Lower corner of the zone: where its ramp begins (along x)."))));
  s.push_back(required(per_dim(key("damping[].max", VT::RealArray, "", "m", "Upper corner of the zone: where its ramp ends."))));
  s.push_back(lands(defaults_to(at_most(positive(key("damping[].strength", VT::Real, "", "1/s",
                                                     "Relaxation rate at the zone's end (DualSPHysics' redumax).")), 1e6), 10.0),
                    &DampingZone::strength));
  s.push_back(one_of_at<DampingZone>(defaults_to(choices(key("damping[].direction", VT::String, "", "",
                  "The way the ramp runs, from where the zone begins to its end: along `+x` (from min to max), `-x` (from "
                  "max to min: a zone at the left end), or along y or z."), {"+x", "-x", "+y", "-y", "+z", "-z"}),
                  std::string("+x")), {0, 1, 2, 3, 4, 5}, [](DampingZone& z) -> auto& { return z.direction; }));
  // [[open_boundary]]
  s.push_back(key("open_boundary", VT::TableArray, "", "",
                  "Open boundaries (boundaries/open_boundary.hpp; docs/boundaries.md, \"Open boundaries\"): an inlet or "
                  "outlet zone of buffer particles beside the fluid, in the manner of Tafuni et al. (2018). The zone's box "
                  "lies outside the geometry's fluid, at least one kernel support and a whole number of particle "
                  "spacings deep along its normal; its face on the fluid's side is the boundary. Buffer particles are "
                  "fluid to their neighbours; their velocity and pressure are prescribed or extrapolated from the fluid "
                  "at their mirror point. Particles are created at an inlet and removed at an outlet; probes/global.csv "
                  "gains the mass balance. WCSPH and Riemann SPH."));
  s.push_back(required(one_of(choices(key("open_boundary[].type", VT::String, "", "",
                  "Inlet (fluid enters: the velocity is prescribed) or outlet (fluid leaves: the pressure is prescribed)."),
                  {"inlet", "outlet"}), {OpenType::Inlet, OpenType::Outlet}, &OpenBoundarySpec::type)));
  s.push_back(required(per_dim(key("open_boundary[].min", VT::RealArray, "", "m", "Lower corner of the buffer box."))));
  s.push_back(required(per_dim(key("open_boundary[].max", VT::RealArray, "", "m", "Upper corner of the buffer box."))));
  s.push_back(required(per_dim(key("open_boundary[].normal", VT::RealArray, "", "-",
                  "Unit vector along one axis from the buffer into the fluid, e.g. [1, 0] for an inlet at the left end "
                  "and [-1, 0] for an outlet at the right end."))));
  s.push_back(per_dim(key("open_boundary[].velocity", VT::ExpressionArray, "zero", "m/s",
                  "Prescribed velocity (velocity_mode = \"prescribed\"): each component a number or an expression of "
                  "x, y, z, e.g. [\"4*0.01*y*(1-y)\", 0] for a parabolic profile.")));
  s.push_back(lands(key("open_boundary[].velocity_file", VT::String, "", "",
                  "Prescribed velocity from a CSV time series (in place of `velocity`): the file (beside the case "
                  "file when relative; a header row names the columns), uniform over the zone, through natural cubic "
                  "splines of time, the first row's value before it and the last's after it."), &OpenBoundarySpec::velocity_file));
  s.push_back(lands(key("open_boundary[].velocity_time", VT::String, "", "", "velocity_file: the header of its time column (s)."),
                  &OpenBoundarySpec::velocity_time));
  s.push_back(per_dim(key("open_boundary[].velocity_columns", VT::StringArray, "", "",
                  "velocity_file: the headers of the columns of the velocity's components (m/s), one per axis; \"\" for a "
                  "component held at 0.")));
  s.push_back(one_of(choices(key("open_boundary[].velocity_mode", VT::String, "inlet: prescribed; outlet: extrapolated", "",
                  "How the buffer's velocity is set: from `velocity`, or extrapolated from the fluid (first order, from "
                  "the mirror point)."), {"prescribed", "extrapolated"}),
                  {OpenVelocity::Prescribed, OpenVelocity::Extrapolated}, &OpenBoundarySpec::velocity_mode));
  s.push_back(lands(defaults_to(range(key("open_boundary[].pressure", VT::Real, "", "Pa",
                  "Prescribed pressure (pressure_mode = \"prescribed\"), above fluid.background_pressure."), -1e9, 1e9), 0.0),
                  &OpenBoundarySpec::pressure));
  s.push_back(one_of(choices(key("open_boundary[].pressure_mode", VT::String, "inlet: extrapolated; outlet: prescribed", "",
                  "How the buffer's pressure is set: `pressure`, extrapolated from the fluid, or hydrostatic below "
                  "`level` (rho0 |g| (level - z))."), {"prescribed", "extrapolated", "hydrostatic"}),
                  {OpenPressure::Prescribed, OpenPressure::Extrapolated, OpenPressure::Hydrostatic}, &OpenBoundarySpec::pressure_mode));
  s.push_back(lands(key("open_boundary[].level", VT::Real, "none", "m",
                  "Free-surface height at the boundary (along gravity's axis): the buffer holds particles only below "
                  "it; the hydrostatic pressure is measured from it."), &OpenBoundarySpec::level));
  // [output]
  s.push_back(lands(key("output.directory", VT::String, "results/<case.name>", "",
                  "Where frames, probes and checkpoints go (relative to the working directory). `seiche run -o` overrides it."), &CaseSpec::output_dir));
  s.push_back(lands(positive(key("output.frame_interval", VT::Real, "end_time / 50", "s", "Simulated time between VTU frames.")), &CaseSpec::frame_interval));
  s.push_back(lands(defaults_to(key("output.frame_pieces", VT::Boolean, "", "",
                           "On several MPI ranks: each rank writes its own particles as one piece of each frame "
                           "(frames/<case.name>_<n>/<rank>.vtu) and the root a .pvtu that lists the pieces (ParaView opens it, "
                           "or the .pvd, as one frame), so that no frame is gathered on one rank. false: the root gathers "
                           "the particles and writes one .vtu, the bytes one process writes. One process writes one .vtu "
                           "either way."), false), &CaseSpec::frame_pieces));
  s.push_back(lands(positive(key("output.checkpoint_interval", VT::Real, "end_time / 10", "s",
                           "Simulated time between checkpoints (one is also written at the end).")), &CaseSpec::checkpoint_interval));
  s.push_back(lands(defaults_to(positive(key("output.log_interval", VT::Real, "", "s (wall clock)",
                           "Time between progress lines when the output is not a terminal.")), 10.0), &CaseSpec::log_interval));
  // [probes]
  s.push_back(lands(positive(key("probes.interval", VT::Real, "output.frame_interval / 20", "s",
                           "Simulated time between probe samples (all probes and the global series).")), &CaseSpec::probe_interval));
  s.push_back(lands(defaults_to(key("probes.forces", VT::Boolean, "", "",
                           "Write probes/forces.csv: the fluid's force on every wall block (its particles' share of the "
                           "pair terms) and its moment about the block's reference point (the centre its rotation turns "
                           "about, a floating body's centre of mass, else the centroid of its particles), with that point, "
                           "for each block `g<index>` (its index among the [[geometry]] tables). WCSPH."), false),
                    &CaseSpec::probe_forces));
  s.push_back(key("probes.pressure", VT::TableArray, "", "",
                  "Pressure probes: Shepard-normalised kernel interpolation at a point; a point on a wall surface reads the wall pressure "
                  "(a flush sensor); a point more than dp/2 inside a wall is refused (it would read the wall particles' "
                  "extrapolated state)."));
  s.push_back(lands(required(key("probes.pressure[].name", VT::String, "", "", "Column name in probes/pressure.csv.")), &ProbeSpec::name));
  s.push_back(required(per_dim(key("probes.pressure[].position", VT::RealArray, "", "m", "Where the pressure is read."))));
  s.push_back(one_of(defaults_to(choices(key("probes.pressure[].particles", VT::String, "", "",
                          "Which particles the probe interpolates: `all`, fluid and wall particles (wall particles that carry a "
                          "pressure: `adami` and `dynamic` walls), so that a point on a wall surface reads the wall; `fluid`, the "
                          "fluid particles alone, as DualSPHysics' gauges read (for a point off the wall in front of `dynamic` "
                          "walls, whose pressure is a repulsion across their gap)."),
                      {"all", "fluid"}), std::string("all")), {false, true}, &ProbeSpec::fluid_only));
  s.push_back(lands(key("probes.pressure[].on", VT::String, "", "",
                  "Attach the probe to a wall surface, as a flush-mounted sensor: `<block>.<face>`, a face (`-x`, `+x`, "
                  "`-y`, `+y`, `-z`, `+z`) of a box block named by its `name` or as `geometry[i]` (a container's face is "
                  "its inner face), moves the position onto the face along its normal and refuses a position off the "
                  "face; `wall` moves it onto the nearest wall surface within 3 dp. The block's face is where it was "
                  "written at every dp (each block's lattice is fitted to it), so the sensor stays on it in a convergence "
                  "study. The point is fixed in space (on a moving block, where the face is at the start)."),
                  &ProbeSpec::on));
  s.push_back(lands(defaults_to(nonnegative(key("probes.pressure[].diameter", VT::Real, "", "m",
                  "The sensor's face: the pressure averaged over a disc of this diameter on the surface (a segment "
                  "along it in 2-D), sampled at cells no wider than dp/4; needs `on`. A dry point of a partly wet face "
                  "counts as the fluid's background pressure (the air's); all dry reads nan. 0: a point.")), 0.0),
                  &ProbeSpec::diameter));
  s.push_back(lands(defaults_to(nonnegative(key("probes.pressure[].cutoff", VT::Real, "", "Hz",
                  "Low-pass filter of the written series: probes/pressure_filtered.csv holds each probe with a cutoff "
                  "through a second-order Butterworth filter run forward and backward (no phase shift; 12 dB per "
                  "octave above the cutoff twice), rewritten from probes/pressure.csv (kept raw) at each checkpoint "
                  "and at the end. Below half the sampling rate 1 / probes.interval. 0: not filtered.")), 0.0),
                  &ProbeSpec::cutoff));
  s.push_back(key("probes.level", VT::TableArray, "", "",
                  "Water-level gauges: where the water's surface crosses a vertical line (along gravity), read as the "
                  "point where the fluid's kernel sum is 0.5 (`surface` says which crossing)."));
  s.push_back(lands(required(key("probes.level[].name", VT::String, "", "", "Column name in probes/level.csv.")), &ProbeSpec::name));
  s.push_back(required(per_dim(key("probes.level[].position", VT::RealArray, "", "m",
                                   "A point on the gauge's vertical line (its height is ignored)."))));
  s.push_back(one_of(defaults_to(choices(key("probes.level[].surface", VT::String, "", "",
                          "Which crossing the gauge reports where the line meets water more than once (a jet or an "
                          "overturning wave above the layer on the floor): `highest`, the highest point where the kernel "
                          "sum reaches 0.5 (the top of anything wet on the line); `floor_layer`, the top of the water "
                          "resting on the floor: scanning up from the bottom of the domain, the first point where the sum "
                          "falls back below 0.5 (what DualSPHysics' GaugeSwl reports)."),
                      {"highest", "floor_layer"}), std::string("highest")), {LevelSurface::Highest, LevelSurface::FloorLayer}, &ProbeSpec::surface));
  s.push_back(key("probes.level[].material", VT::String, "every fluid material", "",
                  "The material whose surface the gauge reads: fluid.name or the name of one of the [[materials]]; the "
                  "kernel sum counts that material's particles alone. Where air fills the rest of the tank, name the "
                  "water: counted with the air the line is wet up to the lid. Between two layers it reads the "
                  "interface, the top of the material named."));
  return s;
}

const char* type_name(ValueType t) {
  switch (t) {
    case VT::Boolean: return "boolean";
    case VT::Integer: return "integer";
    case VT::Real: return "number";
    case VT::String: return "string";
    case VT::RealArray: return "array of numbers";
    case VT::StringArray: return "array of strings";
    case VT::TableArray: return "array of tables";
    case VT::Expression: return "number or expression of x, y, z";
    case VT::ExpressionArray: return "array of numbers or expressions of x, y, z";
  }
  return "?";
}

}  // namespace

const std::vector<KeySpec>& case_schema() {
  static const std::vector<KeySpec> schema = make_schema();
  return schema;
}

const KeySpec* find_key_spec(const std::string& spec_path) {
  for (const auto& k : case_schema())
    if (k.path == spec_path) return &k;
  return nullptr;
}

bool is_table_path(const std::string& spec_path) {
  const std::string prefix = spec_path + ".";
  for (const auto& k : case_schema())
    if (k.path.compare(0, prefix.size(), prefix) == 0) return true;
  return false;
}

namespace {
template <class Target>
void apply_defaults(Target& t) {
  for (const auto& k : case_schema()) {
    const auto& land = k.landing(static_cast<const Target*>(nullptr));
    if (land && !std::holds_alternative<std::monostate>(k.default_value)) land(t, k.default_value);
  }
}
}  // namespace

void apply_declared_defaults(CaseSpec& c) { apply_defaults(c); }
void apply_declared_defaults(MaterialSpec& m) { apply_defaults(m); }
void apply_declared_defaults(GeometryBlock& g) { apply_defaults(g); }
void apply_declared_defaults(ProbeSpec& p) { apply_defaults(p); }
void apply_declared_defaults(DampingZone& z) { apply_defaults(z); }
void apply_declared_defaults(SpringSpec& z) { apply_defaults(z); }
void apply_declared_defaults(OpenBoundarySpec& o) { apply_defaults(o); }

std::string spec_path_of(const std::string& instance_path) {
  static const std::regex index(R"(\[[0-9]+\])");
  return std::regex_replace(instance_path, index, "[]");
}

std::string case_reference_markdown() {
  std::string out;
  out += "# Case file reference\n\n";
  out += "<!-- Generated by `seiche doc case-reference` from src/seiche/io/case_schema.cpp; do not edit by hand. -->\n\n";
  out += "A case is a [TOML](https://toml.io) file. Tables group the keys below; `[[materials]]`, `[[geometry]]`, "
         "`[[probes.pressure]]` and `[[probes.level]]` are arrays of tables, one entry per material, block or probe. "
         "Units are SI. A key that is not listed here is an error (the message suggests the nearest valid key); "
         "so is a value of the wrong type or outside its bounds. Arrays marked *per dimension* have 2 "
         "entries in 2-D and 3 in 3-D (x, y[, z]); in 2-D, y is vertical by default gravity.\n\n";
  // Group: the array of tables a key belongs to ("geometry[]"), else its top-level table.
  auto group_of = [](const KeySpec& k) {
    if (k.type == VT::TableArray) return k.path + "[]";
    const auto br = k.path.find("[]");
    return br != std::string::npos ? k.path.substr(0, br + 2) : k.path.substr(0, k.path.find('.'));
  };
  std::string group;
  for (const auto& k : case_schema()) {
    const std::string g = group_of(k);
    if (g != group) {
      group = g;
      const bool array = g.size() > 2 && g.compare(g.size() - 2, 2, "[]") == 0;
      out += fmt::format("\n## {}\n\n", array ? "[[" + g.substr(0, g.size() - 2) + "]]" : "[" + g + "]");
      if (k.type == VT::TableArray) out += k.doc + "\n\n";
      out += "| key | type | default | unit | meaning |\n|---|---|---|---|---|\n";
    }
    if (k.type == VT::TableArray) continue;
    std::string type = type_name(k.type);
    if (k.dimension_sized) type += ", per dimension";
    if (!k.choices.empty()) {
      std::string c;
      for (const auto& x : k.choices) c += (c.empty() ? "" : ", ") + ("`" + x + "`");
      type += " (" + c + ")";
    }
    std::string bounds;
    if (k.greater_than) bounds += fmt::format(" > {}", *k.greater_than);
    if (k.at_least) bounds += fmt::format(" >= {}", *k.at_least);
    if (k.at_most) bounds += fmt::format(" <= {}", *k.at_most);
    if (!bounds.empty()) type += "," + bounds;
    const std::string doc_default = k.default_doc();
    const std::string def = k.required ? "**required**" : (doc_default.empty() ? "-" : doc_default);
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", k.path.substr(group.size() + 1), type, def,
                       k.unit, k.doc);
  }
  return out;
}

}  // namespace seiche
