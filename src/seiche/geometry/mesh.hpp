#pragma once
// A closed triangle mesh as a shape (geometry[].shape = "mesh"): read from STL (ASCII or binary),
// OBJ, OFF or PLY, checked (closed, consistently oriented, bounding a volume), transformed (scale,
// rotations about x, y and z, translation) and answered as a signed distance, negative inside,
// like the other shapes (geometry/shapes.hpp). CGAL does the work: its polygon-soup readers and
// repair (duplicate points merged), Surface_mesh, an AABB tree for distances and
// Side_of_triangle_mesh for inside tests (Debian's libcgal-dev). This header does not include
// CGAL: the mesh is behind a pointer.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace seiche {

// What is wrong with a mesh file, said so that the reader can put the file and key in front.
struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct MeshTransform {
  double scale = 1;                   // applied first, about the origin
  double rotate_deg[3] = {0, 0, 0};   // then rotations about x, y and z (degrees, in that order)
  double translate[3] = {0, 0, 0};    // then the translation (m)
  bool operator==(const MeshTransform&) const = default;
};

class TriangleMesh {
 public:
  // Reads the file and builds the mesh. A mesh that is not closed (an edge with one triangle),
  // not manifold (an edge with more than two) or whose triangles disagree on the orientation of
  // a shared edge is refused, naming the first bad triangle (its index in the file, from 0) and
  // its corners; one whose normals all point inward is refused too unless `repair`, which then
  // reverses them (and orients an inconsistent soup if it can).
  static std::shared_ptr<const TriangleMesh> load(const std::string& path, const MeshTransform& t, bool repair);
  ~TriangleMesh();

  // Distance to the surface, negative inside (m).
  double signed_distance(const double x[3]) const;
  double volume() const;        // m^3
  double area() const;          // m^2
  std::size_t triangles() const;
  void bounds(double lo[3], double hi[3]) const;
  std::uint64_t file_digest() const { return digest_; }  // XXH3-64 of the file's bytes
  bool repaired() const { return repaired_; }            // its normals were reversed or its soup oriented

 private:
  TriangleMesh();
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::uint64_t digest_ = 0;
  bool repaired_ = false;
};

}  // namespace seiche
