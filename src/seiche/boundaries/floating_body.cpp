#include "seiche/boundaries/floating_body.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "seiche/boundaries/body_contact.hpp"
#include "seiche/core/eigen.hpp"

namespace seiche {

namespace {

Eigen::Vector3d vec3(const double a[3]) { return {a[0], a[1], a[2]}; }
void put(const Eigen::Vector3d& v, double a[3]) {
  for (int d = 0; d < 3; ++d) a[d] = v[d];
}
Eigen::Quaterniond quat(const double q[4]) { return {q[0], q[1], q[2], q[3]}; }
Eigen::Matrix3d inertia_of(const BodyState& b) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = b.inertia[r][c];
  return m;
}

}  // namespace

template <int D>
void FloatingBodies<D>::setup(const std::vector<std::uint16_t>& groups, const std::vector<BodySpec>& specs,
                              const std::vector<std::array<double, 3>>& cells, const Vec<D>& gravity,
                              const ParticleSet<D>& ps, const std::vector<SpringSpec>& springs) {
  bodies_.clear();
  springs_.clear();
  index_.clear();
  for (int d = 0; d < D; ++d) gravity_[d] = gravity[d];
  std::uint16_t top = 0;
  for (auto g : groups) top = std::max<std::uint16_t>(top, g);
  if (!groups.empty()) index_.assign(std::size_t(top) + 1, -1);
  for (std::size_t k = 0; k < groups.size(); ++k) {
    BodyState b;
    b.group = groups[k];
    const BodySpec& s = specs[k];
    std::size_t n = 0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.group[i] == b.group && ps.is_wall(i)) {
        for (int d = 0; d < D; ++d) c[d] += ps.pos[i][d];
        ++n;
      }
    if (n == 0) throw std::invalid_argument(fmt::format("geometry[{}] is a floating body with no particles", b.group));
    c /= double(n);
    const std::array<double, 3>& side = cells[k];
    const double cell = D == 2 ? side[0] * side[1] : side[0] * side[1] * side[2];
    b.mass = s.mass > 0 ? s.mass : s.density * cell * double(n);
    const double sx2 = side[0] * side[0], sy2 = side[1] * side[1], sz2 = side[2] * side[2];
    const double m = b.mass / double(n);
    // Point masses at the particles, each with the inertia of its own cell (a cube or square of
    // sides a, b, c: m (b^2 + c^2) / 12 about x through its centre): exact for a box of whole cells.
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.group[i] != b.group || !ps.is_wall(i)) continue;
      Eigen::Vector3d r = Eigen::Vector3d::Zero();
      for (int d = 0; d < D; ++d) r[d] = ps.pos[i][d] - c[d];
      I += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
      I += m / 12 * Eigen::Vector3d(sy2 + sz2, sx2 + sz2, sx2 + sy2).asDiagonal().toDenseMatrix();
    }
    if constexpr (D == 2) {  // rotation about z only
      const double izz = I(2, 2);
      I = Eigen::Matrix3d::Zero();
      I(2, 2) = izz;
    }
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) b.inertia[r][col] = I(r, col);
    put(c, b.c);
    for (const std::string& f : s.fixed) {
      if (f == "x") b.fix[0] = true;
      else if (f == "y") b.fix[1] = true;
      else if (f == "z") b.fix[2] = true;
      else if (f == "rotation") b.fix[3] = b.fix[4] = b.fix[5] = true;
    }
    if constexpr (D == 2) b.fix[2] = b.fix[3] = b.fix[4] = true;
    if (s.hinged) {
      b.hinged = true;
      const Eigen::Vector3d ax = D == 2 ? Eigen::Vector3d(0, 0, 1) : vec3(s.hinge_axis).normalized();
      put(ax, b.axis);
      for (int d = 0; d < 3; ++d) b.pivot[d] = d < D ? s.hinge[d] : 0.0;
    }
    index_[b.group] = static_cast<int>(bodies_.size());
    bodies_.push_back(b);
  }
  for (const SpringSpec& s : springs) {
    const int k = s.block >= 0 ? body_of(static_cast<std::uint16_t>(s.block)) : -1;
    if (k < 0) throw std::invalid_argument(fmt::format("a spring's block, geometry[{}], is not a floating body", s.block));
    Spring sp;
    sp.body = static_cast<std::size_t>(k);
    const BodyState& b = bodies_[sp.body];
    double len2 = 0;
    for (int d = 0; d < D; ++d) {
      sp.r0[d] = s.point[d] - b.c[d];  // the body frame is the world's at the start
      sp.anchor[d] = s.anchor[d];
      len2 += (s.point[d] - s.anchor[d]) * (s.point[d] - s.anchor[d]);
    }
    sp.k = s.stiffness;
    sp.c = s.damping;
    sp.rest = s.rest_length >= 0 ? s.rest_length : std::sqrt(len2);
    springs_.push_back(sp);
  }
}

