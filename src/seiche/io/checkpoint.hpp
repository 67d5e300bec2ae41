#pragma once
// Checkpoints: the whole particle state and run state in one binary file, written atomically
// (temporary file, then rename), so that a run that dies keeps its last good checkpoint and a
// restarted run ends in the same state, bit for bit, as one that was never stopped. The file ends
// with the XXH3-64 checksum of everything before it: a damaged file is refused, never restarted.

#include <cstdint>
#include <string>
#include <vector>

#include "seiche/integrators/integrator.hpp"
#include "seiche/io/vtu_writer.hpp"
#include "seiche/particles/particle_set.hpp"

namespace seiche {

struct RunState {
  double time = 0;
  IntegratorState integrator;
  std::uint64_t removed = 0;          // particles removed for leaving the domain
  std::uint64_t next_id = 0;          // the identity the next particle made takes (open boundaries)
  // Open boundaries' mass balance: the fluid's mass at t = 0 and what entered and left it since.
  double initial_mass = 0, inflow_mass = 0, outflow_mass = 0;
  std::vector<double> bodies;         // floating bodies' states (FloatingBodies::state)
  std::vector<double> paddles;        // absorbing paddles: each geometry block's correction displacement (m)
  std::uint64_t frame_index = 0;      // next VTU frame number
  double next_frame = 0, next_probe = 0, next_checkpoint = 0;
  std::vector<PvdEntry> frames;       // frames written so far
  std::vector<std::uint64_t> csv_lengths;  // byte length of each probe CSV
  std::vector<std::uint64_t> csv_digests;  // XXH3-64 of those bytes: a restart refuses a changed series
  // The case's settings that make its physics, geometry and probes ("key = value" lines, see
  // physics_settings()): a restart refuses a checkpoint of other settings and says which differ.
  std::vector<std::string> settings;
};

template <int D>
void write_checkpoint(const std::string& path, const RunState& rs, ParticleSet<D>& ps);

// Throws std::runtime_error when the file is missing, damaged (checksum, truncation, values no
// run can hold) or from another build (dimension, precision, field layout).
template <int D>
void read_checkpoint(const std::string& path, RunState& rs, ParticleSet<D>& ps);

// The same, from the file's bytes already in memory; `path` names the file in messages.
template <int D>
void read_checkpoint_data(std::string data, const std::string& path, RunState& rs, ParticleSet<D>& ps);

// The settings of `rs` that differ from `now`, as "key: checkpoint value -> case value" lines.
std::vector<std::string> settings_differences(const std::vector<std::string>& saved, const std::vector<std::string>& now);

}  // namespace seiche
