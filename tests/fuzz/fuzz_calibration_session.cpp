// Fuzz target: the calibration session reader (session.yaml beside a small,
// valid imu_0.csv). Errors must be ConfigErrors with file:line:column or
// io::DataErrors naming the file and line.
#include <string>

#include "fuzz_support.hpp"
#include "imanav/calibration/session.hpp"

namespace {

// 2 s of a static IMU at 100 Hz, z up: enough rows for any session.yaml to be read against.
std::string staticImuFile() {
  std::string csv = "t_s,gx,gy,gz,ax,ay,az\n";
  for (int k = 0; k < 200; ++k) csv += std::to_string(0.01 * k) + ",0,0,0,0,0,9.80665\n";
  return csv;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool imu_written = [] {
    imanav::fuzz::writeScratch("imu_0.csv", staticImuFile());
    return true;
  }();
  (void)imu_written;
  imanav::fuzz::writeScratch("session.yaml", {reinterpret_cast<const char*>(data), size});
  imanav::fuzz::expectLocatedErrors([] { imanav::calibration::readSession(imanav::fuzz::scratchFolder()); });
  return 0;
}