template <int D>
void FloatingBodies<D>::set_contact(const ContactSpec& spec, const std::vector<const GeometryBlock*>& walls, double dp,
                                    const ParticleSet<D>& ps) {
  contact_.reset();
  if (!spec.on || bodies_.empty()) return;
  auto c = std::make_shared<BodyContact<D>>();
  c->setup(spec, bodies_, ps, walls, dp);
  contact_ = std::move(c);
}

template <int D>
std::size_t FloatingBodies<D>::contacts() const {
  return contact_ ? contact_->contacts() : 0;
}

template <int D>
void FloatingBodies<D>::spring_point(const Spring& s, double x[3], double u[3]) const {
  const BodyState& b = bodies_[s.body];
  const Eigen::Vector3d r = quat(b.q).toRotationMatrix() * vec3(s.r0);
  put(vec3(b.c) + r, x);
  put(vec3(b.v) + vec3(b.w).cross(r), u);
}

template <int D>
SpringState FloatingBodies<D>::spring(std::size_t k) const {
  const Spring& s = springs_[k];
  double x[3], u[3];
  spring_point(s, x, u);
  const Eigen::Vector3d line = vec3(x) - vec3(s.anchor);
  SpringState st;
  st.length = line.norm();
  if (st.length > 0) st.rate = vec3(u).dot(line) / st.length;
  st.tension = s.k * (st.length - s.rest) + s.c * st.rate;
  return st;
}

template <int D>
void FloatingBodies<D>::move(ParticleSet<D>& ps, double dt) {
  if (bodies_.empty()) return;
  struct Step {
    Eigen::Matrix3d R;
    Eigen::Vector3d c0, c1, v, w;
  };
  std::vector<Step> steps(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    BodyState& b = bodies_[k];
    Step& s = steps[k];
    // The particles turn about the pivot: the centre of mass as it moves, or the hinge.
    s.c0 = b.hinged ? vec3(b.pivot) : vec3(b.c);
    s.v = b.hinged ? Eigen::Vector3d::Zero() : vec3(b.v);
    s.w = vec3(b.w);
    s.c1 = s.c0 + s.v * dt;
    const double angle = s.w.norm() * dt;
    const Eigen::Quaterniond inc =
        angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, s.w.normalized())) : Eigen::Quaterniond::Identity();
    s.R = inc.toRotationMatrix();
    const Eigen::Vector3d centre = s.c1 + s.R * (vec3(b.c) - s.c0);
    const Eigen::Quaterniond q = (inc * quat(b.q)).normalized();
    b.q[0] = q.w();
    b.q[1] = q.x();
    b.q[2] = q.y();
    b.q[3] = q.z();
    put(centre, b.c);
    if (b.hinged) put(s.w.cross(centre - s.c0), b.v);
  }
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (std::size_t i = 0; i < n; ++i) {
    const int k = body_of(ps.group[i]);
    if (k < 0 || !ps.is_wall(i)) continue;
    const Step& s = steps[static_cast<std::size_t>(k)];
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (int d = 0; d < D; ++d) r[d] = double(ps.pos[i][d]) - s.c0[d];
    const Eigen::Vector3d r1 = s.R * r;
    const Eigen::Vector3d u = s.v + s.w.cross(r1);
    for (int d = 0; d < D; ++d) {
      ps.pos[i][d] = static_cast<real>(s.c1[d] + r1[d]);
      ps.vel[i][d] = static_cast<real>(u[d]);
    }
  }
}

template <int D>
void FloatingBodies<D>::gather_forces(const ParticleSet<D>& ps, const std::vector<Vec<D>>& f) {
  for (BodyState& b : bodies_)
    for (int d = 0; d < 3; ++d) b.force[d] = b.torque[d] = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const int k = body_of(ps.group[i]);
    if (k < 0 || !ps.is_wall(i)) continue;
    BodyState& b = bodies_[static_cast<std::size_t>(k)];
    Eigen::Vector3d r = Eigen::Vector3d::Zero(), fi = Eigen::Vector3d::Zero();
    for (int d = 0; d < D; ++d) {
      r[d] = double(ps.pos[i][d]) - b.c[d];
      fi[d] = f[i][d];
    }
    const Eigen::Vector3d t = r.cross(fi);
    for (int d = 0; d < 3; ++d) {
      b.force[d] += fi[d];
      b.torque[d] += t[d];
    }
  }
}

