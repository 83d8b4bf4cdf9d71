#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "imanav/io/data_error.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/io/text_table.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using namespace imanav::nav;
using namespace imanav::io;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool sameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return sameBits(a.x(), b.x()) && sameBits(a.y(), b.y()) && sameBits(a.z(), b.z());
}

Dataset randomDataset(int imu_count, int imu_samples, unsigned seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0.0, 3.0);
  auto vector = [&] { return Eigen::Vector3d(normal(random), normal(random), normal(random)); };
  Dataset d;
  d.meta.imu_count = imu_count;
  d.meta.imu_rate_hz = 100.0;
  d.meta.gnss_rate_hz = 1.0;
  d.meta.description = "random \"test\" dataset: 0.1 s steps";
  for (int k = 0; k < imu_count; ++k) {
    ImuMount mount;
    mount.position_b = vector() * 0.1;
    mount.q_bs = Eigen::Quaterniond(Eigen::AngleAxisd(normal(random), vector().normalized()));
    d.meta.imu_mounts.push_back(mount);
    std::vector<ImuMeasurement> stream;
    for (int i = 0; i < imu_samples; ++i) {
      ImuMeasurement m;
      m.t = Timestamp{10'000'000} * i + 3 + k;  // odd nanoseconds on purpose
      m.imu_index = k;
      m.gyro = vector() * 1e-3;
      m.accel = vector() + Eigen::Vector3d(0, 0, 9.81);
      stream.push_back(m);
    }
    d.imu.push_back(stream);
  }
  for (int i = 0; i < imu_samples / 100 + 1; ++i) {
    GnssMeasurement g;
    g.t = kNanosPerSecond * i;
    g.llh = Eigen::Vector3d(0.53 + normal(random) * 1e-7, 1.99 + normal(random) * 1e-7, 20.0 + normal(random));
    g.vel_enu = vector();
    g.pos_std_enu = vector().cwiseAbs();
    g.vel_std_enu = vector().cwiseAbs();
    g.valid = i % 3 != 0;
    g.has_velocity = i % 2 == 0;
    d.gnss.push_back(g);
  }
  for (int i = 0; i < imu_samples; ++i) {
    TruthSample s;
    s.nav.t = Timestamp{10'000'000} * i;
    s.nav.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(normal(random), vector().normalized()));
    s.nav.vel_enu = vector();
    s.nav.llh = Eigen::Vector3d(-0.7 + normal(random) * 1e-6, 2.5, 100.0 + normal(random));
    s.f_b = vector();
    s.w_ib_b = vector() * 1e-2;
    d.truth.push_back(s);
  }
  return d;
}

void writeMinimalMeta(const testing::TempFolder& folder, int imu_count = 1) {
  DatasetMeta meta;
  meta.imu_count = imu_count;
  writeDatasetMeta(datasetMetaFile(folder.path()), meta);
}

const std::string kImuHeader = std::string(kDatasetImuHeader) + "\n";

