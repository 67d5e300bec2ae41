#include "seiche/boundaries/body_contact.hpp"

#include <btBulletCollisionCommon.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <numbers>
#include <stdexcept>

#include "seiche/boundaries/motion.hpp"
#include "seiche/geometry/heightmap.hpp"
#include "seiche/geometry/mesh.hpp"

namespace seiche {

template <int D>
struct BodyContact<D>::Impl {
  ContactSpec spec;
  std::size_t found = 0;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  // Triangles, shapes and objects outlive the world, which unlinks its objects when it goes.
  std::vector<std::unique_ptr<btTriangleMesh>> triangles;  // the triangle meshes' corners
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  // The bodies' first (user index = body), then the walls' (user index -1; user index 2 = the
  // wall's motion in `motions`, or -1 for a fixed wall).
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  // The moving walls: each wall block's prescribed motion, and each of their objects' transform
  // as written (at t = 0), which the motion carries.
  std::vector<Motion<D>> motions;
  struct Moving {
    btCollisionObject* object;
    btTransform written;
    int motion;
  };
  std::vector<Moving> moving;
  int motion = -1;  // setup: the motion of the wall block whose shapes are being added

  // Convex pairs give several contact points at once (a face on a face: its corners), by
  // perturbing the pair's orientation, so that a fresh detection at every step holds a resting
  // body (Bullet would otherwise add one point per step to a persistent manifold). The
  // dispatcher holds the configuration's algorithms, so the setting reaches it. Against a
  // triangle, Bullet's separating-axis test and the clipping of the triangle by the hull's faces
  // give the points of a face resting on the triangle, when the hull has its faces (the body's
  // faceted twin); without them GJK's points on a triangle lie where its perturbed orientations
  // put them, and a box rests on three points that need not bear it evenly.
  Impl() {
    config.setConvexConvexMultipointIterations(4, 3);
    config.setPlaneConvexMultipointIterations(4, 3);
    world.getDispatchInfo().m_enableSatConvex = true;
  }
  // Each body's faceted twin (where a wall is a triangle mesh): its hull grown by dp/2 with sharp
  // edges (setup), which meets the triangle meshes alone.
  std::vector<btCollisionObject*> twins;

