<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS configuration for publishing to other machines: Cyclone picks the interface
     (the first non-loopback one that is up; name it instead with name="eth0") and discovers
     peers by multicast, as a default ROS 2 installation does. Select it with
       moth run SCENARIO --dds-config config/dds/lan.xml      or   MOTH_DDS_CONFIG=... moth run
     Peers on a network without multicast: set AllowMulticast false and list them as <Peer>s. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>default</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
