#include "seiche/io/vtu_writer.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <functional>

#include "seiche/io/atomic_file.hpp"

namespace seiche {

namespace {

template <class T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, float>) return "Float32";
  else if constexpr (std::is_same_v<T, double>) return "Float64";
  else if constexpr (std::is_same_v<T, std::uint8_t>) return "UInt8";
  else if constexpr (std::is_same_v<T, std::uint16_t>) return "UInt16";
  else if constexpr (std::is_same_v<T, std::uint32_t>) return "UInt32";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  else return "?";
}

// One appended array: its header and a function that streams its n * components values.
struct AppendedArray {
  std::string name, type;
  int components;
  std::uint64_t bytes;
  std::function<void(AtomicFileWriter&)> stream;
};

template <class T>
AppendedArray direct(const char* name, const std::vector<T>& v) {
  return {name, vtk_type<T>(), 1, v.size() * sizeof(T), [&v](AtomicFileWriter& w) { w.write(v.data(), v.size() * sizeof(T)); }};
}

// Values produced element by element (vectors padded to 3 components, cell arrays), written in
// chunks so that nothing as large as the frame is held in memory.
template <class T, class Gen>
AppendedArray generated(const char* name, int components, std::size_t n, Gen gen) {
  return {name, vtk_type<T>(), components, std::uint64_t(n) * components * sizeof(T), [n, components, gen](AtomicFileWriter& w) {
            constexpr std::size_t chunk = 1 << 14;
            std::vector<T> buf;
            buf.reserve(chunk * components);
            for (std::size_t i0 = 0; i0 < n; i0 += chunk) {
              buf.clear();
              for (std::size_t i = i0; i < std::min(n, i0 + chunk); ++i)
                for (int c = 0; c < components; ++c) buf.push_back(gen(i, c));
              w.write(buf.data(), buf.size() * sizeof(T));
            }
          }};
}

// A frame's arrays: the point data, the points, the cells (one vertex per particle).
struct FrameArrays {
  std::vector<AppendedArray> point_data;
  AppendedArray points;
  std::vector<AppendedArray> cells;
};

template <int D>
FrameArrays frame_arrays(const ParticleSet<D>& ps) {
  const std::size_t n = ps.size();
  auto padded = [](const std::vector<Vec<D>>& v) {
    return [&v](std::size_t i, int c) { return c < D ? v[i][c] : real(0); };
  };
  FrameArrays f;
  f.point_data = {generated<real>("velocity", 3, n, padded(ps.vel)), direct("pressure", ps.p), direct("density", ps.rho),
                  direct("kind", ps.kind), direct("material", ps.material), direct("id", ps.id), direct("group", ps.group)};
  if (!ps.free_surface.empty()) f.point_data.push_back(direct("free_surface", ps.free_surface));  // ISPH, shifting
  if (!ps.eddy_viscosity.empty()) f.point_data.push_back(direct("eddy_viscosity", ps.eddy_viscosity));  // turbulence models
  if (!ps.tke.empty()) f.point_data.push_back(direct("tke", ps.tke));  // k-epsilon
  if (!ps.epsilon.empty()) f.point_data.push_back(direct("epsilon", ps.epsilon));
  f.points = generated<real>("position", 3, n, padded(ps.pos));
  f.cells = {generated<std::int32_t>("connectivity", 1, n, [](std::size_t i, int) { return static_cast<std::int32_t>(i); }),
             generated<std::int32_t>("offsets", 1, n, [](std::size_t i, int) { return static_cast<std::int32_t>(i + 1); }),
             generated<std::uint8_t>("types", 1, n, [](std::size_t, int) { return std::uint8_t(1); })};  // VTK_VERTEX
  return f;
}

}  // namespace

template <int D>
void write_vtu(const std::string& path, const ParticleSet<D>& ps, double time) {
  const std::size_t n = ps.size();
  const FrameArrays f = frame_arrays(ps);
  const std::vector<AppendedArray>& point_data = f.point_data;
  const AppendedArray& points = f.points;
  const std::vector<AppendedArray>& cells = f.cells;

  std::uint64_t offset = 0;
  auto header = [&](const AppendedArray& a) {
    std::string s = fmt::format(R"(        <DataArray type="{}" Name="{}" NumberOfComponents="{}" format="appended" offset="{}"/>)"
                                "\n",
                                a.type, a.name, a.components, offset);
    offset += sizeof(std::uint64_t) + a.bytes;
    return s;
  };
  std::string xml;
  xml += R"(<?xml version="1.0"?>)" "\n";
  xml += R"(<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">)" "\n";
  xml += "  <UnstructuredGrid>\n";
  xml += fmt::format("    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{:.17g}</DataArray>\n    </FieldData>\n", time);
  xml += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  xml += "      <PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
  for (const auto& a : point_data) xml += header(a);
  xml += "      </PointData>\n      <Points>\n";
  xml += header(points);
  xml += "      </Points>\n      <Cells>\n";
  for (const auto& a : cells) xml += header(a);
  xml += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  xml += "  <AppendedData encoding=\"raw\">\n_";

  AtomicFileWriter w(path);
  w.write(xml);
  auto body = [&](const AppendedArray& a) {
    w.put(a.bytes);
    a.stream(w);
  };
  for (const auto& a : point_data) body(a);
  body(points);
  for (const auto& a : cells) body(a);
  w.write("\n  </AppendedData>\n</VTKFile>\n");
  w.commit(false);  // frames need not survive a power cut; checkpoints are durable
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += ch;
    }
  }
  return out;
}

void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries) {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries)
    xml += fmt::format("    <DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time, xml_escaped(e.file));
  xml += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path, xml);
}

template <int D>
void write_pvtu(const std::string& path, const ParticleSet<D>& sample, const std::vector<std::string>& pieces) {
  const FrameArrays f = frame_arrays(sample);
  auto header = [](const AppendedArray& a) {
    return fmt::format("      <PDataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\"/>\n", a.type, a.name, a.components);
  };
  std::string xml;
  xml += R"(<?xml version="1.0"?>)" "\n";
  xml += R"(<VTKFile type="PUnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">)" "\n";
  xml += "  <PUnstructuredGrid GhostLevel=\"0\">\n";
  xml += "    <PPointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
  for (const auto& a : f.point_data) xml += header(a);
  xml += "    </PPointData>\n    <PPoints>\n" + header(f.points) + "    </PPoints>\n    <PCells>\n";
  for (const auto& a : f.cells) xml += header(a);
  xml += "    </PCells>\n";
  for (const auto& p : pieces) xml += fmt::format("    <Piece Source=\"{}\"/>\n", xml_escaped(p));
  xml += "  </PUnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(path, xml);
}

template void write_vtu<2>(const std::string&, const ParticleSet<2>&, double);
template void write_vtu<3>(const std::string&, const ParticleSet<3>&, double);
template void write_pvtu<2>(const std::string&, const ParticleSet<2>&, const std::vector<std::string>&);
template void write_pvtu<3>(const std::string&, const ParticleSet<3>&, const std::vector<std::string>&);

}  // namespace seiche
