// Case files: every class of bad input gives an InputError naming the file, the key and the
// line; valid files (the shipped cases among them) parse.
#include <gtest/gtest.h>

#include "tiny_case.hpp"

#include <filesystem>
#include <regex>

#include "seiche/geometry/build_particles.hpp"
#include "seiche/io/case_reader.hpp"
#include "seiche/io/case_schema.hpp"
#include "seiche/run/simulation.hpp"

using namespace seiche;

namespace {

const std::string kValid = test::kTinyCase;

// The error from parsing `text` (and building its particles); fails the test if none.
InputError error_of(const std::string& text) {
  try {
    CaseSpec c = read_case_text(text, "bad.toml");
    build_particles<2>(c);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError({}, "");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

}  // namespace

TEST(CaseParse, ValidCaseParsesWithDefaults) {
  CaseSpec c = read_case_text(kValid, "ok.toml");
  EXPECT_EQ(c.name, "ok");
  EXPECT_EQ(c.dim, 2);
  EXPECT_DOUBLE_EQ(c.c0, 20.0);
  EXPECT_DOUBLE_EQ(c.h, 0.05 * 1.5);
  EXPECT_EQ(c.kernel, KernelKind::WendlandC2);
  EXPECT_EQ(c.output_dir, "results/ok");
  EXPECT_DOUBLE_EQ(c.gravity[1], -9.81);
  // Every schema key that was resolved appears once in the settings.
  bool found = false;
  for (const auto& s : c.settings) found = found || (s.key == "sph.kernel" && s.origin == "default");
  EXPECT_TRUE(found);
}

TEST(CaseParse, UnknownKeySuggestsNearest) {
  const InputError e = error_of(replace(kValid, "density = 1000.0", "densty = 1000.0"));
  EXPECT_EQ(e.place().file, "bad.toml");
  EXPECT_EQ(e.place().key, "fluid.densty");
  EXPECT_EQ(e.place().line, 6);
  EXPECT_NE(std::string(e.what()).find("did you mean 'fluid.density'"), std::string::npos) << e.what();
  const InputError t = error_of(replace(kValid, "[sph]", "[sphh]"));
  EXPECT_EQ(t.place().key, "sphh");
  EXPECT_NE(std::string(t.what()).find("did you mean 'sph'"), std::string::npos) << t.what();
  const InputError g = error_of(replace(kValid, "kind = \"fluid\"", "knd = \"fluid\""));
  EXPECT_EQ(g.place().key, "geometry[0].knd");
  EXPECT_NE(std::string(g.what()).find("did you mean 'geometry[0].kind'"), std::string::npos) << g.what();
}

TEST(CaseParse, MissingRequiredKey) {
  const InputError e = error_of(replace(kValid, "dp = 0.05\n", ""));
  EXPECT_EQ(e.place().key, "sph.dp");
  EXPECT_NE(std::string(e.what()).find("missing required key"), std::string::npos);
  EXPECT_EQ(error_of(replace(kValid, "end_time = 0.5\n", "")).place().key, "case.end_time");
  EXPECT_EQ(error_of(replace(kValid, "max_speed = 2.0\n", "")).place().key, "fluid");
  EXPECT_EQ(error_of(replace(kValid, "shape = \"box\"\n", "")).place().key, "geometry[0].shape");
  EXPECT_EQ(error_of(replace(kValid, "max = [0.5, 0.5]\n", "")).place().key, "geometry[0].max");
}

TEST(CaseParse, WrongTypes) {
  const InputError e = error_of(replace(kValid, "dp = 0.05", "dp = \"fine\""));
  EXPECT_EQ(e.place().key, "sph.dp");
  EXPECT_EQ(e.place().line, 10);
  EXPECT_NE(std::string(e.what()).find("expected a number, got a string"), std::string::npos) << e.what();
  EXPECT_EQ(error_of(replace(kValid, "dimension = 2", "dimension = 2.5")).place().key, "case.dimension");
  EXPECT_EQ(error_of(replace(kValid, "min = [0.0, 0.0]", "min = [0.0, 0.0, 0.0]")).place().key, "geometry[0].min");
  EXPECT_EQ(error_of(replace(kValid, "kind = \"fluid\"", "kind = \"water\"")).place().key, "geometry[0].kind");
  EXPECT_EQ(error_of("sph = 3\n" + replace(kValid, "[sph]\ndp = 0.05", "")).place().key, "sph");
}

TEST(CaseParse, NonPhysicalValues) {
  const InputError e = error_of(replace(kValid, "dp = 0.05", "dp = -0.01"));
  EXPECT_EQ(e.place().key, "sph.dp");
  EXPECT_NE(std::string(e.what()).find("greater than 0"), std::string::npos) << e.what();
  EXPECT_EQ(error_of(replace(kValid, "dp = 0.05", "dp = 0.0")).place().key, "sph.dp");
  EXPECT_EQ(error_of(replace(kValid, "density = 1000.0", "density = -1000.0")).place().key, "fluid.density");
  EXPECT_EQ(error_of(replace(kValid, "end_time = 0.5", "end_time = -1.0")).place().key, "case.end_time");
  EXPECT_EQ(error_of(replace(kValid, "max = [0.5, 0.5]", "max = [-0.5, 0.5]")).place().key, "geometry[0].max");
  EXPECT_EQ(error_of(replace(kValid, "dimension = 2", "dimension = 4")).place().key, "case.dimension");
  // An integer no double holds exactly (2^63 - 1) is a number like any other, judged by the bounds
  // (the fuzzer found it escaping as std::bad_optional_access).
  EXPECT_EQ(error_of(replace(kValid, "dp = 0.05", "dp = 9223372036854775807")).place().key, "sph.dp");
  EXPECT_EQ(error_of(replace(kValid, "max = [0.5, 0.5]", "max = [9223372036854775807, 0.5]")).place().key, "geometry[0].max[0]");
}

TEST(CaseParse, NoFluidParticles) {
  const InputError e = error_of(replace(kValid, "max = [0.5, 0.5]", "max = [0.01, 0.01]"));
  EXPECT_EQ(e.place().key, "geometry");
  EXPECT_NE(std::string(e.what()).find("no fluid particles"), std::string::npos) << e.what();
  const InputError w = error_of(replace(kValid, "kind = \"fluid\"", "kind = \"wall\""));
  EXPECT_EQ(w.place().key, "geometry");
}

TEST(CaseParse, KeysThatDoNotApply) {
  EXPECT_EQ(error_of(replace(kValid, "max = [0.5, 0.5]\n", "max = [0.5, 0.5]\nradius = 1.0\n")).place().key,
            "geometry[0].radius");
  EXPECT_EQ(error_of(replace(kValid, "max = [0.5, 0.5]\n", "max = [0.5, 0.5]\nlayers = 2\n")).place().key,
            "geometry[0].layers");
  EXPECT_EQ(error_of(replace(kValid, "shape = \"box\"", "shape = \"sphere\"")).place().key, "geometry[0].shape");
}

TEST(CaseParse, LevelGaugeSurface) {
  const std::string probes = "\n[[probes.pressure]]\nname = \"P\"\nposition = [0.5, 0.1]\n"
                             "\n[[probes.level]]\nname = \"A\"\nposition = [0.2, 0.0]\n"
                             "\n[[probes.level]]\nname = \"B\"\nposition = [0.3, 0.0]\nsurface = \"floor_layer\"\n";
  const CaseSpec c = read_case_text(kValid + probes, "good.toml");
  ASSERT_EQ(c.level_probes.size(), 2u);
  EXPECT_EQ(c.level_probes[0].surface, LevelSurface::Highest);  // the default
  EXPECT_EQ(c.level_probes[1].surface, LevelSurface::FloorLayer);
  const InputError e = error_of(kValid + replace(probes, "\"floor_layer\"", "\"lowest\""));
  EXPECT_EQ(e.place().key, "probes.level[1].surface");
  EXPECT_NE(std::string(e.what()).find("floor_layer"), std::string::npos) << e.what();  // names the choices
  EXPECT_EQ(error_of(kValid + replace(probes, "position = [0.5, 0.1]\n", "position = [0.5, 0.1]\nsurface = \"highest\"\n"))
                .place()
                .key,
            "probes.pressure[0].surface");  // a pressure probe has no surface
}

TEST(CaseParse, PressureProbeParticles) {
  const std::string probes = "\n[[probes.pressure]]\nname = \"P\"\nposition = [0.5, 0.1]\n"
                             "\n[[probes.pressure]]\nname = \"Q\"\nposition = [0.45, 0.1]\nparticles = \"fluid\"\n"
                             "\n[[probes.level]]\nname = \"A\"\nposition = [0.2, 0.0]\n";
  const CaseSpec c = read_case_text(kValid + probes, "good.toml");
  ASSERT_EQ(c.pressure_probes.size(), 2u);
  EXPECT_FALSE(c.pressure_probes[0].fluid_only);  // the default: fluid and wall particles
  EXPECT_TRUE(c.pressure_probes[1].fluid_only);
  const InputError e = error_of(kValid + replace(probes, "\"fluid\"", "\"water\""));
  EXPECT_EQ(e.place().key, "probes.pressure[1].particles");
  EXPECT_NE(std::string(e.what()).find("fluid"), std::string::npos) << e.what();  // names the choices
  EXPECT_EQ(error_of(kValid + replace(probes, "position = [0.2, 0.0]\n", "position = [0.2, 0.0]\nparticles = \"all\"\n"))
                .place()
                .key,
            "probes.level[0].particles");  // a level gauge reads the fluid's kernel sum, not a pressure
}

TEST(CaseParse, InvalidToml) {
  const InputError e = error_of(replace(kValid, "dp = 0.05", "dp = = 0.05"));
  EXPECT_EQ(e.place().line, 10);
  EXPECT_NE(std::string(e.what()).find("not valid TOML"), std::string::npos);
}

TEST(CaseParse, UnwritableOutputDirectory) {
  std::string text = replace(kValid, "[[geometry]]", "[output]\ndirectory = \"/proc/seiche-cannot-write\"\n\n[[geometry]]");
  CaseSpec c = read_case_text(text, "bad.toml");
  RunOptions opt;
  opt.log = nullptr;
  try {
    Simulation<2> sim(c, opt);
    ADD_FAILURE() << "no error for an unwritable output directory";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().key, "output.directory");
    EXPECT_EQ(e.place().line, 13);
    EXPECT_NE(std::string(e.what()).find("/proc/seiche-cannot-write"), std::string::npos) << e.what();
  }
}

TEST(CaseParse, MessageFormat) {
  const InputError e = error_of(replace(kValid, "dp = 0.05", "dp = -1.0"));
  EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(R"(^bad\.toml:10:\d+: error: key 'sph\.dp': )"))) << e.what();
}

