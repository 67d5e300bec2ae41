// Checkpoints: a round trip restores every field and the run state exactly; the file appears
// atomically; damaged or mismatched files are refused with a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <cstring>
#include <functional>
#include <iterator>

#include "seiche/io/checkpoint.hpp"
#include "seiche/io/csv_series.hpp"
#include "seiche/io/digest.hpp"
#include "test_lattice.hpp"

using namespace seiche;
namespace fs = std::filesystem;

namespace {
// Each non-empty per-particle field of ps by name, as raw bytes.
std::map<std::string, std::vector<unsigned char>> field_bytes(ParticleSet<2>& ps) {
  std::map<std::string, std::vector<unsigned char>> out;
  ps.for_each_field([&](std::string_view name, auto& v) {
    if (v.empty()) return;
    const auto* b = reinterpret_cast<const unsigned char*>(v.data());
    out[std::string(name)].assign(b, b + v.size() * sizeof(v[0]));
  });
  return out;
}

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("seiche_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST(Checkpoint, RoundTripIsExact) {
  auto c = seiche::test::make_cloud<2>(10, 0.1, 0.2, 0.3, false);
  auto& ps = c.ps;
  ps.enable(ps.vel_old, true);
  ps.enable(ps.acc, true);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.vel[i] = Vec<2>{{real(i) * real(0.1), real(-0.5)}};
    ps.vel_old[i] = ps.vel[i] * real(2);
    ps.acc[i] = Vec<2>{{real(0.25), real(i) * real(-0.75)}};
    ps.rho[i] = real(1000) + real(i);
    ps.p[i] = real(i) * real(12.5);
    ps.mass[i] = real(10) + real(i) * real(0.01);
    ps.group[i] = static_cast<std::uint16_t>(i % 3);
  }
  RunState rs;
  rs.time = 0.125;
  rs.integrator.step = 77;
  rs.integrator.rates_valid = true;
  rs.integrator.limits.max_accel = 9.5;
  rs.integrator.limits.max_visc_speed = 0.375;
  rs.removed = 3;
  rs.frame_index = 2;
  rs.next_frame = 0.2;
  rs.next_probe = 0.13;
  rs.next_checkpoint = 0.5;
  rs.frames = {{0.0, "frames/a_000000.vtu"}, {0.1, "frames/a_000001.vtu"}};
  rs.csv_lengths = {10, 20, 30};
  rs.csv_digests = {7, 8, 9};
  rs.settings = {"sph.dp = 0.01", "fluid.density = 1000"};
  const fs::path dir = temp_dir("ckpt");
  const std::string path = (dir / "checkpoint.bin").string();
  write_checkpoint<2>(path, rs, ps);
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  ParticleSet<2> back;
  back.enable(back.vel_old, false);
  RunState rb;
  read_checkpoint<2>(path, rb, back);
  ASSERT_EQ(back.size(), ps.size());
  // Every field, bit for bit, and no other field enabled.
  const auto want = field_bytes(ps), got = field_bytes(back);
  EXPECT_EQ(want.size(), got.size());
  for (const auto& [name, bytes] : want) {
    ASSERT_TRUE(got.count(name)) << "field " << name << " not restored";
    EXPECT_TRUE(got.at(name) == bytes) << "field " << name << " differs";
  }
  EXPECT_TRUE(want.count("vel") && want.count("acc") && want.count("vel_old") && want.count("mass"));
  EXPECT_EQ(rb.time, rs.time);
  EXPECT_EQ(rb.integrator.step, 77u);
  EXPECT_TRUE(rb.integrator.rates_valid);
  EXPECT_EQ(rb.integrator.limits.max_accel, rs.integrator.limits.max_accel);
  EXPECT_EQ(rb.integrator.limits.max_visc_speed, rs.integrator.limits.max_visc_speed);
  EXPECT_EQ(rb.removed, 3u);
  EXPECT_EQ(rb.frame_index, 2u);
  EXPECT_EQ(rb.next_frame, rs.next_frame);
  EXPECT_EQ(rb.next_probe, rs.next_probe);
  EXPECT_EQ(rb.next_checkpoint, rs.next_checkpoint);
  ASSERT_EQ(rb.frames.size(), 2u);
  EXPECT_EQ(rb.frames[0].time, 0.0);
  EXPECT_EQ(rb.frames[0].file, "frames/a_000000.vtu");
  EXPECT_EQ(rb.frames[1].time, 0.1);
  EXPECT_EQ(rb.frames[1].file, "frames/a_000001.vtu");
  EXPECT_EQ(rb.csv_lengths, rs.csv_lengths);
  EXPECT_EQ(rb.csv_digests, rs.csv_digests);
  EXPECT_EQ(rb.settings, rs.settings);
  fs::remove_all(dir);
}

