<?xml version="1.0" encoding="UTF-8"?>
<!--
  AeroWorks secured domain: permissions (OMG DDS-Security 1.1, section 9.4.1.3), one grant
  per identity of scripts/make-dds-security, matched by certificate subject. Signed by the
  permissions CA into permissions.p7s. Whatever a grant does not allow is denied.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <!-- The simulator: publishes the state topics and SimStatus, reads everything. -->
    <grant name="aeroworks_simulator">
      <subject_name>CN=aeroworks-simulator,O=AeroWorks</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>AeroWorks_AircraftState</topic>
            <topic>AeroWorks_MotionCue</topic>
            <topic>AeroWorks_PlatformState</topic>
            <topic>AeroWorks_SimStatus</topic>
          </topics>
          <partitions><partition>*</partition></partitions>
        </publish>
        <subscribe>
          <topics><topic>AeroWorks_*</topic></topics>
          <partitions><partition>*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- An external cockpit or outside simulator: may publish the inputs. -->
    <grant name="aeroworks_cockpit">
      <subject_name>CN=aeroworks-cockpit,O=AeroWorks</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <publish>
          <topics>
            <topic>AeroWorks_ControlInput</topic>
            <topic>AeroWorks_MotionInput</topic>
          </topics>
          <partitions><partition>*</partition></partitions>
        </publish>
        <subscribe>
          <topics><topic>AeroWorks_*</topic></topics>
          <partitions><partition>*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
    <!-- A display or instructor station (aeroworks monitor): reads, publishes nothing. -->
    <grant name="aeroworks_observer">
      <subject_name>CN=aeroworks-observer,O=AeroWorks</subject_name>
      <validity>
        <not_before>2020-01-01T00:00:00</not_before>
        <not_after>2100-01-01T00:00:00</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
        <subscribe>
          <topics><topic>AeroWorks_*</topic></topics>
          <partitions><partition>*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
