<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS for a master and its workers on one machine: traffic stays on the loopback
     interface. Debian's `lo` has no MULTICAST flag, so Cyclone falls back to unicast discovery
     over localhost, which hands each process a participant index: the default limit of 9
     would stop the tenth process on the host, hence the raised MaxAutoParticipantIndex. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>120</MaxAutoParticipantIndex>
      <!-- How long a silent participant (a crashed master) is kept; worker crashes are
           detected sooner, by the evaluator.lease of their state writer. -->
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
