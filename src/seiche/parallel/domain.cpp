#include "seiche/parallel/domain.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <type_traits>

namespace seiche::parallel {

namespace {

// Particles in bytes, field by field (every field `mask` marks), for the particles `idx`:
// a count, then each field's values in a row.
template <int D>
void pack(ParticleSet<D>& ps, const std::vector<char>& mask, const std::vector<std::uint32_t>& idx, std::vector<char>& out) {
  const std::uint64_t n = idx.size();
  out.resize(sizeof n);
  std::memcpy(out.data(), &n, sizeof n);
  std::size_t k = 0;
  ps.for_each_field([&](std::string_view, auto& v) {
    if (!mask[k++]) return;
    using T = typename std::decay_t<decltype(v)>::value_type;
    const std::size_t off = out.size();
    out.resize(off + n * sizeof(T));
    char* dst = out.data() + off;
    for (std::size_t j = 0; j < n; ++j) std::memcpy(dst + j * sizeof(T), &v[idx[j]], sizeof(T));
  });
}

template <int D>
std::uint64_t count_of(const std::vector<char>& in) {
  std::uint64_t n = 0;
  if (in.size() >= sizeof n) std::memcpy(&n, in.data(), sizeof n);
  return n;
}

// Reads a pack(): for each field `mask` marks, `place(v, n, src)` takes the field's n values at src.
template <int D, class F>
void unpack(ParticleSet<D>& ps, const std::vector<char>& mask, const std::vector<char>& in, F&& place) {
  if (in.empty()) return;
  const std::uint64_t n = count_of<D>(in);
  const char* src = in.data() + sizeof n;
  std::size_t k = 0;
  ps.for_each_field([&](std::string_view, auto& v) {
    if (!mask[k++]) return;
    place(v, n, src);
    src += n * sizeof(v[0]);
  });
}

// Appends the particles of a pack() to `ps`.
template <int D>
void append(ParticleSet<D>& ps, const std::vector<char>& mask, const std::vector<char>& in) {
  unpack(ps, mask, in, [](auto& v, std::size_t n, const char* src) {
    const std::size_t old = v.size();
    v.resize(old + n);
    std::memcpy(static_cast<void*>(v.data() + old), src, n * sizeof(v[0]));
  });
}

// Writes the particles of a pack() over the particles `slots` of `ps`.
template <int D>
void overwrite(ParticleSet<D>& ps, const std::vector<char>& mask, const std::vector<char>& in,
               const std::vector<std::uint32_t>& slots) {
  unpack(ps, mask, in, [&](auto& v, std::size_t n, const char* src) {
    const std::size_t size = sizeof(v[0]);
    for (std::size_t j = 0; j < n; ++j) std::memcpy(static_cast<void*>(&v[slots[j]]), src + j * size, size);
  });
}

template <int D>
void to_double(const Vec<D>& x, double* out) {
  for (int d = 0; d < D; ++d) out[d] = static_cast<double>(x[d]);
}

// The work a particle brings to its rank: a fluid particle's pair sums cost about twice a wall's.
float weight_of(std::uint8_t kind) { return kind == static_cast<std::uint8_t>(Kind::Fluid) ? 1.0f : 0.5f; }

}  // namespace

template <int D>
Domain<D>::Domain(const Comm& comm, double halo_width, const Vec<D, double>& lo, const Vec<D, double>& hi,
                  const bool periodic[D])
    : comm_(comm), part_(comm, D), width_(halo_width), lo_(lo), hi_(hi) {
  for (int d = 0; d < D; ++d) periodic_[d] = periodic[d];
}

// Cuts the domain by the owned particles i = first, first + stride, ... of this rank.
template <int D>
void Domain<D>::balance(const ParticleSet<D>& ps, std::size_t first, std::size_t stride) {
  std::vector<double> xyz;
  std::vector<unsigned> ids;
  std::vector<float> w;
  for (std::size_t i = first; i < ps.size(); i += stride) {
    if (!halo_.empty() && halo_[i]) continue;
    double x[D];
    to_double<D>(ps.pos[i], x);
    xyz.insert(xyz.end(), x, x + D);
    ids.push_back(ps.id[i]);
    w.push_back(weight_of(ps.kind[i]));
  }
  part_.balance(xyz, ids, w);
}

template <int D>
void Domain<D>::distribute(ParticleSet<D>& ps) {
  enabled_.clear();
  state_.clear();
  ps.for_each_field([&](std::string_view name, auto& v) {
    enabled_.push_back(!v.empty());
    state_.push_back(!v.empty() && (name == "pos" || name == "vel" || name == "rho" || name == "p" || name == "tke" ||
                                    name == "epsilon"));
  });
  // Each rank offers a share of the (identical) whole set to the cut, then keeps its part.
  const std::size_t n = ps.size();
  halo_.clear();
  balance(ps, static_cast<std::size_t>(comm_.rank()), static_cast<std::size_t>(comm_.size()));
  std::vector<std::uint8_t> keep(n);
  for (std::size_t i = 0; i < n; ++i) {
    double x[D];
    to_double<D>(ps.pos[i], x);
    keep[i] = part_.owner(x) == comm_.rank();
  }
  ps.compact(keep);
  halo_.assign(ps.size(), 0);
  owned_ = ps.size();
  global_ = comm_.sum(static_cast<std::uint64_t>(owned_));
}

template <int D>
void Domain<D>::drop_halos(ParticleSet<D>& ps) {
  if (owned_ == ps.size()) return;
  std::vector<std::uint8_t> keep(halo_.size());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = halo_[i] == 0;
  ps.compact(keep);
  halo_.assign(ps.size(), 0);
}

template <int D>
void Domain<D>::migrate(ParticleSet<D>& ps) {
  const std::size_t n = ps.size(), ranks = static_cast<std::size_t>(comm_.size());
  std::vector<std::vector<std::uint32_t>> leave(ranks);
  std::vector<std::uint8_t> keep(n, 1);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    double x[D];
    to_double<D>(ps.pos[i], x);
    const int o = part_.owner(x);
    if (o != comm_.rank()) {
      leave[static_cast<std::size_t>(o)].push_back(static_cast<std::uint32_t>(i));
      keep[i] = 0;
      any = true;
    }
  }
  std::vector<std::vector<char>> out(ranks), in;
  for (std::size_t k = 0; k < ranks; ++k)
    if (!leave[k].empty()) pack(ps, enabled_, leave[k], out[k]);
  comm_.exchange(out, in);
  if (any) ps.compact(keep);
  for (std::size_t k = 0; k < ranks; ++k)
    if (k != static_cast<std::size_t>(comm_.rank())) append(ps, enabled_, in[k]);
  halo_.assign(ps.size(), 0);
}

