#include "imanav/io/dataset.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>

#include <yaml-cpp/yaml.h>

#include "imanav/base/config_reader.hpp"
#include "imanav/io/data_error.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/physical_bounds.hpp"
#include "imanav/io/text_table.hpp"

namespace imanav::io {

std::filesystem::path datasetImuFile(const std::filesystem::path& folder, int imu_index) {
  return folder / ("imu_" + std::to_string(imu_index) + ".csv");
}

std::filesystem::path datasetGnssFile(const std::filesystem::path& folder) { return folder / "gnss.csv"; }

std::filesystem::path datasetTruthFile(const std::filesystem::path& folder) { return folder / "truth.csv"; }

std::filesystem::path datasetMetaFile(const std::filesystem::path& folder) { return folder / "meta.yaml"; }

void requireDatasetHeader(const TextTable& table, std::string_view expected, std::string_view file_kind) {
  std::string found;
  for (const auto& name : table.header()) found.append(found.empty() ? "" : ",").append(name);
  if (found == expected) return;
  throw DataError(table.fileName(), table.headerLineNumber(), 0,
                  "header does not match the imanav dataset " + std::string(file_kind) + " format: '" + found + "'",
                  "expected exactly: " + std::string(expected));
}

namespace {

void emitNumberList(YAML::Emitter& out, std::initializer_list<double> values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const double value : values) out << formatDouble(value);
  out << YAML::EndSeq;
}

// The plausible ranges of meta.yaml: an array fits in a vehicle, a rate is
// what an IMU or a GNSS receiver delivers (0: unknown).
constexpr double kMaxMountOffset = 100.0;                 // m
constexpr double kMinImuRate = 1.0, kMaxImuRate = 1e5;    // Hz
constexpr double kMinGnssRate = 1e-3, kMaxGnssRate = 1e3; // Hz

void checkRate(const ConfigMap& map, const char* key, double rate, double lo, double hi) {
  if (rate == 0.0 || (rate >= lo && rate <= hi)) return;
  map.failAtKey(key, std::string(key) + " " + describeDouble(rate) + " Hz is not a plausible rate (" + describeDouble(lo) +
                         " to " + describeDouble(hi) + " Hz)",
                "0 or absent: unknown (taken from the data)");
}

ImuMount readMount(const ConfigNodePtr& node) {
  const ConfigMap map(node, "imu_mounts entry");
  map.rejectUnknownKeys({"position_b_m", "q_bs_wxyz"});
  ImuMount mount;
  const auto position = configNumberList(*map.required("position_b_m"), 3);
  mount.position_b = Eigen::Vector3d(position[0], position[1], position[2]);
  if (!(mount.position_b.cwiseAbs().maxCoeff() <= kMaxMountOffset)) {
    map.failAtKey("position_b_m", "position_b_m " + describeDouble(mount.position_b.cwiseAbs().maxCoeff()) +
                                      " m from the body origin: an IMU of one array is within " +
                                      describeDouble(kMaxMountOffset) + " m",
                  "metres, not millimetres");
  }
  const auto q = configNumberList(*map.required("q_bs_wxyz"), 4);
  mount.q_bs = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  const double norm = mount.q_bs.norm();
  if (!(std::abs(norm - 1.0) <= 1e-6)) {
    map.failAtKey("q_bs_wxyz", "q_bs_wxyz is not a unit quaternion (norm " +
                                   describeDouble(norm) + ")");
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
  const ConfigMap map(ConfigNode::loadFile(source), "dataset meta");
  map.rejectUnknownKeys({"format", "version", "imu_count", "imu_rate_hz", "gnss_rate_hz", "description", "imu_mounts"});
  if (map.text("format") != kDatasetFormatName) {
    map.failAtKey("format", "not an imanav dataset (format '" + map.text("format") + "')",
                  std::string("expected format: ") + kDatasetFormatName);
  }
  if (map.integer("version") != kDatasetFormatVersion) {
    map.failAtKey("version", "unsupported dataset version " + std::to_string(map.integer("version")),
                  "this reader supports version " + std::to_string(kDatasetFormatVersion));
  }
  DatasetMeta meta;
  const std::int64_t imu_count = map.integer("imu_count");
  if (imu_count < 1 || imu_count > 4096) map.failAtKey("imu_count", "imu_count must be between 1 and 4096");
  meta.imu_count = static_cast<int>(imu_count);
  meta.imu_rate_hz = map.number("imu_rate_hz", 0.0);
  meta.gnss_rate_hz = map.number("gnss_rate_hz", 0.0);
  checkRate(map, "imu_rate_hz", meta.imu_rate_hz, kMinImuRate, kMaxImuRate);
  checkRate(map, "gnss_rate_hz", meta.gnss_rate_hz, kMinGnssRate, kMaxGnssRate);
  meta.description = map.text("description", "");
  if (map.has("imu_mounts")) {
    const auto& mounts = map.sequence("imu_mounts", true);
    if (mounts.size() != static_cast<std::size_t>(meta.imu_count)) {
      map.failAtKey("imu_mounts", "imu_mounts must be a list with one entry per IMU (" + std::to_string(meta.imu_count) + ")");
    }
    for (const auto& mount : mounts) meta.imu_mounts.push_back(readMount(mount));
  }
  return meta;
}

DatasetImuFileReader::DatasetImuFileReader(const std::filesystem::path& file, int imu_index,
                                           ValidationOptions validation)
    : table_(file, TableLayout{}, validation), imu_index_(imu_index) {
  requireDatasetHeader(table_, kDatasetImuHeader, "IMU");
}

std::optional<nav::ImuMeasurement> DatasetImuFileReader::next() {
  return nextCheckedRecord(
      table_,
      [this](const Row& row) {
        nav::ImuMeasurement m;
        m.t = row.time(0, kNanosPerSecond);
        m.imu_index = imu_index_;
        for (int i = 0; i < 3; ++i) {
          m.gyro[i] = row.numberWithin(1 + static_cast<std::size_t>(i), bounds::kAngularRate, "angular rate", "rad/s");
          m.accel[i] = row.numberWithin(4 + static_cast<std::size_t>(i), bounds::kSpecificForce, "specific force", "m/s^2");
        }
        return m;
      },
      [](const nav::ImuMeasurement& m) { return m.t; });
}

namespace {

TableLayout gnssLayout() {
  TableLayout layout;
  layout.records_required = false;
  return layout;
}

double nonNegative(const Row& row, std::size_t i) {
  const double value = row.numberWithin(i, bounds::kSigma, "standard deviation", "m or m/s");
  if (value < 0.0) throw row.fieldError(i, "standard deviation must not be negative");
  return value;
}

nav::GnssMeasurement decodeGnss(const Row& row) {
  nav::GnssMeasurement g;
  g.t = row.time(0, kNanosPerSecond);
  g.llh = Eigen::Vector3d(row.number(1), row.number(2), row.numberWithin(3, bounds::kHeight, "height", "m"));
  if (std::abs(g.llh.x()) > std::numbers::pi / 2) throw row.fieldError(1, "latitude outside [-pi/2, pi/2] rad");
  g.vel_enu = Eigen::Vector3d(row.numberWithin(4, bounds::kSpeed, "velocity", "m/s"),
                              row.numberWithin(5, bounds::kSpeed, "velocity", "m/s"),
                              row.numberWithin(6, bounds::kSpeed, "velocity", "m/s"));
  g.pos_std_enu = Eigen::Vector3d(nonNegative(row, 7), nonNegative(row, 8), nonNegative(row, 9));
  g.vel_std_enu = Eigen::Vector3d(nonNegative(row, 10), nonNegative(row, 11), nonNegative(row, 12));
  g.valid = row.flag(13);
  g.has_velocity = row.flag(14);
  return g;
}

}  // namespace

DatasetGnssFileReader::DatasetGnssFileReader(const std::filesystem::path& file, ValidationOptions validation)
    : table_(file, gnssLayout(), validation) {
  requireDatasetHeader(table_, kDatasetGnssHeader, "GNSS");
}

std::optional<nav::GnssMeasurement> DatasetGnssFileReader::next() {
  return nextCheckedRecord(table_, decodeGnss, [](const nav::GnssMeasurement& g) { return g.t; });
}

namespace {

TableLayout truthLayout() {
  TableLayout layout;
  layout.records_required = false;
  return layout;
}

nav::TruthSample decodeTruth(const Row& row) {
  nav::TruthSample s;
  s.nav.t = row.time(0, kNanosPerSecond);
  s.nav.q_nb = Eigen::Quaterniond(row.number(1), row.number(2), row.number(3), row.number(4));
  if (std::abs(s.nav.q_nb.norm() - 1.0) > 1e-6) {
    throw row.fieldError(1, "q_nb is not a unit quaternion (norm " + describeDouble(s.nav.q_nb.norm()) + ")");
  }
  s.nav.vel_enu = Eigen::Vector3d(row.numberWithin(5, bounds::kSpeed, "velocity", "m/s"),
                                  row.numberWithin(6, bounds::kSpeed, "velocity", "m/s"),
                                  row.numberWithin(7, bounds::kSpeed, "velocity", "m/s"));
  s.nav.llh = Eigen::Vector3d(row.number(8), row.number(9), row.numberWithin(10, bounds::kHeight, "height", "m"));
  if (std::abs(s.nav.llh.x()) > std::numbers::pi / 2) throw row.fieldError(8, "latitude outside [-pi/2, pi/2] rad");
  s.f_b = Eigen::Vector3d(row.number(11), row.number(12), row.number(13));
  s.w_ib_b = Eigen::Vector3d(row.number(14), row.number(15), row.number(16));
  return s;
}

}  // namespace

DatasetTruthFileReader::DatasetTruthFileReader(const std::filesystem::path& file, ValidationOptions validation)
    : table_(file, truthLayout(), validation) {
  requireDatasetHeader(table_, kDatasetTruthHeader, "truth");
}

std::optional<nav::TruthSample> DatasetTruthFileReader::next() {
  return nextCheckedRecord(table_, decodeTruth, [](const nav::TruthSample& s) { return s.nav.t; });
}

namespace {

ValidationOptions withRate(ValidationOptions options, double rate_hz) {
  if (options.nominal_interval_s <= 0.0 && rate_hz > 0.0) options.nominal_interval_s = 1.0 / rate_hz;
  return options;
}

}  // namespace

ImuStreamMerger openDatasetImuStream(const std::filesystem::path& folder, const DatasetMeta& meta,
                                     const DatasetReadOptions& options) {
  std::vector<std::unique_ptr<ImuSource>> sources;
  for (int k = 0; k < meta.imu_count; ++k) {
    sources.push_back(std::make_unique<DatasetImuFileReader>(datasetImuFile(folder, k), k,
                                                             withRate(options.imu, meta.imu_rate_hz)));
  }
  return ImuStreamMerger(std::move(sources));
}

Dataset readDataset(const std::filesystem::path& folder, const DatasetReadOptions& options) {
  Dataset dataset;
  dataset.meta = readDatasetMeta(datasetMetaFile(folder));
  for (int k = 0; k < dataset.meta.imu_count; ++k) {
    DatasetImuFileReader reader(datasetImuFile(folder, k), k, withRate(options.imu, dataset.meta.imu_rate_hz));
    dataset.imu.push_back(readAll(reader));
  }
  DatasetGnssFileReader gnss(datasetGnssFile(folder), withRate(options.gnss, dataset.meta.gnss_rate_hz));
  dataset.gnss = readAll(gnss);
  DatasetTruthFileReader truth(datasetTruthFile(folder), withRate(options.truth, dataset.meta.imu_rate_hz));
  dataset.truth = readAll(truth);
  return dataset;
}

namespace {

std::filesystem::path createdFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw DataError(folder.string(), 0, 0, "cannot create dataset folder: " + ec.message());
  return folder;
}

}  // namespace

DatasetWriter::DatasetWriter(const std::filesystem::path& folder, const DatasetMeta& meta)
    : folder_(createdFolder(folder)),
      gnss_(datasetGnssFile(folder), kDatasetGnssHeader),
      truth_(datasetTruthFile(folder), kDatasetTruthHeader) {
  if (meta.imu_count < 1) throw DataError(datasetMetaFile(folder).string(), 0, 0, "imu_count must be at least 1");
  if (!meta.imu_mounts.empty() && meta.imu_mounts.size() != static_cast<std::size_t>(meta.imu_count)) {
    throw DataError(datasetMetaFile(folder).string(), 0, 0, "imu_mounts must be empty or have one entry per IMU");
  }
  writeDatasetMeta(datasetMetaFile(folder), meta);
  imu_.reserve(static_cast<std::size_t>(meta.imu_count));
  for (int k = 0; k < meta.imu_count; ++k) imu_.emplace_back(datasetImuFile(folder, k), kDatasetImuHeader);
}

void DatasetWriter::write(const nav::ImuMeasurement& m) {
  if (m.imu_index < 0 || static_cast<std::size_t>(m.imu_index) >= imu_.size()) {
    throw DataError(datasetImuFile(folder_, m.imu_index).string(), 0, 0,
                    "imu_index " + std::to_string(m.imu_index) + " is outside the dataset's " +
                        std::to_string(imu_.size()) + " IMUs");
  }
  const std::array<double, 6> values{m.gyro.x(), m.gyro.y(), m.gyro.z(), m.accel.x(), m.accel.y(), m.accel.z()};
  imu_[static_cast<std::size_t>(m.imu_index)].write(m.t, values);
}

void DatasetWriter::write(const nav::GnssMeasurement& g) {
  const std::array<double, 12> values{g.llh.x(),         g.llh.y(),         g.llh.z(),         g.vel_enu.x(),
                                      g.vel_enu.y(),     g.vel_enu.z(),     g.pos_std_enu.x(), g.pos_std_enu.y(),
                                      g.pos_std_enu.z(), g.vel_std_enu.x(), g.vel_std_enu.y(), g.vel_std_enu.z()};
  const std::array<bool, 2> flags{g.valid, g.has_velocity};
  gnss_.write(g.t, values, flags);
}

void DatasetWriter::write(const nav::TruthSample& s) {
  const nav::NavState& n = s.nav;
  if (std::abs(n.q_nb.norm() - 1.0) > 1e-6) {
    throw DataError(datasetTruthFile(folder_).string(), truth_.recordsWritten() + 2, 0,
                    "refusing to write q_nb with norm " + describeDouble(n.q_nb.norm()),
                    "truth attitudes must be unit quaternions");
  }
  const std::array<double, 16> values{n.q_nb.w(),   n.q_nb.x(),   n.q_nb.y(),   n.q_nb.z(),
                                      n.vel_enu.x(), n.vel_enu.y(), n.vel_enu.z(), n.llh.x(),
                                      n.llh.y(),    n.llh.z(),    s.f_b.x(),    s.f_b.y(),
                                      s.f_b.z(),    s.w_ib_b.x(), s.w_ib_b.y(), s.w_ib_b.z()};
  truth_.write(n.t, values);
}

void DatasetWriter::close() {
  for (auto& writer : imu_) writer.close();
  gnss_.close();
  truth_.close();
}

void writeDataset(const std::filesystem::path& folder, const Dataset& dataset) {
  DatasetWriter writer(folder, dataset.meta);
  for (const auto& stream : dataset.imu) {
    for (const auto& measurement : stream) writer.write(measurement);
  }
  for (const auto& measurement : dataset.gnss) writer.write(measurement);
  for (const auto& sample : dataset.truth) writer.write(sample);
  writer.close();
}

}  // namespace imanav::io
