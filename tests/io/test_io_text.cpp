#include <catch2/catch.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "imanav/io/data_error.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/text_table.hpp"
#include "test_io_support.hpp"

using namespace imanav;
using namespace imanav::io;

namespace {

bool sameBits(double a, double b) {
  std::uint64_t x = 0;
  std::uint64_t y = 0;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

}  // namespace

TEST_CASE("formatDouble round-trips every double bit for bit", "[io]") {
  std::mt19937_64 random(42);
  std::vector<double> values{0.1, -0.0, 1e-310, std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(), 9.80665, 1.0 / 3.0};
  for (int i = 0; i < 20000; ++i) {
    double value = 0.0;
    const std::uint64_t bits = random();
    std::memcpy(&value, &bits, sizeof value);
    if (std::isfinite(value)) values.push_back(value);
  }
  for (const double value : values) {
    const auto parsed = parseFiniteDouble(formatDouble(value));
    REQUIRE(parsed.value);
    REQUIRE(sameBits(*parsed.value, value));
  }
  CHECK(formatDouble(0.1) == "0.1");
  CHECK_THROWS_AS(formatDouble(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  // In a message a non-finite value is named, not refused (the mutation
  // probe's "cannot write a NaN or infinite value" in place of a located error).
  CHECK(describeDouble(0.1) == "0.1");
  CHECK(describeDouble(std::numeric_limits<double>::quiet_NaN()) == "nan");
  CHECK(describeDouble(-std::numeric_limits<double>::infinity()) == "-inf");
  CHECK(describeDouble(std::numeric_limits<double>::infinity()) == "inf");
}

TEST_CASE("appendFixed writes printf's fixed digits (std::to_chars fixed) for every magnitude", "[io]") {
  auto reference = [](double v, int d) {
    std::array<char, 400> b{};
    return std::string(b.data(), std::to_chars(b.data(), b.data() + b.size(), v, std::chars_format::fixed, d).ptr);
  };
  auto fixed = [](double v, int d) {
    std::string out = "x";  // appends
    appendFixed(out, v, d);
    return out.substr(1);
  };
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-40, 40), decimals(0, 9);
  std::vector<double> values{0.0, -0.0, 1e-310, -1e-310, 0.5, 1.5, 2.5, -2.5, 8589934591.75, 8589934592.0,
                             -8589934593.5, 1e300, 30.5, 114.3, 456300.01, std::numeric_limits<double>::min()};
  for (int k = 0; k < 200000; ++k) values.push_back(std::ldexp(unit(random), exponent(random)));
  // Exact ties at 9 and fewer decimals: k / 2^j with j <= 10 (half to even).
  for (int k = -3000; k <= 3000; ++k) values.push_back(k / 1024.0);
  long compared = 0;
  for (const double v : values) {
    for (int d : {decimals(random), 9}) {
      REQUIRE(fixed(v, d) == reference(v, d));
      ++compared;
    }
  }
  CHECK(compared > 400000);
  CHECK(fixed(0.0009765625, 9) == "0.000976562");  // a tie, to even (printf's digits)
  CHECK(fixed(-1e-12, 9) == "-0.000000000");
  CHECK(fixed(2.5, 0) == "2");
  CHECK_THROWS_AS(fixed(std::numeric_limits<double>::infinity(), 9), std::invalid_argument);
  CHECK_THROWS_AS(fixed(1.0, 10), std::invalid_argument);
}

TEST_CASE("formatSeconds writes nine decimals that parse back to the same nanoseconds", "[io]") {
  CHECK(formatSeconds(0) == "0.000000000");
  CHECK(formatSeconds(1'500'000'001) == "1.500000001");
  CHECK(formatSeconds(-5) == "-0.000000005");
  std::mt19937_64 random(7);
  std::uniform_int_distribution<Timestamp> any(-9'000'000'000'000'000'000, 9'000'000'000'000'000'000);
  for (int i = 0; i < 10000; ++i) {
    const Timestamp t = any(random);
    const auto parsed = parseDecimalNanos(formatSeconds(t), kNanosPerSecond);
    REQUIRE(parsed.value);
    REQUIRE(*parsed.value == t);
  }
}

TEST_CASE("parseDecimalNanos converts decimal times exactly", "[io]") {
  CHECK(*parseDecimalNanos("1234567.123456789", kNanosPerSecond).value == 1'234'567'123'456'789);
  CHECK(*parseDecimalNanos("456250.005", kNanosPerSecond).value == 456'250'005'000'000);
  CHECK(*parseDecimalNanos("0.1", kNanosPerSecond).value == 100'000'000);
  CHECK(*parseDecimalNanos(".25", kNanosPerSecond).value == 250'000'000);
  CHECK(*parseDecimalNanos("+3", kNanosPerSecond).value == 3'000'000'000);
  CHECK(*parseDecimalNanos("1.0000000005", kNanosPerSecond).value == 1'000'000'001);
  CHECK(*parseDecimalNanos("1.00000000049", kNanosPerSecond).value == 1'000'000'000);
  CHECK(*parseDecimalNanos("-0.0000000015", kNanosPerSecond).value == -2);
  CHECK(*parseDecimalNanos("1.5", 1'000'000).value == 1'500'000);
  CHECK(*parseDecimalNanos("1500", 1'000).value == 1'500'000);
  CHECK(*parseDecimalNanos("1403636579758555392", 1).value == 1'403'636'579'758'555'392);
  CHECK(*parseDecimalNanos("1.5e3", kNanosPerSecond).value == 1'500'000'000'000);

  CHECK_FALSE(parseDecimalNanos("", kNanosPerSecond).value);
  CHECK_FALSE(parseDecimalNanos("-", kNanosPerSecond).value);
  CHECK_FALSE(parseDecimalNanos("1.2.3", kNanosPerSecond).value);
  CHECK_FALSE(parseDecimalNanos("12:00", kNanosPerSecond).value);
  CHECK_FALSE(parseDecimalNanos("99999999999", kNanosPerSecond).value);
  const auto nan = parseDecimalNanos("nan", kNanosPerSecond);
  REQUIRE_FALSE(nan.value);
  CHECK_THAT(nan.problem, Catch::Contains("NaN"));
}

TEST_CASE("parseFiniteDouble rejects NaN, infinity, overflow and trailing garbage", "[io]") {
  CHECK(*parseFiniteDouble("+1.5").value == 1.5);
  CHECK(*parseFiniteDouble("-2e-3").value == -2e-3);
  CHECK_THAT(parseFiniteDouble("nan").problem, Catch::Contains("NaN"));
  CHECK_THAT(parseFiniteDouble("-inf").problem, Catch::Contains("infinite"));
  CHECK_THAT(parseFiniteDouble("1e400").problem, Catch::Contains("out of the double range"));
  CHECK_THAT(parseFiniteDouble("1.5x").problem, Catch::Contains("not a number"));
  CHECK_THAT(parseFiniteDouble("++1").problem, Catch::Contains("not a number"));
  CHECK_THAT(parseFiniteDouble("").problem, Catch::Contains("empty"));
  CHECK(*parseInteger("-12").value == -12);
  CHECK_FALSE(parseInteger("1.0").value);
}

TEST_CASE("splitFields handles commas with blanks and runs of whitespace", "[io]") {
  std::vector<std::string_view> fields;
  splitFields(" 1, 2 ,,3\t", Delimiter::Comma, fields);
  REQUIRE(fields.size() == 4);
  CHECK(fields[0] == "1");
  CHECK(fields[1] == "2");
  CHECK(fields[2].empty());
  CHECK(fields[3] == "3");
  splitFields("  1 \t 2   3 ", Delimiter::Whitespace, fields);
  REQUIRE(fields.size() == 3);
  CHECK(fields[2] == "3");
}

TEST_CASE("DataError formats FILE:LINE:COLUMN: error: message and a hint", "[io]") {
  const DataError located("a.csv", 12, 7, "bad value", "fix it");
  CHECK(std::string(located.what()) == "a.csv:12:7: error: bad value\n  hint: fix it");
  CHECK(located.file() == "a.csv");
  CHECK(located.line() == 12);
  CHECK(located.column() == 7);
  CHECK(std::string(DataError("a.csv", 3, 0, "short line").what()) == "a.csv:3: error: short line");
  CHECK(std::string(DataError("a.csv", 0, 0, "file not found").what()) == "a.csv: error: file not found");
}

TEST_CASE("LineReader names missing files and directories, skips blank lines, sees truncation", "[io]") {
  testing::TempFolder folder;
  try {
    LineReader reader(folder.path() / "absent.csv");
    FAIL("expected DataError");
  } catch (const DataError& e) {
    CHECK(e.file() == (folder.path() / "absent.csv").string());
    CHECK_THAT(e.what(), Catch::Contains("file not found"));
  }
  CHECK_THROWS_WITH(LineReader(folder.path()), Catch::Contains("is a directory"));
  // A device is not a data file; /dev/zero would be read as one endless line.
  CHECK_THROWS_WITH(LineReader("/dev/zero"), Catch::Contains("/dev/zero: error: is a device or socket"));
  {
    LineReader endless(folder.write("endless.bin", std::string((1u << 20) + 1, 'x') + "\n"));
    CHECK_THROWS_WITH(endless.next(), Catch::Contains("endless.bin:1: error: line longer than 1 MiB"));
    LineReader just(folder.write("long.txt", std::string(1u << 20, 'x') + "\nb\n"));
    REQUIRE(just.next());
    CHECK(just.text().size() == (1u << 20));
    REQUIRE(just.next());
    CHECK(just.text() == "b");
    CHECK(just.number() == 2);
  }

  LineReader reader(folder.write("lines.txt", "a\r\n\n  \n# note\nb"));
  REQUIRE(reader.next());
  CHECK(reader.text() == "a");
  CHECK(reader.number() == 1);
  REQUIRE(reader.next());
  CHECK(reader.isComment());
  CHECK(reader.number() == 4);
  REQUIRE(reader.next());
  CHECK(reader.text() == "b");
  CHECK_FALSE(reader.endedWithNewline());
  CHECK_FALSE(reader.next());

  LineReader with_bom(folder.write("bom.csv", "\xEF\xBB\xBFt,gx\n"));
  REQUIRE(with_bom.next());
  CHECK(with_bom.text() == "t,gx");
}
