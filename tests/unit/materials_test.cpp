// Materials as data (physics/material.hpp): each material's Tait state equation; the case file's
// [[materials]] and geometry[].material, with the errors a reader gives; the piecewise hydrostatic
// initial pressure of layered blocks (geometry/build_particles.hpp); the two-material Riemann star
// state, and its continuity without the pressure jump between two materials; and the pair forces of two materials, which still cancel pair by pair (WCSPH and Riemann
// SPH in a periodic box, as tests/unit/momentum_test.cpp does for one material).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <limits>
#include <regex>

#include "../common/momentum_check.hpp"
#include "../common/periodic_box.hpp"
#include "seiche/geometry/build_particles.hpp"
#include "seiche/geometry/lattice_fill.hpp"
#include "seiche/io/case_reader.hpp"
#include "seiche/physics/material.hpp"
#include "seiche/physics/riemann.hpp"
#include "seiche/physics/surface_tension.hpp"
#include "seiche/kernels/wendland.hpp"
#include "seiche/run/simulation.hpp"
#include "seiche/schemes/riemann_pair.hpp"

using namespace seiche;

namespace {

// A tank with water below and a lighter fluid above, each `h` deep, walls of material `wall`.
std::string two_layers(const std::string& extra_fluid = "", const std::string& wall = "",
                       const std::string& scheme = "") {
  return fmt::format(R"([case]
dimension = 2
end_time = 0.1
[fluid]
name = "water"
density = 1000.0
sound_speed = 30.0
{}
[[materials]]
name = "light"
density = 750.0
sound_speed = 40.0
gamma = 7.0
background_pressure = 0.0
[sph]
dp = 0.02
{}
[[geometry]]
shape = "box"
kind = "wall"
min = [0.0, 0.0]
max = [0.4, 0.8]
fill = "hollow"
open = ["+y"]
{}
[[geometry]]
shape = "box"
kind = "fluid"
min = [0.0, 0.0]
max = [0.4, 0.3]
[[geometry]]
shape = "box"
kind = "fluid"
material = "light"
min = [0.0, 0.3]
max = [0.4, 0.6]
)",
                     extra_fluid, scheme, wall);
}

std::string error_of(const std::string& text) {
  try {
    const CaseSpec c = read_case_text(text, "m.toml");
    build_particles<2>(c);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return p == std::string::npos ? s : s.replace(p, from.size(), to);
}

}  // namespace

// Each material's state equation: B = rho0 c0^2 / gamma, p(rho0) = p_b, the inverse exact; at one
// pressure the two materials' densities stand in the ratio of their rho0 when their B stand so.
TEST(Materials, StateEquationPerMaterial) {
  const Material water{1000, 30, 7, 0, real(0.02), 0};
  const Material light{750, 40, 7, 100, real(0.02), 0};
  EXPECT_FLOAT_EQ(water.eos().B(), real(1000.0 * 900 / 7));
  EXPECT_FLOAT_EQ(light.eos().B(), real(750.0 * 1600 / 7));
  EXPECT_FLOAT_EQ(water.eos().pressure(1000), 0);
  EXPECT_FLOAT_EQ(light.eos().pressure(750), 100);
  for (double p : {0.0, 1000.0, 5150.0}) {
    for (const Material& m : {water, light}) {
      const real rho = m.eos().density(static_cast<real>(p));
      EXPECT_NEAR(m.eos().pressure(rho), p, 1e-5 * m.eos().B()) << p;
      // Compression by the linearised state equation: rho0 (1 + (p - p_b) / (gamma B)).
      EXPECT_NEAR(rho, m.rho0 * (1 + (p - m.p_background) / (m.gamma * m.eos().B())), 2e-4 * m.rho0) << p;
    }
  }
  // The same pressure above p_b is a different compression of each: 5150 Pa compresses this
  // water by 0.56 %, the light fluid (rho0 c0^2 1.33 times the water's) by 0.42 %.
  const double cw = water.eos().density(5150) / 1000 - 1, cl = light.eos().density(5150 + 100) / 750 - 1;
  EXPECT_NEAR(cw, std::pow(1 + 5150 / double(water.eos().B()), 1 / 7.0) - 1, 1e-6);
  EXPECT_NEAR(cl, std::pow(1 + 5150 / double(light.eos().B()), 1 / 7.0) - 1, 1e-6);
  EXPECT_NEAR(cw / cl, 1.33, 0.01);
  EXPECT_FLOAT_EQ(largest_sound_speed({water, light}), 40);
}

