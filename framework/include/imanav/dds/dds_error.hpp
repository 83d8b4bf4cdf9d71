#pragma once
// A Cyclone DDS call that failed: the message says what was being done (with
// the topic or file involved) and the name of Cyclone's return code.
#include <stdexcept>

namespace imanav::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace imanav::dds
