// Writes seed inputs for checkpoint_fuzzer: real checkpoints of a few small particle sets and run
// states, written by seiche::write_checkpoint<D> and read back by seiche::read_checkpoint<D> (so a
// seed that the reader refuses is an error here), each saved without its 8-byte XXH3-64 trailer,
// as the fuzzer takes its input (checkpoint_fuzzer.cpp).
//
//   checkpoint_seeds DIR      writes DIR/seed_*.bin
//
// The fuzz tests run it before each campaign, so the campaign starts from bodies of the present
// format even when the committed corpus (fuzz/corpus/checkpoint/) is older; to refresh the
// committed corpus, run it into that folder (docs/fuzzing.md).

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "seiche/io/checkpoint.hpp"

namespace fs = std::filesystem;
using seiche::real;

namespace {

template <int D>
seiche::Vec<D> vec(double a, double b, double c = 0) {
  seiche::Vec<D> v = seiche::Vec<D>::zero();
  v[0] = real(a);
  v[1] = real(b);
  if constexpr (D == 3) v[2] = real(c);
  return v;
}

template <int D>
seiche::ParticleSet<D> particles(int n, bool optional_fields) {
  seiche::ParticleSet<D> ps;
  for (int i = 0; i < n; ++i)
    ps.push_back(vec<D>(0.01 * i, 0.02 * (i % 3), 0.005 * i), vec<D>(0.1, -0.2 * i, 0.3), real(1000 + i),
                 real(9.81 * i), real(0.0001), i % 4 == 3 ? seiche::Kind::Wall : seiche::Kind::Fluid,
                 static_cast<std::uint16_t>(i % 2));
  if (optional_fields) {
    ps.enable(ps.vel_old, true);
    ps.enable(ps.pos_old, true);
    ps.enable(ps.rho_old, true);
    ps.enable(ps.free_surface, true);
    if (n > 0) ps.free_surface[0] = 1;
  }
  return ps;
}

seiche::RunState run_state(int frames, bool series) {
  seiche::RunState rs;
  rs.time = 0.0125 * frames;
  rs.integrator.step = 17u * static_cast<unsigned>(frames);
  rs.integrator.rates_valid = frames % 2 == 1;
  rs.integrator.limits.max_accel = real(9.81);
  rs.integrator.limits.max_visc_speed = real(0.5);
  rs.removed = static_cast<std::uint64_t>(frames);
  rs.frame_index = static_cast<std::uint64_t>(frames);
  for (int k = 0; k < frames; ++k) rs.frames.push_back({0.01 * k, "frames/seed_" + std::to_string(k) + ".vtu"});
  rs.next_frame = 0.01 * frames;
  rs.next_probe = 0.0005;
  rs.next_checkpoint = 0.1;
  if (series) {
    rs.csv_lengths = {120, 64};
    rs.csv_digests = {0x0123456789abcdefull, 42};
    rs.settings = {"case.dimension = 2", "sph.dp = 0.01", "sph.scheme = \"wcsph\""};
  }
  return rs;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <int D>
void seed(const fs::path& dir, const std::string& name, seiche::RunState rs, seiche::ParticleSet<D> ps) {
  const fs::path file = dir / (name + ".ckpt");
  seiche::write_checkpoint<D>(file.string(), rs, ps);
  seiche::RunState back_rs;
  seiche::ParticleSet<D> back_ps;
  seiche::read_checkpoint<D>(file.string(), back_rs, back_ps);  // throws if the reader refuses the seed
  std::string bytes = slurp(file);
  fs::remove(file);
  if (bytes.size() < 8) throw std::runtime_error("checkpoint " + file.string() + " is shorter than its trailer");
  bytes.resize(bytes.size() - 8);  // the XXH3-64 trailer: the fuzzer appends its own
  std::ofstream(dir / ("seed_" + name + ".bin"), std::ios::binary) << bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  try {
    const fs::path dir = argv[1];
    fs::create_directories(dir);
    // No seed of 0 particles: write_checkpoint leaves empty fields out, and read_checkpoint then
    // refuses the file for lacking the field pos.
    seed<2>(dir, "2d_n1", run_state(0, false), particles<2>(1, false));
    seed<2>(dir, "2d_n5", run_state(2, false), particles<2>(5, false));
    seed<2>(dir, "2d_n8_optional_series", run_state(3, true), particles<2>(8, true));
    seed<3>(dir, "3d_n4", run_state(1, false), particles<3>(4, false));
    seed<3>(dir, "3d_n6_optional_series", run_state(2, true), particles<3>(6, true));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "checkpoint_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