// The case file: [fluid] is material 0 (named "water" by default), [[materials]] the rows after
// it; a block names its material, walls default to material 0; the wcsph settings carry the table.
TEST(Materials, ReadFromTheCaseFile) {
  const CaseSpec c = read_case_text(two_layers("", "material = \"light\""), "m.toml");
  ASSERT_EQ(c.extra_materials.size(), 1u);
  EXPECT_EQ(c.fluid_name, "water");
  EXPECT_EQ(c.materials()[1].name, "light");
  EXPECT_DOUBLE_EQ(c.materials()[1].rho0, 750);
  EXPECT_DOUBLE_EQ(c.materials()[1].c0, 40);
  EXPECT_DOUBLE_EQ(c.largest_sound_speed(), 40);
  EXPECT_EQ(c.geometry[0].material, 1);  // the wall block named "light"
  EXPECT_EQ(c.geometry[1].material, 0);
  EXPECT_EQ(c.geometry[2].material, 1);
  const WcsphSettings<2> s = c.wcsph_settings<2>();
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_TRUE(s.multi_material());
  EXPECT_FLOAT_EQ(s.materials[1].rho0, 750);
  EXPECT_FLOAT_EQ(s.materials[0].alpha, 0.01f);
  // Defaults: the [fluid] one is named "water"; a material's sound speed from its max_speed.
  const CaseSpec d = read_case_text(replace(replace(two_layers(), "name = \"water\"\n", ""), "sound_speed = 40.0", "max_speed = 3.5"), "m.toml");
  EXPECT_EQ(d.fluid_name, "water");
  EXPECT_DOUBLE_EQ(d.materials()[1].c0, 35);
  bool derived = false;
  for (const auto& k : d.settings) derived = derived || (k.key == "materials[0].sound_speed" && k.origin == "derived");
  EXPECT_TRUE(derived);
  // A case without [[materials]] has one material and runs the single-material pass.
  const CaseSpec one = read_case_file(std::string(SEICHE_SOURCE_DIR) + "/cases/hydrostatic_2d.toml");
  EXPECT_EQ(one.materials().size(), 1u);
  EXPECT_FALSE(one.wcsph_settings<2>().multi_material());
}

