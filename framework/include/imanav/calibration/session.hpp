#pragma once
// A calibration session (format: docs/calibration.md): a folder with the
// raw IMU files imu_0.csv ... imu_{N-1}.csv of the imanav dataset format (or
// user CSV files) and session.yaml: rate, place, reference IMU, optionally the
// static positions and rotations between them and the IMUs' coarse rotations.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "imanav/nav/types.hpp"

namespace imanav::calibration {

inline constexpr const char* kSessionFormatName = "imanav-calibration-session";
inline constexpr int kSessionFormatVersion = 1;

enum class SegmentKind { kStatic, kRotation };

// A sample with time t (interval (t - dt, t]) belongs to the segment if start < t <= end.
struct SessionSegment {
  SegmentKind kind = SegmentKind::kStatic;
  Timestamp start = 0;
  Timestamp end = 0;
  int face = -1;                                        // face index of the solid, -1 unknown
  bool has_normal = false;                              // up direction known in the array frame
  Eigen::Vector3d up_normal = Eigen::Vector3d::Zero();  // unit, array frame (top face normal)
};

// Parameters of the static-position detection (segment_detection.hpp),
// session.yaml `detection:` map.
struct DetectionParams {
  double window = 1.0;       // sliding window [s]
  double gyro_ratio = 3.0;   // gyro spread in the window / white-noise sigma, every IMU
  double accel_ratio = 3.0;  // accelerometer spread in the window / white-noise sigma, every IMU
  double min_static = 5.0;   // shortest static position [s]
  double margin = 0.25;      // trimmed from both ends of each detected position [s]
};

struct CalibrationSession {
  std::string solid;          // informational
  double imu_rate_hz = 0.0;
  double gravity = 0.0;       // local gravity magnitude [m/s^2]
  std::string gravity_source = "given";  // "given" or how it was computed (normal gravity)
  double height = 0.0;        // ellipsoidal height [m] (normal gravity when gravity is not given)
  bool has_latitude = false;  // enables the vertical earth-rate term
  double latitude = 0.0;      // [rad]
  double accel_range = 0.0;   // saturation [m/s^2]; 0 = unknown
  double gyro_range = 0.0;    // saturation [rad/s]; 0 = unknown
  double normal_std = 1e-3;   // accuracy of the face normals [rad]
  int reference_imu = 0;
  std::vector<std::string> imu_names;
  // Per IMU, the coarse rotation R = R_(i)^(j) of eq. (1) (reference axes ->
  // IMU axes) given in session.yaml (`rotation_from_reference:`); empty or
  // nullopt: found from the static data (mounting.hpp). The calibrator checks
  // a given one against the data.
  std::vector<std::optional<Eigen::Matrix3d>> rotation_from_reference;
  std::vector<SessionSegment> segments;               // in time order; empty = found by the tool
  DetectionParams detection;
  std::vector<std::vector<nav::ImuMeasurement>> imu;  // raw samples, imu[k] from imu_k.csv
};

std::filesystem::path sessionFile(const std::filesystem::path& folder);

// Writes session.yaml and the IMU files (as an imanav dataset: meta.yaml,
// imu_k.csv, empty gnss.csv and truth.csv). Throws io::DataError.
void writeSession(const std::filesystem::path& folder, const CalibrationSession& session);

// Reads the session file (default folder/session.yaml) and the IMU samples:
// imu_k.csv of the imanav dataset format in the folder (imu_count and
// imu_rate may then come from its meta.yaml: a plain dataset folder), or the
// user CSV files named by the io::ImuCsvOptions YAML of `imu_csv:` (units and
// axes declared there, docs/data-formats.md). Throws imanav::ConfigError
// (YAML, with file:line:column) or io::DataError (CSV).
CalibrationSession readSession(const std::filesystem::path& folder, const std::filesystem::path& session_file = {});

}  // namespace imanav::calibration
