// What the tests that run a Cyclone DDS program (tests/interop/) share: the
// CYCLONEDDS_URI that puts it on loopback beside Fast DDS's loopback
// participants (interop_test, cold_start_dds_test).
#pragma once

namespace radbias::service_test {

// Cyclone DDS on loopback without multicast, finding Fast DDS's loopback
// participants (radbias_participant_loopback: unicast discovery on
// 127.0.0.1) at the standard ports of participant indices.
inline constexpr const char* kCycloneLoopback =
    "<CycloneDDS><Domain Id=\"any\"><General><Interfaces>"
    "<NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>"
    "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";

}  // namespace radbias::service_test