DataError imuReadError(const testing::TempFolder& folder, const std::string& body,
                       ValidationOptions validation = ValidationOptions::forImu()) {
  const auto file = folder.write("imu_0.csv", kImuHeader + body);
  try {
    DatasetImuFileReader reader(file, 0, validation);
    readAll(reader);
  } catch (const DataError& e) {
    return e;
  }
  FAIL("expected a DataError for:\n" << body);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("dataset written then read back is bit-identical", "[io]") {
  testing::TempFolder folder;
  const Dataset original = randomDataset(3, 250, 1);
  writeDataset(folder.path(), original);
  const Dataset copy = readDataset(folder.path());

  CHECK(copy.meta.imu_count == 3);
  CHECK(copy.meta.description == original.meta.description);
  CHECK(sameBits(copy.meta.imu_rate_hz, 100.0));
  REQUIRE(copy.meta.imu_mounts.size() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(sameBits(copy.meta.imu_mounts[k].position_b, original.meta.imu_mounts[k].position_b));
    CHECK(sameBits(copy.meta.imu_mounts[k].q_bs.coeffs().head<3>(), original.meta.imu_mounts[k].q_bs.coeffs().head<3>()));
    CHECK(sameBits(copy.meta.imu_mounts[k].q_bs.w(), original.meta.imu_mounts[k].q_bs.w()));
  }
  REQUIRE(copy.imu.size() == 3);
  for (int k = 0; k < 3; ++k) {
    REQUIRE(copy.imu[k].size() == original.imu[k].size());
    for (std::size_t i = 0; i < copy.imu[k].size(); ++i) {
      REQUIRE(copy.imu[k][i].t == original.imu[k][i].t);
      REQUIRE(copy.imu[k][i].imu_index == k);
      REQUIRE(sameBits(copy.imu[k][i].gyro, original.imu[k][i].gyro));
      REQUIRE(sameBits(copy.imu[k][i].accel, original.imu[k][i].accel));
    }
  }
  REQUIRE(copy.gnss.size() == original.gnss.size());
  for (std::size_t i = 0; i < copy.gnss.size(); ++i) {
    const auto& a = copy.gnss[i];
    const auto& b = original.gnss[i];
    REQUIRE(a.t == b.t);
    REQUIRE((sameBits(a.llh, b.llh) && sameBits(a.vel_enu, b.vel_enu)));
    REQUIRE((sameBits(a.pos_std_enu, b.pos_std_enu) && sameBits(a.vel_std_enu, b.vel_std_enu)));
    REQUIRE((a.valid == b.valid && a.has_velocity == b.has_velocity));
  }
  REQUIRE(copy.truth.size() == original.truth.size());
  for (std::size_t i = 0; i < copy.truth.size(); ++i) {
    const auto& a = copy.truth[i];
    const auto& b = original.truth[i];
    REQUIRE(a.nav.t == b.nav.t);
    REQUIRE(sameBits(a.nav.q_nb.w(), b.nav.q_nb.w()));
    REQUIRE(sameBits(a.nav.q_nb.vec(), b.nav.q_nb.vec()));
    REQUIRE((sameBits(a.nav.vel_enu, b.nav.vel_enu) && sameBits(a.nav.llh, b.nav.llh)));
    REQUIRE((sameBits(a.f_b, b.f_b) && sameBits(a.w_ib_b, b.w_ib_b)));
  }

  testing::TempFolder again;
  writeDataset(again.path(), copy);
  for (const auto* name : {"imu_0.csv", "imu_2.csv", "gnss.csv", "truth.csv", "meta.yaml"}) {
    CHECK(testing::readText(again.path() / name) == testing::readText(folder.path() / name));
  }
}

TEST_CASE("dataset files start with the documented header lines", "[io]") {
  testing::TempFolder folder;
  writeDataset(folder.path(), randomDataset(1, 3, 2));
  const std::string imu = testing::readText(folder.path() / "imu_0.csv");
  CHECK(imu.rfind(std::string(kDatasetImuHeader) + "\n0.000000003,", 0) == 0);
  CHECK(testing::readText(folder.path() / "gnss.csv").rfind(std::string(kDatasetGnssHeader) + "\n0.000000000,", 0) == 0);
  CHECK(testing::readText(folder.path() / "truth.csv").rfind(kDatasetTruthHeader, 0) == 0);
}

TEST_CASE("dataset IMU stream merges all IMU files by time then index", "[io]") {
  testing::TempFolder folder;
  const Dataset original = randomDataset(4, 30, 3);
  writeDataset(folder.path(), original);
  const DatasetMeta meta = readDatasetMeta(datasetMetaFile(folder.path()));
  ImuStreamMerger stream = openDatasetImuStream(folder.path(), meta);
  REQUIRE(stream.next());
  for (std::size_t k = 0; k < stream.sourceCount(); ++k) {
    CHECK(stream.source(k).report().lines_read <= 3);  // streaming: nothing is read ahead
  }
  auto merged = readAll(stream);
  merged.insert(merged.begin(), original.imu[0][0]);
  REQUIRE(merged.size() == 4 * 30);
  for (std::size_t i = 1; i < merged.size(); ++i) {
    const bool ordered = merged[i - 1].t < merged[i].t ||
                         (merged[i - 1].t == merged[i].t && merged[i - 1].imu_index < merged[i].imu_index);
    REQUIRE(ordered);
  }
  CHECK(merged[5].t == original.imu[1][1].t);
  CHECK(merged[5].imu_index == 1);
  CHECK(stream.source(2).report().records == 30);
}

TEST_CASE("dataset reader accepts header-only gnss and truth files", "[io]") {
  testing::TempFolder folder;
  Dataset d = randomDataset(1, 5, 4);
  d.gnss.clear();
  d.truth.clear();
  writeDataset(folder.path(), d);
  const Dataset copy = readDataset(folder.path());
  CHECK(copy.gnss.empty());
  CHECK(copy.truth.empty());
  CHECK(copy.imu[0].size() == 5);
}

TEST_CASE("dataset IMU reader errors name file, line and column", "[io]") {
  testing::TempFolder folder;

  SECTION("non-numeric value") {
    const DataError e = imuReadError(folder, "0.0,0,0,0,0,0,9.8\n0.01,0,0,abc,0,0,9.8\n");
    CHECK(e.line() == 3);
    CHECK(e.column() == 10);
    CHECK_THAT(e.what(), Catch::Contains("imu_0.csv:3:10: error: field 4 (gyro_z_rad_s): 'abc' is not a number"));
  }
  SECTION("NaN and infinity") {
    CHECK_THAT(imuReadError(folder, "0.0,nan,0,0,0,0,9.8\n").what(), Catch::Contains(":2:5: error: field 2 (gyro_x_rad_s): NaN"));
    CHECK_THAT(imuReadError(folder, "0.0,0,0,0,0,0,inf\n").what(), Catch::Contains("infinite"));
  }
  SECTION("time going backwards") {
    const DataError e = imuReadError(folder, "0.02,0,0,0,0,0,9.8\n0.01,0,0,0,0,0,9.8\n");
    CHECK(e.line() == 3);
    CHECK_THAT(e.message(), Catch::Contains("time goes backwards: 0.010000000 s after 0.020000000 s"));
  }
  SECTION("duplicate timestamp") {
    const DataError e = imuReadError(folder, "0.01,0,0,0,0,0,9.8\n0.01,0,0,0,0,0,9.8\n");
    CHECK(e.line() == 3);
    CHECK_THAT(e.message(), Catch::Contains("duplicate timestamp"));
  }
  SECTION("gap longer than the limit") {
    const DataError e = imuReadError(folder, "0.00,0,0,0,0,0,9.8\n0.01,0,0,0,0,0,9.8\n0.02,0,0,0,0,0,9.8\n0.50,0,0,0,0,0,9.8\n");
    CHECK(e.line() == 5);
    CHECK_THAT(e.message(), Catch::Contains("time gap of 0.480000000 s"));
    CHECK_THAT(e.hint(), Catch::Contains("on_gap"));
  }
  SECTION("wrong column count") {
    const DataError e = imuReadError(folder, "0.00,0,0,0,0,0,9.8,1\n");
    CHECK(e.line() == 2);
    CHECK(e.column() == 0);
    CHECK_THAT(e.message(), Catch::Contains("expected 7 fields, found 8"));
  }
  SECTION("truncated last line") {
    const DataError e = imuReadError(folder, "0.00,0,0,0,0,0,9.8\n0.01,0,0,0,0");
    CHECK(e.line() == 3);
    CHECK_THAT(e.hint(), Catch::Contains("truncated"));
  }
  SECTION("header only") {
    const DataError e = imuReadError(folder, "");
    CHECK(e.line() == 0);
    CHECK_THAT(e.what(), Catch::Contains("no data records"));
  }
}

TEST_CASE("dataset readers reject empty files, missing files and foreign headers", "[io]") {
  testing::TempFolder folder;
  CHECK_THROWS_WITH(DatasetImuFileReader(folder.write("imu_0.csv", ""), 0), Catch::Contains("file is empty"));
  CHECK_THROWS_WITH(DatasetImuFileReader(folder.path() / "imu_9.csv", 9), Catch::Contains("imu_9.csv: error: file not found"));
  try {
    DatasetImuFileReader reader(folder.write("imu_0.csv", "# produced by hand\nt,gx,gy,gz,ax,ay,az\n"), 0);
    FAIL("expected DataError");
  } catch (const DataError& e) {
    CHECK(e.line() == 2);
    CHECK_THAT(e.message(), Catch::Contains("header does not match"));
    CHECK_THAT(e.hint(), Catch::Contains(kDatasetImuHeader));
  }
  writeMinimalMeta(folder, 2);
  CHECK_THROWS_WITH(readDataset(folder.path()), Catch::Contains("imu_0.csv"));
}

TEST_CASE("Policy::Warn skips bad records and counts gaps in the ReadReport", "[io]") {
  testing::TempFolder folder;
  const auto file = folder.write("imu_0.csv", kImuHeader +
                                                  "0.00,0,0,0,0,0,9.8\n"
                                                  "0.01,0,0,0,0,0,9.8\n"
                                                  "0.01,0,0,0,0,0,9.8\n"
                                                  "0.02,0,x,0,0,0,9.8\n"
                                                  "0.02,0,0,0,0,0,9.8\n"
                                                  "0.90,0,0,0,0,0,9.8\n"
                                                  "0.91,0,0,0\n"
                                                  "0.92,0,0,0,0,0,9.8\n");
  ValidationOptions lenient;
  lenient.on_bad_record = Policy::Warn;
  lenient.on_gap = Policy::Warn;
  DatasetImuFileReader reader(file, 0, lenient);
  const auto records = readAll(reader);
  const ReadReport& report = reader.report();
  CHECK(records.size() == 5);
  CHECK(report.records == 5);
  CHECK(report.skipped == 3);
  CHECK(report.gaps == 1);
  CHECK(report.lines_read == 9);
  CHECK(report.first_t == 0);
  CHECK(report.last_t == 920'000'000);
  CHECK(report.warning_count == 4);
  REQUIRE(report.warnings.size() == 4);
  CHECK_THAT(report.warnings[0], Catch::Contains("imu_0.csv:4:1: error: field 1 (t_s): duplicate timestamp"));
  CHECK_THAT(report.warnings[1], Catch::Contains(":5:8:"));
  CHECK_THAT(report.warnings[2], Catch::Contains("time gap"));
}

TEST_CASE("Policy::Warn with every record bad still fails loudly", "[io]") {
  testing::TempFolder folder;
  ValidationOptions lenient;
  lenient.on_bad_record = Policy::Warn;
  DatasetImuFileReader reader(folder.write("imu_0.csv", kImuHeader + "a,b,c,d,e,f,g\n"), 0, lenient);
  CHECK_THROWS_WITH(reader.next(), Catch::Contains("no usable records: all 1 records were skipped"));
}

TEST_CASE("dataset GNSS reader checks flags and standard deviations", "[io]") {
  testing::TempFolder folder;
  const std::string header = std::string(kDatasetGnssHeader) + "\n";
  DatasetGnssFileReader flags(folder.write("gnss.csv", header + "0,0.5,2,10,0,0,0,1,1,1,1,1,1,2,0\n"));
  CHECK_THROWS_WITH(flags.next(), Catch::Contains("field 14 (valid): '2' is not a flag"));
  DatasetGnssFileReader sigma(folder.write("gnss.csv", header + "0,0.5,2,10,0,0,0,1,-1,1,1,1,1,1,0\n"));
  CHECK_THROWS_WITH(sigma.next(), Catch::Contains("field 9 (pos_std_n_m): standard deviation must not be negative"));
  DatasetGnssFileReader latitude(folder.write("gnss.csv", header + "0,30.5,2,10,0,0,0,1,1,1,1,1,1,1,0\n"));
  CHECK_THROWS_WITH(latitude.next(), Catch::Contains("latitude outside"));
}

TEST_CASE("dataset writer refuses NaN values, non-increasing times and foreign IMU indices", "[io]") {
  testing::TempFolder folder;
  DatasetMeta meta;
  meta.imu_count = 2;
  DatasetWriter writer(folder.path() / "out", meta);
  ImuMeasurement m;
  m.t = 10;
  writer.write(m);
  CHECK_THROWS_WITH(writer.write(m), Catch::Contains("imu_0.csv:3: error: refusing to write time"));
  m.t = 20;
  m.accel.y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(writer.write(m), Catch::Contains("NaN or infinite value in column accel_y_m_s2"));
  m.imu_index = 2;
  m.accel.y() = 0.0;
  CHECK_THROWS_WITH(writer.write(m), Catch::Contains("imu_index 2 is outside"));
  TruthSample s;
  s.nav.q_nb.coeffs() << 0.0, 0.0, 0.0, 2.0;
  CHECK_THROWS_WITH(writer.write(s), Catch::Contains("q_nb with norm 2"));
  writer.close();
}

TEST_CASE("dataset meta.yaml errors point at the YAML line and column", "[io]") {
  testing::TempFolder folder;
  const auto meta = folder.write("meta.yaml", "format: imanav-dataset\nversion: 1\nimu_count: 2\nimu_rate: 100\n");
  try {
    readDatasetMeta(meta);
    FAIL("expected ConfigError");
  } catch (const ConfigError& e) {
    CHECK(e.file() == meta.string());
    CHECK(e.line() == 4);
    CHECK(e.column() == 1);
    CHECK_THAT(e.message(), Catch::Contains("unknown key 'imu_rate'"));
  }
  folder.write("meta.yaml", "format: imanav-dataset\nversion: 1\nimu_count: two\n");
  CHECK_THROWS_WITH(readDatasetMeta(meta), Catch::Contains("meta.yaml:3:12: error: 'two' is not an integer"));
  folder.write("meta.yaml", "format: imanav-dataset\nversion: 2\nimu_count: 1\n");
  CHECK_THROWS_WITH(readDatasetMeta(meta), Catch::Contains("unsupported dataset version 2"));
  folder.write("meta.yaml", "format: [imanav\n");
  CHECK_THROWS_AS(readDatasetMeta(meta), ConfigError);
  CHECK_THROWS_WITH(readDatasetMeta(folder.path() / "none.yaml"), Catch::Contains("file not found"));
}

TEST_CASE("dataset meta.yaml: implausible rates and mount offsets are refused at their key", "[io][bounds]") {
  testing::TempFolder folder;
  const std::string head = "format: imanav-dataset\nversion: 1\nimu_count: 1\n";
  const auto meta = folder.write("meta.yaml", head + "imu_rate_hz: 1e308\n");
  CHECK_THROWS_WITH(readDatasetMeta(meta), Catch::Contains("meta.yaml:4:") && Catch::Contains("not a plausible rate"));
  folder.write("meta.yaml", head + "imu_rate_hz: 0.5\n");
  CHECK_THROWS_WITH(readDatasetMeta(meta), Catch::Contains("imu_rate_hz 0.5 Hz"));
  folder.write("meta.yaml", head + "gnss_rate_hz: 1e-300\n");
  CHECK_THROWS_WITH(readDatasetMeta(meta), Catch::Contains("gnss_rate_hz"));
  folder.write("meta.yaml", head + "imu_mounts:\n  - {position_b_m: [100000, 0, 0], q_bs_wxyz: [1, 0, 0, 0]}\n");
  CHECK_THROWS_WITH(readDatasetMeta(meta), Catch::Contains("position_b_m 1e+05 m") && Catch::Contains("millimetres"));
  folder.write("meta.yaml", head + "imu_rate_hz: 0\ngnss_rate_hz: 10\n");  // 0: unknown
  CHECK(readDatasetMeta(meta).gnss_rate_hz == 10.0);
}
