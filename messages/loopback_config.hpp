// Cyclone DDS configuration for tests and single-machine simulation: loopback
// only, no multicast, unicast discovery among the participants of this
// machine (ParticipantIndex auto, up to max_participant_index + 1 of them per
// domain), datagrams up to 64 kB and a socket receive buffer of up to 4 MiB
// for the stereo images (QOS.md "Stereo images"). Isolation between
// concurrent runs comes from the domain id. Pass it to
// DdsParticipant::open() or put it in CYCLONEDDS_URI (Cyclone accepts the XML
// text itself there). A non-empty discovery tag isolates further:
// participants only discover peers with the same domain id AND tag (tests
// use one per test process, so concurrent runs never see each other).
#pragma once

#include <string>

namespace navbox::link {

std::string loopback_config_xml(int max_participant_index = 20,
                                const std::string& discovery_tag = {});

}  // namespace navbox::link
