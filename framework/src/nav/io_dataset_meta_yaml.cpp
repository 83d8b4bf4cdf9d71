#include "imanav/nav/io/dataset_meta_yaml.hpp"

#include <cmath>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "imanav/nav/io/data_error.hpp"
#include "imanav/nav/io/number_format.hpp"
#include "imanav/nav/io/yaml_map_reader.hpp"

namespace imanav::nav::io {
namespace {

void emitNumberList(YAML::Emitter& out, std::initializer_list<double> values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const double value : values) out << formatDouble(value);
  out << YAML::EndSeq;
}

ImuMount readMount(const YAML::Node& node, const std::string& source) {
  const YamlMapReader map(node, source, "imu_mounts entry");
  map.rejectUnknownKeys({"position_b_m", "q_bs_wxyz"});
  ImuMount mount;
  const auto position = yamlNumberList(map.required("position_b_m"), source, 3);
  mount.position_b = Eigen::Vector3d(position[0], position[1], position[2]);
  const auto q = yamlNumberList(map.required("q_bs_wxyz"), source, 4);
  mount.q_bs = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  if (std::abs(mount.q_bs.norm() - 1.0) > 1e-6) {
    map.fail(map.required("q_bs_wxyz"), "q_bs_wxyz is not a unit quaternion (norm " +
                                            formatDouble(mount.q_bs.norm()) + ")");
  }
  return mount;
}

}  // namespace

void writeDatasetMeta(const std::filesystem::path& file, const DatasetMeta& meta) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kDatasetFormatName;
  out << YAML::Key << "version" << YAML::Value << kDatasetFormatVersion;
  out << YAML::Key << "imu_count" << YAML::Value << meta.imu_count;
  out << YAML::Key << "imu_rate_hz" << YAML::Value << formatDouble(meta.imu_rate_hz);
  out << YAML::Key << "gnss_rate_hz" << YAML::Value << formatDouble(meta.gnss_rate_hz);
  out << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << meta.description;
  if (!meta.imu_mounts.empty()) {
    out << YAML::Key << "imu_mounts" << YAML::Value << YAML::BeginSeq;
    for (const auto& mount : meta.imu_mounts) {
      out << YAML::BeginMap << YAML::Key << "position_b_m" << YAML::Value;
      emitNumberList(out, {mount.position_b.x(), mount.position_b.y(), mount.position_b.z()});
      out << YAML::Key << "q_bs_wxyz" << YAML::Value;
      emitNumberList(out, {mount.q_bs.w(), mount.q_bs.x(), mount.q_bs.y(), mount.q_bs.z()});
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  std::ofstream stream(file);
  stream << out.c_str() << '\n';
  stream.close();
  if (!stream) throw DataError(file.string(), 0, 0, "cannot write file", "check the folder exists and is writable");
}

DatasetMeta readDatasetMeta(const std::filesystem::path& file) {
  const std::string source = file.string();
  if (!std::filesystem::exists(file)) {
    throw DataError(source, 0, 0, "file not found", "an imanav dataset folder must contain meta.yaml");
  }
  const YAML::Node root = loadYamlFile(file);
  const YamlMapReader map(root, source, "dataset meta");
  map.rejectUnknownKeys({"format", "version", "imu_count", "imu_rate_hz", "gnss_rate_hz", "description", "imu_mounts"});
  if (map.text("format") != kDatasetFormatName) {
    map.fail(map.required("format"), "not an imanav dataset (format '" + map.text("format") + "')",
             std::string("expected format: ") + kDatasetFormatName);
  }
  if (map.integer("version") != kDatasetFormatVersion) {
    map.fail(map.required("version"), "unsupported dataset version " + std::to_string(map.integer("version")),
             "this reader supports version " + std::to_string(kDatasetFormatVersion));
  }
  DatasetMeta meta;
  const std::int64_t imu_count = map.integer("imu_count");
  if (imu_count < 1 || imu_count > 4096) map.fail(map.required("imu_count"), "imu_count must be between 1 and 4096");
  meta.imu_count = static_cast<int>(imu_count);
  meta.imu_rate_hz = map.number("imu_rate_hz", 0.0);
  meta.gnss_rate_hz = map.number("gnss_rate_hz", 0.0);
  if (meta.imu_rate_hz < 0.0) map.fail(map.required("imu_rate_hz"), "imu_rate_hz must not be negative");
  if (meta.gnss_rate_hz < 0.0) map.fail(map.required("gnss_rate_hz"), "gnss_rate_hz must not be negative");
  meta.description = map.text("description", "");
  if (map.has("imu_mounts")) {
    const YAML::Node mounts = map.required("imu_mounts");
    if (!mounts.IsSequence() || mounts.size() != static_cast<std::size_t>(meta.imu_count)) {
      map.fail(mounts, "imu_mounts must be a list with one entry per IMU (" + std::to_string(meta.imu_count) + ")");
    }
    for (const auto& mount : mounts) meta.imu_mounts.push_back(readMount(mount, source));
  }
  return meta;
}

}  // namespace imanav::nav::io
