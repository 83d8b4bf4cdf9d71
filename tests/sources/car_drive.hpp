#pragma once
// The simulated car drive of the recorded-data tests: 30 s at rest, then
// 80 s of driving with two turns (100 Hz), and the turn-on biases of an
// uncalibrated 5-IMU MEMS array on it (150-360 deg/h, 2-7 mg).
#include <string>

namespace imanav::test {

inline constexpr const char* kCarDrive = R"(imu_rate: 100 Hz
initial: {latitude: 30.5 deg, longitude: 114.3 deg, height: 25 m, yaw: -60 deg, pitch: 1.5 deg, roll: -2 deg}
segments:
  - {type: static, duration: 30 s}
  - {type: accelerate, duration: 10 s, speed_change: 12 m/s}
  - {type: turn, duration: 15 s, heading_change: 90 deg}
  - {type: cruise, duration: 20 s}
  - {type: turn, duration: 15 s, heading_change: -120 deg}
  - {type: cruise, duration: 20 s}
)";

// Five IMUs with their own turn-on biases, as a sim_ima calibration file.
inline std::string arrayErrors() {
  std::string errors = "imus:\n";
  for (int i = 0; i < 5; ++i) {
    errors += "  - name: imu" + std::to_string(i) + "\n    accel: {bias: {value: [" + std::to_string(2 * i - 4) + ", " +
              std::to_string(5 - i) + ", " + std::to_string(3 + i) + "], unit: mg}}\n    gyro: {bias: {value: [" +
              std::to_string(200 + 40 * i) + ", " + std::to_string(-150 + 60 * i) + ", " + std::to_string(100 - 30 * i) +
              "], unit: deg/h}}\n";
  }
  return errors;
}

}  // namespace imanav::test