TEST(Checkpoint, RefusesDamagedAndMismatchedFiles) {
  auto c = seiche::test::make_cloud<2>(6, 0.1, 0.0, 0.3, false);
  RunState rs;
  const fs::path dir = temp_dir("ckpt_bad");
  const std::string path = (dir / "checkpoint.bin").string();
  write_checkpoint<2>(path, rs, c.ps);
  {
    ParticleSet<3> ps3;
    RunState r;
    EXPECT_THROW(read_checkpoint<3>(path, r, ps3), std::runtime_error);  // a 2-D checkpoint
  }
  {
    ParticleSet<2> ps;
    ps.enable(ps.rho_old, true);  // a field the checkpoint does not have
    ps.rho_old.resize(1);
    RunState r;
    EXPECT_THROW(read_checkpoint<2>(path, r, ps), std::runtime_error);
  }
  fs::resize_file(path, fs::file_size(path) / 2);
  {
    ParticleSet<2> ps;
    RunState r;
    try {
      read_checkpoint<2>(path, r, ps);
      ADD_FAILURE() << "a truncated checkpoint was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
  }
  {
    ParticleSet<2> ps;
    RunState r;
    EXPECT_THROW(read_checkpoint<2>((dir / "none.bin").string(), r, ps), std::runtime_error);
  }
  fs::remove_all(dir);
}

namespace {
// The file's bytes with `edit` applied to its body and the checksum trailer recomputed: a file
// Seiche could have written, holding values no run can hold.
std::string rewritten(const std::string& path, const std::function<void(std::string&)>& edit) {
  std::ifstream f(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  data.resize(data.size() - 8);
  edit(data);
  const std::uint64_t sum = digest64(data);
  data.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return data;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Checkpoint, RefusesAnyChangedByte) {
  auto c = seiche::test::make_cloud<2>(6, 0.1, 0.0, 0.3, false);
  RunState rs;
  rs.time = 0.5;
  const fs::path dir = temp_dir("ckpt_bits");
  const std::string path = (dir / "checkpoint.bin").string();
  write_checkpoint<2>(path, rs, c.ps);
  std::ifstream f(path, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // Every byte past the magic and version, one bit at a time in turn: each is refused by the checksum.
  std::size_t refused = 0;
  for (std::size_t i = 12; i < good.size(); ++i) {
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ (1 << (i % 8)));
    ParticleSet<2> ps;
    RunState r;
    const std::string m = error_of([&] { read_checkpoint_data<2>(bad, path, r, ps); });
    refused += m.find("checksum (XXH3-64) does not match") != std::string::npos;
  }
  EXPECT_EQ(refused, good.size() - 12);
  fs::remove_all(dir);
}

TEST(Checkpoint, RefusesValuesNoRunHolds) {
  auto c = seiche::test::make_cloud<2>(6, 0.1, 0.0, 0.3, false);
  RunState rs;
  rs.time = 0.5;
  const fs::path dir = temp_dir("ckpt_values");
  const std::string path = (dir / "checkpoint.bin").string();
  write_checkpoint<2>(path, rs, c.ps);
  const std::size_t time_at = 8 + 3 * 4;  // magic, version, dimension, precision
  auto read = [&](const std::string& data) {
    ParticleSet<2> ps;
    RunState r;
    return error_of([&] { read_checkpoint_data<2>(data, path, r, ps); });
  };
  EXPECT_EQ(read(rewritten(path, [](std::string&) {})), "");
  EXPECT_NE(read(rewritten(path, [&](std::string& d) {
              const double t = -45877;
              std::memcpy(d.data() + time_at, &t, sizeof t);
            })).find("its time is -45877 s"), std::string::npos);
  // The kind field's bytes: the first particle's kind set to 0xFF.
  EXPECT_NE(read(rewritten(path, [&](std::string& d) {
              const auto at = d.find("kind");
              ASSERT_NE(at, std::string::npos);
              d[at + 4 + 4 + 8] = static_cast<char>(0xFF);  // name, element size, count, then the values
            })).find("particle 0 has kind 255"), std::string::npos);
  // A count of frames the file cannot hold is refused before anything is allocated.
  EXPECT_NE(read(rewritten(path, [&](std::string& d) {
              const std::uint64_t huge = std::uint64_t(1) << 60;
              // time, step, rates flag, limits, removed, next id and the three masses, the bodies' and the
              // paddles' counts (no values), frame index, next times
              const std::size_t frames_at = time_at + 8 + 8 + 1 + 2 * sizeof(real) + 8 + 4 * 8 + 8 + 8 + 8 + 3 * 8;
              std::memcpy(d.data() + frames_at, &huge, sizeof huge);
            })).find("more than the file holds"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Checkpoint, SettingsDifferencesNameEachKey) {
  const auto d = settings_differences({"sph.dp = 0.01", "fluid.alpha = 0.02", "walls.model = \"adami\""},
                                      {"sph.dp = 0.01", "fluid.alpha = 0.05", "geometry[2].kind = \"wall\""});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], "fluid.alpha: 0.02 in the checkpoint, 0.05 in the case");
  EXPECT_EQ(d[1], "walls.model: \"adami\" in the checkpoint, not set by the case now");
  EXPECT_EQ(d[2], "geometry[2].kind: not in the checkpoint, \"wall\" in the case");
  EXPECT_TRUE(settings_differences({"a = 1"}, {"a = 1"}).empty());
}

TEST(CsvSeries, ResumeRefusesAnEditedSeries) {
  const fs::path dir = temp_dir("csv_resume");
  const std::string path = (dir / "global.csv").string();
  std::uint64_t length = 0, digest = 0;
  {
    CsvSeries s;
    s.create(path, {"a", "b"});
    s.row(0.0, {1.0, 2.0});
    s.row(0.5, {3.0, 4.0});
    s.flush();
    length = s.length();
    digest = s.digest();
    s.row(1.0, {5.0, 6.0});  // after the checkpoint: cut away by the resume
  }
  {
    CsvSeries s;
    s.resume(path, length, digest);
    s.row(1.0, {7.0, 8.0});
    s.flush();
    EXPECT_EQ(s.digest(), digest64("time,a,b\n0,1,2\n0.5,3,4\n1,7,8\n"));
  }
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(10);
    f.put('9');
  }
  CsvSeries s;
  const std::string m = error_of([&] { s.resume(path, length, digest); });
  EXPECT_NE(m.find("is not the series the checkpoint was written with"), std::string::npos) << m;
  fs::remove_all(dir);
}
