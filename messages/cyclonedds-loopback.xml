<!-- Cyclone DDS configuration for a single machine (tests, pc-sim): loopback
     only, no multicast, unicast discovery among up to 21 participants per
     domain. The same text as navbox::link::loopback_config_xml() (a test
     checks it). Use: CYCLONEDDS_URI=file://$PWD/rt_core/link/cyclonedds-loopback.xml -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
