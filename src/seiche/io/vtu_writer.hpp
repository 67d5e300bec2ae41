#pragma once
// ParaView output: one VTU file (XML UnstructuredGrid, raw appended binary) per frame, or one per
// rank and a PVTU that lists them, and a PVD collection that lists the frames with their times.

#include <string>
#include <vector>

#include "seiche/particles/particle_set.hpp"

namespace seiche {

// Point data written: velocity, pressure, density, kind (0 fluid, 1 wall), id, group.
template <int D>
void write_vtu(const std::string& path, const ParticleSet<D>& ps, double time);

// A frame in pieces (a run over MPI ranks): the .pvtu that lists the pieces' files (relative to
// it), each a VTU of write_vtu with the arrays `sample` has (any piece's particle set).
template <int D>
void write_pvtu(const std::string& path, const ParticleSet<D>& sample, const std::vector<std::string>& pieces);

struct PvdEntry {
  double time;
  std::string file;  // relative to the .pvd file
};

// Text with the five XML special characters written as entities (a case named "tank&co").
std::string xml_escaped(const std::string& text);

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace seiche
