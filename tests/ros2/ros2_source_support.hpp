#pragma once
// What the ROS 2 source tests share: a simulated drive saved as a dataset,
// the GNSS/INS pipeline fed either from those files (csv_replay) or from
// ROS 2 topics (ros2_imu, ros2_navsatfix), and the comparison of the two
// solutions' CSVs.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dds/dds_test_support.hpp"
#include "imanav/time.hpp"

namespace imanav::ros2::test {

namespace fs = std::filesystem;

// The first 60 s of the car drive (30 s static, then moving), one IMU with
// Table 1 errors and noise, 1 Hz GNSS without velocity (NavSatFix has none),
// as an imanav dataset: <work>/sim/dataset.
inline fs::path simulateDrive(const fs::path& work) {
  const std::string cmd = std::string(IMANAV_BINARY_DIR) + "/bin/imanav run " + IMANAV_SOURCE_DIR +
                          "/configs/demo/sim-dataset.yaml --out " + (work / "sim").string() +
                          " --log-level warn --set nodes.sim.params.motion=builtin:motion/car-drive.yaml"
                          " --set nodes.sim.params.imu_count=1 --set nodes.sim.params.duration=60"
                          " --set nodes.sim.params.gnss_with_velocity=false > " +
                          (work / "sim.log").string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  return work / "sim" / "dataset";
}

// The GNSS/INS pipeline (single_imu_gps, Table 1 calibration, initial state
// of the drive's motion file) with `sources` (YAML lines under nodes:) and
// the two connections into ins.imu and ins.gnss.
inline fs::path insGraph(const fs::path& file, const std::string& sources, const std::string& imu,
                         const std::string& gnss) {
  std::ofstream(file) << "graph: ros2-sources-check\nnodes:\n"
                      << sources
                      << "  ins:\n    plugin: single_imu_gps\n"
                         "    params: {calibration: \"builtin:calibration/paper-table1.yaml\", imu_index: 0,"
                         " noise: \"builtin:calibration/mems-noise.yaml\", initialization: config,"
                         " initial_latitude: 30.5 deg, initial_longitude: 114.3 deg, initial_height: 25,"
                         " initial_attitude: [-2 deg, 1.5 deg, -60 deg]}\n"
                         "  out: {plugin: nav_writer}\n"
                         "connections:\n"
                      << "  - " << imu << " -> ins.imu\n  - " << gnss << " -> ins.gnss\n  - ins.nav -> out.nav\n";
  return file;
}

inline fs::path fileGraph(const fs::path& work, const fs::path& dataset) {
  return insGraph(work / "files.yaml",
                  "  replay: {plugin: csv_replay, params: {format: dataset, path: " + dataset.string() + "}}\n",
                  "replay.imu[0]", "replay.gnss");
}

inline fs::path rosGraph(const fs::path& work, const std::string& ns) {
  return insGraph(work / "ros2.yaml",
                  "  imu: {plugin: ros2_imu, params: {topics: [" + ns + "/imu], qos: default, durability: transient_local}}\n"
                  "  fix: {plugin: ros2_navsatfix, params: {topic: " + ns + "/fix, qos: default, durability: transient_local}}\n",
                  "imu.imu[0]", "fix.gnss");
}

// `imanav run GRAPH --out OUT [ARGS]` in a child process, its output in OUT.log.
inline std::vector<std::string> runCommand(const fs::path& graph, const fs::path& out, const std::string& args = "") {
  return {"/bin/sh", "-c",
          std::string(IMANAV_BINARY_DIR) + "/bin/imanav run " + graph.string() + " --out " + out.string() + " " + args +
              " > " + out.string() + ".log 2>&1"};
}

struct NavRow {
  Timestamp t;
  std::vector<double> v;  // lat, lon, h, vE, vN, vU, roll, pitch, yaw, qw, qx, qy, qz, flags, imus_used
};

inline std::vector<NavRow> readNavCsv(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string line;
  std::getline(in, line);
  std::vector<NavRow> rows;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    std::getline(s, cell, ',');
    NavRow r{static_cast<Timestamp>(std::llround(std::stod(cell) * 1e9)), {}};
    while (std::getline(s, cell, ',')) r.v.push_back(std::stod(cell));
    REQUIRE(r.v.size() == 15);
    rows.push_back(std::move(r));
  }
  return rows;
}

struct SolutionDifference {
  std::size_t rows = 0;
  std::size_t identical_rows = 0;
  double position_m = 0, velocity_m_s = 0, attitude_rad = 0;
};

// Row by row: the same times and flags; the largest differences.
inline SolutionDifference compareSolutions(const fs::path& a_csv, const fs::path& b_csv) {
  const auto a = readNavCsv(a_csv), b = readNavCsv(b_csv);
  REQUIRE(a.size() == b.size());
  SolutionDifference d;
  d.rows = a.size();
  constexpr double kEarthRadius = 6.378e6;
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("solution " << i);
    REQUIRE(a[i].t == b[i].t);
    REQUIRE(a[i].v[13] == b[i].v[13]);  // flags (GNSS aided, rejected, ...)
    d.identical_rows += a[i].v == b[i].v;
    const double dn = (a[i].v[0] - b[i].v[0]) * kEarthRadius;
    const double de = (a[i].v[1] - b[i].v[1]) * kEarthRadius * std::cos(a[i].v[0]);
    d.position_m = std::max(d.position_m, std::sqrt(dn * dn + de * de + std::pow(a[i].v[2] - b[i].v[2], 2)));
    d.velocity_m_s = std::max(d.velocity_m_s, std::hypot(a[i].v[3] - b[i].v[3], a[i].v[4] - b[i].v[4], a[i].v[5] - b[i].v[5]));
    for (int k = 6; k < 9; ++k) {
      d.attitude_rad = std::max(d.attitude_rad, std::abs(std::remainder(a[i].v[k] - b[i].v[k], 2 * 3.14159265358979323846)));
    }
  }
  return d;
}

inline std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace imanav::ros2::test
