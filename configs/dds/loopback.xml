<?xml version="1.0" encoding="UTF-8"?>
<!-- imanav's default Cyclone DDS 0.10 configuration: this machine only.
     The loopback interface, no multicast, unicast discovery of 127.0.0.1:
     nothing is ever sent to an address outside 127.0.0.0/8. Used by the
     tests and by local launches (imanav::dds::Domain's default). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="lo" multicast="false"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>50</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
      <!-- A process that dies is noticed after 2 s (default 10 s). -->
      <LeaseDuration>2 s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
