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
    <!-- A deleted writer whose data a crashed peer never acknowledged lingers this long (1 s by
         default, per writer): a master interrupted after its workers died would wait for dead
         readers before it exits. Live peers acknowledge at once, and a worker learns that a
         run ended from the master's participant leaving as well. -->
    <Internal>
      <WriterLingerDuration>0 s</WriterLingerDuration>
    </Internal>
  </Domain>
</CycloneDDS>