template <int D>
void Domain<D>::build_halo(ParticleSet<D>& ps) {
  const std::size_t n = ps.size(), ranks = static_cast<std::size_t>(comm_.size());
  const int me = comm_.rank();
  send_.assign(ranks, {});
  // This rank's part, closed by the domain's faces on periodic axes (a particle within a halo
  // width of such a face has an image beyond it, in another rank's part).
  double plo[3], phi[3];
  part_.part_box(me, plo, phi);
  for (int d = 0; d < D; ++d)
    if (periodic_[d]) {
      plo[d] = std::max(plo[d], lo_[d]);
      phi[d] = std::min(phi[d], hi_[d]);
    }
  std::vector<int> found, targets;
  for (std::size_t i = 0; i < n; ++i) {
    double x[D];
    to_double<D>(ps.pos[i], x);
    bool inside = true;  // farther than the halo width from every face of the part
    for (int d = 0; d < D; ++d) inside = inside && x[d] - width_ > plo[d] && x[d] + width_ < phi[d];
    if (inside) continue;
    targets.clear();
    // The box of the halo width around x, and its periodic images that meet the domain.
    int images = 1;
    for (int d = 0; d < D; ++d) images *= periodic_[d] ? 3 : 1;
    for (int c = 0; c < images; ++c) {
      double lo[3], hi[3];
      int code = c;
      bool meets = true;
      for (int d = 0; d < D; ++d) {
        double shift = 0;
        if (periodic_[d]) {
          shift = (code % 3 - 1) * (hi_[d] - lo_[d]);
          code /= 3;
        }
        lo[d] = x[d] + shift - width_;
        hi[d] = x[d] + shift + width_;
        meets = meets && hi[d] >= lo_[d] && lo[d] <= hi_[d];
      }
      if (!meets) continue;
      part_.ranks_in_box(lo, hi, found);
      for (int r : found)
        if (r != me) targets.push_back(r);
    }
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    for (int r : targets) send_[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::vector<char>> out(ranks), in;
  for (std::size_t k = 0; k < ranks; ++k)
    if (!send_[k].empty()) pack(ps, enabled_, send_[k], out[k]);
  comm_.exchange(out, in);
  slots_.assign(ranks, {});
  for (std::size_t k = 0; k < ranks; ++k) {
    if (k == static_cast<std::size_t>(me) || in[k].empty()) continue;
    const std::size_t first = ps.size();
    append(ps, enabled_, in[k]);
    for (std::size_t j = first; j < ps.size(); ++j) slots_[k].push_back(static_cast<std::uint32_t>(j));
  }
  halo_.assign(ps.size(), 1);
  std::fill(halo_.begin(), halo_.begin() + static_cast<std::ptrdiff_t>(n), std::uint8_t(0));
}

template <int D>
void Domain<D>::rebuild(ParticleSet<D>& ps, CellList<D>& cells, std::vector<std::uint32_t>& perm,
                        typename ParticleSet<D>::PermuteScratch& scratch, const std::vector<std::string_view>& skip) {
  ++rebuilds_;
  migrate(ps);
  // A new cut when the heaviest rank carries 10 % more than the mean, looked at every 20 steps;
  // after a cut the next look waits twice as long (up to 1,280 steps) until a look finds the load
  // even again, so that a set too small to cut within 10 % (a few hundred particles per rank) is
  // not cut at every look.
  if (rebuilds_ >= next_check_) {
    double w = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) w += weight_of(ps.kind[i]);
    const double wmax = comm_.max(w), wsum = comm_.sum(w);
    imbalance_ = wsum > 0 ? wmax * comm_.size() / wsum : 1.0;
    if (imbalance_ > 1.1) {
      balance(ps, 0, 1);
      migrate(ps);
      check_every_ = std::min<std::uint64_t>(2 * check_every_, 1280);
    } else {
      check_every_ = 20;
    }
    next_check_ = rebuilds_ + check_every_;
  }
  owned_ = ps.size();
  build_halo(ps);
  cells.bin(ps.pos, perm, &ps.id);
  ps.permute(perm, scratch, skip);
  // The halo flags and the exchange lists follow the particles to their sorted places.
  std::vector<std::uint32_t> where(perm.size());
  for (std::size_t j = 0; j < perm.size(); ++j) where[perm[j]] = static_cast<std::uint32_t>(j);
  std::vector<std::uint8_t> flags(halo_.size());
  for (std::size_t j = 0; j < perm.size(); ++j) flags[j] = halo_[perm[j]];
  halo_.swap(flags);
  for (auto& list : send_)
    for (auto& i : list) i = where[i];
  for (auto& list : slots_)
    for (auto& i : list) i = where[i];
  global_ = comm_.sum(static_cast<std::uint64_t>(owned_));
  fresh_ = true;
}

template <int D>
void Domain<D>::refresh(ParticleSet<D>& ps) {
  const std::size_t ranks = static_cast<std::size_t>(comm_.size());
  std::vector<std::vector<char>> out(ranks), in;
  for (std::size_t k = 0; k < ranks; ++k)
    if (!send_[k].empty()) pack(ps, state_, send_[k], out[k]);
  comm_.exchange(out, in);
  for (std::size_t k = 0; k < ranks; ++k)
    if (k != static_cast<std::size_t>(comm_.rank())) overwrite(ps, state_, in[k], slots_[k]);
  fresh_ = true;
}

template <int D>
TimeStepLimits Domain<D>::reduce(const TimeStepLimits& lim, const ParticleSet<D>& ps) const {
  real amax2 = 0;  // as the scheme takes it, over the owned fluid
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!halo_[i] && ps.is_fluid(i)) amax2 = std::max(amax2, norm2(ps.acc[i]));
  real numax = lim.max_eddy_viscosity;  // a turbulence model's, over the owned particles
  if (!ps.eddy_viscosity.empty()) {
    numax = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (!halo_[i]) numax = std::max(numax, ps.eddy_viscosity[i]);
  }
  double v[3] = {double(std::sqrt(amax2)), double(lim.max_visc_speed), double(numax)};
  comm_.max(v, 3);
  TimeStepLimits out;
  out.max_accel = static_cast<real>(v[0]);
  out.max_visc_speed = static_cast<real>(v[1]);
  out.max_eddy_viscosity = static_cast<real>(v[2]);
  return out;
}

