#include "imanav/nav/io/kfgins_gnss_reader.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "imanav/nav/io/kfgins_frames.hpp"
#include "imanav/nav/io/next_checked_record.hpp"

namespace imanav::nav::io {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TableLayout kfginsLayout() {
  TableLayout layout;
  layout.delimiter = Delimiter::Whitespace;
  layout.has_header = false;
  return layout;
}

Eigen::Vector3d standardDeviations(const Row& row, std::size_t first) {
  Eigen::Vector3d sigma;
  for (std::size_t i = 0; i < 3; ++i) {
    sigma[static_cast<Eigen::Index>(i)] = row.number(first + i);
    if (sigma[static_cast<Eigen::Index>(i)] < 0.0) throw row.fieldError(first + i, "standard deviation must not be negative");
  }
  return sigma;
}

Eigen::Vector3d numbers(const Row& row, std::size_t first) {
  return {row.number(first), row.number(first + 1), row.number(first + 2)};
}

}  // namespace

KfGinsGnssReader::KfGinsGnssReader(const std::filesystem::path& file, KfGinsGnssOptions options)
    : options_(std::move(options)), epoch_(fromSeconds(options_.epoch_s)), table_(file, kfginsLayout(), options_.validation) {}

GnssMeasurement KfGinsGnssReader::decode(const Row& row) {
  if (row.size() != 7 && row.size() != 13) {
    throw row.lineError("a KF-GINS GNSS file has 7 or 13 columns, this one has " + std::to_string(row.size()),
                        "time lat lon h std_n std_e std_d, or time lat lon h vel_n vel_e vel_d std_n std_e std_d "
                        "vel_std_n vel_std_e vel_std_d");
  }
  GnssMeasurement g;
  g.t = row.time(0, kNanosPerSecond) - epoch_;
  const double latitude_deg = row.number(1);
  if (std::abs(latitude_deg) > 90.0) throw row.fieldError(1, "latitude outside [-90, 90] deg");
  g.llh = Eigen::Vector3d(latitude_deg * kRadPerDeg, row.number(2) * kRadPerDeg, row.number(3));
  g.valid = true;
  g.has_velocity = row.size() == 13;
  if (g.has_velocity) {
    g.vel_enu = nedToEnu(numbers(row, 4));
    g.pos_std_enu = nedToEnu(standardDeviations(row, 7)).cwiseAbs();
    g.vel_std_enu = nedToEnu(standardDeviations(row, 10)).cwiseAbs();
  } else {
    g.pos_std_enu = nedToEnu(standardDeviations(row, 4)).cwiseAbs();
  }
  return g;
}

std::optional<GnssMeasurement> KfGinsGnssReader::next() {
  return nextCheckedRecord(
      table_,
      [this](const Row& row) { return decode(row); },
      [](const GnssMeasurement& g) { return g.t; });
}

}  // namespace imanav::nav::io
