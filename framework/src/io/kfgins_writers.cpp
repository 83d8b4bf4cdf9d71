// KF-GINS IMU and GNSS text file writers (the readers' layouts, kfgins.cpp):
// what a simulated drive needs to be replayed, imported and run exactly as a
// recording in KF-GINS's files.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "imanav/io/data_error.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/kfgins.hpp"
#include "line_file.hpp"

namespace imanav::io {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Strictly increasing, finite, not before the start of the week: the checks
// both writers make before a line is formatted.
void checkRecord(const LineFile& file, std::size_t records, Timestamp t, Timestamp last_t, Timestamp epoch,
                 bool finite) {
  const std::size_t line = file.linesWritten() + 1;
  if (records > 0 && t <= last_t) {
    throw DataError(file.fileName(), line, 0, "refusing to write time " + formatSeconds(t) + " s after " + formatSeconds(last_t) + " s",
                    "the records of one file must have strictly increasing times");
  }
  if (epoch + t < 0) {
    throw DataError(file.fileName(), line, 0, "time " + formatSeconds(t) + " s is before the start of the GPS week",
                    "check the seconds of week of t = 0 (epoch_s)");
  }
  if (!finite) {
    throw DataError(file.fileName(), line, 0, "refusing to write a NaN or infinite value at t = " + formatSeconds(t) + " s",
                    "check the data given to the writer");
  }
}

void appendColumns(std::string& line, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    line += ' ';
    appendDouble(line, v(i));
  }
}

}  // namespace

KfGinsImuWriter::KfGinsImuWriter(const std::filesystem::path& file, KfGinsImuWriterOptions options)
    : epoch_(fromSeconds(options.epoch_s)), file_(std::make_unique<LineFile>(file)) {
  line_.reserve(7 * 26);
}

KfGinsImuWriter::~KfGinsImuWriter() = default;

void KfGinsImuWriter::write(const nav::ImuMeasurement& sample, Timestamp interval) {
  const double dt = toSeconds(interval);
  const Eigen::Matrix3d rfu_to_frd = kfginsFrdToRfu();  // its own inverse
  const Eigen::Vector3d dtheta = rfu_to_frd * sample.gyro * dt;
  const Eigen::Vector3d dvel = rfu_to_frd * sample.accel * dt;
  checkRecord(*file_, records_, sample.t, last_t_, epoch_, dtheta.allFinite() && dvel.allFinite() && interval > 0);
  line_.clear();
  appendSeconds(line_, epoch_ + sample.t);
  appendColumns(line_, dtheta);
  appendColumns(line_, dvel);
  line_ += '\n';
  file_->put(line_);
  last_t_ = sample.t;
  ++records_;
}

void KfGinsImuWriter::close() { file_->close(); }

KfGinsGnssWriter::KfGinsGnssWriter(const std::filesystem::path& file, KfGinsGnssWriterOptions options)
    : options_(options), epoch_(fromSeconds(options.epoch_s)), file_(std::make_unique<LineFile>(file)) {
  line_.reserve(13 * 26);
}

KfGinsGnssWriter::~KfGinsGnssWriter() = default;

void KfGinsGnssWriter::write(const nav::GnssMeasurement& fix) {
  const bool finite = fix.llh.allFinite() && fix.pos_std_enu.allFinite() &&
                      (!options_.with_velocity || (fix.vel_enu.allFinite() && fix.vel_std_enu.allFinite()));
  checkRecord(*file_, records_, fix.t, last_t_, epoch_, finite);
  if (options_.with_velocity && !fix.has_velocity) {
    throw DataError(file_->fileName(), file_->linesWritten() + 1, 0,
                    "the fix at t = " + formatSeconds(fix.t) + " s has no velocity for the 13-column layout",
                    "write the 7-column layout (with_velocity false) or give fixes with velocity");
  }
  line_.clear();
  appendSeconds(line_, epoch_ + fix.t);
  appendColumns(line_, Eigen::Vector3d(fix.llh.x() * kDegPerRad, fix.llh.y() * kDegPerRad, fix.llh.z()));
  if (options_.with_velocity) appendColumns(line_, nedToEnu(fix.vel_enu));  // the swap is its own inverse
  appendColumns(line_, nedToEnu(fix.pos_std_enu).cwiseAbs());
  if (options_.with_velocity) appendColumns(line_, nedToEnu(fix.vel_std_enu).cwiseAbs());
  line_ += '\n';
  file_->put(line_);
  last_t_ = fix.t;
  ++records_;
}

void KfGinsGnssWriter::close() { file_->close(); }

}  // namespace imanav::io
