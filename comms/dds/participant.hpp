// A DDS domain participant with its publisher and subscriber in the configured partition.
//
// Network configuration: the Cyclone DDS XML given in DdsConfig::cyclone_config. By
// default that is $CYCLONEDDS_URI when the user has set it, otherwise
// data/dds/loopback.xml (loopback interface only, no multicast): AeroWorks never starts
// on Cyclone's built-in default, which multicasts discovery on the first interface.
#pragma once

#include <dds/dds.h>

#include <memory>
#include <optional>
#include <string>

#include "comms/dds/entity.hpp"
#include "comms/dds/security.hpp"

namespace aw::comms::dds {

// The Cyclone configuration of data/dds/loopback.xml, as a file:// URI.
std::string loopback_config();
// $CYCLONEDDS_URI when set and not empty, else loopback_config().
std::string default_cyclone_config();

struct DdsConfig {
  dds_domainid_t domain_id = 0;
  std::string partition = "aeroworks";
  std::string cyclone_config = default_cyclone_config();  // XML or file:// URIs
  std::optional<SecurityFiles> security;                  // set: a secured participant
};

class Participant {
 public:
  explicit Participant(const DdsConfig& config);

  dds_entity_t get() const { return participant_.get(); }
  dds_entity_t publisher() const { return publisher_.get(); }
  dds_entity_t subscriber() const { return subscriber_.get(); }
  const DdsConfig& config() const { return config_; }

 private:
  DdsConfig config_;
  // The domain (one per id and process, shared by its participants); declared first so
  // that it is deleted last.
  std::shared_ptr<Entity> domain_;
  Entity participant_;
  // Children of participant_: deleted with it. Held to give them names.
  Entity publisher_;
  Entity subscriber_;
};

}  // namespace aw::comms::dds