  btCollisionShape* keep(btCollisionShape* s) {
    shapes.emplace_back(s);
    return s;
  }
  // A body's object (body >= 0), or a wall's (body = -1, moving with `motion` when that is set).
  void add(btCollisionShape* shape, const btTransform& at, int body) {
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(shape);
    o->setWorldTransform(at);
    o->setUserIndex(body);
    o->setUserIndex2(body < 0 ? motion : -1);
    if (body < 0)
      o->setCollisionFlags(o->getCollisionFlags() |
                           (motion >= 0 ? btCollisionObject::CF_KINEMATIC_OBJECT : btCollisionObject::CF_STATIC_OBJECT));
    if (body < 0 && motion >= 0) moving.push_back({o.get(), at, motion});
    // Which pairs are tested: a body's hull with the other bodies' and the solid walls, its
    // faceted twin with the triangle meshes; never two walls.
    const bool mesh = shape->getShapeType() == TRIANGLE_MESH_SHAPE_PROXYTYPE;
    const bool faceted = body >= 0 && static_cast<const btConvexHullShape*>(shape)->getConvexPolyhedron() != nullptr;
    const int group = body < 0 ? (mesh ? kTriangles : kSolidWall) : faceted ? kFaceted : kBody;
    const int mask = group == kBody ? kBody | kSolidWall : group == kFaceted ? kTriangles : group == kTriangles ? kFaceted : kBody;
    world.addCollisionObject(o.get(), group, mask);
    objects.push_back(std::move(o));
  }
  static constexpr int kBody = 1 << 6, kFaceted = 1 << 7, kSolidWall = 1 << 8, kTriangles = 1 << 9;
};

namespace {

btVector3 bt(const double a[3]) { return {a[0], a[1], a[2]}; }
btVector3 bt(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// A static triangle mesh (Bullet's bounding-volume tree over the triangles) of the corners and
// triangles given, in the world's frame as written.
template <class Impl>
void add_triangles(Impl& m, const std::vector<std::array<double, 3>>& points,
                   const std::vector<std::array<std::size_t, 3>>& triangles) {
  auto mesh = std::make_unique<btTriangleMesh>();  // 32-bit indices, corners as btVector3 (double)
  mesh->preallocateVertices(static_cast<int>(3 * triangles.size()));
  for (const auto& t : triangles) mesh->addTriangle(bt(points[t[0]]), bt(points[t[1]]), bt(points[t[2]]));
  auto* shape = new btBvhTriangleMeshShape(mesh.get(), true);
  shape->setMargin(0);  // the triangles are the surface itself
  m.triangles.push_back(std::move(mesh));
  btTransform at;
  at.setIdentity();
  m.add(m.keep(shape), at, -1);
}

// A bed's surface: in 3-D two triangles per cell of its grid; in 2-D its profile's segments,
// each a strip from -depth to depth along z.
template <int D, class Impl>
void add_bed(Impl& m, const HeightMap& H, double depth) {
  std::vector<std::array<double, 3>> p;
  std::vector<std::array<std::size_t, 3>> t;
  const std::size_t nx = H.xs().size();
  if constexpr (D == 2) {
    for (std::size_t i = 0; i < nx; ++i) {
      p.push_back({H.xs()[i], H.node(i, 0), -depth});
      p.push_back({H.xs()[i], H.node(i, 0), depth});
    }
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      t.push_back({2 * i, 2 * i + 2, 2 * i + 3});
      t.push_back({2 * i, 2 * i + 3, 2 * i + 1});
    }
  } else {
    const std::size_t ny = H.ys().size();
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) p.push_back({H.xs()[i], H.ys()[j], H.node(i, j)});
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i) {
        const std::size_t a = j * nx + i, b = a + 1, c = a + nx + 1, d = a + nx;  // counter-clockwise seen from above
        t.push_back({a, b, c});
        t.push_back({a, c, d});
      }
  }
  add_triangles(m, p, t);
}

