// Creates a Cyclone DDS participant the way bathassist configures DDS: loopback only, multicast
// off, unicast discovery of peers on 127.0.0.1 -- unless CYCLONEDDS_URI is set, in which case
// that configuration (the one ROS 2 users already maintain) is used unchanged.
#pragma once

#include <dds/dds.h>

#include <string>

namespace bath {

class DdsDomain {
 public:
  // Returns a participant handle (> 0), or a negative value and a sentence in *error.
  // *owned_domain receives the domain handle this call created (0 when it reused an existing
  // domain or CYCLONEDDS_URI is in charge); delete it after the participant.
  static dds_entity_t createParticipant(int domain_id, dds_entity_t* owned_domain, std::string* error);
  // The configuration used when CYCLONEDDS_URI is not set.
  static std::string loopbackConfig();
  // The ROS 2 domain from ROS_DOMAIN_ID (0 when unset); false and *error when it is not 0..232.
  static bool rosDomainFromEnvironment(int* domain_id, std::string* error);
};

}  // namespace bath