TEST(Materials, ReaderErrorsNameTheKeyAndTheChoices) {
  // An unknown material name: the error names the block's key and the case's materials.
  {
    const std::string e = error_of(replace(two_layers(), "material = \"light\"", "material = \"lite\""));
    EXPECT_NE(e.find("geometry[2].material"), std::string::npos) << e;
    EXPECT_NE(e.find("\"lite\" is not a material of this case; its materials are \"water\" ([fluid]), \"light\" (materials[0])"),
              std::string::npos)
        << e;
    EXPECT_TRUE(std::regex_search(e, std::regex("^m\\.toml:[0-9]+:[0-9]+: "))) << e;  // file, line, column
  }
  // A level gauge's material, by name.
  {
    const std::string e = error_of(two_layers() + "[[probes.level]]\nname = \"g\"\nposition = [0.2, 0.0]\nmaterial = \"oil\"\n");
    EXPECT_NE(e.find("probes.level[0].material"), std::string::npos) << e;
    EXPECT_NE(e.find("\"oil\" is not a material of this case"), std::string::npos) << e;
  }
  // A name names columns of probes/global.csv: no commas.
  EXPECT_NE(error_of(replace(two_layers(), "name = \"light\"", "name = \"li,ght\"")).find("without quotes, commas"),
            std::string::npos);
  // Names: unique, and unlike the [fluid] one.
  EXPECT_NE(error_of(replace(two_layers(), "name = \"light\"", "name = \"water\"")).find("names the [fluid] material already"),
            std::string::npos);
  // Both or neither of sound_speed and max_speed.
  EXPECT_NE(error_of(replace(two_layers(), "sound_speed = 40.0\n", "")).find("missing materials[0].sound_speed or materials[0].max_speed"),
            std::string::npos);
  EXPECT_NE(error_of(replace(two_layers(), "sound_speed = 40.0\n", "sound_speed = 40.0\nmax_speed = 4.0\n")).find("not both"),
            std::string::npos);
  // Bounds and types of the schema.
  EXPECT_NE(error_of(replace(two_layers(), "density = 750.0", "density = -750.0")).find("materials[0].density"),
            std::string::npos);
  EXPECT_NE(error_of(replace(two_layers(), "gamma = 7.0", "gamma = \"seven\"")).find("expected a number"), std::string::npos);
  EXPECT_NE(error_of(replace(two_layers(), "gamma = 7.0", "gama = 7.0")).find("did you mean 'materials[0].gamma'"),
            std::string::npos);
  // A material no block takes.
  EXPECT_NE(error_of(replace(two_layers(), "material = \"light\"\n", "")).find("no geometry block takes the material \"light\""),
            std::string::npos);
  // A void block has no material.
  EXPECT_NE(error_of(two_layers() + "[[geometry]]\nshape = \"box\"\nkind = \"void\"\nmaterial = \"light\"\nmin = [0.0, 0.5]\nmax = [0.1, 0.6]\n")
                .find("does not apply to a void box block"),
            std::string::npos);
  // ISPH and particle shifting take one material, and say why.
  const std::string isph = error_of(two_layers("viscosity = \"laminar\"", "", "scheme = \"isph\""));
  EXPECT_NE(isph.find("sph.scheme = \"isph\" takes one material"), std::string::npos) << isph;
  const std::string shift = error_of(two_layers() + "[shifting]\nmodel = \"lind\"\n");
  EXPECT_NE(shift.find("particle shifting takes one material"), std::string::npos) << shift;
}

namespace {

// The head of the hydrostatic-start cases below: 2-D water, c0 = 20 m/s, dp = 0.1 m.
const std::string kHydroHead = R"([case]
dimension = 2
end_time = 0.1
[fluid]
density = 1000.0
sound_speed = 20.0
[sph]
dp = 0.1
)";

// A geometry block of those cases: a box of `kind` from `lo` to `hi`, with `more` keys.
std::string box(const char* kind, const char* lo, const char* hi, const char* more = "") {
  return fmt::format("[[geometry]]\nshape = \"box\"\nkind = \"{}\"\n{}min = [{}]\nmax = [{}]\n", kind, more, lo, hi);
}

// The hydrostatic start of the case `text` against `expected(x, y, block)` at every point of the
// filled lattices, to round-off (NaN: no fluid there, none computed).
void expect_hydrostatic(const std::string& text, const std::function<double(double, double, int)>& expected) {
  const CaseSpec c = read_case_text(text, "hydrostatic.toml");
  const FilledLattice<2> lat = fill_lattice<2>(c.geometry, c.dp);
  const std::vector<double> p = initial_hydrostatic_pressure<2>(c, lat);
  for (std::size_t i = 0; i < lat.x.size(); ++i) {
    const double x = lat.x[i][0], y = lat.x[i][1], e = expected(x, y, lat.block[i]);
    if (std::isnan(e)) {
      EXPECT_TRUE(std::isnan(p[i])) << x << " " << y;
      continue;
    }
    EXPECT_NEAR(p[i], e, 1e-9 * 1000 * 9.81) << x << " " << y;
  }
}

}  // namespace