template <int D>
ParticleSet<D> Domain<D>::gather(ParticleSet<D>& ps, const std::vector<std::uint8_t>* pick) const {
  std::vector<std::uint32_t> mine;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!halo_[i] && (!pick || (*pick)[i])) mine.push_back(static_cast<std::uint32_t>(i));
  std::vector<char> bytes, all;
  pack(ps, enabled_, mine, bytes);
  comm_.gather(bytes, all);
  ParticleSet<D> out;
  if (!comm_.root()) return out;
  // The ranks' packs one after another: each a count, then its fields.
  std::size_t at = 0;
  while (at < all.size()) {
    const std::uint64_t n = count_of<D>(std::vector<char>(all.begin() + static_cast<std::ptrdiff_t>(at),
                                                          all.begin() + static_cast<std::ptrdiff_t>(at + sizeof n)));
    std::size_t len = sizeof n;
    std::size_t k = 0;
    out.for_each_field([&](std::string_view, auto& v) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      if (enabled_[k++]) len += n * sizeof(T);
    });
    append(out, enabled_, std::vector<char>(all.begin() + static_cast<std::ptrdiff_t>(at),
                                            all.begin() + static_cast<std::ptrdiff_t>(at + len)));
    at += len;
  }
  return out;
}

template <int D>
ParticleSet<D> Domain<D>::owned_copy(ParticleSet<D>& ps) const {
  std::vector<std::uint32_t> mine;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!halo_[i]) mine.push_back(static_cast<std::uint32_t>(i));
  std::vector<char> bytes;
  pack(ps, enabled_, mine, bytes);
  ParticleSet<D> out;
  append(out, enabled_, bytes);
  return out;
}

template <int D>
DecompositionStats Domain<D>::stats() const {
  DecompositionStats s;
  const auto mine = static_cast<std::uint64_t>(owned_);
  s.owned_total = comm_.sum(mine);
  s.owned_max = comm_.max(mine);
  s.owned_min = static_cast<std::uint64_t>(-comm_.max(-static_cast<double>(mine)));
  s.halo_total = comm_.sum(static_cast<std::uint64_t>(halo_.size() - owned_));
  s.imbalance = imbalance_;
  s.balances = part_.balances();
  // Each rebuild() but the first ends a step.
  const double steps = double(std::max<std::uint64_t>(rebuilds_, 2) - 1) * comm_.size();
  s.bytes_per_step = double(comm_.sum(comm_.sent_bytes())) / steps;
  s.messages_per_step = double(comm_.sum(comm_.sent_messages())) / steps;
  s.collectives_per_step = double(comm_.collectives()) * comm_.size() / steps;
  return s;
}

template class Domain<2>;
template class Domain<3>;

}  // namespace seiche::parallel
