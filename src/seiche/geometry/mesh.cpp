#include "seiche/geometry/mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

// CGAL's headers, with the warnings of code that is not ours (GCC and clang) silenced.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include "seiche/io/digest.hpp"

namespace seiche {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, Kernel, CGAL::Default, Tree>;

struct TriangleMesh::Impl {
  Mesh mesh;
  std::unique_ptr<Tree> tree;
  std::unique_ptr<Side> side;
  double volume = 0, area = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
};

TriangleMesh::TriangleMesh() : impl_(std::make_unique<Impl>()) {}
TriangleMesh::~TriangleMesh() = default;

namespace {

std::string corners(const std::vector<Point>& pts, const std::vector<std::size_t>& tri) {
  std::string s;
  for (std::size_t v : tri)
    s += fmt::format("{}({:.6g}, {:.6g}, {:.6g})", s.empty() ? "" : " ", pts[v].x(), pts[v].y(), pts[v].z());
  return s;
}

// The soup's first defect, by triangle index in the file: an edge not shared by exactly two
// triangles (the mesh is not closed, or not manifold), or shared by two that run it the same way
// (their normals disagree). Empty when there is none.
std::string first_defect(const std::vector<Point>& pts, const std::vector<std::vector<std::size_t>>& tris) {
  struct Use {
    std::size_t tri;
    bool forward;  // the triangle runs the edge from its smaller to its larger vertex
  };
  std::map<std::pair<std::size_t, std::size_t>, std::vector<Use>> edges;
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t a = tris[t][k], b = tris[t][(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({t, a < b});
    }
  // The defect of the lowest triangle index.
  std::size_t worst = tris.size();
  std::string what;
  for (const auto& [e, uses] : edges) {
    std::size_t first = uses[0].tri;
    std::string w;
    if (uses.size() == 1) {
      w = fmt::format("triangle {} ({}) has an edge no other triangle shares: the mesh is not closed (a hole or a gap)",
                      first, corners(pts, tris[first]));
    } else if (uses.size() > 2) {
      w = fmt::format("triangle {} ({}) shares an edge with {} other triangles: the mesh is not manifold", first,
                      corners(pts, tris[first]), uses.size() - 1);
    } else if (uses[0].forward == uses[1].forward) {
      first = std::max(uses[0].tri, uses[1].tri);
      const std::size_t other = std::min(uses[0].tri, uses[1].tri);
      w = fmt::format("triangle {} ({}) runs its edge with triangle {} the same way: their normals point to opposite sides "
                      "(inconsistent orientation)",
                      first, corners(pts, tris[first]), other);
    } else {
      continue;
    }
    if (first < worst) {
      worst = first;
      what = w;
    }
  }
  return what;
}

std::array<double, 9> rotation(const double deg[3]) {
  // R = Rz Ry Rx: about x first, then y, then z.
  const double pi = std::numbers::pi;
  const double a = deg[0] * pi / 180, b = deg[1] * pi / 180, c = deg[2] * pi / 180;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c), sc = std::sin(c);
  return {cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa,
          sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa,
          -sb,     cb * sa,                cb * ca};
}

}  // namespace

std::shared_ptr<const TriangleMesh> TriangleMesh::load(const std::string& path, const MeshTransform& t, bool repair) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw MeshError(fmt::format("cannot open the mesh file '{}'", path));
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext != ".stl" && ext != ".obj" && ext != ".off" && ext != ".ply")
    throw MeshError(fmt::format("'{}': a mesh file is .stl (ASCII or binary), .obj, .off or .ply", path));
  std::vector<Point> pts;
  std::vector<std::vector<std::size_t>> polys;
  if (!CGAL::IO::read_polygon_soup(path, pts, polys) || polys.empty())
    throw MeshError(fmt::format("'{}' could not be read as a {} mesh (or holds no triangles)", path, ext.substr(1)));
  for (std::size_t i = 0; i < polys.size(); ++i)
    if (polys[i].size() != 3)
      throw MeshError(fmt::format("'{}': face {} has {} corners; Seiche takes triangles (triangulate the mesh in the CAD tool)",
                                  path, i, polys[i].size()));
  // STL repeats each corner in every triangle: one vertex per position.
  PMP::merge_duplicate_points_in_polygon_soup(pts, polys);
  for (std::size_t i = 0; i < polys.size(); ++i)
    if (polys[i][0] == polys[i][1] || polys[i][1] == polys[i][2] || polys[i][0] == polys[i][2])
      throw MeshError(fmt::format("'{}': triangle {} ({}) has two corners at one point (a degenerate triangle)", path, i,
                                  corners(pts, polys[i])));
  // The transform.
  const auto R = rotation(t.rotate_deg);
  for (Point& p : pts) {
    const double x[3] = {p.x() * t.scale, p.y() * t.scale, p.z() * t.scale};
    double y[3];
    for (int r = 0; r < 3; ++r) y[r] = R[3 * r] * x[0] + R[3 * r + 1] * x[1] + R[3 * r + 2] * x[2] + t.translate[r];
    p = Point(y[0], y[1], y[2]);
  }
  std::shared_ptr<TriangleMesh> out(new TriangleMesh());
  out->digest_ = digest64(bytes);
  const std::string defect = first_defect(pts, polys);
  if (!defect.empty()) {
    const bool orientation_only = defect.find("inconsistent orientation") != std::string::npos;
    if (!(repair && orientation_only))
      throw MeshError(fmt::format("'{}': {}{}", path, defect,
                                  orientation_only ? "; geometry[].repair = true orients the triangles consistently" : ""));
    if (!PMP::orient_polygon_soup(pts, polys) || !first_defect(pts, polys).empty())
      throw MeshError(fmt::format("'{}': {}; the triangles could not be oriented consistently", path, defect));
    out->repaired_ = true;
  }
  Impl& m = *out->impl_;
  PMP::polygon_soup_to_polygon_mesh(pts, polys, m.mesh);
  if (!CGAL::is_closed(m.mesh) || !CGAL::is_triangle_mesh(m.mesh))
    throw MeshError(fmt::format("'{}': the triangles do not make a closed surface", path));
  if (!PMP::is_outward_oriented(m.mesh)) {
    if (!repair)
      throw MeshError(fmt::format("'{}': the triangles' normals point inward (the surface is inside out); reverse them in the "
                                  "CAD tool, or set geometry[].repair = true",
                                  path));
    PMP::reverse_face_orientations(m.mesh);
    out->repaired_ = true;
  }
  m.volume = PMP::volume(m.mesh);
  m.area = PMP::area(m.mesh);
  if (!(m.volume > 0)) throw MeshError(fmt::format("'{}': the surface encloses no volume", path));
  const CGAL::Bbox_3 box = PMP::bbox(m.mesh);
  for (int d = 0; d < 3; ++d) {
    m.lo[d] = box.min(d);
    m.hi[d] = box.max(d);
  }
  m.tree = std::make_unique<Tree>(faces(m.mesh).first, faces(m.mesh).second, m.mesh);
  m.tree->accelerate_distance_queries();
  m.side = std::make_unique<Side>(*m.tree);
  return out;
}

double TriangleMesh::signed_distance(const double x[3]) const {
  const Point p(x[0], x[1], x[2]);
  const double d = std::sqrt(impl_->tree->squared_distance(p));
  return (*impl_->side)(p) == CGAL::ON_BOUNDED_SIDE ? -d : d;
}

double TriangleMesh::volume() const { return impl_->volume; }
double TriangleMesh::area() const { return impl_->area; }
std::size_t TriangleMesh::triangles() const { return impl_->mesh.number_of_faces(); }
void TriangleMesh::bounds(double lo[3], double hi[3]) const {
  for (int d = 0; d < 3; ++d) {
    lo[d] = impl_->lo[d];
    hi[d] = impl_->hi[d];
  }
}

}  // namespace seiche
