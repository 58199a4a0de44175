#include "devices/dds/dds_domain.h"

#include <cstdlib>

namespace bath {

std::string DdsDomain::loopbackConfig() {
  // Unicast peers on loopback need participant indices so that each process gets its own port;
  // MaxAutoParticipantIndex bounds the ports a peer probes.
  return "<CycloneDDS><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General>"
         "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "</Domain></CycloneDDS>";
}

bool DdsDomain::rosDomainFromEnvironment(int* domain_id, std::string* error) {
  *domain_id = 0;
  const char* domain = std::getenv("ROS_DOMAIN_ID");
  if (domain == nullptr || *domain == '\0') return true;
  char* end = nullptr;
  const long id = std::strtol(domain, &end, 10);
  if (*end != '\0' || id < 0 || id > 232) {
    if (error) *error = std::string("ROS_DOMAIN_ID \"") + domain + "\" is not 0..232";
    return false;
  }
  *domain_id = static_cast<int>(id);
  return true;
}

dds_entity_t DdsDomain::createParticipant(int domain_id, dds_entity_t* owned_domain, std::string* error) {
  *owned_domain = 0;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri == nullptr || *uri == '\0') {
    const dds_entity_t domain = dds_create_domain(static_cast<dds_domainid_t>(domain_id), loopbackConfig().c_str());
    if (domain > 0) {
      *owned_domain = domain;
    } else if (domain != DDS_RETCODE_PRECONDITION_NOT_MET) {  // already created in this process: reuse it
      if (error) *error = std::string("cannot create the DDS domain: ") + dds_strretcode(domain);
      return domain;
    }
  }
  const dds_entity_t participant = dds_create_participant(static_cast<dds_domainid_t>(domain_id), nullptr, nullptr);
  if (participant < 0) {
    if (error) *error = std::string("cannot create a DDS participant: ") + dds_strretcode(participant);
    if (*owned_domain > 0) dds_delete(*owned_domain);
    *owned_domain = 0;
  }
  return participant;
}

}  // namespace bath
