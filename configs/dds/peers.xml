<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS across machines on a network without multicast (clouds, containers, most
     VPNs): discovery is by unicast to the listed peers. Put the master's and every worker
     host's address in <Peers> (the same file on every machine is simplest) and select this
     file with CYCLONEDDS_URI=file:///path/peers.xml or evaluator.dds_config. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <!-- The interface that reaches the other hosts; "auto" picks the first usable one. -->
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="master.example.org"/>
        <Peer Address="worker1.example.org"/>
        <Peer Address="worker2.example.org"/>
      </Peers>
      <LeaseDuration>5 s</LeaseDuration>
    </Discovery>
  </Domain>
</CycloneDDS>
