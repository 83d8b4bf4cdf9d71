// imanav: command-line entry point.
#include <iostream>
#include <new>

#include "commands.hpp"
#include "imanav/base/config_error.hpp"

int main(int argc, char** argv) {
#ifdef IMANAV_BUILT_WITH_AVX2
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2")) {
    std::cerr << "imanav: error: this build uses AVX2 instructions (IMANAV_AVX2), which this CPU lacks; "
                 "rebuild with cmake -DIMANAV_AVX2=OFF\n";
    return imanav::cli::kExitFailure;
  }
#endif
  CLI::App app{"imanav: GPS-aided IMU-array navigation framework"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "imanav 0.1.0");
  imanav::cli::Action action;
  imanav::cli::addRegisteredCommands(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : imanav::cli::kExitConfigError;
  }
  try {
    return action ? action() : imanav::cli::kExitConfigError;
  } catch (const imanav::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return imanav::cli::kExitConfigError;
  } catch (const std::bad_alloc&) {
    std::cerr << "imanav: error: out of memory (a configuration or file asking for more than this machine has?)\n";
    return imanav::cli::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "imanav: error: " << e.what() << "\n";
    return imanav::cli::kExitFailure;
  }
}
