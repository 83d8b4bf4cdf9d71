// Fuzz target: every data reader on malformed files. The input's first line
// names the format (dataset_imu, dataset_gnss, dataset_truth, dataset_meta,
// kfgins_imu, kfgins_gnss, kfgins_nav, rtklib_pos, user_csv); the rest is the
// file. Every record is read; errors must be io::DataErrors naming the file
// and line (ConfigError with file:line:column for meta.yaml), and every
// record delivered must be finite.
#include <cmath>

#include "fuzz_support.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/io/imu_csv.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/rtklib.hpp"

namespace {

using namespace imanav;

constexpr int kMaxRecords = 200000;

void checkFinite(bool finite, const char* format) {
  if (!finite) fuzz::finding("a non-finite record delivered", format);
}

template <class Reader, class Finite>
void drain(Reader& reader, const char* format, Finite&& finite) {
  for (int k = 0; k < kMaxRecords; ++k) {
    const auto record = reader.next();
    if (!record) return;
    checkFinite(finite(*record), format);
  }
}

bool finiteImu(const nav::ImuMeasurement& m) { return m.gyro.allFinite() && m.accel.allFinite(); }
bool finiteFix(const nav::GnssMeasurement& f) {
  return !f.valid || (f.llh.allFinite() && (!f.has_velocity || f.vel_enu.allFinite()));
}
bool finiteNav(const nav::NavState& s) {
  return s.llh.allFinite() && s.vel_enu.allFinite() && s.q_nb.coeffs().allFinite();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [format, body] = fuzz::selectorAndBody(data, size);
  fuzz::expectLocatedErrors([&, format = format, body = body] {
    if (format == "dataset_imu") {
      io::DatasetImuFileReader r(fuzz::writeScratch("imu_0.csv", body), 0);
      drain(r, "dataset_imu", finiteImu);
    } else if (format == "dataset_gnss") {
      io::DatasetGnssFileReader r(fuzz::writeScratch("gnss.csv", body));
      drain(r, "dataset_gnss", finiteFix);
    } else if (format == "dataset_truth") {
      io::DatasetTruthFileReader r(fuzz::writeScratch("truth.csv", body));
      drain(r, "dataset_truth", [](const nav::TruthSample& s) { return finiteNav(s.nav); });
    } else if (format == "dataset_meta") {
      io::readDatasetMeta(fuzz::writeScratch("meta.yaml", body));
    } else if (format == "kfgins_imu") {
      io::KfGinsImuOptions o;
      o.rate_hz = 100.0;
      io::KfGinsImuReader r(fuzz::writeScratch("imu.txt", body), o);
      drain(r, "kfgins_imu", finiteImu);
    } else if (format == "kfgins_gnss") {
      io::KfGinsGnssReader r(fuzz::writeScratch("gnss.txt", body));
      drain(r, "kfgins_gnss", finiteFix);
    } else if (format == "kfgins_nav") {
      io::KfGinsNavReader r(fuzz::writeScratch("truth.nav", body));
      drain(r, "kfgins_nav", finiteNav);
    } else if (format == "rtklib_pos") {
      io::RtklibPosReader r(fuzz::writeScratch("solution.pos", body));
      drain(r, "rtklib_pos", finiteFix);
    } else if (format == "user_csv") {
      io::ImuCsvOptions o;
      o.file = fuzz::writeScratch("imu.csv", body);
      io::ImuCsvReader r(o);
      drain(r, "user_csv", finiteImu);
    }
  });
  return 0;
}
