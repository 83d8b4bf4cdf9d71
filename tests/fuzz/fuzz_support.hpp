#pragma once
// Shared by the fuzz targets (tests/fuzz/*.cpp): each defines libFuzzer's
// LLVMFuzzerTestOneInput. Built two ways: by tools/fuzz.sh with clang's
// -fsanitize=fuzzer (coverage-guided search), and with the project's
// compiler and replay_main.cpp, which runs the shipped corpora under ctest.
//
// The contract a target checks: bad input ends in the project's located
// errors (ConfigError with file:line:column, io::DataError with file and
// line, UnitError), or in what the API documents; anything else - another
// exception, a crash, a hang - is a finding: the target aborts with it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <string_view>

#include <unistd.h>

#include "imanav/base/config_error.hpp"
#include "imanav/base/units.hpp"
#include "imanav/io/data_error.hpp"

namespace imanav::fuzz {

// A folder of this process for the files a target writes its input into.
inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path p = std::filesystem::path(tmp ? tmp : "/tmp") / ("imanav-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return folder;
}

inline std::filesystem::path writeScratch(const std::string& name, std::string_view bytes) {
  const std::filesystem::path file = scratchFolder() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

[[noreturn]] inline void finding(const char* what, const char* message) {
  std::fprintf(stderr, "imanav fuzz finding: %s: %s\n", what, message);
  std::abort();
}

// Runs fn; the project's located errors are the expected outcome of bad input.
template <class Fn>
void expectLocatedErrors(Fn&& fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    if (std::string_view(e.what()).find(':') == std::string_view::npos) finding("ConfigError without a location", e.what());
  } catch (const io::DataError&) {
  } catch (const units::UnitError&) {
  } catch (const std::bad_alloc&) {
    finding("std::bad_alloc", "an allocation the input size does not justify");
  } catch (const std::exception& e) {
    finding("unexpected exception", e.what());
  }
}

// Splits "NAME\nREST": the first line selects what a target exercises.
inline std::pair<std::string_view, std::string_view> selectorAndBody(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const auto newline = all.find('\n');
  if (newline == std::string_view::npos) return {all, {}};
  return {all.substr(0, newline), all.substr(newline + 1)};
}

}  // namespace imanav::fuzz
