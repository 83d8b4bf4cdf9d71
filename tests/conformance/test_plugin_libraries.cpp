// The kit on real plugin libraries: conforming test plugins pass every
// check; each deliberately non-conforming plugin fails exactly its fault.
#include <catch2/catch.hpp>

#include "conformance_fixtures.hpp"

using namespace imanav::conformance;
using namespace imanav::conformance::test;
using Strings = std::vector<std::string>;

TEST_CASE("conforming test plugins pass every check") {
  for (const char* name : {"test_ticker", "test_mixer", "test_recorder"}) {
    const auto lines = checkPluginLibrary(good(name), quick());
    INFO(report(lines));
    CHECK(failed(lines).empty());
    CHECK(findLine(lines, "deterministic") != nullptr);
    CHECK(findLine(lines, "end_of_stream") != nullptr);
  }
}

TEST_CASE("a source run reports end of data or the epoch cap") {
  auto lines = checkPluginLibrary(good("test_ticker"), quick());
  REQUIRE(findLine(lines, "end_of_stream"));
  CHECK_THAT(findLine(lines, "end_of_stream")->detail, Catch::Contains("end of data after 100 epochs"));
  ConformanceOptions o = quick();
  o.max_epochs = 40;
  lines = checkPluginLibrary(good("test_ticker"), o);
  CHECK_THAT(findLine(lines, "end_of_stream")->detail, Catch::Contains("cap reached after 40 epochs"));
  CHECK(failed(lines).empty());
}

TEST_CASE("a library that is not a plugin gives one failing line") {
  const auto lines = checkPluginLibrary(kTestPlugins + "/broken/libtest_not_a_plugin.so");
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].check == "loads");
  CHECK_FALSE(lines[0].pass);
  CHECK_THAT(lines[0].detail, Catch::Contains("not an imanav plugin"));
  CHECK(tally(lines).failed == 1);
}

TEST_CASE("a missing library or an ABI mismatch fails to load") {
  auto lines = checkPluginLibrary(kBadPlugins + "/libimanav_no_such_plugin.so");
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0].detail, Catch::Contains("does not exist"));
  lines = checkPluginLibrary(kTestPlugins + "/broken/libimanav_test_abi_mismatch.so");
  REQUIRE(lines.size() == 1);
  CHECK_FALSE(lines[0].pass);
  CHECK_THAT(lines[0].detail, Catch::Contains("ABI"));
}

TEST_CASE("a default outside its own range fails the descriptor and the defaults check") {
  const auto lines = checkPluginLibrary(bad("test_bad_range_filter"), quick());
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"descriptor_valid", "params_defaults_applied"});
  CHECK_THAT(findLine(lines, "descriptor_valid")->detail, Catch::Contains("outside its own range"));
  CHECK(findLine(lines, "linear_gaussian_equals_kf")->pass);
}

TEST_CASE("a filter that accepts a NaN measurement fails the bad-input check only") {
  const auto lines = checkPluginLibrary(bad("test_bad_unchecked_filter"), quick());
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"bad_inputs_rejected"});
  CHECK(findLine(lines, "bad_inputs_rejected")->measured >= 1);
}

TEST_CASE("a source emitting the wrong type on a port fails the port check") {
  const auto lines = checkPluginLibrary(bad("test_bad_type_source"));
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"ports_match_emissions"});
  CHECK(findLine(lines, "ports_match_emissions")->measured == 10);
}

TEST_CASE("a source whose timestamps go back fails the timestamp check") {
  const auto lines = checkPluginLibrary(bad("test_bad_backwards_source"));
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"timestamps_non_decreasing"});
  CHECK(findLine(lines, "timestamps_non_decreasing")->measured == 20);
}

TEST_CASE("a source that restarts after its end of data fails the end-of-stream check") {
  const auto lines = checkPluginLibrary(bad("test_bad_revive_source"));
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"end_of_stream"});
}

TEST_CASE("a node emitting before the input time fails the timestamp check") {
  const auto lines = checkPluginLibrary(bad("test_bad_early_node"), quick());
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"timestamps_non_decreasing"});
  CHECK(findLine(lines, "timestamps_non_decreasing")->measured == 500);
}

TEST_CASE("a node emitting while handling a feedback input fails the port check") {
  const auto lines = checkPluginLibrary(bad("test_bad_feedback_node"), quick());
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"ports_match_emissions"});
  CHECK(findLine(lines, "ports_match_emissions")->detail.find("while handling a feedback input") != std::string::npos);
}

TEST_CASE("a node emitting from finish() fails the end-of-stream check") {
  const auto lines = checkPluginLibrary(bad("test_bad_finish_node"), quick());
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"end_of_stream"});
}

TEST_CASE("a node whose output depends on other instances fails determinism") {
  const auto lines = checkPluginLibrary(bad("test_bad_nondeterministic_node"), quick());
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"deterministic"});
}

TEST_CASE("a descriptor breaking the rules lists every problem") {
  const auto lines = checkPluginLibrary(bad("test_bad_descriptor"), quick());
  INFO(report(lines));
  CHECK(failed(lines) == Strings{"descriptor_valid", "params_defaults_applied"});
  const CheckLine& d = *findLine(lines, "descriptor_valid");
  CHECK(d.measured == 6);
  for (const char* what : {"is not [a-z0-9_]+", "no summary", "its default is not", "has no doc",
                           "is not one of its choices", "declared twice"}) {
    CHECK_THAT(d.detail, Catch::Contains(what));
  }
}

TEST_CASE("the built-in ukf plugin passes in quick mode") {
  const auto lines = checkPluginLibrary(kBuiltinPlugins + "/libimanav_ukf.so", quick());
  INFO(report(lines));
  CHECK(failed(lines).empty());
  const CheckLine* kf = findLine(lines, "linear_gaussian_equals_kf");
  REQUIRE(kf);
  CHECK(kf->measured <= 1e-9);
  CHECK(findLine(lines, "params_out_of_range_refused")->bound == "= 0 of 8");
  CHECK(findLine(lines, "params_unknown_choice_refused")->bound == "= 0 of 1");
}
