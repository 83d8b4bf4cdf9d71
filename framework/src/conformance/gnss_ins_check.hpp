#pragma once
// Filter plugins in the framework's own GNSS/INS error-state filter
// (fusion::GnssInsFilter through fusion::SingleImuEngine) with 9, 15 and 21
// states: a Monte-Carlo run on a simulated drive whose IMU has the errors the
// states model (docs/conformance.md, `gnss_ins_error_states`).
#include "imanav/conformance/check_line.hpp"
#include "imanav/conformance/options.hpp"
#include "imanav/filters/conformance.hpp"
#include "imanav/runtime/plugin.hpp"

namespace imanav::conformance::detail {

CheckLine gnssInsCheck(const PluginDescriptor& d, const filters::FilterFactory& make, const ConformanceOptions& o);

}  // namespace imanav::conformance::detail