TEST(CaseParse, ShippedCasesParse) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(SEICHE_SOURCE_DIR) + "/cases")) {
    if (f.path().extension() != ".toml") continue;
    SCOPED_TRACE(f.path().string());
    EXPECT_NO_THROW(read_case_file(f.path().string()));
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(CaseParse, SchemaPathsAreUnique) {
  std::set<std::string> seen;
  for (const auto& k : case_schema()) EXPECT_TRUE(seen.insert(k.path).second) << k.path;
}

// Initial fields of a fluid block as expressions of x, y, z (muparser): each particle gets the
// value at its own position; the density follows the pressure by the state equation.
TEST(CaseParse, InitialFieldsFromExpressions) {
  const std::string text =
      replace(kValid, "max = [0.5, 0.5]\n",
              "max = [0.5, 0.5]\nvelocity = [\"-cos(2*pi*x) * sin(2*pi*y)\", 0.25]\npressure = \"100 * x + 50 * y^2\"\n");
  const CaseSpec c = read_case_text(text, "fields.toml");
  EXPECT_FALSE(c.geometry[0].hydrostatic);  // the pressure key replaces the hydrostatic start
  const ParticleSet<2> ps = build_particles<2>(c);
  const TaitEOS eos = c.wcsph_settings<2>().materials[0].eos();
  ASSERT_GT(ps.size(), 50u);
  double max_u = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double x = ps.pos[i][0], y = ps.pos[i][1];
    const double pi = 3.14159265358979323846;
    EXPECT_NEAR(ps.vel[i][0], -std::cos(2 * pi * x) * std::sin(2 * pi * y), 1e-6) << x << " " << y;
    EXPECT_FLOAT_EQ(ps.vel[i][1], 0.25f);
    EXPECT_NEAR(ps.rho[i], eos.density(static_cast<real>(100 * x + 50 * y * y + c.p_background)), 1e-4 * ps.rho[i]);
    EXPECT_NEAR(ps.p[i], 100 * x + 50 * y * y, 1e-3 * (1 + 100 * x + 50 * y * y) + 0.5);
    max_u = std::max(max_u, std::fabs(double(ps.vel[i][0])));
  }
  EXPECT_GT(max_u, 0.9);  // the field varies over the block: not one value for all
  // `seiche check` lists the expressions as given.
  bool listed = false;
  for (const auto& s : c.settings)
    if (s.key == "geometry[0].velocity")
      listed = s.value == "[\"-cos(2*pi*x) * sin(2*pi*y)\", 0.25]" && s.origin == "file";
  EXPECT_TRUE(listed);
}

