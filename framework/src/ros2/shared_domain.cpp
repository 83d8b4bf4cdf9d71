#include "imanav/ros2/shared_domain.hpp"

#include <map>
#include <mutex>

namespace imanav::ros2 {

std::shared_ptr<dds::Domain> sharedDomain() {
  static std::mutex mutex;
  static std::map<std::uint32_t, std::weak_ptr<dds::Domain>> domains;
  const std::uint32_t id = dds::Domain::idFromEnvironment(0);
  const std::lock_guard lock(mutex);
  if (auto existing = domains[id].lock()) return existing;
  auto domain = std::make_shared<dds::Domain>(id);
  domains[id] = domain;
  return domain;
}

}  // namespace imanav::ros2
