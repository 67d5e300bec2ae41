// Triangle meshes as geometry (geometry/mesh.hpp, shape = "mesh"): a box read from an ASCII STL
// fills the same lattice points as the same box written as a box block; its volume, signed
// distance and transform; the refusals of meshes that are open, inconsistently oriented or inside
// out (and their repair when asked); the case reader's handling of the file path.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "seiche/core/error.hpp"
#include "seiche/geometry/lattice_fill.hpp"
#include "seiche/geometry/mesh.hpp"
#include "seiche/io/case_reader.hpp"
#include "tiny_case.hpp"

using namespace seiche;
namespace fs = std::filesystem;

namespace {

using Tri = std::array<std::array<double, 3>, 3>;

// The 12 triangles of the box [lo, hi], normals outward.
std::vector<Tri> box_triangles(const double lo[3], const double hi[3]) {
  auto P = [&](int i, int j, int k) { return std::array<double, 3>{i ? hi[0] : lo[0], j ? hi[1] : lo[1], k ? hi[2] : lo[2]}; };
  // Each face as a quad a b c d, counter-clockwise seen from outside.
  const int quads[6][4][3] = {{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}},   // -z
                              {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},   // +z
                              {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},   // -y
                              {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},   // +y
                              {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}},   // -x
                              {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};  // +x
  std::vector<Tri> t;
  for (const auto& q : quads) {
    auto v = [&](int n) { return P(q[n][0], q[n][1], q[n][2]); };
    t.push_back({v(0), v(1), v(2)});
    t.push_back({v(0), v(2), v(3)});
  }
  return t;
}

