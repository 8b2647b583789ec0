<?xml version="1.0" encoding="UTF-8"?>
<!-- moth's default Cyclone DDS configuration: this machine only.
     Loopback interface, no multicast (lo has none, and nothing leaves the host), discovery by
     unicast to the local host. A fixed participant index ("auto": the first free one from 0) is
     what lets a unicast peer find a participant: Cyclone derives each participant's ports from
     the domain id and its index, and probes the indices 0..MaxAutoParticipantIndex of every
     peer. Any tool on this machine with the same file (CYCLONEDDS_URI=file://.../loopback.xml,
     or ros2 with RMW_IMPLEMENTATION=rmw_cyclonedds_cpp) sees moth's topics.
     Domain id="any": the domain id comes from the program (moth: --dds-domain, ROS_DOMAIN_ID). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
