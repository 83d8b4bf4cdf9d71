#include "imanav/calibration/calibration_yaml.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

#include "imanav/io/data_error.hpp"
#include "imanav/calibration/mounting.hpp"
#include <cmath>

namespace imanav::calibration {
namespace {

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream o;
  o << std::setprecision(10) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return o.str();
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

void values(std::ostream& o, const char* name, const nav::SensorTriadErrors& t, const char* bias_unit) {
  o << "    " << name << ":\n";
  o << "      scale: " << vec(t.scale) << "\n";
  o << "      nonorthogonality: {value: " << vec(t.nonorthogonality) << ", unit: rad}\n";
  o << "      misalignment: {value: " << vec(t.misalignment) << ", unit: rad}\n";
  o << "      bias: {value: " << vec(t.bias) << ", unit: " << bias_unit << "}\n";
}

// R = R_(i)^(j) as the Euler angles (eq. 4) of C_j^ref = R^T, as io::loadImuArrayCalibration reads it.
void mounting(std::ostream& o, const Eigen::Matrix3d& r) {
  o << "    rotation_from_reference: {value: " << vec(mountingAngles(r) * (180.0 / M_PI))
    << ", unit: deg}  # [yaw, pitch, roll] of the IMU axes w.r.t. the reference axes\n";
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw io::DataError(file.string(), 0, 0, "cannot write the calibration file");
}

void triad(std::ostream& o, const char* name, const nav::SensorTriadErrors& t, const TriadStd& sd, bool reference,
           const char* bias_unit) {
  values(o, name, t, bias_unit);
  o << "      std:  # 1 sigma, from the residuals (bias drift allowed for; docs/calibration.md, Uncertainties)\n";
  o << "        scale: " << vec(sd.scale) << "\n";
  o << "        " << (reference ? "nonorthogonality" : "misalignment") << ": {value: " << vec(sd.rotation)
    << ", unit: rad}\n";
  o << "        bias: {value: " << vec(sd.bias) << ", unit: " << bias_unit << "}\n";
}

}  // namespace

std::string calibrationYaml(const CalibrationResult& r) {
  std::ostringstream o;
  o << "# IMU array calibration estimated by `imanav calibrate` (docs/calibration.md), eq. (1) model of\n"
       "# framework/include/imanav/nav/imu_error_model.hpp. Only dA + xi is identifiable per triad: the\n"
       "# reference IMU carries it as nonorthogonality (xi = 0), the others as misalignment.\n";
  o << "reference_imu: " << r.estimate.reference_imu << "\nimus:\n";
  for (std::size_t j = 0; j < r.estimate.imus.size(); ++j) {
    const bool ref = static_cast<int>(j) == r.estimate.reference_imu;
    o << "  - name: " << r.estimate.names[j] << "\n";
    mounting(o, r.estimate.imus[j].rotation_from_reference);
    triad(o, "accel", r.estimate.imus[j].accel, r.accel_std[j], ref, "m/s^2");
    triad(o, "gyro", r.estimate.imus[j].gyro, r.gyro_std[j], ref, "rad/s");
  }
  o << std::setprecision(6);
  o << "calibration_report:\n";
  o << "  array_frame: " << (r.frame_from_normals ? "face normals" : "reference accelerometer triad") << "\n";
  o << "  segments: " << (r.segments_detected ? quoted(r.detection) : "given in session.yaml") << "\n";
  o << "  used_positions: " << r.used_positions << "\n  used_rotations: " << r.used_rotations << "\n";
  o << "  accel_unit_weight_sigma: " << r.accel_sigma << "\n  gyro_unit_weight_sigma: " << r.gyro_sigma << "\n";
  o << "  positions:  # residual RMS: accel [m/s^2], static gyro [rad/s], rotation to the next position [rad]\n";
  for (const PositionReport& p : r.positions) {
    o << "    - {segment: " << p.segment << ", start: " << p.start << ", end: " << p.end
      << ", accel_rms: " << p.accel_rms << ", gyro_rms: " << p.gyro_rms << ", rotation_rms: " << p.rotation_rms;
    if (!p.flag.empty()) o << ", flagged: " << quoted(p.flag);
    if (!p.rotation_flag.empty()) o << ", rotation_flagged: " << quoted(p.rotation_flag);
    o << "}\n";
  }
  o << "  warnings:" << (r.warnings.empty() ? " []" : "") << "\n";
  for (const std::string& w : r.warnings) o << "    - " << quoted(w) << "\n";
  return o.str();
}

void writeCalibrationYaml(const std::filesystem::path& file, const CalibrationResult& r) {
  writeText(file, calibrationYaml(r));
}

std::string arrayCalibrationYaml(const nav::ImuArrayCalibration& c, const std::string& comment) {
  std::ostringstream o;
  o << "# " << comment << "\nreference_imu: " << c.reference_imu << "\nimus:\n";
  for (std::size_t j = 0; j < c.imus.size(); ++j) {
    o << "  - name: " << (j < c.names.size() ? c.names[j] : "IMU" + std::to_string(j)) << "\n";
    if (!c.imus[j].rotation_from_reference.isIdentity(1e-12)) mounting(o, c.imus[j].rotation_from_reference);
    values(o, "accel", c.imus[j].accel, "m/s^2");
    values(o, "gyro", c.imus[j].gyro, "rad/s");
  }
  return o.str();
}

void writeArrayCalibrationYaml(const std::filesystem::path& file, const nav::ImuArrayCalibration& c,
                               const std::string& comment) {
  writeText(file, arrayCalibrationYaml(c, comment));
}

}  // namespace imanav::calibration