std::string write_ascii_stl(const std::string& name, const std::vector<Tri>& tris) {
  const fs::path dir = fs::temp_directory_path() / ("seiche_mesh_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream f(p);
  f << "solid test\n";
  for (const Tri& t : tris) {
    f << "facet normal 0 0 0\nouter loop\n";
    for (const auto& v : t) f << "vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    f << "endloop\nendfacet\n";
  }
  f << "endsolid test\n";
  return p.string();
}

std::string load_error(const std::string& path, bool repair = false) {
  try {
    TriangleMesh::load(path, MeshTransform{}, repair);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "accepted";
}

const double kLo[3] = {0.1, 0.2, 0.0}, kHi[3] = {0.4, 0.5, 0.3};

}  // namespace

TEST(Mesh, StlBoxFillsTheSameParticlesAsABoxBlock) {
  const std::string path = write_ascii_stl("box.stl", box_triangles(kLo, kHi));
  GeometryBlock mesh_block;
  mesh_block.shape = ShapeKind::Mesh;
  mesh_block.kind = BlockKind::Fluid;
  mesh_block.mesh = TriangleMesh::load(path, MeshTransform{}, false);
  GeometryBlock box_block;
  box_block.shape = ShapeKind::Box;
  box_block.kind = BlockKind::Fluid;
  for (int d = 0; d < 3; ++d) {
    box_block.min[d] = kLo[d];
    box_block.max[d] = kHi[d];
  }
  const double dp = 0.02;
  const FilledLattice<3> a = fill_lattice<3>({mesh_block}, dp), b = fill_lattice<3>({box_block}, dp);
  ASSERT_EQ(a.x.size(), 15u * 15u * 15u);
  ASSERT_EQ(a.x.size(), b.x.size());
  for (std::size_t i = 0; i < a.x.size(); ++i)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(a.x[i][d], b.x[i][d]);
  // A hollow shell outside the surface: the same as the box's, except at the edges and corners
  // (a box's max-norm distance keeps them square, the mesh's Euclidean one rounds them).
  mesh_block.fill = box_block.fill = Fill::Hollow;
  mesh_block.layers = box_block.layers = 2;
  const FilledLattice<3> ha = fill_lattice<3>({mesh_block}, dp), hb = fill_lattice<3>({box_block}, dp);
  EXPECT_LT(ha.x.size(), hb.x.size());
  EXPECT_GT(ha.x.size(), 6u * 15u * 15u * 2u);  // the six faces' layers at least
}

TEST(Mesh, VolumeDistanceAndTransform) {
  const std::string path = write_ascii_stl("box.stl", box_triangles(kLo, kHi));
  const auto m = TriangleMesh::load(path, MeshTransform{}, false);
  EXPECT_EQ(m->triangles(), 12u);
  EXPECT_NEAR(m->volume(), 0.3 * 0.3 * 0.3, 1e-12);
  EXPECT_NEAR(m->area(), 6 * 0.09, 1e-12);
  const double centre[3] = {0.25, 0.35, 0.15}, outside[3] = {0.6, 0.35, 0.15};
  EXPECT_NEAR(m->signed_distance(centre), -0.15, 1e-12);
  EXPECT_NEAR(m->signed_distance(outside), 0.2, 1e-12);
  // Millimetres to metres, a quarter turn about z, then a shift.
  MeshTransform t;
  t.scale = 1e-3;
  t.rotate_deg[2] = 90;
  t.translate[0] = 1.0;
  const double lo_mm[3] = {0, 0, 0}, hi_mm[3] = {100, 200, 50};
  const auto r = TriangleMesh::load(write_ascii_stl("mm.stl", box_triangles(lo_mm, hi_mm)), t, false);
  double lo[3], hi[3];
  r->bounds(lo, hi);
  EXPECT_NEAR(lo[0], 1.0 - 0.2, 1e-9);  // y's 0.2 m now along -x
  EXPECT_NEAR(hi[0], 1.0, 1e-9);
  EXPECT_NEAR(lo[1], 0.0, 1e-9);
  EXPECT_NEAR(hi[1], 0.1, 1e-9);
  EXPECT_NEAR(hi[2], 0.05, 1e-9);
  EXPECT_NEAR(r->volume(), 0.1 * 0.2 * 0.05, 1e-12);
}

TEST(Mesh, RefusesOpenInconsistentAndInsideOutMeshes) {
  std::vector<Tri> tris = box_triangles(kLo, kHi);
  std::vector<Tri> open = tris;
  open.erase(open.begin() + 5);
  const std::string e_open = load_error(write_ascii_stl("open.stl", open));
  EXPECT_NE(e_open.find("not closed"), std::string::npos) << e_open;
  EXPECT_NE(e_open.find("open.stl"), std::string::npos) << e_open;
  EXPECT_NE(e_open.find("triangle "), std::string::npos) << e_open;

  std::vector<Tri> flipped = tris;
  std::swap(flipped[7][1], flipped[7][2]);
  const std::string flip_path = write_ascii_stl("flipped.stl", flipped);
  const std::string e_flip = load_error(flip_path);
  EXPECT_NE(e_flip.find("inconsistent orientation"), std::string::npos) << e_flip;
  EXPECT_NE(e_flip.find("triangle 7"), std::string::npos) << e_flip;
  const auto fixed = TriangleMesh::load(flip_path, MeshTransform{}, true);
  EXPECT_TRUE(fixed->repaired());
  EXPECT_NEAR(fixed->volume(), 0.027, 1e-12);

  std::vector<Tri> inside_out = tris;
  for (Tri& t : inside_out) std::swap(t[1], t[2]);
  const std::string io_path = write_ascii_stl("inside_out.stl", inside_out);
  const std::string e_io = load_error(io_path);
  EXPECT_NE(e_io.find("point inward"), std::string::npos) << e_io;
  const auto turned = TriangleMesh::load(io_path, MeshTransform{}, true);
  EXPECT_TRUE(turned->repaired());
  const double centre[3] = {0.25, 0.35, 0.15};
  EXPECT_LT(turned->signed_distance(centre), 0.0);

  EXPECT_NE(load_error("/nonexistent/none.stl").find("cannot open"), std::string::npos);
  const std::string txt = write_ascii_stl("box.txt", tris);
  EXPECT_NE(load_error(txt).find(".stl (ASCII or binary), .obj, .off or .ply"), std::string::npos);
}

TEST(Mesh, CaseReaderResolvesTheFileAndRecordsTheMesh) {
  const std::string path = write_ascii_stl("box.stl", box_triangles(kLo, kHi));
  const std::string dir = fs::path(path).parent_path().string();
  const std::string text = test::tiny_head_3d() + R"(
[[geometry]]
shape = "mesh"
kind = "fluid"
file = "box.stl"
)";
  const CaseSpec c = read_case_text(text, dir + "/case.toml");  // relative to the case file
  ASSERT_EQ(c.geometry.size(), 1u);
  ASSERT_TRUE(c.geometry[0].mesh);
  EXPECT_EQ(c.geometry[0].mesh_file, path);
  bool volume = false, digest = false;
  for (const auto& s : c.settings) {
    volume = volume || (s.key == "geometry[0].mesh_volume" && s.origin == "derived");
    digest = digest || (s.key == "geometry[0].mesh_digest" && s.value.size() == 16);
  }
  EXPECT_TRUE(volume);
  EXPECT_TRUE(digest);
  auto error_of = [&](const std::string& from, const std::string& to, const std::string& file) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    try {
      read_case_text(t, file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string missing = error_of("file = \"box.stl\"", "file = \"none.stl\"", dir + "/case.toml");
  EXPECT_NE(missing.find("geometry[0].file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("cannot open"), std::string::npos) << missing;
  const std::string flat = error_of("dimension = 3", "dimension = 2", dir + "/case.toml");
  EXPECT_NE(flat.find("\"mesh\" is a 3-D shape"), std::string::npos) << flat;
  const std::string stray = error_of("file = \"box.stl\"", "file = \"box.stl\"\nradius = 0.1", dir + "/case.toml");
  EXPECT_NE(stray.find("does not apply"), std::string::npos) << stray;
}

TEST(Mesh, ReadsObj) {
  // The unit cube as an OBJ file: 8 vertices, 12 faces (1-based indices), normals outward.
  const fs::path dir = fs::temp_directory_path() / ("seiche_mesh_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "cube.obj";
  std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                      "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                      "f 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";
  const auto m = TriangleMesh::load(p.string(), MeshTransform{}, false);
  EXPECT_EQ(m->triangles(), 12u);
  EXPECT_NEAR(m->volume(), 1.0, 1e-12);
  EXPECT_FALSE(m->repaired());
}