TEST(CaseParse, BadInitialFieldExpressions) {
  auto with = [&](const std::string& extra) { return replace(kValid, "max = [0.5, 0.5]\n", "max = [0.5, 0.5]\n" + extra); };
  // Not an expression: the component, the line and muparser's reason.
  InputError e = error_of(with("velocity = [0.0, \"sin(2*pi*q)\"]\n"));
  EXPECT_EQ(e.place().key, "geometry[0].velocity[1]");
  EXPECT_EQ(e.place().line, 17);
  EXPECT_NE(std::string(e.what()).find("is not an expression of x, y, z"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("q"), std::string::npos) << e.what();
  EXPECT_EQ(error_of(with("velocity = [0.0, \"2 * (x + \"]\n")).place().key, "geometry[0].velocity[1]");
  EXPECT_EQ(error_of(with("velocity = [0.0, true]\n")).place().key, "geometry[0].velocity[1]");
  EXPECT_EQ(error_of(with("velocity = [\"x\"]\n")).place().key, "geometry[0].velocity");  // one per dimension
  EXPECT_EQ(error_of(with("pressure = \"rho * x\"\n")).place().key, "geometry[0].pressure");
  // The pressure key and a hydrostatic start exclude each other.
  e = error_of(with("pressure = 10.0\nhydrostatic = true\n"));
  EXPECT_EQ(e.place().key, "geometry[0].hydrostatic");
  // A value that is not finite at some particle, and a pressure the state equation cannot take.
  e = error_of(with("velocity = [\"sqrt(x - 0.25)\", 0.0]\n"));
  EXPECT_EQ(e.place().key, "geometry[0].velocity[0]");
  EXPECT_NE(std::string(e.what()).find("nan"), std::string::npos) << e.what();
  e = error_of(with("pressure = \"-1e12\"\n"));
  EXPECT_EQ(e.place().key, "geometry[0].pressure");
  EXPECT_NE(std::string(e.what()).find("state equation"), std::string::npos) << e.what();
  // Walls take no initial fields.
  EXPECT_EQ(error_of(with("pressure = 1.0\n[[geometry]]\nshape = \"box\"\nkind = \"wall\"\nmin = [0.6, 0.0]\nmax = [0.7, 0.1]\n"
                          "velocity = [\"x\", 0.0]\n"))
                .place()
                .key,
            "geometry[1].velocity");
}

// Blocks that reach past a given domain: an error naming the block and the bound, not particles
// lost at the first step (walls thinner than the kernel support).
TEST(CaseParse, ParticlesOutsideTheGivenDomain) {
  auto error_in_simulation = [](const std::string& text) {
    RunOptions opt;
    opt.log = nullptr;
    opt.write_outputs = false;
    try {
      Simulation<2> sim(read_case_text(text, "domain.toml"), opt);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return InputError({}, "");
  };
  const std::string walls = "[[geometry]]\nshape = \"box\"\nkind = \"wall\"\nmin = [0.0, 0.0]\nmax = [0.5, 0.6]\n"
                            "fill = \"hollow\"\nopen = [\"+y\"]\n\n[[geometry]]";
  const std::string tank = replace(kValid, "[[geometry]]", walls);
  // Three layers of 0.05 m outside the box reach x = -0.125 m.
  InputError e = error_in_simulation(replace(tank, "[sph]", "[domain]\nmin = [-0.1, -0.2]\nmax = [0.7, 0.8]\n\n[sph]"));
  EXPECT_EQ(e.place().key, "domain.min");
  EXPECT_EQ(e.place().line, 10);
  EXPECT_NE(std::string(e.what()).find("geometry[0] at x = -0.125 m"), std::string::npos) << e.what();
  e = error_in_simulation(replace(tank, "[sph]", "[domain]\nmin = [-0.2, -0.2]\nmax = [0.6, 0.8]\n\n[sph]"));
  EXPECT_EQ(e.place().key, "domain.max");
  // Room for the walls: no error.
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  EXPECT_NO_THROW(Simulation<2>(read_case_text(replace(tank, "[sph]", "[domain]\nmin = [-0.2, -0.2]\nmax = [0.7, 0.8]\n\n[sph]"),
                                               "domain.toml"),
                                opt));
}

// A pressure probe more than half a spacing inside a wall is refused (it would read the wall
// particles' extrapolated state); one on the wall's face, as a flush sensor, is taken.
TEST(CaseParse, PressureProbeInsideAWall) {
  const std::string walls = "[[geometry]]\nshape = \"box\"\nkind = \"wall\"\nmin = [0.0, 0.0]\nmax = [0.5, 0.6]\n"
                            "fill = \"hollow\"\nopen = [\"+y\"]\n\n[[geometry]]";
  const std::string tank = replace(kValid, "[[geometry]]", walls);
  auto with_probe = [&](const char* position) {
    return tank + "\n[[probes.pressure]]\nname = \"S\"\nposition = " + position + "\n";
  };
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  try {
    Simulation<2> sim(read_case_text(with_probe("[0.55, 0.1]"), "probe.toml"), opt);
    ADD_FAILURE() << "a probe 0.05 m inside the right wall (dp = 0.05) was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place().key, "probes.pressure[0].position");
    EXPECT_NE(std::string(e.what()).find("inside the wall of geometry[0]"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Simulation<2>(read_case_text(with_probe("[0.5, 0.1]"), "probe.toml"), opt)) << "on the face";
  EXPECT_NO_THROW(Simulation<2>(read_case_text(with_probe("[0.51, 0.1]"), "probe.toml"), opt)) << "within dp/2 of the face";
  EXPECT_NO_THROW(Simulation<2>(read_case_text(with_probe("[0.25, 0.1]"), "probe.toml"), opt)) << "in the water";
}