// A hollow disc, sphere or cylinder as triangles on its surface (a circle's segments as strips
// along z in 2-D; a sphere's rings; a cylinder's side and its closed ends), the corners on the
// surface and enough of them that a chord lies within dp/100 of it. A cylinder with an open end
// has the shell's other face too (radius R -+ its layers), that a body may meet inside or out;
// the rim of an open end is left out.
template <int D, class Impl>
void add_round_shell(Impl& m, const GeometryBlock& g, double dp, double depth) {
  const double pi = std::numbers::pi, R = g.radius;
  const int n = std::clamp(static_cast<int>(std::ceil(pi / std::acos(std::max(1 - dp / (100 * R), -1.0)))), 16, 2048);
  std::vector<std::array<double, 3>> p;
  std::vector<std::array<std::size_t, 3>> t;
  auto quad = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
    t.push_back({a, b, c});
    t.push_back({a, c, d});
  };
  if constexpr (D == 2) {
    for (int i = 0; i < n; ++i) {
      const double a = 2 * pi * i / n, x = g.center[0] + R * std::cos(a), y = g.center[1] + R * std::sin(a);
      p.push_back({x, y, -depth});
      p.push_back({x, y, depth});
    }
    for (int i = 0; i < n; ++i) {
      const auto a = static_cast<std::size_t>(2 * i), b = static_cast<std::size_t>(2 * ((i + 1) % n));
      quad(a, b, b + 1, a + 1);
    }
  } else if (g.shape == ShapeKind::Sphere) {
    const int rings = std::max(8, n / 2);
    for (int j = 0; j <= rings; ++j) {  // from the south pole to the north, n corners a ring (one at the poles)
      const double th = pi * j / rings;
      for (int i = 0; i < (j == 0 || j == rings ? 1 : n); ++i) {
        const double ph = 2 * pi * i / n;
        p.push_back({g.center[0] - R * std::sin(th) * std::cos(ph), g.center[1] - R * std::sin(th) * std::sin(ph),
                     g.center[2] - R * std::cos(th)});
      }
    }
    auto at = [&](int j, int i) -> std::size_t {  // ring j's corner i
      if (j == 0) return 0;
      if (j == rings) return p.size() - 1;
      return static_cast<std::size_t>(1 + (j - 1) * n + (i % n));
    };
    for (int i = 0; i < n; ++i) {
      t.push_back({at(0, 0), at(1, i + 1), at(1, i)});
      t.push_back({at(rings, 0), at(rings - 1, i), at(rings - 1, i + 1)});
      for (int j = 1; j + 1 < rings; ++j) quad(at(j, i), at(j, i + 1), at(j + 1, i + 1), at(j + 1, i));
    }
  } else {  // a cylinder from start to end
    const btVector3 s = bt(g.start), e = bt(g.end), axis = (e - s).normalized();
    btVector3 u = axis.cross(std::fabs(axis[0]) < 0.9 ? btVector3(1, 0, 0) : btVector3(0, 1, 0)).normalized();
    const btVector3 v = axis.cross(u);
    auto open = [&](const char* face) { return std::find(g.open.begin(), g.open.end(), face) != g.open.end(); };
    const bool start_open = open("start"), end_open = open("end");
    std::vector<double> radii = {R};
    if (start_open || end_open) radii.push_back(g.side == Side::Outside ? R + g.layers * dp : R - g.layers * dp);
    for (const double r : radii) {
      if (!(r > 0)) continue;
      const std::size_t base = p.size();
      for (int i = 0; i < n; ++i) {
        const double a = 2 * pi * i / n;
        const btVector3 off = r * (std::cos(a) * u + std::sin(a) * v), x0 = s + off, x1 = e + off;
        p.push_back({x0[0], x0[1], x0[2]});
        p.push_back({x1[0], x1[1], x1[2]});
      }
      for (int i = 0; i < n; ++i) {
        const std::size_t a = base + static_cast<std::size_t>(2 * i), b = base + static_cast<std::size_t>(2 * ((i + 1) % n));
        quad(a, b, b + 1, a + 1);
      }
      if (r != R) continue;
      for (int end = 0; end < 2; ++end) {  // the closed ends: a fan about the axis' point
        if (end == 0 ? start_open : end_open) continue;
        const btVector3 c = end == 0 ? s : e;
        const std::size_t hub = p.size();
        p.push_back({c[0], c[1], c[2]});
        for (int i = 0; i < n; ++i)
          t.push_back({hub, base + static_cast<std::size_t>(2 * i + end), base + static_cast<std::size_t>(2 * ((i + 1) % n) + end)});
      }
    }
  }
  add_triangles(m, p, t);
}

// A box from lo to hi (2-D: deep along z) as a static object.
template <class Impl>
void add_box(Impl& m, const double lo[3], const double hi[3], int dim, double depth) {
  btVector3 half, mid;
  for (int d = 0; d < 3; ++d) {
    const bool flat = d >= dim;
    half[d] = flat ? depth : 0.5 * (hi[d] - lo[d]);
    mid[d] = flat ? 0.0 : 0.5 * (hi[d] + lo[d]);
  }
  btTransform at;
  at.setIdentity();
  at.setOrigin(mid);
  m.add(m.keep(new btBoxShape(half)), at, -1);
}

}  // namespace

template <int D>
BodyContact<D>::BodyContact() : impl_(std::make_unique<Impl>()) {}
template <int D>
BodyContact<D>::~BodyContact() = default;

