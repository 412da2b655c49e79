<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS (ground segment) profile for a multi-host rig (docs/hil.md): bound to the rig
     interface only, no multicast. 192.168.10.11 is THIS host, 192.168.10.12 the other one:
     EDIT both (one Peer per host of the rig); deploy/hosts/netns-hosts.sh makes the test
     hosts' copies from this file by replacing exactly these two addresses. Discovery is
     unicast to the listed hosts, probing participant indices 0..30 on the domain's ports,
     where the Fast DDS participants of deploy/dds/fastdds-lan.xml listen. Load with
     CYCLONEDDS_URI=file://<this file> (despin run --hosts does it on the test hosts). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface address="192.168.10.11"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="192.168.10.11"/>
        <Peer address="192.168.10.12"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
