#include "imanav/dds/domain.hpp"

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <dds/dds.h>

#include "imanav/dds/dds_error.hpp"
#include "imanav/runtime/data_files.hpp"

namespace imanav::dds {

namespace {

std::string readConfig(const std::string& path) {
  if (path.empty()) {
    throw DdsError("no DDS configuration file: dds/loopback.xml is not in " + configSearchPathText() +
                   "; give a path or set IMANAV_DDS_CONFIG");
  }
  std::ifstream in(path);
  if (!in) throw DdsError("cannot read the DDS configuration file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  if (xml.find("<CycloneDDS") == std::string::npos) {
    throw DdsError("'" + path + "' is not a Cyclone DDS configuration: it has no <CycloneDDS> element "
                   "(see configs/dds/loopback.xml)");
  }
  return xml;
}

}  // namespace

Domain::Domain(std::uint32_t domain_id, const std::string& config_path)
    : id_(domain_id), config_path_(config_path) {
  if (domain_id > kMaxDomainId) {
    throw std::invalid_argument("DDS domain id " + std::to_string(domain_id) + " is above " +
                                std::to_string(kMaxDomainId));
  }
  const std::string xml = readConfig(config_path_);
  domain_ = dds_create_domain(domain_id, xml.c_str());
  if (domain_ < 0) {
    const std::string what = "cannot create DDS domain " + std::to_string(domain_id) + " from '" + config_path_ + "': ";
    if (domain_ == DDS_RETCODE_PRECONDITION_NOT_MET) {
      throw DdsError(what + "the domain already exists in this process (one Domain per domain id)");
    }
    throw DdsError(what + dds_strretcode(domain_) + " (Cyclone DDS printed the details on stderr)");
  }
  participant_ = dds_create_participant(domain_id, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    dds_delete(domain_);
    throw DdsError("cannot create a DDS participant in domain " + std::to_string(domain_id) + ": " +
                   dds_strretcode(rc));
  }
}

Domain::~Domain() {
  dds_delete(participant_);
  dds_delete(domain_);
}

std::string Domain::defaultConfigPath() {
  if (const char* env = std::getenv("IMANAV_DDS_CONFIG"); env && *env) return env;
  return findConfigFile("dds/loopback.xml");
}

std::uint32_t Domain::idFromEnvironment(std::uint32_t fallback) {
  const char* env = std::getenv("IMANAV_DDS_DOMAIN");
  if (!env || !*env) return fallback;
  const std::string_view text(env);
  std::uint32_t id = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), id);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || id > kMaxDomainId) {
    throw std::invalid_argument("IMANAV_DDS_DOMAIN='" + std::string(text) + "' is not a DDS domain id (0.." +
                                std::to_string(kMaxDomainId) + ")");
  }
  return id;
}

}  // namespace imanav::dds
