#include "imanav/nav/io/dataset_writer.hpp"

#include <array>
#include <cmath>
#include <string>

#include "imanav/nav/io/data_error.hpp"
#include "imanav/nav/io/dataset_columns.hpp"
#include "imanav/nav/io/dataset_meta_yaml.hpp"
#include "imanav/nav/io/number_format.hpp"

namespace imanav::nav::io {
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

void DatasetWriter::write(const ImuMeasurement& m) {
  if (m.imu_index < 0 || static_cast<std::size_t>(m.imu_index) >= imu_.size()) {
    throw DataError(datasetImuFile(folder_, m.imu_index).string(), 0, 0,
                    "imu_index " + std::to_string(m.imu_index) + " is outside the dataset's " +
                        std::to_string(imu_.size()) + " IMUs");
  }
  const std::array<double, 6> values{m.gyro.x(), m.gyro.y(), m.gyro.z(), m.accel.x(), m.accel.y(), m.accel.z()};
  imu_[static_cast<std::size_t>(m.imu_index)].write(m.t, values);
}

void DatasetWriter::write(const GnssMeasurement& g) {
  const std::array<double, 12> values{g.llh.x(),         g.llh.y(),         g.llh.z(),         g.vel_enu.x(),
                                      g.vel_enu.y(),     g.vel_enu.z(),     g.pos_std_enu.x(), g.pos_std_enu.y(),
                                      g.pos_std_enu.z(), g.vel_std_enu.x(), g.vel_std_enu.y(), g.vel_std_enu.z()};
  const std::array<bool, 2> flags{g.valid, g.has_velocity};
  gnss_.write(g.t, values, flags);
}

void DatasetWriter::write(const TruthSample& s) {
  const NavState& n = s.nav;
  if (std::abs(n.q_nb.norm() - 1.0) > 1e-6) {
    throw DataError(datasetTruthFile(folder_).string(), truth_.recordsWritten() + 2, 0,
                    "refusing to write q_nb with norm " + formatDouble(n.q_nb.norm()),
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

}  // namespace imanav::nav::io
