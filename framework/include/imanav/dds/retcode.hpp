#pragma once
// Turning Cyclone DDS return codes into DdsError (includes Cyclone DDS's
// headers, as native_qos.hpp).
#include <string>
#include <string_view>

#include <dds/dds.h>

#include "imanav/dds/dds_error.hpp"

namespace imanav::dds {

// Returns rc when it is not an error (>= 0, entity handles included), else
// throws DdsError("<what>: <Cyclone's name of rc>").
inline dds_return_t checkDds(dds_return_t rc, std::string_view what) {
  if (rc < 0) throw DdsError(std::string(what) + ": " + dds_strretcode(rc));
  return rc;
}

}  // namespace imanav::dds