template <int D>
void BodyContact<D>::setup(const ContactSpec& spec, const std::vector<BodyState>& bodies, const ParticleSet<D>& ps,
                           const std::vector<const GeometryBlock*>& walls, double dp) {
  Impl& m = *impl_;
  m.spec = spec;
  const double depth = 10 * dp;  // 2-D: how deep along z the walls reach (the bodies' hulls reach dp)
  std::vector<btConvexHullShape*> hulls;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BodyState& b = bodies[k];
    auto* hull = new btConvexHullShape();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.group[i] != b.group || !ps.is_wall(i)) continue;
      btVector3 r(0, 0, 0);
      for (int d = 0; d < D; ++d) r[d] = double(ps.pos[i][d]) - b.c[d];
      if constexpr (D == 2) {
        hull->addPoint(btVector3(r[0], r[1], -dp), false);
        hull->addPoint(btVector3(r[0], r[1], dp), false);
      } else {
        hull->addPoint(r, false);
      }
    }
    hull->recalcLocalAabb();
    hull->optimizeConvexHull();
    hull->setMargin(0.5 * dp);  // the hull of the particles grown to the block's surface
    btTransform at;
    at.setIdentity();
    at.setOrigin(bt(b.c));
    at.setRotation(btQuaternion(b.q[1], b.q[2], b.q[3], b.q[0]));
    m.add(m.keep(hull), at, static_cast<int>(k));
    hulls.push_back(hull);
  }
  const bool triangles = std::any_of(walls.begin(), walls.end(), [](const GeometryBlock* g) {
    const bool round = g->shape == ShapeKind::Sphere || g->shape == ShapeKind::Cylinder;
    return g->shape == ShapeKind::Mesh || g->shape == ShapeKind::HeightMap ||
           (round && g->fill == Fill::Hollow && (g->side == Side::Outside || !g->open.empty()));
  });
  for (std::size_t k = 0; triangles && k < bodies.size(); ++k) {
    // The hull's corners, each grown by dp/2 along 26 directions (those of a cube's faces, edges and
    // corners; 2-D: the 8 of a square's in the plane): the hull's Minkowski sum with those points
    // of the ball, within 8 % of dp/2 of the hull grown by its margin (exact on faces normal to
    // an axis).
    auto* twin = new btConvexHullShape();
    const btVector3* corner = hulls[k]->getUnscaledPoints();
    for (int i = 0; i < hulls[k]->getNumPoints(); ++i)
      for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
          for (int z = D == 3 ? -1 : 0; z <= (D == 3 ? 1 : 0); ++z)
            if (x || y || z) twin->addPoint(corner[i] + 0.5 * dp * btVector3(x, y, z).normalized(), false);
    twin->recalcLocalAabb();
    twin->optimizeConvexHull();
    twin->setMargin(1e-6 * dp);  // the clipping against triangles takes the faces as they are
    twin->initializePolyhedralFeatures();
    m.add(m.keep(twin), m.objects[k]->getWorldTransform(), static_cast<int>(k));
    m.twins.push_back(m.objects.back().get());
  }
  for (const GeometryBlock* g : walls) {
    m.motion = -1;
    if (g->motion.kind != MotionKind::None) {  // its objects move with it (kinematic)
      m.motion = static_cast<int>(m.motions.size());
      m.motions.push_back(Motion<D>{g->motion});
    }
    const bool hollow = g->fill == Fill::Hollow;
    if (g->shape == ShapeKind::Mesh || g->shape == ShapeKind::HeightMap) {  // the surface's triangles, solid or hollow
      if (g->shape == ShapeKind::HeightMap) {
        add_bed<D>(m, *g->heights, depth);
        continue;
      }
      if (D != 3 || !g->mesh) throw std::invalid_argument(fmt::format("{}: a mesh is a 3-D shape", g->key));
      std::vector<std::array<double, 3>> points;
      std::vector<std::array<std::size_t, 3>> faces;
      g->mesh->triangle_list(points, faces);
      add_triangles(m, points, faces);
      continue;
    }
    if (g->shape == ShapeKind::Box) {
      if (!hollow) {
        add_box(m, g->min, g->max, D, depth);
        continue;
      }
      // A hollow box: a slab of its layers on each face that is not open, inside or outside the face.
      const double t = g->layers * dp;
      for (int a = 0; a < D; ++a)
        for (int s = 0; s < 2; ++s) {
          const std::string face = std::string(s ? "+" : "-") + "xyz"[a];
          if (std::find(g->open.begin(), g->open.end(), face) != g->open.end()) continue;
          double lo[3], hi[3];
          for (int d = 0; d < 3; ++d) {
            const bool out = g->side == Side::Outside;
            lo[d] = g->min[d] - (out ? t : 0.0);
            hi[d] = g->max[d] + (out ? t : 0.0);
          }
          const double at = s ? g->max[a] : g->min[a];
          const double into = (g->side == Side::Outside) == (s == 1) ? t : -t;  // away from the box's inside, or into it
          lo[a] = std::min(at, at + into);
          hi[a] = std::max(at, at + into);
          add_box(m, lo, hi, D, depth);
        }
      continue;
    }
    // A round shape. Hollow with its layers inside its surface and no face open, it is the solid
    // shape to a body outside it; else (a container, a pipe) the triangles of its surfaces.
    if (hollow && (g->side == Side::Outside || !g->open.empty())) {
      add_round_shell<D>(m, *g, dp, depth);
      continue;
    }
    btTransform at;
    at.setIdentity();
    if (g->shape == ShapeKind::Sphere) {
      at.setOrigin(bt(g->center));
      if constexpr (D == 2) {
        at.setOrigin(btVector3(g->center[0], g->center[1], 0));
        m.add(m.keep(new btCylinderShapeZ(btVector3(g->radius, g->radius, depth))), at, -1);
      } else {
        m.add(m.keep(new btSphereShape(g->radius)), at, -1);
      }
      continue;
    }
    // A cylinder from start to end: Bullet's along z, turned onto the axis.
    const btVector3 s = bt(g->start), e = bt(g->end), axis = (e - s).normalized(), z(0, 0, 1);
    const btVector3 turn = z.cross(axis);
    btQuaternion q = btQuaternion::getIdentity();
    if (turn.length() > 1e-12) q = btQuaternion(turn.normalized(), std::acos(std::clamp(z.dot(axis), -1.0, 1.0)));
    else if (z.dot(axis) < 0) q = btQuaternion(btVector3(1, 0, 0), std::numbers::pi);
    at.setOrigin(0.5 * (s + e));
    at.setRotation(q);
    m.add(m.keep(new btCylinderShapeZ(btVector3(g->radius, g->radius, 0.5 * (e - s).length()))), at, -1);
  }
  m.motion = -1;
}

