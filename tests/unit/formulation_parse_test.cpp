// Case files for the formulations (sph.scheme, sph.riemann_*, [isph], [free_surface],
// [shifting]): valid combinations parse with the documented defaults; keys that do not apply
// to the chosen formulation, and combinations that cannot work, are InputErrors naming the key
// and saying what to change.
#include <gtest/gtest.h>

#include "tiny_case.hpp"

#include "seiche/io/case_reader.hpp"

using namespace seiche;

namespace {

const std::string kBase = test::kTinyCase;

// kBase with `sph_lines` appended to [sph] and `tables` (whole tables) at the end.
std::string with(const std::string& sph_lines, const std::string& tables = "") {
  std::string s = kBase;
  const std::string anchor = "dp = 0.05\n";
  s.insert(s.find(anchor) + anchor.size(), sph_lines + (sph_lines.empty() ? "" : "\n"));
  return s + "\n" + tables;
}

// kBase with `fluid_lines` appended to [fluid].
std::string with_fluid(const std::string& fluid_lines, std::string s = kBase) {
  const std::string anchor = "max_speed = 2.0\n";
  s.insert(s.find(anchor) + anchor.size(), fluid_lines + "\n");
  return s;
}

struct Failure {
  std::string key, message;
  int line = 0;
};

Failure error_of(const std::string& text) {
  try {
    read_case_text(text, "formulation.toml");
  } catch (const InputError& e) {
    return {e.place().key, e.what(), e.place().line};
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return {};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The case text is refused with an InputError that names `key` and, where given, says `phrase`.
void expect_refused(const std::string& text, const std::string& key, const std::string& phrase = "") {
  const Failure f = error_of(text);
  EXPECT_EQ(f.key, key) << text;
  if (!phrase.empty()) {
    EXPECT_TRUE(contains(f.message, phrase)) << f.message;
  }
}

}  // namespace

TEST(FormulationParse, DefaultsOfEachScheme) {
  const CaseSpec w = read_case_text(with(""), "w.toml");
  EXPECT_EQ(w.scheme, SchemeKind::Wcsph);
  EXPECT_EQ(w.viscosity, ViscosityKind::Artificial);
  EXPECT_EQ(w.diffusion, DiffusionKind::Fourtakas);
  EXPECT_EQ(w.shifting, ShiftingModel::None);

  const CaseSpec r = read_case_text(with("scheme = \"riemann\""), "r.toml");
  EXPECT_EQ(r.scheme, SchemeKind::Riemann);
  EXPECT_EQ(r.viscosity, ViscosityKind::None);
  EXPECT_EQ(r.diffusion, DiffusionKind::None);
  EXPECT_EQ(r.riemann_solver, RiemannSolverKind::ZhangLimited);
  EXPECT_DOUBLE_EQ(r.riemann_eta, 3.0);
  const CaseSpec r2 = read_case_text(with("scheme = \"riemann\"\nriemann_solver = \"parshikov_medin\""), "r2.toml");
  EXPECT_EQ(r2.riemann_solver, RiemannSolverKind::ParshikovMedin);
  EXPECT_EQ(r2.wcsph_settings<2>().pairs, PairModel::Riemann);

  const CaseSpec i = read_case_text(with("scheme = \"isph\""), "i.toml");
  EXPECT_EQ(i.scheme, SchemeKind::Isph);
  EXPECT_EQ(i.viscosity, ViscosityKind::Laminar);
  EXPECT_EQ(i.diffusion, DiffusionKind::None);
  EXPECT_EQ(i.pressure_solver.solver, LinearSolverKind::BiCGSTAB);
  EXPECT_EQ(i.pressure_solver.preconditioner, PreconditionerKind::IncompleteLU);
  EXPECT_DOUBLE_EQ(i.pressure_solver.tolerance, 1e-6);
  EXPECT_EQ(i.pressure_solver.max_iterations, 1000);
  EXPECT_EQ(i.ppe_laplacian, PpeLaplacian::Consistent);
  EXPECT_EQ(i.free_surface_criterion, FreeSurfaceCriterion::Divergence);
  EXPECT_DOUBLE_EQ(i.free_surface_threshold, 1.5);

  const CaseSpec e = read_case_text(with("scheme = \"isph\"", "[free_surface]\ncriterion = \"eigenvalue\"\n"), "e.toml");
  EXPECT_EQ(e.free_surface_criterion, FreeSurfaceCriterion::Eigenvalue);
  const CaseSpec mr = read_case_text(with("scheme = \"isph\"", "[free_surface]\ncriterion = \"marrone\"\n"), "m.toml");
  EXPECT_EQ(mr.free_surface_criterion, FreeSurfaceCriterion::Marrone);
  EXPECT_NEAR(mr.free_surface_threshold, 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(e.free_surface_threshold, 0.75);  // the criterion's own default

  const CaseSpec s = read_case_text(with("", "[shifting]\nmodel = \"lind\"\ncoefficient = 3.0\n"), "s.toml");
  EXPECT_EQ(s.shifting, ShiftingModel::Lind);
  EXPECT_DOUBLE_EQ(s.shifting_coefficient, 3.0);
  EXPECT_EQ(s.shifting_settings().model, ShiftingModel::Lind);
  EXPECT_TRUE(s.shifting_settings().correct_density);  // WCSPH integrates density
}

TEST(FormulationParse, IsphTakesArtificialViscosityWithC0AsItsSpeedScale) {
  const CaseSpec c = read_case_text(with_fluid("viscosity = \"artificial\"\nalpha = 0.02", with("scheme = \"isph\"")), "a.toml");
  const IsphSettings<2> s = c.isph_settings<2>();
  EXPECT_EQ(s.viscosity, ViscosityKind::Artificial);
  EXPECT_FLOAT_EQ(s.alpha, 0.02f);
  EXPECT_FLOAT_EQ(s.c0, 20.0f) << "10 x fluid.max_speed";
  const CaseSpec d = read_case_text(with("scheme = \"isph\""), "d.toml");
  EXPECT_EQ(d.isph_settings<2>().viscosity, ViscosityKind::Laminar) << "ISPH's default stays laminar";
}

TEST(FormulationParse, RiemannAndIsphRefuseDensityDiffusion) {
  const Failure r = error_of(with("scheme = \"riemann\"\ndensity_diffusion = \"molteni\""));
  EXPECT_EQ(r.key, "sph.density_diffusion");
  EXPECT_TRUE(contains(r.message, "sph.scheme = \"riemann\" diffuses density through its Riemann solver")) << r.message;
  EXPECT_TRUE(contains(r.message, "set it to \"none\"")) << r.message;
  expect_refused(with("scheme = \"isph\"\ndensity_diffusion = \"fourtakas\""),
                 "sph.density_diffusion", "keeps the density constant");
  // "none" is accepted by both.
  EXPECT_NO_THROW(read_case_text(with("scheme = \"riemann\"\ndensity_diffusion = \"none\""), "ok.toml"));
  EXPECT_NO_THROW(read_case_text(with("scheme = \"isph\"\ndensity_diffusion = \"none\""), "ok.toml"));
}

TEST(FormulationParse, IsphRefusesTimeIntegratorAndOtherRateKeys) {
  const Failure t = error_of(with("scheme = \"isph\"", "[time]\nintegrator = \"symplectic\"\n"));
  EXPECT_EQ(t.key, "time.integrator");
  EXPECT_TRUE(contains(t.message, "own projection step")) << t.message;
  EXPECT_TRUE(contains(t.message, "remove it")) << t.message;
  expect_refused(with("scheme = \"isph\"", "[time]\nverlet_euler_every = 20\n"), "time.verlet_euler_every");
  expect_refused(with("scheme = \"isph\"\ndensity = \"summation\""), "sph.density");
  expect_refused(with("scheme = \"isph\"\ndensity_filter_every = 20"), "sph.density_filter_every");
  expect_refused(with("scheme = \"isph\"", "[walls]\nmodel = \"dynamic\"\n"), "walls.model", "\"adami\"");
}

TEST(FormulationParse, KeysOfAnotherFormulationAreRefused) {
  expect_refused(with("riemann_solver = \"parshikov_medin\""),
                 "sph.riemann_solver", "applies to sph.scheme = \"riemann\" only");
  expect_refused(with("riemann_eta = 2.0"), "sph.riemann_eta");
  expect_refused(with("scheme = \"isph\"\nriemann_hydrostatic_correction = true"), "sph.riemann_hydrostatic_correction",
                 "applies to sph.scheme = \"riemann\" only");
  EXPECT_FALSE(read_case_text(with("scheme = \"riemann\"\ndensity_diffusion = \"none\""), "ok.toml")
                   .riemann_hydrostatic_correction);
  EXPECT_TRUE(read_case_text(with("scheme = \"riemann\"\ndensity_diffusion = \"none\"\nriemann_hydrostatic_correction = true"),
                             "ok.toml")
                  .riemann_hydrostatic_correction);
  expect_refused(with("scheme = \"riemann\"\nriemann_solver = \"parshikov_medin\"\nriemann_eta = 2.0"),
                 "sph.riemann_eta", "applies to sph.riemann_solver = \"zhang_limited\" only");
  expect_refused(with("scheme = \"riemann\"", "[isph]\ntolerance = 1e-8\n"),
                 "isph.tolerance", "applies to sph.scheme = \"isph\" only");
  expect_refused(with("scheme = \"isph\"", "[isph]\ngmres_restart = 50\n"),
                 "isph.gmres_restart", "applies to isph.solver = \"gmres\" only");
  EXPECT_NO_THROW(read_case_text(with("scheme = \"isph\"", "[isph]\nsolver = \"gmres\"\ngmres_restart = 50\n"), "ok.toml"));
  expect_refused(with("scheme = \"isph\"", "[isph]\npreconditioner = \"jacobi\"\nilut_fill_factor = 4\n"),
                 "isph.ilut_fill_factor", "applies to isph.preconditioner = \"ilut\" only");
  const CaseSpec ilut =
      read_case_text(with("scheme = \"isph\"", "[isph]\nilut_drop_tolerance = 1e-5\nilut_fill_factor = 8\n"), "ok.toml");
  EXPECT_EQ(ilut.pressure_solver.ilut_drop_tolerance, 1e-5);
  EXPECT_EQ(ilut.pressure_solver.ilut_fill_factor, 8);
  EXPECT_EQ(read_case_text(with("scheme = \"isph\""), "ok.toml").pressure_solver.ilut_fill_factor, 10);
}

TEST(FormulationParse, ShiftingAndFreeSurfaceKeysNeedTheirModel) {
  expect_refused(with("", "[shifting]\ncoefficient = 3.0\n"),
                 "shifting.coefficient", "applies to shifting.model = \"lind\" only");
  expect_refused(with("", "[free_surface]\ncriterion = \"eigenvalue\"\n"),
                 "free_surface.criterion", "nothing else looks for the free surface");
  expect_refused(with("scheme = \"riemann\"", "[free_surface]\nthreshold = 1.2\n"), "free_surface.threshold");
  // With shifting, [free_surface] applies.
  const CaseSpec ok = read_case_text(with("", "[shifting]\nmodel = \"lind\"\n[free_surface]\nthreshold = 1.3\n"), "ok.toml");
  EXPECT_DOUBLE_EQ(ok.free_surface_threshold, 1.3);
}

TEST(FormulationParse, BoundsAndChoices) {
  expect_refused(with("scheme = \"isph\"", "[isph]\ntolerance = 0.5\n"), "isph.tolerance", "must be at most 0.1");
  const Failure zero = error_of(with("scheme = \"isph\"", "[isph]\ntolerance = 0.0\n"));
  EXPECT_TRUE(contains(zero.message, "must be greater than 0")) << zero.message;
  expect_refused(with("scheme = \"isph\"", "[isph]\nmax_iterations = 0\n"),
                 "isph.max_iterations", "must be at least 1");
  expect_refused(with("scheme = \"riemann\"\nriemann_eta = -1.0"), "sph.riemann_eta");
  const Failure sch = error_of(with("scheme = \"sph2\""));
  EXPECT_EQ(sch.key, "sph.scheme");
  EXPECT_TRUE(contains(sch.message, "isph")) << sch.message;  // the choices are listed
  expect_refused(with("", "[shifting]\nmodel = \"lind\"\ncoefficient = 20.0\n"),
                 "shifting.coefficient", "must be at most 10");
}

TEST(FormulationParse, IsphSurfaceCondition) {
  EXPECT_EQ(read_case_text(with("scheme = \"isph\""), "ok.toml").ppe_surface, PpeSurface::Dirichlet);  // the default
  const CaseSpec mv = read_case_text(
      with("scheme = \"isph\"", "[isph]\nlaplacian = \"morris\"\nsurface_condition = \"missing_volume\"\n"), "ok.toml");
  EXPECT_EQ(mv.ppe_surface, PpeSurface::MissingVolume);
  expect_refused(with("scheme = \"isph\"", "[isph]\nsurface_condition = \"missing_volume\"\n"), "isph.surface_condition",
                 "needs isph.laplacian = \"morris\"");  // with the default, consistent Laplacian
  const Failure bad = error_of(with("scheme = \"isph\"", "[isph]\nsurface_condition = \"air\"\n"));
  EXPECT_EQ(bad.key, "isph.surface_condition");
  EXPECT_TRUE(contains(bad.message, "missing_volume")) << bad.message;  // the choices are listed
  expect_refused(with("", "[isph]\nsurface_condition = \"dirichlet\"\n"), "isph.surface_condition",
                 "applies to sph.scheme = \"isph\" only");
}

TEST(FormulationParse, WallAndViscosityCorrectionsNeedWhatTheyCorrect) {
  // The extrapolated ghost velocity is a no-slip Adami wall's; the lattice correction the laminar
  // viscosity's: elsewhere the key would do nothing, so it is an error that names it.
  expect_refused(with("", "[walls]\nmodel = \"dynamic\"\nghost_velocity = \"extrapolated\"\n"),
                 "walls.ghost_velocity", "no-slip \"adami\" walls only");
  expect_refused(with("", "[walls]\nslip = \"free_slip\"\nghost_velocity = \"extrapolated\"\n"),
                 "walls.ghost_velocity");
  const Failure v = error_of(with_fluid("viscosity_correction = \"lattice\""));  // WCSPH's default is artificial
  EXPECT_EQ(v.key, "fluid.viscosity_correction");
  EXPECT_TRUE(contains(v.message, "laminar viscosity only")) << v.message;
  // Where they apply they are read.
  const CaseSpec c = read_case_text(with_fluid("viscosity = \"laminar\"\nviscosity_correction = \"lattice\"",
                                               with("", "[walls]\nghost_velocity = \"extrapolated\"\n")),
                                    "formulation.toml");
  EXPECT_EQ(c.ghost_velocity, GhostVelocity::Extrapolated);
  EXPECT_TRUE(c.viscosity_lattice_correction);
}

TEST(FormulationParse, RepulsiveWallsReadTheirKeysAndRefuseWhatCannotWork) {
  // Defaults: K = c0^2 / 400 (c0 = 10 max_speed = 20 m/s here), beta = 2.
  const CaseSpec c = read_case_text(with("", "[walls]\nmodel = \"repulsive\"\n"), "formulation.toml");
  EXPECT_EQ(c.walls, WallKind::Repulsive);
  EXPECT_DOUBLE_EQ(c.repulsion_k, 1.0);
  EXPECT_EQ(c.repulsion_beta, 2);
  const CaseSpec d = read_case_text(with("", "[walls]\nmodel = \"repulsive\"\nrepulsion_k = 3.5\nrepulsion_beta = 3\n"),
                                    "formulation.toml");
  EXPECT_DOUBLE_EQ(d.repulsion_k, 3.5);
  EXPECT_EQ(d.repulsion_beta, 3);
  // Their keys apply to repulsive walls only.
  for (const char* k : {"repulsion_k = 1.0", "repulsion_beta = 2"}) {
    const Failure f = error_of(with("", std::string("[walls]\nmodel = \"dynamic\"\n") + k + "\n"));
    EXPECT_EQ(f.key.rfind("walls.repulsion_", 0), 0u) << f.key;
    EXPECT_TRUE(contains(f.message, "walls.model = \"repulsive\" only")) << f.message;
  }
  expect_refused(with("", "[walls]\nmodel = \"repulsive\"\nrepulsion_k = -1.0\n"), "walls.repulsion_k");
  expect_refused(with("", "[walls]\nmodel = \"repulsive\"\nrepulsion_beta = 0\n"), "walls.repulsion_beta");
  // ISPH's Poisson equation needs dummy particles; summation density would count the wall row as fluid.
  expect_refused(with("scheme = \"isph\"", "[walls]\nmodel = \"repulsive\"\n"), "walls.model");
  expect_refused(with("density = \"summation\"", "[walls]\nmodel = \"repulsive\"\n"), "walls.model", "summation");
  // 2-D only: over a plane the push vanishes at the plane.
  std::string three = with("", "[walls]\nmodel = \"repulsive\"\n");
  three.replace(three.find("dimension = 2"), 13, "dimension = 3");
  three.replace(three.find("max = [0.5, 0.5]"), 16, "max = [0.5, 0.5, 0.5]");
  three.replace(three.find("min = [0.0, 0.0]"), 16, "min = [0.0, 0.0, 0.0]");
  expect_refused(three, "walls.model", "2-D only");
}

TEST(FormulationParse, WallGuardReadsItsStrengthAndAppliesToPressureWalls) {
  const CaseSpec c = read_case_text(with("", "[walls]\nguard = \"lennard_jones\"\n"), "formulation.toml");
  EXPECT_DOUBLE_EQ(c.guard_strength, 4.0);  // c0^2 / 100, c0 = 20 m/s
  const CaseSpec d = read_case_text(with("", "[walls]\nguard = \"lennard_jones\"\nguard_strength = 2.5\n"), "formulation.toml");
  EXPECT_DOUBLE_EQ(d.guard_strength, 2.5);
  const CaseSpec off = read_case_text(kBase, "formulation.toml");
  EXPECT_EQ(off.guard_strength, 0.0);
  expect_refused(with("", "[walls]\nguard_strength = 2.5\n"), "walls.guard_strength");
  expect_refused(with("", "[walls]\nmodel = \"repulsive\"\nguard = \"lennard_jones\"\n"), "walls.guard");
  expect_refused(with("", "[walls]\nguard = \"lj\"\n"), "walls.guard");
  // isph.guard_limit: ISPH's, with the guard only.
  const CaseSpec l = read_case_text(with("scheme = \"isph\"", "[isph]\nguard_limit = true\n\n[walls]\nguard = \"lennard_jones\"\n"), "l.toml");
  EXPECT_TRUE(l.isph_guard_limit);
  EXPECT_TRUE(l.isph_settings<2>().guard_limit);
  EXPECT_FALSE(read_case_text(with("scheme = \"isph\"", "[walls]\nguard = \"lennard_jones\"\n"), "n.toml").isph_guard_limit);
  expect_refused(with("scheme = \"isph\"", "[isph]\nguard_limit = true\n"), "isph.guard_limit", "walls.guard");
  expect_refused(with("", "[isph]\nguard_limit = true\n\n[walls]\nguard = \"lennard_jones\"\n"), "isph.guard_limit",
                 "sph.scheme = \"isph\" only");
}

TEST(FormulationParse, IsphPositionUpdate) {
  const CaseSpec d = read_case_text(with("scheme = \"isph\""), "ok.toml");
  EXPECT_EQ(d.isph_position_update, IsphPositionUpdate::Average) << "seed eq. 22e by default";
  EXPECT_EQ(d.isph_settings<2>().position_update, IsphPositionUpdate::Average);
  const CaseSpec c = read_case_text(with("scheme = \"isph\"", "[isph]\nposition_update = \"corrected\"\n"), "ok.toml");
  EXPECT_EQ(c.isph_position_update, IsphPositionUpdate::Corrected);
  EXPECT_EQ(c.isph_settings<2>().position_update, IsphPositionUpdate::Corrected) << "the scheme is given it";
  expect_refused(with("scheme = \"isph\"", "[isph]\nposition_update = \"euler\"\n"), "isph.position_update",
                 "\"average\"");
  expect_refused(with("", "[isph]\nposition_update = \"corrected\"\n"), "isph.position_update",
                 "applies to sph.scheme = \"isph\" only");
}

TEST(FormulationParse, IsphGradientMinEigenvalue) {
  EXPECT_EQ(read_case_text(with("scheme = \"isph\""), "ok.toml").isph_gradient_min_eigenvalue, 0.0);  // off
  const CaseSpec c = read_case_text(with("scheme = \"isph\"", "[isph]\ngradient_min_eigenvalue = 0.25\n"), "ok.toml");
  EXPECT_DOUBLE_EQ(c.isph_gradient_min_eigenvalue, 0.25);
  EXPECT_FLOAT_EQ(c.isph_settings<2>().correction_min_eigenvalue, 0.25f) << "the scheme is given it";
  expect_refused(with("scheme = \"isph\"", "[isph]\ngradient_min_eigenvalue = 1.0\n"), "isph.gradient_min_eigenvalue",
                 "at most 0.99");  // inside the water the eigenvalue is 1: nothing would be renormalised
  expect_refused(with("scheme = \"isph\"", "[isph]\ngradient_min_eigenvalue = -0.1\n"), "isph.gradient_min_eigenvalue",
                 "at least 0");
  expect_refused(with("", "[isph]\ngradient_min_eigenvalue = 0.25\n"), "isph.gradient_min_eigenvalue",
                 "applies to sph.scheme = \"isph\" only");
}
