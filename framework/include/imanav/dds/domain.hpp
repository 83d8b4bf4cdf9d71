#pragma once
// One Cyclone DDS domain of this process and the participant every stream
// writer and reader of the process uses.
//
// The domain is always created from an XML configuration file, passed to
// Cyclone as its configuration string; Cyclone's built-in default (which
// uses multicast on every interface) is never used. The default file is
// configs/dds/loopback.xml: interface lo, no multicast, unicast discovery of
// 127.0.0.1 only, so nothing leaves 127.0.0.0/8.
//
// Cyclone allows one domain object per domain id in a process: create one
// Domain per process (or per test) and destroy every StreamWriter and
// StreamReader made from it before the Domain.
#include <cstdint>
#include <string>

namespace imanav::dds {

inline constexpr std::uint32_t kMaxDomainId = 230;

class Domain {
 public:
  // Throws std::invalid_argument for a domain id above kMaxDomainId, DdsError
  // when the file cannot be read or Cyclone refuses it (Cyclone prints its
  // own diagnostics on stderr) or the domain id is already in use here.
  explicit Domain(std::uint32_t domain_id, const std::string& config_path = defaultConfigPath());
  ~Domain();
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  std::uint32_t id() const { return id_; }
  const std::string& configPath() const { return config_path_; }
  std::int32_t participant() const { return participant_; }  // dds_entity_t

  // $IMANAV_DDS_CONFIG if set, else configs/dds/loopback.xml found by
  // imanav::findConfigFile (install tree, then source tree); "" if none.
  static std::string defaultConfigPath();

  // $IMANAV_DDS_DOMAIN if set (0..kMaxDomainId), else `fallback`. Throws
  // std::invalid_argument for a malformed or out-of-range value.
  static std::uint32_t idFromEnvironment(std::uint32_t fallback);

 private:
  std::uint32_t id_ = 0;
  std::string config_path_;
  std::int32_t domain_ = 0;
  std::int32_t participant_ = 0;
};

}  // namespace imanav::dds