// The initial state of layered blocks: the piecewise hydrostatic pressure p = rho_u g (H - y) in
// the upper layer and rho_u g h_u + rho_w g (y_i - y) below the interface y_i, at every particle
// to round-off; each particle's density from its own material's state equation and its mass
// rho dp^D; walls at their material's rho0.
TEST(Materials, PiecewiseHydrostaticInitialPressure) {
  const CaseSpec c = read_case_text(two_layers(), "m.toml");
  const ParticleSet<2> ps = build_particles<2>(c);
  const WcsphSettings<2> s = c.wcsph_settings<2>();
  const double g = 9.81, H = 0.6, yi = 0.3, dp = 0.02;
  auto exact_at = [&](double y) { return y > yi ? 750 * g * (H - y) : 750 * g * (H - yi) + 1000 * g * (yi - y); };
  // The pressure as computed (double precision): the profile to round-off.
  const FilledLattice<2> lat = fill_lattice<2>(c.geometry, c.dp);
  const std::vector<double> hp = initial_hydrostatic_pressure<2>(c, lat);
  double worst = 0;
  for (std::size_t i = 0; i < lat.x.size(); ++i)
    if (c.geometry[lat.block[i]].kind == BlockKind::Fluid) worst = std::max(worst, std::fabs(hp[i] - exact_at(lat.x[i][1])));
  std::printf("initial pressure: largest difference from the piecewise hydrostatic profile %.3g Pa of %.1f Pa at the bottom\n",
              worst, exact_at(0));
  EXPECT_LT(worst, 1e-9);
  std::size_t n[2] = {0, 0};
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const int m = ps.material[i];
    const TaitEOS eos = s.materials[m].eos();
    if (!ps.is_fluid(i)) {
      EXPECT_EQ(m, 0);
      EXPECT_FLOAT_EQ(ps.rho[i], 1000);
      EXPECT_FLOAT_EQ(ps.mass[i], real(1000 * dp * dp));
      continue;
    }
    const double y = ps.pos[i][1];
    EXPECT_EQ(m, y > yi ? 1 : 0) << y;
    ++n[m];
    const double exact = exact_at(y);
    // The particle's pressure is its state equation's at its (single-precision) density.
    EXPECT_NEAR(ps.p[i], exact, 1e-6 * eos.B()) << "y = " << y;
    EXPECT_FLOAT_EQ(ps.rho[i], eos.density(static_cast<real>(exact)));
    EXPECT_FLOAT_EQ(ps.mass[i], ps.rho[i] * real(dp * dp));
  }
  EXPECT_EQ(n[0], 300u);
  EXPECT_EQ(n[1], 300u);
  // Continuous at the interface: the two rows beside it differ by the weight of half a spacing
  // of each material.
  double below = 0, above = 0;
  for (std::size_t i = 0; i < lat.x.size(); ++i) {
    if (std::fabs(lat.x[i][1] - (yi - dp / 2)) < 1e-9 && std::fabs(lat.x[i][0] - 0.21) < 1e-9) below = hp[i];
    if (std::fabs(lat.x[i][1] - (yi + dp / 2)) < 1e-9 && std::fabs(lat.x[i][0] - 0.21) < 1e-9) above = hp[i];
  }
  EXPECT_NEAR(below - above, (1000 + 750) * g * dp / 2, 1e-9);
}

// Columns, not blocks: two stacked blocks of one material start as one column (the lower block
// under the weight of the upper one); a wall shelf ends a column (the water above it rests on it).
TEST(Materials, HydrostaticColumnsAcrossBlocksAndGaps) {
  const std::string text = kHydroHead + box("fluid", "0.0, 0.0", "1.0, 0.5") + box("fluid", "0.0, 0.5", "1.0, 1.0") +
                           box("wall", "0.0, 0.6", "0.5, 0.7");
  const double g = 9.81;
  expect_hydrostatic(text, [&](double x, double y, int block) {
    if (block == 2) return std::numeric_limits<double>::quiet_NaN();  // the shelf
    // Right of the shelf: one column to y = 1; left of it: the water above the shelf (to y = 1)
    // and the water below it (to y = 0.6, the shelf's underside).
    const double top = x > 0.5 || y > 0.7 ? 1.0 : 0.6;
    return 1000 * g * (top - y);
  });
}

