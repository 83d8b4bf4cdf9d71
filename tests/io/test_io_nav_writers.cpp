// The navigation result writers: KF-GINS navresult.nav and RTKLIB .pos,
// written and read back with the io readers; the KF-GINS attitude convention
// against hand-computed cases; absolute GPS time split into week and
// calendar.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "imanav/io/data_error.hpp"
#include "imanav/io/gps_time.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/rtklib.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "test_files.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using namespace imanav::io;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// C_b^n (RFU body -> ENU) from the body axes right, forward, up written in ENU.
Eigen::Quaterniond fromBodyAxes(const Eigen::Vector3d& right, const Eigen::Vector3d& forward, const Eigen::Vector3d& up) {
  Eigen::Matrix3d c;
  c.col(0) = right;
  c.col(1) = forward;
  c.col(2) = up;
  REQUIRE((c.transpose() * c - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  REQUIRE(c.determinant() == Approx(1.0));
  return Eigen::Quaterniond(c);
}

// A few states of a manoeuvring vehicle with all attitude ranges covered.
std::vector<nav::NavState> sampleStates() {
  std::vector<nav::NavState> states;
  const double yaws[] = {0.3, 359.9, 90.0, 181.0, 270.5, 1e-7};
  for (int k = 0; k < 6; ++k) {
    nav::NavState s;
    s.t = Timestamp{k} * 5'000'000 + (k == 3 ? 1 : 0);  // 200 Hz, one time off the grid by 1 ns
    s.llh = Eigen::Vector3d((30.5 + 0.001 * k) * kDeg, (114.3 - 0.002 * k) * kDeg, 20.0 + 3.25 * k - (k == 5 ? 400.0 : 0.0));
    s.vel_enu = Eigen::Vector3d(12.345678 - k, -3.5 + 0.25 * k, 0.125 * k - 0.3);
    nav::EulerAngles e;
    e.yaw = yaws[k] * kDeg;
    e.pitch = (-40.0 + 17.0 * k) * kDeg;
    e.roll = (170.0 - 65.0 * k) * kDeg;
    s.q_nb = nav::quatFromEuler(e);
    states.push_back(s);
  }
  return states;
}

double horizontalErrorM(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = nav::llhDeltaToEnu(a, b - a);
  return std::hypot(d.x(), d.y());
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("GPS time: week, seconds of week and the GPST calendar", "[io][gps_time]") {
  const Timestamp t2020 = gpsTimeFromWeekSeconds(2086, Timestamp{259200} * kNanosPerSecond);
  const GpsWeekTime w = gpsWeekTime(t2020 + 123'456'789);
  CHECK(w.week == 2086);
  CHECK(w.nanos_of_week == Timestamp{259200} * kNanosPerSecond + 123'456'789);
  const GpsCalendarTime c = gpsCalendarTime(t2020 + 123'456'789);
  CHECK(c.year == 2020);
  CHECK(c.month == 1);
  CHECK(c.day == 1);
  CHECK(c.hour == 0);
  CHECK(c.minute == 0);
  CHECK(c.nanos_of_minute == 123'456'789);
  const GpsCalendarTime epoch = gpsCalendarTime(0);
  CHECK((epoch.year == 1980 && epoch.month == 1 && epoch.day == 6));
  // Every calendar time parsed back is the time it came from (leap days and year ends included).
  for (const char* date : {"1980/01/06", "1999/12/31", "2000/02/29", "2016/12/31", "2020/02/29", "2100/03/01"}) {
    for (const char* time : {"00:00:00", "23:59:59.999999999", "12:34:56.5"}) {
      INFO(date << " " << time);
      const Timestamp t = *parseCalendarGpsTime(date, time).value;
      const GpsCalendarTime back = gpsCalendarTime(t);
      CHECK(*gpsTimeFromCalendar(back.year, back.month, back.day, back.hour, back.minute, back.nanos_of_minute).value == t);
      const GpsWeekTime wt = gpsWeekTime(t);
      CHECK(gpsTimeFromWeekSeconds(wt.week, wt.nanos_of_week) == t);
      CHECK((wt.nanos_of_week >= 0 && wt.nanos_of_week < kNanosPerGpsWeek));
    }
  }
}

TEST_CASE("KF-GINS attitude: a body heading east, pitched up 10 deg, in both conventions", "[io][kfgins]") {
  const double c = std::cos(10 * kDeg), s = std::sin(10 * kDeg);
  // Nose east and 10 deg up; right wing points south; up tilts back to the west.
  const Eigen::Quaterniond q = fromBodyAxes({0, -1, 0}, {c, 0, s}, {-s, 0, c});
  const nav::EulerAngles imanav_angles = nav::eulerFromQuat(q);  // eq. (4): yaw clockwise from north
  CHECK(imanav_angles.yaw == Approx(90 * kDeg).epsilon(1e-14));
  CHECK(imanav_angles.pitch == Approx(10 * kDeg).epsilon(1e-14));
  CHECK(std::abs(imanav_angles.roll) < 1e-14);
  const KfGinsAttitude k = kfginsAttitude(q);
  CHECK(std::abs(k.roll) < 1e-14);
  CHECK(k.pitch == Approx(10 * kDeg).epsilon(1e-14));
  CHECK(k.yaw == Approx(90 * kDeg).epsilon(1e-14));
  // Its FRD forward axis is (cos 10, 0, -sin 10) in NED: north 0, east cos 10, down -sin 10.
  const Eigen::Matrix3d m = kfginsFrdToRfu();
  const Eigen::Vector3d forward_ned = m * (q * (m * Eigen::Vector3d(1, 0, 0)));
  CHECK((forward_ned - Eigen::Vector3d(0, c, -s)).norm() < 1e-15);
  CHECK(quatFromKfginsAttitude(k).angularDistance(q) < 1e-14);
}

TEST_CASE("KF-GINS attitude: right wing down 20 deg, heading west wraps to 270 deg", "[io][kfgins]") {
  const double c10 = std::cos(10 * kDeg), s10 = std::sin(10 * kDeg);
  const double c20 = std::cos(20 * kDeg), s20 = std::sin(20 * kDeg);
  // Heading east, 10 deg up, then rolled 20 deg about the nose, right wing down.
  const Eigen::Vector3d forward(c10, 0, s10);
  const Eigen::Vector3d right(s20 * s10, -c20, -s20 * c10);
  const Eigen::Vector3d up(-c20 * s10, -s20, c20 * c10);
  const KfGinsAttitude rolled = kfginsAttitude(fromBodyAxes(right, forward, up));
  CHECK(rolled.roll == Approx(20 * kDeg).epsilon(1e-13));  // FRD: positive roll lowers the right wing
  CHECK(rolled.pitch == Approx(10 * kDeg).epsilon(1e-13));
  CHECK(rolled.yaw == Approx(90 * kDeg).epsilon(1e-13));
  const nav::EulerAngles e = nav::eulerFromQuat(fromBodyAxes(right, forward, up));
  CHECK(e.roll == Approx(20 * kDeg).epsilon(1e-13));  // eq. (4) roll: right wing down positive too
  // Level, nose west: imanav yaw -90 deg, KF-GINS heading 270 deg.
  const KfGinsAttitude west = kfginsAttitude(fromBodyAxes({0, 1, 0}, {-1, 0, 0}, {0, 0, 1}));
  CHECK(west.yaw == Approx(270 * kDeg).epsilon(1e-14));
  CHECK(std::abs(west.pitch) < 1e-15);
  CHECK(std::abs(west.roll) < 1e-15);
  // In general the two conventions give the same physical angles, only the yaw range differs.
  for (const auto& state : sampleStates()) {
    const nav::EulerAngles imanav_angles = nav::eulerFromQuat(state.q_nb);
    const KfGinsAttitude kf = kfginsAttitude(state.q_nb);
    CHECK(kf.roll == Approx(imanav_angles.roll).margin(1e-12));
    CHECK(kf.pitch == Approx(imanav_angles.pitch).margin(1e-12));
    CHECK(std::abs(nav::wrapAngle(kf.yaw - imanav_angles.yaw)) < 1e-12);
    CHECK((kf.yaw >= 0.0 && kf.yaw < 2 * std::numbers::pi));
  }
  // Nose straight up (gimbal lock): the rotation survives the round trip.
  const Eigen::Quaterniond vertical = fromBodyAxes({1, 0, 0}, {0, 0, 1}, {0, -1, 0});
  const KfGinsAttitude lock = kfginsAttitude(vertical);
  CHECK(lock.pitch == Approx(90 * kDeg).epsilon(1e-12));
  CHECK(quatFromKfginsAttitude(lock).angularDistance(vertical) < 1e-7);
}

TEST_CASE("KF-GINS navresult.nav: KF-GINS' layout, and read back", "[io][kfgins]") {
  testing::TempFolder folder;
  const auto file = folder.path() / "navresult.nav";
  const Timestamp epoch = gpsTimeFromWeekSeconds(2086, Timestamp{259200} * kNanosPerSecond + 500'000'000);
  const auto states = sampleStates();
  {
    KfGinsNavWriter writer(file, {epoch});
    for (const auto& s : states) writer.write(s);
    CHECK(writer.recordsWritten() == states.size());
    writer.close();
  }
  const auto text = lines(testing::readText(file));
  REQUIRE(text.size() == states.size());
  // "%-15.9f " per column, like KF-GINS' FileSaver: week, seconds of week, lat, lon, h, v NED, roll pitch yaw.
  CHECK_THAT(text[0], StartsWith("2086.000000000  259200.500000000 30.500000000    114.300000000   20.000000000    "
                                 "-3.500000000    12.345678000    0.300000000     "));
  CHECK(text[0].size() == 11 * 16 + 1);  // the seconds of week take 16 characters
  CHECK_THAT(text[3], StartsWith("2086.000000000  259200.515000001 "));

  KfGinsNavOptions options;
  options.epoch_s = 259200.5;
  KfGinsNavReader reader(file, options);
  const auto back = readAll(reader);
  REQUIRE(back.size() == states.size());
  for (std::size_t k = 0; k < states.size(); ++k) {
    INFO("state " << k);
    CHECK(back[k].t == states[k].t);  // exact: nine decimals
    CHECK(horizontalErrorM(states[k].llh, back[k].llh) < 1e-4);
    CHECK(std::abs(back[k].llh.z() - states[k].llh.z()) < 1e-8);
    CHECK((back[k].vel_enu - states[k].vel_enu).norm() < 1e-8);
    CHECK(back[k].q_nb.angularDistance(states[k].q_nb) < 1e-6);
    CHECK(back[k].q_nb.angularDistance(states[k].q_nb) < 1e-9);
  }
  // The velocity columns are north, east, down.
  const auto first = [&] {
    std::vector<std::string_view> f;
    splitFields(text[0], Delimiter::Whitespace, f);
    return f;
  }();
  CHECK(*parseFiniteDouble(first[5]).value == Approx(states[0].vel_enu.y()));
  CHECK(*parseFiniteDouble(first[6]).value == Approx(states[0].vel_enu.x()));
  CHECK(*parseFiniteDouble(first[7]).value == Approx(-states[0].vel_enu.z()));
}

TEST_CASE("KF-GINS navresult.nav: the writer refuses what the reader could not read", "[io][kfgins]") {
  testing::TempFolder folder;
  const auto file = folder.path() / "bad.nav";
  auto states = sampleStates();
  KfGinsNavWriter writer(file);
  writer.write(states[0]);
  writer.write(states[1]);
  try {
    writer.write(states[1]);
    FAIL("no throw");
  } catch (const DataError& e) {
    CHECK(e.line() == 3);
    CHECK_THAT(e.what(), Contains("bad.nav:3: error: refusing to write time 0.005000000 s after 0.005000000 s"));
  }
  states[2].vel_enu.y() = std::nan("");
  CHECK_THROWS_WITH(writer.write(states[2]), Contains("bad.nav:3: error: refusing to write a NaN"));
  writer.write(states[3]);
  writer.close();
  // The default epoch writes week 0 and t as the seconds of week.
  const auto text = lines(testing::readText(file));
  REQUIRE(text.size() == 3);
  CHECK_THAT(text[2], StartsWith("0.000000000     0.015000001     "));
  CHECK_THROWS_WITH(KfGinsNavWriter(folder.path() / "missing" / "x.nav"), Contains("cannot create file"));
}

TEST_CASE("KF-GINS navresult.nav: bad files name the file, line and column", "[io][kfgins]") {
  testing::TempFolder folder;
  const std::string good = "0 100.0 30 114 20 1 2 3 4 5 6\n";
  auto error = [&](const std::string& text) {
    try {
      KfGinsNavReader reader(folder.write("r.nav", text));
      readAll(reader);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error(good + "0 100.1 30 114 20 1 2 3 4 5\n"), Contains("r.nav:2: error:"));
  CHECK_THAT(error(good + "0.5 100.1 30 114 20 1 2 3 4 5 6\n"), Contains("r.nav:2:1: error:"));
  CHECK_THAT(error(good + "0 100.1 95 114 20 1 2 3 4 5 6\n"), Contains("latitude outside"));
  CHECK_THAT(error(good + "0 100.1 30 114 20 1 2 3 4 95 6\n"), Contains("pitch outside"));
  CHECK_THAT(error(good + "0 100.0 30 114 20 1 2 3 4 5 6\n"), Contains("r.nav:2:"));
  CHECK(error(good) == "no error");
}

TEST_CASE("RTKLIB .pos writer: calendar time with velocity, read back by RtklibPosReader", "[io][rtklib]") {
  testing::TempFolder folder;
  const auto file = folder.path() / "navresult.pos";
  const Timestamp epoch = *parseCalendarGpsTime("2020/01/01", "00:00:00").value;
  RtklibPosWriterOptions options;
  options.epoch_gps = epoch;
  options.comments = {"a comment"};
  std::vector<RtklibSolution> solutions;
  for (int k = 0; k < 4; ++k) {
    RtklibSolution s;
    s.t = Timestamp{k} * 100'000'000 + (k == 3 ? 60'000'000'000 : 0);  // the last one a minute later
    s.llh = Eigen::Vector3d((30.444785805 + 1e-5 * k) * kDeg, 114.471866116 * kDeg, 21.0950 + k);
    s.vel_enu = Eigen::Vector3d(1.0 + k, 2.0, -0.5);
    s.pos_cov_enu << 0.0081, -0.0004, 0.0009,  //
        -0.0004, 0.01, -0.0016,                //
        0.0009, -0.0016, 0.0361;
    s.vel_cov_enu = Eigen::Vector3d(0.0016, 0.0025, 0.01).asDiagonal();
    s.quality = k == 2 ? 2 : 1;
    s.satellites = 18;
    s.age_s = 1.0;
    s.ratio = 999.9;
    solutions.push_back(s);
  }
  {
    RtklibPosWriter writer(file, options);
    for (const auto& s : solutions) writer.write(s);
    writer.close();
  }
  const auto text = lines(testing::readText(file));
  REQUIRE(text.size() == 4 + solutions.size());
  CHECK(text[0] == "% program   : imanav");
  CHECK(text[1] == "% a comment");
  CHECK(text[2] == "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)");
  CHECK(text[3] ==
        "%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  "
        "sdeu(m)  sdun(m) age(s)  ratio    vn(m/s)    ve(m/s)    vu(m/s)      sdvn     sdve     sdvu    sdvne    sdveu    sdvun");
  // RTKLIB's widths: sdn = sqrt(Q_nn), sde, sdu, then the signed roots of Q_en, Q_eu, Q_nu.
  CHECK(text[4] ==
        "2020/01/01 00:00:00.000   30.444785805  114.471866116    21.0950   1  18   0.1000   0.0900   0.1900  -0.0200   "
        "0.0300  -0.0400   1.00  999.9    2.00000    1.00000   -0.50000   0.05000  0.04000  0.10000  0.00000  0.00000  0.00000");
  CHECK_THAT(text[7], StartsWith("2020/01/01 00:01:00.300 "));

  RtklibPosOptions read_options;
  read_options.epoch_gps = epoch;
  RtklibPosReader reader(file, read_options);
  const auto back = readAll(reader);
  CHECK(reader.hasVelocity());
  CHECK(reader.timeFormat() == RtklibTimeFormat::Calendar);
  REQUIRE(back.size() == solutions.size());
  for (std::size_t k = 0; k < solutions.size(); ++k) {
    INFO("solution " << k);
    CHECK(back[k].t == solutions[k].t);
    CHECK(horizontalErrorM(solutions[k].llh, back[k].llh) < 1e-3);
    CHECK(std::abs(back[k].llh.z() - solutions[k].llh.z()) < 1e-4);
    CHECK((back[k].vel_enu - solutions[k].vel_enu).norm() < 1e-5);
    CHECK((back[k].pos_std_enu - Eigen::Vector3d(0.09, 0.1, 0.19)).norm() < 1e-12);
    CHECK((back[k].vel_std_enu - Eigen::Vector3d(0.04, 0.05, 0.1)).norm() < 1e-12);
    CHECK(back[k].valid);
  }
}

TEST_CASE("RTKLIB .pos writer: GPS week time without velocity, rounding and refusals", "[io][rtklib]") {
  testing::TempFolder folder;
  const auto file = folder.path() / "week.pos";
  RtklibPosWriterOptions options;
  options.time_format = RtklibTimeFormat::WeekSeconds;
  options.velocity = false;
  options.time_decimals = 2;
  options.epoch_gps = gpsTimeFromWeekSeconds(2086, Timestamp{604799} * kNanosPerSecond);
  RtklibPosWriter writer(file, options);
  RtklibSolution s;
  s.llh = Eigen::Vector3d(-33.5 * kDeg, -70.25 * kDeg, 500.0);
  writer.write(s);
  s.t = 999'996'000;  // rounds to the next week at two decimals
  writer.write(s);
  s.t = 1'000'001'000;  // the same time at two decimals
  try {
    writer.write(s);
    FAIL("no throw");
  } catch (const DataError& e) {
    CHECK_THAT(e.what(), Contains("week.pos:6: error: refusing to write time 1.000001000 s: at 2 decimals"));
  }
  s.t = 2'004'000'000;
  s.quality = 7;
  CHECK_THROWS_WITH(writer.write(s), Contains("quality Q 7 outside 0..6"));
  s.quality = 5;
  s.llh.x() = INFINITY;
  CHECK_THROWS_WITH(writer.write(s), Contains("NaN or infinite"));
  s.llh.x() = -33.5 * kDeg;
  writer.write(s);
  writer.close();
  const auto text = lines(testing::readText(file));
  REQUIRE(text.size() == 3 + 3);
  CHECK(text[2] ==
        "%  GPST         latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  sdeu(m)  "
        "sdun(m) age(s)  ratio");
  CHECK(text[3] == "2086 604799.00  -33.500000000  -70.250000000   500.0000   5   0   0.0000   0.0000   0.0000   0.0000   "
                   "0.0000   0.0000   0.00    0.0");
  CHECK_THAT(text[4], StartsWith("2087      0.00  "));
  CHECK_THAT(text[5], StartsWith("2087      1.00  "));

  RtklibPosOptions read_options;
  read_options.epoch_gps = options.epoch_gps;
  RtklibPosReader reader(file, read_options);
  const auto back = readAll(reader);
  CHECK(!reader.hasVelocity());
  CHECK(reader.timeFormat() == RtklibTimeFormat::WeekSeconds);
  REQUIRE(back.size() == 3);
  CHECK(back[0].t == 0);
  CHECK(back[1].t == 1'000'000'000);
  CHECK(back[2].t == 2'000'000'000);
  CHECK(back[2].llh.x() == Approx(-33.5 * kDeg).epsilon(1e-12));
  CHECK(back[2].llh.y() == Approx(-70.25 * kDeg).epsilon(1e-12));
  CHECK(!back[2].has_velocity);

  CHECK_THROWS_WITH(RtklibPosWriter(folder.path() / "x.pos", [] {
                      RtklibPosWriterOptions o;
                      o.time_decimals = 10;
                      return o;
                    }()),
                    Contains("time_decimals 10 outside 0..9"));
}

TEST_CASE("KF-GINS IMU and GNSS writers: read back by the KF-GINS readers, bad records refused", "[io][kfgins]") {
  testing::TempFolder folder;
  const double sow = 356400.25;
  std::vector<nav::ImuMeasurement> samples;
  for (int k = 1; k <= 4; ++k) {
    nav::ImuMeasurement m;
    m.t = fromSeconds(0.005 * k);
    m.gyro = Eigen::Vector3d(0.01 * k, -0.02, 0.3);  // RFU rad/s
    m.accel = Eigen::Vector3d(0.1, 0.2 * k, 9.8);     // RFU m/s^2
    samples.push_back(m);
  }
  {
    KfGinsImuWriter writer(folder.path() / "imu.txt", KfGinsImuWriterOptions{sow});
    for (const auto& m : samples) writer.write(m, fromSeconds(0.005));
    CHECK(writer.recordsWritten() == 4);
    try {
      writer.write(samples[1], fromSeconds(0.005));
      FAIL("no throw");
    } catch (const DataError& e) {
      CHECK_THAT(e.what(), Contains("imu.txt:5: error: refusing to write time 0.010000000 s after 0.020000000 s"));
    }
    nav::ImuMeasurement bad = samples[3];
    bad.t += fromSeconds(0.005);
    bad.accel.x() = std::nan("");
    CHECK_THROWS_WITH(writer.write(bad, fromSeconds(0.005)), Contains("imu.txt:5: error: refusing to write a NaN"));
    writer.close();
  }
  // The first line: seconds of week exact, increments in FRD (forward, right, down).
  const std::string text = imanav::test::readFile(folder.path() / "imu.txt");
  CHECK(text.rfind("356400.255000000 ", 0) == 0);
  KfGinsImuOptions options;
  options.rate_hz = 200.0;
  options.epoch_s = sow;
  KfGinsImuReader reader(folder.path() / "imu.txt", options);
  for (const auto& m : samples) {
    const auto read = reader.next();
    REQUIRE(read);
    CHECK(read->t == m.t);
    CHECK((read->gyro - m.gyro).norm() < 1e-14);
    CHECK((read->accel - m.accel).norm() < 1e-13);
  }
  CHECK_FALSE(reader.next());

  for (const bool with_velocity : {false, true}) {
    const auto file = folder.path() / (with_velocity ? "gnss13.txt" : "gnss7.txt");
    nav::GnssMeasurement fix;
    fix.t = fromSeconds(0.2537);
    fix.llh = Eigen::Vector3d(30.5 * kDeg, 114.3 * kDeg, 25.125);
    fix.vel_enu = Eigen::Vector3d(1.5, -2.5, 0.25);
    fix.pos_std_enu = Eigen::Vector3d(0.02, 0.03, 0.05);
    fix.vel_std_enu = Eigen::Vector3d(0.1, 0.2, 0.3);
    {
      KfGinsGnssWriter writer(file, KfGinsGnssWriterOptions{sow, with_velocity});
      writer.write(fix);
      writer.close();
    }
    std::istringstream first(imanav::test::readFile(file));
    std::vector<std::string> columns;
    for (std::string c; first >> c;) columns.push_back(c);
    CHECK(columns.size() == (with_velocity ? 13u : 7u));
    CHECK(columns[4] == (with_velocity ? "-2.5" : "0.03"));  // north first
    KfGinsGnssReader reader(file, KfGinsGnssOptions{sow});
    const auto read = reader.next();
    REQUIRE(read);
    CHECK(read->t == fix.t);
    CHECK((read->llh - fix.llh).norm() < 1e-15);
    CHECK((read->pos_std_enu - fix.pos_std_enu).norm() < 1e-15);
    CHECK(read->has_velocity == with_velocity);
    if (with_velocity) CHECK((read->vel_enu - fix.vel_enu).norm() < 1e-15);
  }
  nav::GnssMeasurement no_velocity;
  no_velocity.has_velocity = false;
  KfGinsGnssWriter writer(folder.path() / "gnss_bad.txt", KfGinsGnssWriterOptions{sow, true});
  CHECK_THROWS_WITH(writer.write(no_velocity), Contains("gnss_bad.txt:1: error: the fix at t = 0.000000000 s has no velocity"));
}
