#include "comms/dds/participant.hpp"

#include <cstdlib>
#include <map>
#include <mutex>

#include "aw/version.hpp"
#include "comms/dds/check.hpp"
#include "comms/dds/cyclone_log.hpp"
#include "comms/dds/qos.hpp"

namespace aw::comms::dds {
namespace {

// dds_create_domain() may be called once per domain id and process; participants of the
// same id share that domain, which lives as long as one of them does.
std::shared_ptr<Entity> acquire_domain(dds_domainid_t id, const std::string& config) {
  capture_cyclone_log();  // before the domain starts its threads
  static std::mutex mutex;
  static std::map<dds_domainid_t, std::weak_ptr<Entity>> domains;
  const std::lock_guard lock(mutex);
  if (auto existing = domains[id].lock()) return existing;
  auto domain =
      std::make_shared<Entity>(check(dds_create_domain(id, config.c_str()), "dds_create_domain"));
  domains[id] = domain;
  return domain;
}

}  // namespace

std::string loopback_config() {
  return std::string("file://") + aw::data_dir + "/dds/loopback.xml";
}

std::string default_cyclone_config() {
  const char* user = std::getenv("CYCLONEDDS_URI");
  return (user != nullptr && *user != '\0') ? std::string(user) : loopback_config();
}

Participant::Participant(const DdsConfig& config)
    : config_(config), domain_(acquire_domain(config.domain_id, config.cyclone_config)) {
  Qos participant_qos;
  if (config.security) apply_security(participant_qos.get(), *config.security);
  participant_ =
      Entity(check(dds_create_participant(config.domain_id, participant_qos.get(), nullptr),
                   "dds_create_participant"));
  Qos group_qos;
  const char* partition = config.partition.c_str();
  dds_qset_partition(group_qos.get(), 1, &partition);
  publisher_ = Entity(check(dds_create_publisher(participant_.get(), group_qos.get(), nullptr),
                            "dds_create_publisher"));
  subscriber_ = Entity(check(dds_create_subscriber(participant_.get(), group_qos.get(), nullptr),
                             "dds_create_subscriber"));
}

}  // namespace aw::comms::dds
