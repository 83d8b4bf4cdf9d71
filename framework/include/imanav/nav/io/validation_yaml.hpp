#pragma once
// ValidationOptions from a YAML map:
//   { max_gap_factor: 10, nominal_interval_s: 0.005, on_bad_record: error|warn, on_gap: error|warn }
#include <string>

#include <yaml-cpp/yaml.h>

#include "imanav/nav/io/validation.hpp"

namespace imanav::nav::io {

// Keys left out keep their value from defaults. Throws ConfigError.
ValidationOptions validationFromYaml(const YAML::Node& node, const std::string& source,
                                     ValidationOptions defaults);

}  // namespace imanav::nav::io
