<!-- Cyclone DDS configuration for a single machine (tests, pc-sim): loopback
     only, no multicast, unicast discovery among up to 21 participants per
     domain; datagrams of up to 64 kB (loopback's MTU) and a socket receive
     buffer of up to 4 MiB, so that the stereo images (0.36-1.4 MB samples,
     best effort, messages/QOS.md) arrive whole. The same text as
     navbox::link::loopback_config_xml() (a test checks it). Use: CYCLONEDDS_URI=file://$PWD/rt_core/link/cyclonedds-loopback.xml -->
<CycloneDDS>
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
      <FragmentSize>62000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="4MiB"/>
    </Internal>
  </Domain>
</CycloneDDS>
