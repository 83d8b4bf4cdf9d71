#include <cmath>
#include <fstream>
#include <numbers>
#include <iomanip>
#include <sstream>

#include "imanav/calibration/session.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "imanav/base/config_reader.hpp"
#include "imanav/calibration/mounting.hpp"
#include "imanav/io/data_error.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/imu_csv.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/nav/earth.hpp"
#include <algorithm>
#include <optional>
#include <set>

namespace imanav::calibration {

std::filesystem::path sessionFile(const std::filesystem::path& folder) { return folder / "session.yaml"; }

namespace {

// Largest deviation of R R^T from I for a given rotation matrix (4-decimal entries pass).
constexpr double kRotationTolerance = 1e-3;

std::string sessionYaml(const CalibrationSession& s) {
  std::ostringstream o;
  o << std::setprecision(17);
  o << "# Calibration session (docs/calibration.md). Times in s since the start of the IMU files.\n";
  o << "format: " << kSessionFormatName << "\nversion: " << kSessionFormatVersion << "\n";
  o << "solid: " << (s.solid.empty() ? "unknown" : s.solid) << "\n";
  o << "imu_count: " << s.imu.size() << "\nimu_rate: " << s.imu_rate_hz << " Hz\n";
  if (s.gravity_source == "given") o << "gravity: " << s.gravity << " m/s^2\n";
  if (s.height != 0.0) o << "height: " << s.height << " m\n";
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
  bool given = false;
  for (std::size_t k = 0; k < s.rotation_from_reference.size(); ++k) {
    if (!s.rotation_from_reference[k]) continue;
    if (!given) o << "rotation_from_reference:  # R per IMU index, rows = the IMU's axes in the reference axes\n";
    given = true;
    const Eigen::Matrix3d& r = *s.rotation_from_reference[k];
    o << "  " << k << ": [";
    for (int i = 0; i < 3; ++i) o << (i ? ", " : "") << "[" << r(i, 0) << ", " << r(i, 1) << ", " << r(i, 2) << "]";
    o << "]\n";
  }
  if (!s.segments.empty()) o << "segments:\n";
  for (const SessionSegment& g : s.segments) {
    o << "  - {type: " << (g.kind == SegmentKind::kStatic ? "static" : "rotation")
      << ", start: " << toSeconds(g.start) << ", end: " << toSeconds(g.end);
    if (g.face >= 0) o << ", face: " << g.face;
    if (g.has_normal) o << ", face_normal: [" << g.up_normal.x() << ", " << g.up_normal.y() << ", " << g.up_normal.z() << "]";
    o << "}\n";
  }
  return o.str();
}

SessionSegment readSegment(const ConfigNodePtr& node) {
  const ConfigMap map(node, "session segment {type, start, end[, face, face_normal]}");
  map.rejectUnknownKeys({"type", "start", "end", "face", "face_normal"});
  SessionSegment g;
  const std::string type = map.text("type");
  if (type == "static") {
    g.kind = SegmentKind::kStatic;
  } else if (type == "rotation") {
    g.kind = SegmentKind::kRotation;
  } else {
    map.failAtKey("type", "segment type must be 'static' or 'rotation'");
  }
  g.start = fromSeconds(map.quantity("start", "s"));
  g.end = fromSeconds(map.quantity("end", "s"));
  if (g.end <= g.start) map.fail(nullptr, "segment end must be after its start");
  if (map.has("face")) {
    const std::int64_t face = map.integer("face");
    if (face < 0) map.failAtKey("face", "face must not be negative");
    g.face = static_cast<int>(face);
  }
  if (map.has("face_normal")) {
    const Eigen::Vector3d v = map.vector3("face_normal", "1");
    if (!(v.norm() > 0.5)) map.failAtKey("face_normal", "face_normal must be a (near-)unit vector");
    g.has_normal = true;
    g.up_normal = v.normalized();
  }
  return g;
}

DetectionParams readDetection(const ConfigMap& map) {
  map.rejectUnknownKeys({"window", "gyro_ratio", "accel_ratio", "min_static", "margin"});
  DetectionParams p;
  p.window = map.quantity("window", "s", p.window);
  p.gyro_ratio = map.number("gyro_ratio", p.gyro_ratio);
  p.accel_ratio = map.number("accel_ratio", p.accel_ratio);
  p.min_static = map.quantity("min_static", "s", p.min_static);
  p.margin = map.quantity("margin", "s", p.margin);
  if (!(p.window > 0.0)) map.failAtKey("window", "detection: window must be positive", "e.g. window: 1 s");
  if (!(p.gyro_ratio > 0.0)) map.failAtKey("gyro_ratio", "detection: gyro_ratio must be positive", "default 3");
  if (!(p.accel_ratio > 0.0)) map.failAtKey("accel_ratio", "detection: accel_ratio must be positive", "default 3");
  if (!(p.min_static > 0.0)) map.failAtKey("min_static", "detection: min_static must be positive", "default 5 s");
  if (!(p.margin >= 0.0)) map.failAtKey("margin", "detection: margin must not be negative", "default 0.5 s");
  return p;
}

// One IMU's rotation_from_reference: [yaw, pitch, roll] as the calibration
// YAML writes it ({value: [...], unit: deg}, docs/imu-error-model.md), or R
// itself as three rows (row i: the IMU's axis i in the reference axes),
// checked to be a rotation and orthonormalised.
Eigen::Matrix3d readRotation(const ConfigNode& node, const std::string& who) {
  const std::string forms =
      "write [yaw, pitch, roll] as the calibration YAML does ({value: [90, 0, 180], unit: deg}) or R as three rows "
      "([[0, 1, 0], [1, 0, 0], [0, 0, -1]], row i = the IMU's axis i in the reference axes)";
  const bool rows = node.isSequence() && !node.items().empty() && node.items()[0]->isSequence();
  if (!rows) {
    if (!node.isMap() && !(node.isSequence() && node.items().size() == 3)) {
      failAt(node, "rotation_from_reference of " + who + ": expected 3 Euler angles or a 3x3 matrix", forms);
    }
    const Eigen::Vector3d ypr = configVector3(node, "rad");
    if (!ypr.allFinite()) failAt(node, "rotation_from_reference of " + who + ": the angles must be finite", forms);
    return mountingFromAngles(ypr);
  }
  if (node.items().size() != 3) {
    failAt(node, "rotation_from_reference of " + who + ": a matrix needs 3 rows, got " +
                     std::to_string(node.items().size()), forms);
  }
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    const ConfigNode& row = *node.items()[static_cast<std::size_t>(i)];
    if (!row.isSequence() || row.items().size() != 3) {
      failAt(row, "rotation_from_reference of " + who + ": every row of the matrix needs 3 numbers", forms);
    }
    const std::vector<double> v = configNumberList(row, 3);
    r.row(i) = Eigen::Vector3d(v[0], v[1], v[2]).transpose();
  }
  const double off = (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(off <= kRotationTolerance)) {
    std::ostringstream o;
    o << "rotation_from_reference of " << who << " is not a rotation: R R^T differs from the identity by up to " << off
      << " (tolerance " << kRotationTolerance << ")";
    failAt(node, o.str(), "the rows must be orthogonal unit vectors (at least 4 decimals, e.g. 0.7071); " + forms);
  }
  if (r.determinant() < 0.0) {
    failAt(node, "rotation_from_reference of " + who + " is a reflection (determinant -1), not a rotation",
           "one axis has the wrong sign (a left-handed frame): flip the sign of the row of the axis that is mirrored");
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

// session.yaml `rotation_from_reference:`, a map from IMU (its name as in the
// messages, imu_names or IMU<k>, or its index) to its rotation.
std::vector<std::optional<Eigen::Matrix3d>> readRotations(const ConfigMap& root, const CalibrationSession& s,
                                                          std::int64_t count) {
  const ConfigMap map = root.map("rotation_from_reference");
  std::vector<std::optional<Eigen::Matrix3d>> out(static_cast<std::size_t>(count));
  for (const auto& e : map.node()->entries()) {
    int k = -1;
    std::string who;
    for (std::int64_t j = 0; j < count && k < 0; ++j) {
      const std::string name = j < static_cast<std::int64_t>(s.imu_names.size()) ? s.imu_names[j] : "IMU" + std::to_string(j);
      if (e.key == name || e.key == std::to_string(j)) {
        k = static_cast<int>(j);
        who = name;
      }
    }
    if (k < 0) {
      throw ConfigError(e.key_location, "rotation_from_reference: no IMU '" + e.key + "'",
                        "use an IMU's name (imu_names, else IMU0..IMU" + std::to_string(count - 1) + ") or its index");
    }
    if (out[k]) throw ConfigError(e.key_location, "rotation_from_reference: IMU '" + e.key + "' is given twice");
    out[k] = readRotation(*e.value, who);
    if (k == s.reference_imu && rotationAngle(*out[k], Eigen::Matrix3d::Identity()) > kRotationTolerance) {
      failAt(*e.value, "rotation_from_reference of " + who + ", the reference IMU, must be the identity",
             "the rotations are relative to reference_imu: leave it out, or give [0, 0, 0]");
    }
  }
  return out;
}

// The declared imu_rate against the median sample interval of one IMU file.
void checkRate(const ConfigMap& root, double declared, const std::vector<nav::ImuMeasurement>& v, const std::string& file) {
  if (v.size() < 3) return;
  std::vector<double> d;
  d.reserve(v.size() - 1);
  for (std::size_t i = 1; i < v.size(); ++i) d.push_back(toSeconds(v[i].t - v[i - 1].t));
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  const double measured = 1.0 / d[d.size() / 2];
  if (std::abs(measured - declared) > 0.02 * declared) {
    std::ostringstream o;
    o << "imu_rate " << declared << " Hz does not match the time stamps of " << file << " (median interval gives "
      << std::setprecision(6) << measured << " Hz)";
    root.failAtKey("imu_rate", o.str(), "declare the rate the sensor really samples at");
  }
}

// Where the IMU samples come from: imu_k.csv of the imanav dataset format in
// the session folder (imu_count and imu_rate from session.yaml, else from
// meta.yaml), or the user CSV files of an io::ImuCsvOptions YAML (`imu_csv:`).
struct ImuFiles {
  std::int64_t count = 0;
  double rate = 0.0;
  std::vector<io::ImuCsvOptions> csv;  // empty: dataset files
  std::string csv_yaml;
};

ImuFiles imuFiles(const ConfigMap& root, const std::filesystem::path& folder, const std::filesystem::path& yaml_dir) {
  ImuFiles f;
  std::optional<io::DatasetMeta> meta;
  if (root.has("imu_csv")) {
    const std::filesystem::path rel = root.text("imu_csv");
    f.csv_yaml = (rel.is_absolute() ? rel : yaml_dir / rel).string();
    if (!std::filesystem::is_regular_file(f.csv_yaml)) {
      root.failAtKey("imu_csv", "imu_csv: no file " + f.csv_yaml,
                     "the IMU CSV options YAML (docs/data-formats.md, \"IMU CSV\"), relative to session.yaml");
    }
    f.csv = io::loadImuCsvOptions(f.csv_yaml);
    std::set<int> indices;
    for (const auto& o : f.csv) {
      for (const auto& imu : o.imus) {
        if (!indices.insert(imu.imu_index).second) {
          root.failAtKey("imu_csv", "IMU index " + std::to_string(imu.imu_index) + " appears twice in " + f.csv_yaml,
                         "give every IMU its own index 0..N-1");
        }
      }
    }
    f.count = indices.empty() ? 0 : *indices.rbegin() + 1;
    if (indices.empty() || static_cast<std::size_t>(f.count) != indices.size()) {
      root.failAtKey("imu_csv", "the IMU indices of " + f.csv_yaml + " are not 0..N-1", "number the IMUs 0, 1, ... without gaps");
    }
  } else if (std::filesystem::is_regular_file(io::datasetMetaFile(folder))) {
    meta = io::readDatasetMeta(io::datasetMetaFile(folder));
    f.count = meta->imu_count;
  }
  if (root.has("imu_count")) {
    const std::int64_t given = root.integer("imu_count");
    if (given < 1 || given > 4096) root.failAtKey("imu_count", "imu_count must be between 1 and 4096");
    if (f.count > 0 && given != f.count) {
      root.failAtKey("imu_count", "imu_count " + std::to_string(given) + " but " +
                                      (f.csv.empty() ? io::datasetMetaFile(folder).string() : f.csv_yaml) + " has " +
                                      std::to_string(f.count) + " IMUs", "leave imu_count out: it is taken from there");
    }
    f.count = given;
  } else if (f.count < 1) {
    root.fail(nullptr, "calibration session: imu_count is missing",
              "give imu_count, or the folder's meta.yaml (imanav dataset) or imu_csv: (user CSV options) tells it");
  }
  if (root.has("imu_rate")) {
    f.rate = root.quantity("imu_rate", "Hz");
    if (!(f.rate > 0.0)) root.failAtKey("imu_rate", "imu_rate must be positive");
  } else if (meta && meta->imu_rate_hz > 0.0) {
    f.rate = meta->imu_rate_hz;
  } else {
    root.fail(nullptr, "calibration session: imu_rate is missing", "give the IMU sample rate, e.g. imu_rate: 100 Hz");
  }
  return f;
}

// Where one IMU's samples were read from, and how far the file went.
struct ImuSource {
  std::string file;
  std::size_t lines = 0;  // physical lines read
};

std::vector<std::vector<nav::ImuMeasurement>> readImu(const ConfigMap& root, const ImuFiles& f,
                                                      const std::filesystem::path& folder, double rate,
                                                      std::vector<ImuSource>& sources) {
  std::vector<std::vector<nav::ImuMeasurement>> imu(f.count);
  sources.assign(f.count, ImuSource{});
  if (f.csv.empty()) {
    io::ValidationOptions v = io::ValidationOptions::forImu();
    v.nominal_interval_s = 1.0 / rate;
    for (int k = 0; k < static_cast<int>(f.count); ++k) {
      io::DatasetImuFileReader reader(io::datasetImuFile(folder, k), k, v);
      imu[k] = io::readAll(reader);
      sources[k] = {io::datasetImuFile(folder, k).string(), reader.report().lines_read};
      checkRate(root, rate, imu[k], sources[k].file);
    }
    return imu;
  }
  for (const io::ImuCsvOptions& given : f.csv) {
    io::ImuCsvOptions o = given;
    if (o.validation.nominal_interval_s <= 0.0) o.validation.nominal_interval_s = 1.0 / rate;
    io::ImuCsvReader reader(std::move(o));
    while (const auto m = reader.next()) imu[m->imu_index].push_back(*m);
    for (const auto& c : given.imus) sources[c.imu_index] = {given.file.string(), reader.report().lines_read};
  }
  for (std::size_t k = 0; k < imu.size(); ++k) checkRate(root, rate, imu[k], sources[k].file);
  return imu;
}

// Every IMU's samples must reach the end of the last labelled segment, or
// without labels within a second of the longest: an IMU file that stops
// early is cut short (a copy that did not finish), which is said at its
// last line rather than as a segment with too few samples.
void checkCoverage(const CalibrationSession& s, const std::vector<ImuSource>& sources) {
  Timestamp longest = 0;
  for (const auto& v : s.imu) {
    if (!v.empty()) longest = std::max(longest, v.back().t);
  }
  const bool labelled = !s.segments.empty();
  const Timestamp needed = labelled ? s.segments.back().end : longest - kNanosPerSecond;
  for (std::size_t k = 0; k < s.imu.size(); ++k) {
    const auto& v = s.imu[k];
    if (!v.empty() && v.back().t >= needed) continue;
    std::ostringstream o;
    o << "IMU " << k << "'s samples "
      << (v.empty() ? std::string("are missing") : "end at " + io::describeDouble(toSeconds(v.back().t)) + " s") << ", before "
      << (labelled ? "the end of the last segment of session.yaml (" : "the other IMUs' (")
      << io::describeDouble(toSeconds(needed + (labelled ? 0 : kNanosPerSecond))) << " s)";
    throw io::DataError(sources[k].file, sources[k].lines, 0, o.str(),
                        "the file is cut short (a copy that did not finish?), or the session's segments belong to "
                        "another recording");
  }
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

CalibrationSession readSession(const std::filesystem::path& folder, const std::filesystem::path& session_file) {
  const std::string file = (session_file.empty() ? sessionFile(folder) : session_file).string();
  if (!std::filesystem::is_regular_file(file)) {
    throw io::DataError(file, 0, 0, "no session file",
                        "write session.yaml (rate, gravity or latitude, reference IMU), see docs/calibration.md");
  }
  const ConfigMap root(ConfigNode::loadFile(file), "calibration session");
  root.rejectUnknownKeys({"format", "version", "solid", "imu_count", "imu_rate", "gravity", "latitude", "height",
                          "accel_range", "gyro_range", "face_normal_std", "reference_imu", "imu_names", "segments",
                          "detection", "imu_csv", "rotation_from_reference"});
  if (root.has("format") && root.text("format") != kSessionFormatName) {
    root.failAtKey("format", std::string("format must be ") + kSessionFormatName);
  }
  if (root.has("version") && root.integer("version") != kSessionFormatVersion) {
    root.failAtKey("version", "unsupported session version " + std::to_string(root.integer("version")),
                   "this reader supports version " + std::to_string(kSessionFormatVersion));
  }
  CalibrationSession s;
  s.solid = root.text("solid", "unknown");
  const ImuFiles files = imuFiles(root, folder, std::filesystem::path(file).parent_path());
  const std::int64_t count = files.count;
  s.imu_rate_hz = files.rate;
  if (root.has("latitude")) {
    s.has_latitude = true;
    s.latitude = root.quantity("latitude", "rad");
    if (!(std::abs(s.latitude) <= std::numbers::pi / 2)) root.failAtKey("latitude", "latitude must be within +-90 deg");
  }
  s.height = root.quantity("height", "m", 0.0);
  if (!(std::abs(s.height) < 10000.0)) root.failAtKey("height", "height must be within +-10 km");
  if (root.has("gravity")) {
    s.gravity = root.quantity("gravity", "m/s^2");
    if (!(s.gravity > 9.7 && s.gravity < 9.9)) root.failAtKey("gravity", "gravity must be the local g (9.7 .. 9.9 m/s^2)");
  } else if (s.has_latitude) {
    s.gravity = nav::normalGravity(s.latitude, s.height);
    std::ostringstream why;
    why << std::setprecision(7) << "normal gravity (WGS-84 Somigliana with free-air height term) at latitude "
        << s.latitude * 180.0 / std::numbers::pi << " deg, height " << s.height << " m";
    s.gravity_source = why.str();
  } else {
    root.fail(nullptr, "calibration session: neither gravity nor latitude is given",
              "give the local g (gravity: 9.7940 m/s^2) or the latitude (and height) for normal gravity");
  }
  s.accel_range = root.quantity("accel_range", "m/s^2", 0.0);
  s.gyro_range = root.quantity("gyro_range", "rad/s", 0.0);
  if (s.accel_range < 0.0) root.failAtKey("accel_range", "accel_range must not be negative", "0 = not given");
  if (s.gyro_range < 0.0) root.failAtKey("gyro_range", "gyro_range must not be negative", "0 = not given");
  s.normal_std = root.quantity("face_normal_std", "rad", s.normal_std);
  // Its inverse square weighs the face-normal residuals: 1e-300 overflowed
  // to inf and NaN calibrations. A machined solid's faces are flat to ~1e-4 rad.
  if (!(s.normal_std >= 1e-6 && s.normal_std <= 0.5)) {
    root.failAtKey("face_normal_std", "face_normal_std must be between 1e-6 and 0.5 rad",
                   "the accuracy of the calibration solid's face normals, e.g. 1e-3 rad");
  }
  const std::int64_t reference = root.integer("reference_imu", 0);
  if (reference < 0 || reference >= count) root.failAtKey("reference_imu", "reference_imu out of range");
  s.reference_imu = static_cast<int>(reference);
  if (root.has("imu_names")) {
    const auto& names = root.sequence("imu_names");
    if (static_cast<std::int64_t>(names.size()) != count) root.failAtKey("imu_names", "imu_names needs imu_count names");
    for (const auto& n : names) s.imu_names.push_back(configText(*n));
  }
  if (root.has("segments")) {
    for (const auto& n : root.sequence("segments", true)) {
      s.segments.push_back(readSegment(n));
      if (s.segments.size() > 1 && s.segments.back().start < s.segments[s.segments.size() - 2].end) {
        failAt(*n, "segments must be in time order and must not overlap");
      }
    }
  }
  if (root.has("rotation_from_reference")) s.rotation_from_reference = readRotations(root, s, count);
  if (root.has("detection")) s.detection = readDetection(root.map("detection"));
  std::vector<ImuSource> sources;
  s.imu = readImu(root, files, folder, s.imu_rate_hz, sources);
  checkCoverage(s, sources);
  return s;
}

}  // namespace imanav::calibration
