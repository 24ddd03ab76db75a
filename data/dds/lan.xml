<?xml version="1.0" encoding="UTF-8"?>
<!--
  Example Cyclone DDS configuration for AeroWorks peers on several hosts of one LAN
  (simulator, cockpit displays, instructor station, motion computer).
  Select it with
      CYCLONEDDS_URI=file://$PWD/data/dds/lan.xml AW_DDS_INTERFACE=eth0 aeroworks ...
    - AW_DDS_INTERFACE names the one interface that faces the simulator LAN (never leave
      the choice to Cyclone: it takes the first interface it finds);
    - discovery by SPDP multicast on that interface (239.255.0.1, UDP 7400 + 250 * domain),
      so the hosts need no list of each other; keep the simulator LAN a separate segment or
      VLAN, and use a domain id of its own;
    - on a network without multicast, set AllowMulticast to false and list the hosts as
      <Peer Address="10.0.0.2"/> entries under Discovery/Peers.
  A secured domain (only authorised participants publish ControlInput or MotionInput)
  adds the DDS Security files: see README, "DDS".
-->
<CycloneDDS xmlns="https://cdds.io/config"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${AW_DDS_INTERFACE}"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