// Blocks whose sides are no whole numbers of dp, each on its own fitted lattice: rho g (H - y)
// from the written surface, and oil of another width (another lattice) above the water adds its
// weight where it lies over it.
TEST(Materials, HydrostaticFromTheWrittenSurfaceAcrossLattices) {
  const std::string text = kHydroHead + "[[materials]]\nname = \"oil\"\ndensity = 800.0\nsound_speed = 30.0\n" +
                           box("fluid", "0.0, 0.0", "1.0, 0.537") + box("fluid", "0.0, 0.537", "0.73, 0.911", "material = \"oil\"\n");
  const double g = 9.81;
  expect_hydrostatic(text, [&](double x, double y, int block) {
    if (block == 1) return 800 * g * (0.911 - y);
    return (x < 0.73 ? 800 * g * (0.911 - 0.537) : 0.0) + 1000 * g * (0.537 - y);
  });
}

// Gravity along no lattice axis: each block under its own highest particle, as before columns.
TEST(Materials, HydrostaticWithTiltedGravity) {
  const std::string text = kHydroHead + "[physics]\ngravity = [3.0, -4.0]\n" + box("fluid", "0.0, 0.0", "1.0, 0.5");
  const CaseSpec c = read_case_text(text, "tilt.toml");
  const FilledLattice<2> lat = fill_lattice<2>(c.geometry, c.dp);
  const std::vector<double> p = initial_hydrostatic_pressure<2>(c, lat);
  double top = -1e300;
  for (const auto& x : lat.x) top = std::max(top, (-3 * x[0] + 4 * x[1]) / 5);
  for (std::size_t i = 0; i < lat.x.size(); ++i)
    EXPECT_NEAR(p[i], 1000 * 5 * (top + 0.05 - (-3 * lat.x[i][0] + 4 * lat.x[i][1]) / 5), 1e-9);
}

// The two-material star state (riemann.hpp): with one impedance it is Zhang's state; symmetric in
// the two sides; with the limiter open (beta = 1) the acoustic state of Parshikov & Medin; its
// U_L - U* that state's, so that in a still interface (dU = 0, equal pressures) nothing moves.
TEST(Materials, TwoMaterialRiemannState) {
  const real rho = 1000, c0 = 30, eta = 3;
  for (real dU : {real(-0.5), real(0), real(0.2), real(50)}) {
    const real z = zhang_two_material_star_pressure(rho * c0, rho * c0, rho, rho, 2000, 1500, dU, eta);
    EXPECT_NEAR(z, zhang_star_pressure(2000, 1500, rho, dU, c0, eta), 1e-4 * (2000 + std::fabs(rho * c0 * dU)));
  }
  EXPECT_NEAR(parshikov_left_minus_star(rho * c0, rho * c0, real(0.2), 500), zhang_left_minus_star(real(0.2), 500, rho, c0), 1e-7);
  const real Zw = 1000 * 30, Zl = 750 * 40;
  for (real dU : {real(-0.3), real(0.1), real(2)}) {
    EXPECT_FLOAT_EQ(zhang_two_material_star_pressure(Zw, Zl, 1000, 750, 3000, 2500, dU, eta),
                    zhang_two_material_star_pressure(Zl, Zw, 750, 1000, 2500, 3000, dU, eta));
  }
  // beta = 1 once eta dU exceeds cbar = (Z_L + Z_R)/(rho_L + rho_R).
  EXPECT_NEAR(zhang_two_material_star_pressure(Zw, Zl, 1000, 750, 3000, 2500, 20, eta),
              parshikov_star_pressure(Zw, Zl, 3000, 2500, 20), 1e-3);
  EXPECT_FLOAT_EQ(zhang_two_material_star_pressure(Zw, Zl, 1000, 750, 2207, 2207, 0, eta), 2207);
  EXPECT_FLOAT_EQ(parshikov_left_minus_star(Zw, Zl, 0, 0), 0);
}

