<?xml version="1.0" encoding="UTF-8"?>
<!--
  AeroWorks's default Cyclone DDS configuration: everything stays on this host.
  Used by every test and example, and by aeroworks unless CYCLONEDDS_URI is set.
    - the loopback interface only (Cyclone's own default takes the first interface);
    - no multicast: discovery is unicast to the peer 127.0.0.1, at the ports of
      participant indices 0..MaxAutoParticipantIndex;
    - participant index "auto": each process takes the next free index (and port pair).
-->
<CycloneDDS xmlns="https://cdds.io/config"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
