#include "messages/loopback_config.hpp"

namespace navbox::link {

std::string loopback_config_xml(int max_participant_index, const std::string& discovery_tag) {
  return "<CycloneDDS><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast>"
         "<MaxMessageSize>65500B</MaxMessageSize><FragmentSize>62000B</FragmentSize></General>"
         "<Discovery>" +
         (discovery_tag.empty() ? std::string() : "<Tag>" + discovery_tag + "</Tag>") +
         "<ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>" +
         std::to_string(max_participant_index) +
         "</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "<Internal><SocketReceiveBufferSize min=\"default\" max=\"4MiB\"/></Internal>"
         "</Domain></CycloneDDS>";
}

}  // namespace navbox::link