template <int D>
void BodyContact<D>::add_forces(const std::vector<BodyState>& bodies, double t, std::vector<std::array<double, 3>>& F,
                                std::vector<std::array<double, 3>>& T) {
  Impl& m = *impl_;
  // The moving walls where their motions have carried them at t: a point x written at t = 0 is at
  // c(t) + Q (x - c(0)) with Q = R(t) R(0)^T (c the motion's centre, carried by its path), as
  // the walls' particles move.
  std::vector<btVector3> wall_v(m.motions.size()), wall_w(m.motions.size()), wall_c(m.motions.size());
  std::vector<btTransform> carry(m.motions.size());
  for (std::size_t j = 0; j < m.motions.size(); ++j) {
    const Motion<D>& mo = m.motions[j];
    btVector3 c0(0, 0, 0), c1(0, 0, 0);
    const auto a = mo.center_at(0.0), b = mo.center_at(t), u = mo.velocity(t);
    wall_v[j] = btVector3(0, 0, 0);
    for (int d = 0; d < 3; ++d) {
      c0[d] = d < D ? a[d] : mo.s.center[d];
      c1[d] = d < D ? b[d] : mo.s.center[d];
      if (d < D) wall_v[j][d] = u[d];
    }
    const auto r1 = mo.rotation(t), r0 = mo.rotation(0.0);
    btMatrix3x3 Q;
    for (int d = 0; d < 3; ++d)
      for (int e = 0; e < 3; ++e)
        Q[d][e] = r1[std::size_t(d)][0] * r0[std::size_t(e)][0] + r1[std::size_t(d)][1] * r0[std::size_t(e)][1] +
                  r1[std::size_t(d)][2] * r0[std::size_t(e)][2];
    carry[j] = btTransform(Q, c1 - Q * c0);
    wall_w[j] = bt(mo.omega(t));
    wall_c[j] = c1;
  }
  for (const auto& w : m.moving) w.object->setWorldTransform(carry[std::size_t(w.motion)] * w.written);
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BodyState& b = bodies[k];
    btTransform at;
    at.setIdentity();
    at.setOrigin(bt(b.c));
    at.setRotation(btQuaternion(b.q[1], b.q[2], b.q[3], b.q[0]));
    m.objects[k]->setWorldTransform(at);
    if (k < m.twins.size()) m.twins[k]->setWorldTransform(at);
  }
  // A fresh detection: the contacts of this state alone (so that a restart finds the same ones).
  for (int i = 0; i < m.dispatcher.getNumManifolds(); ++i) m.dispatcher.getManifoldByIndexInternal(i)->clearManifold();
  m.world.performDiscreteCollisionDetection();
  const double k = m.spec.stiffness, e = std::clamp(m.spec.restitution, 1e-6, 1.0), mu = m.spec.friction;
  const double zeta = -std::log(e) / std::sqrt(std::numbers::pi * std::numbers::pi + std::log(e) * std::log(e));
  m.found = 0;
  // A point's velocity: a body's v + w x (x - c), a moving wall's v + omega x (x - c) from its
  // motion, a fixed wall's none.
  auto velocity_at = [&](const btCollisionObject* o, const btVector3& x) {
    const int body = o->getUserIndex();
    if (body < 0) {
      const int j = o->getUserIndex2();
      if (j < 0) return btVector3(0, 0, 0);
      const auto u = static_cast<std::size_t>(j);
      return wall_v[u] + wall_w[u].cross(x - wall_c[u]);
    }
    const BodyState& b = bodies[static_cast<std::size_t>(body)];
    return bt(b.v) + bt(b.w).cross(x - bt(b.c));
  };
  auto push = [&](int body, const btVector3& x, const btVector3& f) {
    if (body < 0) return;
    const auto u = static_cast<std::size_t>(body);
    const btVector3 moment = (x - bt(bodies[u].c)).cross(f);
    for (int d = 0; d < 3; ++d) {
      F[u][static_cast<std::size_t>(d)] += f[d];
      T[u][static_cast<std::size_t>(d)] += moment[d];
    }
  };
  for (int i = 0; i < m.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* pm = m.dispatcher.getManifoldByIndexInternal(i);
    const int a = pm->getBody0()->getUserIndex(), b = pm->getBody1()->getUserIndex();
    if (a < 0 && b < 0) continue;
    const double ma = a >= 0 ? bodies[static_cast<std::size_t>(a)].mass : 0.0, mb = b >= 0 ? bodies[static_cast<std::size_t>(b)].mass : 0.0;
    const double mass = a >= 0 && b >= 0 ? ma * mb / (ma + mb) : a >= 0 ? ma : mb;
    // The pair's n touching points share its dashpot: n springs of k and n dashpots of
    // 2 zeta sqrt(k m / n) damp the pair as one spring of n k at the damping ratio zeta.
    int touching = 0;
    for (int p = 0; p < pm->getNumContacts(); ++p) touching += pm->getContactPoint(p).getDistance() < 0 ? 1 : 0;
    if (touching == 0) continue;
    const double cn = 2 * zeta * std::sqrt(k * mass / touching);
    for (int p = 0; p < pm->getNumContacts(); ++p) {
      const btManifoldPoint& pt = pm->getContactPoint(p);
      const double overlap = -pt.getDistance();
      if (!(overlap > 0)) continue;
      ++m.found;
      const btVector3 n = pt.m_normalWorldOnB;  // from B toward A
      const btVector3 x = 0.5 * (pt.getPositionWorldOnA() + pt.getPositionWorldOnB());
      const btVector3 rel = velocity_at(pm->getBody0(), x) - velocity_at(pm->getBody1(), x);
      const double vn = rel.dot(n);
      const double fn = std::max(0.0, k * overlap - cn * vn);
      btVector3 f = fn * n;
      btVector3 vt = rel - vn * n;
      if constexpr (D == 2) vt[2] = 0;
      const double slip = vt.length();
      if (slip > 0) f -= std::min(mu * fn, cn * slip) / slip * vt;
      if constexpr (D == 2) f[2] = 0;
      push(a, x, f);
      push(b, x, -f);
    }
  }
}

template <int D>
std::size_t BodyContact<D>::contacts() const {
  return impl_->found;
}

template class BodyContact<2>;
template class BodyContact<3>;

}  // namespace seiche
