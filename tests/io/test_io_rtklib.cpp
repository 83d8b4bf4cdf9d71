#include <catch2/catch.hpp>

#include <numbers>

#include "imanav/io/data_error.hpp"
#include "imanav/io/rtklib.hpp"
#include "imanav/io/text_table.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using namespace imanav::nav;
using namespace imanav::io;
using Catch::Matchers::Contains;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const std::filesystem::path kReplay = std::filesystem::path(IMANAV_SOURCE_DIR) / "tests/data/replay";

const std::string kColumns =
    "%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  "
    "sdeu(m)  sdun(m) age(s)  ratio\n";

std::string record(const std::string& time, const std::string& lat = "30.444785805", const std::string& q = "1") {
  return time + "   " + lat + "  114.471866116    21.0950   " + q +
         "  18   0.0100   0.0090   0.0190  -0.0012   0.0020  -0.0030   1.00  999.9\n";
}

std::string firstError(const testing::TempFolder& folder, const std::string& text, RtklibPosOptions options = {}) {
  try {
    readRtklibPos(folder.write("sol.pos", text), options);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("GPS time from calendar dates and weeks", "[io]") {
  CHECK(*parseCalendarGpsTime("1980/01/06", "00:00:00").value == 0);
  CHECK(*parseCalendarGpsTime("2020/01/01", "00:00:00.000").value ==
        gpsTimeFromWeekSeconds(2086, Timestamp{259200} * kNanosPerSecond));
  CHECK(*parseCalendarGpsTime("2020-02-29", "23:59:59.999999999").value ==
        *parseCalendarGpsTime("2020/03/01", "00:00:00").value - 1);
  CHECK_THAT(parseCalendarGpsTime("2021/02/29", "00:00:00").problem, Contains("day 29 does not exist"));
  CHECK_THAT(parseCalendarGpsTime("2020/13/01", "00:00:00").problem, Contains("month 13"));
  CHECK_THAT(parseCalendarGpsTime("2020/01/01", "24:00:00").problem, Contains("time of day out of range"));
  CHECK_THAT(parseCalendarGpsTime("2020/01/01", "00:00:60").problem, Contains("seconds outside"));
  CHECK_THAT(parseCalendarGpsTime("1979/12/31", "00:00:00").problem, Contains("outside 1980"));
  CHECK_THAT(parseCalendarGpsTime("20200101", "00:00:00").problem, Contains("not a date"));
}

TEST_CASE("RTKLIB .pos with calendar time and velocity columns", "[io]") {
  RtklibPosReader reader(kReplay / "rtklib_llh_calendar_vel.pos");
  CHECK(reader.hasVelocity());
  const auto fixes = readAll(reader);
  REQUIRE(fixes.size() == 28);
  CHECK(reader.timeFormat() == RtklibTimeFormat::Calendar);
  CHECK(reader.epochGps() == gpsTimeFromWeekSeconds(2086, Timestamp{259200} * kNanosPerSecond));
  CHECK(fixes[0].t == 0);
  CHECK(fixes[12].t == 14 * kNanosPerSecond);  // seconds 12 and 13 are missing
  CHECK(fixes.back().t == 29 * kNanosPerSecond);
  CHECK(fixes[0].llh.x() == Approx(30.444785805 * kDeg).epsilon(1e-15));
  CHECK(fixes[0].llh.y() == Approx(114.471866116 * kDeg).epsilon(1e-15));
  CHECK(fixes[0].llh.z() == 21.095);
  CHECK(fixes[0].pos_std_enu == Eigen::Vector3d(0.009, 0.010, 0.019));
  CHECK(fixes[0].has_velocity);
  CHECK(fixes[0].vel_enu == Eigen::Vector3d(1.0, 2.0, 0.0));
  CHECK(fixes[0].vel_std_enu == Eigen::Vector3d(0.004, 0.005, 0.010));
  CHECK(fixes.back().vel_std_enu.x() == Approx(0.02));
  for (const auto& fix : fixes) CHECK(fix.valid);
  CHECK(reader.report().gaps == 0);
  CHECK(reader.report().records == 28);
}

TEST_CASE("RTKLIB .pos with GPS week time gives the same fixes", "[io]") {
  const auto by_date = readRtklibPos(kReplay / "rtklib_llh_calendar_vel.pos");
  RtklibPosReader reader(kReplay / "rtklib_llh_week.pos");
  CHECK_FALSE(reader.hasVelocity());
  const auto by_week = readAll(reader);
  CHECK(reader.timeFormat() == RtklibTimeFormat::WeekSeconds);
  REQUIRE(by_week.size() == by_date.size());
  for (std::size_t i = 0; i < by_week.size(); ++i) {
    CHECK(by_week[i].t == by_date[i].t);
    CHECK(by_week[i].llh == by_date[i].llh);
    CHECK_FALSE(by_week[i].has_velocity);
    CHECK(by_week[i].vel_enu == Eigen::Vector3d::Zero());
  }
}

TEST_CASE("RTKLIB quality flags, epoch and gap options", "[io]") {
  RtklibPosOptions options;
  options.valid_quality = {1, 2};
  options.epoch_gps = gpsTimeFromWeekSeconds(2086, Timestamp{259190} * kNanosPerSecond);
  options.validation.max_gap_factor = 2.0;
  ReadReport report;
  const auto fixes = readRtklibPos(kReplay / "rtklib_llh_week.pos", options, &report);
  REQUIRE(fixes.size() == 28);
  CHECK(fixes[0].t == 10 * kNanosPerSecond);
  CHECK(fixes[17].valid);        // second 19, Q = 1
  CHECK(fixes[23].valid);        // second 25, Q = 2
  CHECK_FALSE(fixes[24].valid);  // second 26, Q = 5
  CHECK(report.gaps == 1);
  CHECK_THAT(report.warnings.at(0), Contains("rtklib_llh_week.pos:33:1:"));

  options.validation.on_gap = Policy::Error;
  try {
    readRtklibPos(kReplay / "rtklib_llh_week.pos", options);
    FAIL("expected DataError");
  } catch (const DataError& e) {
    CHECK(e.line() == 33);
    CHECK_THAT(e.message(), Contains("time gap of 3.000000000 s"));
  }
}

TEST_CASE("RTKLIB variants that are not supported are rejected with a reason", "[io]") {
  testing::TempFolder folder;
  CHECK_THAT(firstError(folder, "% program : RTKPOST\n" +
                                    std::string("%  GPST                      x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns\n") +
                                    "2020/01/01 00:00:00.000  -2267749.4  5009154.3  3221294.6  1  9\n"),
             Contains("sol.pos:2: error: ECEF x/y/z solutions are not supported"));
  CHECK_THAT(firstError(folder, "%  GPST   latitude(d'\") longitude(d'\") height(m) Q ns sdn(m) sde(m) sdu(m)\n"),
             Contains("deg-min-sec"));
  CHECK_THAT(firstError(folder, "%  GPST  e-baseline(m) n-baseline(m) u-baseline(m) Q ns\n"), Contains("ENU baseline"));
  CHECK_THAT(firstError(folder, "%  UTC   latitude(deg) longitude(deg) height(m) Q ns sdn(m) sde(m) sdu(m)\n"),
             Contains("sol.pos:1: error: time system UTC is not supported"));
  CHECK_THAT(firstError(folder, "% no column line\n" + record("2020/01/01 00:00:00.000")),
             Contains("sol.pos:2: error: no RTKLIB column header line"));
  CHECK_THAT(firstError(folder, "%  GPST  latitude(deg) longitude(deg) height(m) Q ns sde(m) sdu(m)\n"),
             Contains("column header has no 'sdn(m)' column"));
  CHECK_THAT(firstError(folder, ""), Contains("sol.pos: error: file is empty"));
  CHECK_THAT(firstError(folder, kColumns), Contains("no data records"));
  CHECK_THROWS_WITH(RtklibPosReader(folder.path() / "missing.pos"), Contains("missing.pos: error: file not found"));
}

TEST_CASE("RTKLIB bad records name file, line and column", "[io]") {
  testing::TempFolder folder;
  const std::string first = record("2020/01/01 00:00:00.000");
  CHECK_THAT(firstError(folder, kColumns + first + record("2020/01/01 00:00:01.000", "nan")),
             Contains("sol.pos:3:27: error: field 3: NaN value 'nan' is not allowed"));
  CHECK_THAT(firstError(folder, kColumns + first + record("2020/01/01 00:00:01.000", "91.0")),
             Contains("latitude outside [-90, 90] deg"));
  CHECK_THAT(firstError(folder, kColumns + first + record("2020/13/01 00:00:01.000")),
             Contains("sol.pos:3:1: error: field 1: month 13 outside 1..12"));
  CHECK_THAT(firstError(folder, kColumns + first + record("2020/01/01 00:00:01.000", "30.4", "F")),
             Contains("'F' is not an integer"));
  CHECK_THAT(firstError(folder, kColumns + first + record("2020/01/01 00:00:00.000")), Contains("duplicate timestamp"));
  CHECK_THAT(firstError(folder, kColumns + first + "2020/01/01 00:00:01.000   30.4  114.4\n"),
             Contains("sol.pos:3: error: expected 15 fields, found 4"));
  CHECK_THAT(firstError(folder, kColumns + record("2086 604800.000")), Contains("seconds of week outside [0, 604800)"));
  CHECK_THAT(firstError(folder, kColumns + record("2086 259200.000") + record("2020/01/01 00:00:01.000")),
             Contains("sol.pos:3:1: error: field 1: '2020/01/01' is not an integer"));

  RtklibPosOptions lenient;
  lenient.validation.on_bad_record = Policy::Warn;
  ReadReport report;
  const auto fixes = readRtklibPos(
      folder.write("sol.pos", kColumns + first + record("2020/01/01 00:00:01.000", "x") + record("2020/01/01 00:00:02.000")),
      lenient, &report);
  CHECK(fixes.size() == 2);
  CHECK(report.skipped == 1);
  CHECK(fixes[1].t == 2 * kNanosPerSecond);
}
