#include "imanav/nav/io/dataset_gnss_file_reader.hpp"

#include <cmath>
#include <numbers>

#include "imanav/nav/io/dataset_columns.hpp"
#include "imanav/nav/io/next_checked_record.hpp"

namespace imanav::nav::io {
namespace {

TableLayout gnssLayout() {
  TableLayout layout;
  layout.records_required = false;
  return layout;
}

double nonNegative(const Row& row, std::size_t i) {
  const double value = row.number(i);
  if (value < 0.0) throw row.fieldError(i, "standard deviation must not be negative");
  return value;
}

GnssMeasurement decodeGnss(const Row& row) {
  GnssMeasurement g;
  g.t = row.time(0, kNanosPerSecond);
  g.llh = Eigen::Vector3d(row.number(1), row.number(2), row.number(3));
  if (std::abs(g.llh.x()) > std::numbers::pi / 2) throw row.fieldError(1, "latitude outside [-pi/2, pi/2] rad");
  g.vel_enu = Eigen::Vector3d(row.number(4), row.number(5), row.number(6));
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

std::optional<GnssMeasurement> DatasetGnssFileReader::next() {
  return nextCheckedRecord(table_, decodeGnss, [](const GnssMeasurement& g) { return g.t; });
}

}  // namespace imanav::nav::io