// Riemann SPH's continuity between two materials (schemes/riemann_pair.hpp, RiemannPairCoeffs::
// jump = 0): the pressure jump's term of U* is a density diffusion, taken within one material
// only. At rest a pair of water and air at different pressures then changes neither density; the
// same pair within one material (jump = 1) diffuses, and both still feel the star pressure.
TEST(Materials, RiemannContinuityBetweenMaterialsTakesNoPressureJump) {
  const WendlandC2<2> kern(real(0.03));
  RiemannConstants k{};
  k.h = real(0.03);
  k.eta2 = real(0.01) * k.h * k.h;
  k.c0 = 387;
  k.eta = 3;
  k.wall_visc = 1;
  const Vec<2> g{{0, real(-9.81)}}, dx{{0, real(0.02)}}, zero = Vec<2>::zero();
  auto pair = [&](real jump, real p_a, real p_b) {
    const RiemannPairCoeffs pc{real(387), real(30), real(0), real(0), real(0), real(0), jump};
    return riemann_pair<2, WendlandC2<2>, RiemannSolverKind::ZhangLimited, false, false, true>(
        kern, k, pc, g, dx, zero, zero, dot(dx, dx), real(1000 * 4e-4), real(1), real(1.2), real(1000), p_a, p_b,
        real(0), real(0));
  };
  const auto across = pair(0, 1000, 1200), within = pair(1, 1000, 1200);
  EXPECT_EQ(across.dr, 0) << "no density change at rest across the interface";
  EXPECT_NE(within.dr, 0) << "within one material the jump diffuses density";
  EXPECT_FLOAT_EQ(across.acc[1], within.acc[1]) << "the momentum takes the star pressure either way";
  EXPECT_GT(across.acc[1], 0) << "pushed apart along dx by the positive star pressure";
  // With a velocity jump the continuity is the impedances' share of it, as without a pressure jump.
  const Vec<2> u{{0, real(-0.01)}};
  const RiemannPairCoeffs pc{real(387), real(30), real(0), real(0), real(0), real(0), real(0)};
  const auto moving = riemann_pair<2, WendlandC2<2>, RiemannSolverKind::ZhangLimited, false, false, true>(
      kern, k, pc, g, dx, u, u, dot(dx, dx), real(1000 * 4e-4), real(1), real(1.2), real(1000), real(1000), real(1200),
      real(0), real(0));
  const auto same_p = riemann_pair<2, WendlandC2<2>, RiemannSolverKind::ZhangLimited, false, false, true>(
      kern, k, pc, g, dx, u, u, dot(dx, dx), real(1000 * 4e-4), real(1), real(1.2), real(1000), real(1000), real(1000),
      real(0), real(0));
  EXPECT_GT(moving.dr, 0) << "approaching: the air compresses";
  EXPECT_FLOAT_EQ(moving.dr, same_p.dr);
}

namespace {

// A doubly periodic box, left half material 0, right half "b" (denser, stiffer), random
// velocities and densities: the net force of one evaluation cancels pair by pair and the
// momentum stays put over 60 steps.
void check_momentum(const std::string& fluid, const std::string& sph, const char* what) {
  SCOPED_TRACE(what);
  const std::string text =
      test::periodic_box_case("density = 1000.0\nsound_speed = 10.0\nalpha = 0.1\nkinematic_viscosity = 1e-3\n" + fluid,
                              "dp = 0.05\n" + sph, 0.02,
                              "[[materials]]\nname = \"b\"\ndensity = 1300.0\nsound_speed = 14.0\nalpha = 0.05\n"
                              "kinematic_viscosity = 3e-3") +
      "[[geometry]]\nshape = \"box\"\nkind = \"fluid\"\nmaterial = \"b\"\nmin = [0.5, 0.0]\nmax = [1.0, 1.0]\n"
      "hydrostatic = false\n";  // the right half: the later block takes the box's particles there
  const CaseSpec c = read_case_text(text, "periodic_two.toml");
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  seiche::test::expect_momentum_conserved(sim, 7, [](int m) { return m == 0 ? 1000.0 : 1300.0; }, 400, what);
}

}  // namespace

TEST(Materials, PairForcesCancelAcrossAnInterface) {
  check_momentum("viscosity = \"artificial\"", "density_diffusion = \"fourtakas\"", "WCSPH, artificial viscosity, Fourtakas");
  check_momentum("viscosity = \"artificial\"", "density_diffusion = \"antuono\"", "WCSPH, artificial viscosity, Antuono");
  check_momentum("viscosity = \"laminar\"", "density_diffusion = \"molteni\"", "WCSPH, laminar viscosity, Molteni");
  check_momentum("viscosity = \"none\"", "scheme = \"riemann\"", "Riemann SPH, zhang_limited");
  check_momentum("viscosity = \"laminar\"", "scheme = \"riemann\"\nriemann_solver = \"parshikov_medin\"",
                 "Riemann SPH, parshikov_medin, laminar viscosity");
  check_momentum("viscosity = \"artificial\"", "scheme = \"riemann\"\nriemann_hydrostatic_correction = true",
                 "Riemann SPH, zhang_limited, artificial viscosity");
}

