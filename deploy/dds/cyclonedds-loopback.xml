<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS (ground segment) profile: loopback only, no multicast (docs/architecture.md).
     Derived from the verified ../shared/dds-loopback/cyclonedds.xml. Discovery is unicast
     to 127.0.0.1, probing participant indices 0..30 on the domain's ports, which is where
     the Fast DDS participants of deploy/dds/fastdds-loopback.xml listen, so onboard
     (Fast DDS) and ground (Cyclone DDS) find each other without leaving the host. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