template <int D>
void FloatingBodies<D>::advance(double dt) {
  // The loads: the fluid's, gravity, and the springs' at their points.
  std::vector<Eigen::Vector3d> F(bodies_.size()), T(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    F[k] = vec3(bodies_[k].force) + bodies_[k].mass * vec3(gravity_);
    T[k] = vec3(bodies_[k].torque);
  }
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    const Spring& s = springs_[k];
    double x[3], u[3];
    spring_point(s, x, u);
    const SpringState st = spring(k);
    if (!(st.length > 0)) continue;
    const Eigen::Vector3d f = -st.tension * (vec3(x) - vec3(s.anchor)) / st.length;
    F[s.body] += f;
    T[s.body] += (vec3(x) - vec3(bodies_[s.body].c)).cross(f);
  }
  if (contact_) {
    std::vector<std::array<double, 3>> cf(bodies_.size(), {0, 0, 0}), ct(bodies_.size(), {0, 0, 0});
    contact_->add_forces(bodies_, cf, ct);
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      F[k] += Eigen::Vector3d(cf[k][0], cf[k][1], cf[k][2]);
      T[k] += Eigen::Vector3d(ct[k][0], ct[k][1], ct[k][2]);
    }
  }
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    BodyState& b = bodies_[k];
    const Eigen::Matrix3d R = quat(b.q).toRotationMatrix();
    const Eigen::Matrix3d Iw = R * inertia_of(b) * R.transpose();
    if (b.hinged) {  // about the hinge's axis: its moment over the inertia about it
      const Eigen::Vector3d ax = vec3(b.axis), r = vec3(b.c) - vec3(b.pivot), w0 = vec3(b.w);
      const double moment = (T[k] + r.cross(F[k])).dot(ax);
      const double inertia = ax.dot(Iw * ax) + b.mass * (r.squaredNorm() - r.dot(ax) * r.dot(ax));
      const double alpha = moment / inertia;
      const Eigen::Vector3d w = (w0.dot(ax) + alpha * dt) * ax;
      put(w, b.w);
      put(w.cross(r), b.v);
      put(alpha * ax.cross(r) + w0.cross(w0.cross(r)), b.accel);
      continue;
    }
    Eigen::Vector3d a = F[k] / b.mass;
    for (int d = 0; d < 3; ++d)
      if (b.fix[d] || d >= D) a[d] = 0;
    put(a, b.accel);
    Eigen::Vector3d v = vec3(b.v) + a * dt;
    put(v, b.v);
    Eigen::Vector3d w = vec3(b.w);
    if constexpr (D == 2) {
      if (!b.fix[5]) w[2] += T[k][2] / b.inertia[2][2] * dt;
    } else {
      w += Iw.inverse() * (T[k] - w.cross(Iw * w)) * dt;  // Euler's equations in the world frame
    }
    for (int d = 0; d < 3; ++d)
      if (b.fix[3 + d]) w[d] = 0;
    put(w, b.w);
  }
}

template <int D>
std::vector<double> FloatingBodies<D>::state() const {
  std::vector<double> s;
  for (const BodyState& b : bodies_) {
    for (const double* a : {b.c, b.v, b.w, b.force, b.torque, b.accel}) s.insert(s.end(), a, a + 3);
    s.insert(s.end(), b.q, b.q + 4);
  }
  return s;
}

template <int D>
void FloatingBodies<D>::set_state(const std::vector<double>& s) {
  if (s.size() != 22 * bodies_.size())
    throw std::runtime_error(fmt::format("the checkpoint holds the state of {} floating bodies, the case has {}", s.size() / 22,
                                         bodies_.size()));
  std::size_t k = 0;
  for (BodyState& b : bodies_) {
    for (double* a : {b.c, b.v, b.w, b.force, b.torque, b.accel})
      for (int d = 0; d < 3; ++d) a[d] = s[k++];
    for (int d = 0; d < 4; ++d) b.q[d] = s[k++];
  }
}

template <int D>
std::vector<std::string> FloatingBodies<D>::columns() const {
  std::vector<std::string> c;
  for (const BodyState& b : bodies_) {
    const std::string p = fmt::format("body{}_", b.group);
    const std::vector<std::string> names =
        D == 2 ? std::vector<std::string>{"x", "y", "vx", "vy", "angle", "omega", "fx", "fy", "torque"}
               : std::vector<std::string>{"x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "wx", "wy", "wz",
                                          "fx", "fy", "fz", "tx", "ty", "tz"};
    for (const auto& n : names) c.push_back(p + n);
  }
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    c.push_back(fmt::format("spring{}_length", k));
    c.push_back(fmt::format("spring{}_tension", k));
  }
  return c;
}

template <int D>
std::vector<double> FloatingBodies<D>::row() const {
  std::vector<double> r;
  for (const BodyState& b : bodies_) {
    if constexpr (D == 2) {
      r.insert(r.end(), {b.c[0], b.c[1], b.v[0], b.v[1], 2 * std::atan2(b.q[3], b.q[0]), b.w[2], b.force[0], b.force[1],
                         b.torque[2]});
    } else {
      for (const double* a : {b.c, b.v}) r.insert(r.end(), a, a + 3);
      r.insert(r.end(), b.q, b.q + 4);
      for (const double* a : {b.w, b.force, b.torque}) r.insert(r.end(), a, a + 3);
    }
  }
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    const SpringState st = spring(k);
    r.insert(r.end(), {st.length, st.tension});
  }
  return r;
}

template class FloatingBodies<2>;
template class FloatingBodies<3>;

}  // namespace seiche
