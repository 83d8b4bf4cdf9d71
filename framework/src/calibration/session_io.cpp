#include <fstream>
#include <iomanip>
#include <sstream>

#include "imanav/calibration/session.hpp"
#include "imanav/io/data_error.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/io/yaml_reader.hpp"

namespace imanav::calibration {

std::filesystem::path sessionFile(const std::filesystem::path& folder) { return folder / "session.yaml"; }

namespace {

std::string sessionYaml(const CalibrationSession& s) {
  std::ostringstream o;
  o << std::setprecision(17);
  o << "# Calibration session (docs/calibration.md). Times in s since the start of the IMU files.\n";
  o << "format: " << kSessionFormatName << "\nversion: " << kSessionFormatVersion << "\n";
  o << "solid: " << (s.solid.empty() ? "unknown" : s.solid) << "\n";
  o << "imu_count: " << s.imu.size() << "\nimu_rate: " << s.imu_rate_hz << " Hz\n";
  o << "gravity: " << s.gravity << " m/s^2\n";
  if (s.has_latitude) o << "latitude: " << s.latitude << " rad\n";
  if (s.accel_range > 0.0) o << "accel_range: " << s.accel_range << " m/s^2\n";
  if (s.gyro_range > 0.0) o << "gyro_range: " << s.gyro_range << " rad/s\n";
  o << "face_normal_std: " << s.normal_std << " rad\n";
  o << "reference_imu: " << s.reference_imu << "\n";
  if (!s.imu_names.empty()) {
    o << "imu_names: [";
    for (std::size_t k = 0; k < s.imu_names.size(); ++k) o << (k ? ", " : "") << s.imu_names[k];
    o << "]\n";
  }
  o << "segments:\n";
  for (const SessionSegment& g : s.segments) {
    o << "  - {type: " << (g.kind == SegmentKind::kStatic ? "static" : "rotation")
      << ", start: " << toSeconds(g.start) << ", end: " << toSeconds(g.end);
    if (g.face >= 0) o << ", face: " << g.face;
    if (g.has_normal) o << ", face_normal: [" << g.up_normal.x() << ", " << g.up_normal.y() << ", " << g.up_normal.z() << "]";
    o << "}\n";
  }
  return o.str();
}

SessionSegment readSegment(const io::YamlContext& ctx, const YAML::Node& n) {
  if (!n.IsMap()) ctx.fail(n, "expected a map {type, start, end[, face, face_normal]}");
  SessionSegment g;
  const std::string type = ctx.string(n, "type");
  if (type == "static") {
    g.kind = SegmentKind::kStatic;
  } else if (type == "rotation") {
    g.kind = SegmentKind::kRotation;
  } else {
    ctx.fail(n["type"], "segment type must be 'static' or 'rotation'");
  }
  g.start = fromSeconds(ctx.quantity(n, "start", "s"));
  g.end = fromSeconds(ctx.quantity(n, "end", "s"));
  if (g.end <= g.start) ctx.fail(n, "segment end must be after its start");
  if (n["face"]) g.face = static_cast<int>(ctx.quantity(n, "face", "1"));
  if (n["face_normal"]) {
    const Eigen::Vector3d v = ctx.vector3(n["face_normal"], "1");
    if (!(v.norm() > 0.5)) ctx.fail(n["face_normal"], "face_normal must be a (near-)unit vector");
    g.has_normal = true;
    g.up_normal = v.normalized();
  }
  return g;
}

}  // namespace

void writeSession(const std::filesystem::path& folder, const CalibrationSession& s) {
  io::DatasetMeta meta;
  meta.imu_count = static_cast<int>(s.imu.size());
  meta.imu_rate_hz = s.imu_rate_hz;
  meta.description = "IMU-array calibration session (" + s.solid + "), labels in session.yaml";
  io::DatasetWriter writer(folder, meta);
  for (const auto& samples : s.imu) {
    for (const nav::ImuMeasurement& m : samples) writer.write(m);
  }
  writer.close();
  std::ofstream out(sessionFile(folder));
  out << sessionYaml(s);
  if (!out) throw io::DataError(sessionFile(folder).string(), 0, 0, "cannot write the session file");
}

CalibrationSession readSession(const std::filesystem::path& folder) {
  const std::string file = sessionFile(folder).string();
  if (!std::filesystem::is_regular_file(file)) {
    throw io::DataError(file, 0, 0, "no session.yaml", "label the static and rotation segments, see docs/calibration.md");
  }
  const io::YamlContext ctx(file);
  const YAML::Node root = io::YamlContext::loadFile(file);
  if (!root.IsMap()) ctx.fail(root, "expected a map");
  if (root["format"] && root["format"].Scalar() != kSessionFormatName) {
    ctx.fail(root["format"], std::string("format must be ") + kSessionFormatName);
  }
  CalibrationSession s;
  s.solid = root["solid"] ? root["solid"].Scalar() : "unknown";
  const int count = static_cast<int>(ctx.quantity(root, "imu_count", "1"));
  if (count < 1) ctx.fail(root["imu_count"], "imu_count must be at least 1");
  s.imu_rate_hz = ctx.quantity(root, "imu_rate", "Hz");
  if (!(s.imu_rate_hz > 0.0)) ctx.fail(root["imu_rate"], "imu_rate must be positive");
  s.gravity = ctx.quantity(root, "gravity", "m/s^2");
  if (!(s.gravity > 9.7 && s.gravity < 9.9)) ctx.fail(root["gravity"], "gravity must be the local g (9.7 .. 9.9 m/s^2)");
  if (root["latitude"]) {
    s.has_latitude = true;
    s.latitude = ctx.quantity(root, "latitude", "rad");
  }
  s.accel_range = ctx.quantityOr(root, "accel_range", "m/s^2", 0.0);
  s.gyro_range = ctx.quantityOr(root, "gyro_range", "rad/s", 0.0);
  s.normal_std = ctx.quantityOr(root, "face_normal_std", "rad", s.normal_std);
  if (!(s.normal_std > 0.0)) ctx.fail(root["face_normal_std"], "face_normal_std must be positive");
  s.reference_imu = static_cast<int>(ctx.quantityOr(root, "reference_imu", "1", 0.0));
  if (s.reference_imu < 0 || s.reference_imu >= count) ctx.fail(root["reference_imu"], "reference_imu out of range");
  if (const YAML::Node names = root["imu_names"]) {
    if (!names.IsSequence() || static_cast<int>(names.size()) != count) ctx.fail(names, "imu_names needs imu_count names");
    for (const auto& n : names) s.imu_names.push_back(n.Scalar());
  }
  const YAML::Node segs = ctx.require(root, "segments");
  if (!segs.IsSequence()) ctx.fail(segs, "expected a sequence of segments");
  for (const auto& n : segs) {
    s.segments.push_back(readSegment(ctx, n));
    if (s.segments.size() > 1 && s.segments.back().start < s.segments[s.segments.size() - 2].end) {
      ctx.fail(n, "segments must be in time order and must not overlap");
    }
  }
  io::ValidationOptions v = io::ValidationOptions::forImu();
  v.nominal_interval_s = 1.0 / s.imu_rate_hz;
  for (int k = 0; k < count; ++k) {
    io::DatasetImuFileReader reader(io::datasetImuFile(folder, k), k, v);
    s.imu.push_back(io::readAll(reader));
  }
  return s;
}

}  // namespace imanav::calibration
