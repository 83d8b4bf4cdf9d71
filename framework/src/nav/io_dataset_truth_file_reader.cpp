#include "imanav/nav/io/dataset_truth_file_reader.hpp"

#include <cmath>
#include <numbers>

#include "imanav/nav/io/dataset_columns.hpp"
#include "imanav/nav/io/next_checked_record.hpp"
#include "imanav/nav/io/number_format.hpp"

namespace imanav::nav::io {
namespace {

TableLayout truthLayout() {
  TableLayout layout;
  layout.records_required = false;
  return layout;
}

TruthSample decodeTruth(const Row& row) {
  TruthSample s;
  s.nav.t = row.time(0, kNanosPerSecond);
  s.nav.q_nb = Eigen::Quaterniond(row.number(1), row.number(2), row.number(3), row.number(4));
  if (std::abs(s.nav.q_nb.norm() - 1.0) > 1e-6) {
    throw row.fieldError(1, "q_nb is not a unit quaternion (norm " + formatDouble(s.nav.q_nb.norm()) + ")");
  }
  s.nav.vel_enu = Eigen::Vector3d(row.number(5), row.number(6), row.number(7));
  s.nav.llh = Eigen::Vector3d(row.number(8), row.number(9), row.number(10));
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

std::optional<TruthSample> DatasetTruthFileReader::next() {
  return nextCheckedRecord(table_, decodeTruth, [](const TruthSample& s) { return s.nav.t; });
}

}  // namespace imanav::nav::io
