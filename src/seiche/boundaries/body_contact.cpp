#include "seiche/boundaries/body_contact.hpp"

#include <btBulletCollisionCommon.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <numbers>
#include <stdexcept>

namespace seiche {

template <int D>
struct BodyContact<D>::Impl {
  ContactSpec spec;
  std::size_t found = 0;
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  // Shapes and objects outlive the world, which unlinks its objects when it goes.
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;  // the bodies' first (user index = body), then the walls' (-1)
  btCollisionWorld world{&dispatcher, &broadphase, &config};

  // Convex pairs give several contact points at once (a face on a face: its corners), by
  // perturbing the pair's orientation, so that a fresh detection at every step holds a resting
  // body (Bullet would otherwise add one point per step to a persistent manifold). The
  // dispatcher holds the configuration's algorithms, so the setting reaches it.
  Impl() {
    config.setConvexConvexMultipointIterations(4, 3);
    config.setPlaneConvexMultipointIterations(4, 3);
  }

  btCollisionShape* keep(btCollisionShape* s) {
    shapes.emplace_back(s);
    return s;
  }
  void add(btCollisionShape* shape, const btTransform& at, int body) {
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(shape);
    o->setWorldTransform(at);
    o->setUserIndex(body);
    if (body < 0) o->setCollisionFlags(o->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    world.addCollisionObject(o.get(), body < 0 ? btBroadphaseProxy::StaticFilter : btBroadphaseProxy::DefaultFilter,
                             body < 0 ? btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter
                                      : btBroadphaseProxy::AllFilter);
    objects.push_back(std::move(o));
  }
};

namespace {

btVector3 bt(const double a[3]) { return {a[0], a[1], a[2]}; }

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
  }
  for (const GeometryBlock* g : walls) {
    const bool hollow = g->fill == Fill::Hollow;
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
    if (hollow || g->shape == ShapeKind::Mesh || g->shape == ShapeKind::HeightMap)
      throw std::invalid_argument(fmt::format(
          "{}: contact takes fixed wall blocks that are boxes (solid or hollow) or solid discs, spheres and cylinders; "
          "this block is {}", g->key,
          hollow ? "a hollow round shape" : g->shape == ShapeKind::Mesh ? "a mesh" : "a bed from heights"));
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
}

template <int D>
void BodyContact<D>::add_forces(const std::vector<BodyState>& bodies, std::vector<std::array<double, 3>>& F,
                                std::vector<std::array<double, 3>>& T) {
  Impl& m = *impl_;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const BodyState& b = bodies[k];
    btTransform at;
    at.setIdentity();
    at.setOrigin(bt(b.c));
    at.setRotation(btQuaternion(b.q[1], b.q[2], b.q[3], b.q[0]));
    m.objects[k]->setWorldTransform(at);
  }
  // A fresh detection: the contacts of this state alone (so that a restart finds the same ones).
  for (int i = 0; i < m.dispatcher.getNumManifolds(); ++i) m.dispatcher.getManifoldByIndexInternal(i)->clearManifold();
  m.world.performDiscreteCollisionDetection();
  const double k = m.spec.stiffness, e = std::clamp(m.spec.restitution, 1e-6, 1.0), mu = m.spec.friction;
  const double zeta = -std::log(e) / std::sqrt(std::numbers::pi * std::numbers::pi + std::log(e) * std::log(e));
  m.found = 0;
  auto velocity_at = [&](int body, const btVector3& x) {
    if (body < 0) return btVector3(0, 0, 0);
    const BodyState& b = bodies[static_cast<std::size_t>(body)];
    return bt(b.v) + bt(b.w).cross(x - bt(b.c));
  };
  auto push = [&](int body, const btVector3& x, const btVector3& f) {
    if (body < 0) return;
    const auto u = static_cast<std::size_t>(body);
    const btVector3 t = (x - bt(bodies[u].c)).cross(f);
    for (int d = 0; d < 3; ++d) {
      F[u][static_cast<std::size_t>(d)] += f[d];
      T[u][static_cast<std::size_t>(d)] += t[d];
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
      const btVector3 rel = velocity_at(a, x) - velocity_at(b, x);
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
