#include "imanav/nodes/param_files.hpp"

#include "imanav/io/nav_yaml.hpp"
#include "imanav/nodes/array_calibration.hpp"

namespace imanav::nodes {

std::vector<nav::ImuDeterministicErrors> loadArrayCalibration(const NodeContext& ctx, int count) {
  if (ctx.params.text("calibration").empty()) {
    if (ctx.log) ctx.log->info("calibration: none (the samples are used as they come)");
    return {};
  }
  const auto table = loadParamFile(ctx, "calibration", "calibration",
                                   [](const std::string& f) { return io::loadImuArrayCalibration(f); });
  if (ctx.log) {
    ctx.log->info("calibration: {} ({} IMUs) removed from the samples", ctx.params.text("calibration"), table.imus.size());
  }
  return arrayErrors(table, count);
}

nav::ImuNoiseModel loadNoise(const NodeContext& ctx) {
  return loadParamFile(ctx, "noise", "noise", [](const std::string& f) { return io::loadImuNoiseModel(f); });
}

}  // namespace imanav::nodes