// Surface tension (schemes/surface_tension.cpp): the curvature's sums give D num/den, 0 without a
// denominator; on a disc of one material (R = 0.25 m) in another, at rest and without pressure,
// one evaluation's capillary force pulls the disc in: sum_a m_a a_a . e_r = -sigma 2 pi R / R =
// -2 pi sigma, the integral of -sigma kappa over the circle, which a pressure jump of sigma/R
// inside balances, within 10 %; by the disc's symmetry the net force vanishes.
TEST(Materials, SurfaceTensionPullsADiscIn) {
  real num = 0, den = 0;
  curvature_sums_add(real(2), real(0.5), real(4), real(-0.25), num, den);
  EXPECT_FLOAT_EQ(num, 1.0f);
  EXPECT_FLOAT_EQ(den, 2.0f);
  EXPECT_FLOAT_EQ(curvature(2, num, den), 1.0f);
  EXPECT_EQ(curvature(3, real(1), real(0)), 0);

  const double sigma = 0.8, R = 0.25;
  const std::string text =
      test::periodic_box_case("density = 1.0\nsound_speed = 10.0\nviscosity = \"none\"",
                              "dp = 0.01\ndensity_diffusion = \"none\"", 0.01,
                              fmt::format("[[materials]]\nname = \"drop\"\ndensity = 1.0\nsound_speed = 10.0\n"
                                          "[[surface_tension]]\nbetween = [\"water\", \"drop\"]\ncoefficient = {}",
                                          sigma)) +
      fmt::format("[[geometry]]\nshape = \"disc\"\nkind = \"fluid\"\nmaterial = \"drop\"\ncenter = [0.5, 0.5]\n"
                  "radius = {}\nhydrostatic = false\n",
                  R);
  const CaseSpec c = read_case_text(text, "disc.toml");
  ASSERT_EQ(c.surface_tension.size(), 1u);
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  sim.initial_time_step();
  const auto& ps = sim.particles();
  double fr = 0, fx = 0, fy = 0, fs = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double dx = ps.pos[i][0] - 0.5, dy = ps.pos[i][1] - 0.5, r = std::hypot(dx, dy);
    const double ax = ps.acc[i][0], ay = ps.acc[i][1], m = ps.mass[i];
    fx += m * ax;
    fy += m * ay;
    fs += m * std::hypot(ax, ay);
    if (r > 0) fr += m * (ax * dx + ay * dy) / r;
  }
  std::printf("radial force %.5g N/m against -2 pi sigma = %.5g; net (%.3g, %.3g) of sum |m a| %.4g\n", fr,
              -2 * M_PI * sigma, fx, fy, fs);
  // Measured: 7.6 % above at R = 25 dp (the curvature of a lattice's staircase; the square drop
  // of `seiche validate square_drop` measures the jump it makes at rest).
  EXPECT_NEAR(fr, -2 * M_PI * sigma, 0.1 * 2 * M_PI * sigma);
  EXPECT_LT(std::fabs(fx), 1e-4 * fs);
  EXPECT_LT(std::fabs(fy), 1e-4 * fs);
  // A pair no material of the case has, or one material twice, is refused by name.
  EXPECT_NE(error_of(replace(text, "between = [\"water\", \"drop\"]", "between = [\"water\", \"oil\"]"))
                .find("\"oil\" is not a material of this case"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "between = [\"water\", \"drop\"]", "between = [\"drop\", \"drop\"]")).find("twice"),
            std::string::npos);
  EXPECT_NE(error_of(replace(text, "between = [\"water\", \"drop\"]", "between = [\"drop\"]")).find("an interface has two"),
            std::string::npos);
}
